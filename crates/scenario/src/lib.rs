#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod comfort;
mod controller_settings;
mod controller_stage;
mod dispatch;
mod faulted;
mod grid;
mod in_order;
mod network;
mod patch;
mod plant_system;
mod resolve;
mod scenario_file;
mod seat;
pub mod setting_names;
pub mod shipped;
mod summary;
mod suspension;
mod unstable;
mod validate;
mod value_tree;
mod vehicle;

use std::collections::BTreeMap;
use std::str::FromStr;

use mrdamp_bouc_wen::{ModifiedBoucWenParams, ParametricModel};
use mrdamp_comfort::WeightedSummary;
use mrdamp_core::{Error, PlantOutputs};
use mrdamp_plants::{QuarterCar, QuarterCarParams, SeatParams};
use mrdamp_road::RoadSpec;
use mrdamp_signal::Metrics;
use mrdamp_sim::fault::{Fault, FaultReport};
use mrdamp_sim::{Discard, Record, SimConfig, Sink};
use serde::{Deserialize, Serialize};

pub use comfort::RunComfort;
pub use controller_settings::{
    ControllerSettings, PassiveDamping, apply_controller_params, load_controller_params,
};
pub use controller_stage::{CarPresets, ControllerSpec, ControllerStage, Corners, Hardware, Target};
pub use dispatch::{AnyDamperController, AnySystem};
pub use faulted::{FAULT_SEED, FaultStage, Supervised};
pub use grid::{AxisValues, ExpandOptions, GridAxis, GridRange, GridRun, SweepGrid, expand};
pub use in_order::run_in_order;
pub use mrdamp_system_control::SlidingModeSettings;
pub use network::NetworkSource;
pub use patch::{ScenarioPatch, SlidingModePatch};
pub use plant_system::PlantSystem;
pub use resolve::{SIMULATE_FLAGS, check_iso8608_drive, resolve, resolve_road};
pub use scenario_file::{read_scenario, scenario_from_toml, scenario_to_toml};
pub use seat::body_motion;
pub use shipped::ShippedNetwork;
use summary::{Forward, Summarise};
pub use suspension::{DamperKind, Suspension, SystemKind};
pub use validate::{Runnable, ValidScenario};
pub use vehicle::{CarSetup, corner_properties, corner_system, left_right_tracks, modal_skyhook};

/// Which plant to simulate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PlantKind {
    /// The quarter car of eqs 6.1–6.3 (Table 6.1).
    QuarterCar,
    /// The seat of eqs 7.1–7.2 on the body of a separately solved quarter car.
    Seat,
    /// The half car with a seat (`mrdamp_plants::HalfCar`), a damper at both corners.
    HalfCar,
    /// The full car with a seat (`mrdamp_plants::FullCar`), a damper at all four corners.
    FullCar,
}

impl PlantKind {
    /// The command-line names.
    pub const NAMES: &'static [&'static str] = &["quarter-car", "seat", "half-car", "full-car"];

    /// True for the plants with corners (half and full car).
    pub fn is_car(self) -> bool {
        matches!(self, Self::HalfCar | Self::FullCar)
    }

    /// Its command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Self::QuarterCar => "quarter-car",
            Self::Seat => "seat",
            Self::HalfCar => "half-car",
            Self::FullCar => "full-car",
        }
    }
}

impl FromStr for PlantKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "quarter-car" => Ok(Self::QuarterCar),
            "seat" => Ok(Self::Seat),
            "half-car" => Ok(Self::HalfCar),
            "full-car" => Ok(Self::FullCar),
            _ => Err(Error::invalid("plant", s, format!("must be one of {}", Self::NAMES.join(", ")))),
        }
    }
}

/// Everything that defines a run. Serialised as the `scenario` of `mrdamp simulate --format
/// json` and as a scenario file (TOML, [`scenario_to_toml`]); unknown keys are rejected.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The plant.
    pub plant: PlantKind,
    /// The road under the quarter car (for the seat: under the quarter car beneath it).
    pub road: RoadSpec,
    /// The plant's own suspension (for the seat: the seat's).
    pub suspension: Suspension,
    /// For the seat: the suspension of the quarter car whose body is the seat's base.
    pub base: Option<Suspension>,
    /// Engine settings.
    pub sim: SimConfig,
    /// Quarter-car parameters (Table 6.1), for the quarter car and the seat's base (unused by
    /// the half and full car, which take theirs from `vehicle`).
    pub quarter_car: QuarterCarParams,
    /// Seat parameters (section 7.2), for the seat plant.
    pub seat: Option<SeatParams>,
    /// The MR damper's model and parameters (Table 4.1 by default), when an MR damper is fitted.
    pub mr_damper: Option<MrDamper>,
    /// The inverse network, when an inverse-RNN controller is used (the caller names it: a
    /// file, or a network shipped inside the program, shown by its name).
    pub network: Option<NetworkSource>,
    /// The sliding mode's settings (Table 6.2 by default; absent in older scenario files).
    #[serde(default)]
    pub sliding_mode: SlidingModeSettings,
    /// Every other controller's gains and settings, and the passive suspension's dampers
    /// (each field's preset by default; absent in older scenario files).
    #[serde(default)]
    pub controllers: ControllerSettings,
    /// For the half and full car: the vehicle's parameters and speed (absent otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<CarSetup>,
    /// Faults injected into the plant's own sensor stage and coil supply (none by default;
    /// absent from the JSON when empty). Grammar: [`mrdamp_sim::fault::Fault`].
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub faults: Vec<Fault>,
}

impl Scenario {
    /// A scenario with the thesis parameters and no network (see [`Scenario::with_network`]).
    pub fn new(
        plant: PlantKind,
        road: RoadSpec,
        suspension: Suspension,
        base: Option<Suspension>,
        sim: SimConfig,
    ) -> Self {
        let base = match plant {
            PlantKind::Seat => Some(base.unwrap_or(Suspension::Passive)),
            _ => None,
        };
        let uses_mr = suspension.uses_mr_damper() || base.is_some_and(|b| b.uses_mr_damper());
        Self {
            plant,
            suspension,
            base,
            sim,
            quarter_car: QuarterCarParams::table_6_1(),
            seat: (plant == PlantKind::Seat).then(SeatParams::section_7_2),
            mr_damper: uses_mr.then(|| MrDamper::ModifiedBoucWen(ModifiedBoucWenParams::table_4_1())),
            network: None,
            sliding_mode: SlidingModeSettings::table_6_2(),
            controllers: ControllerSettings::default(),
            vehicle: plant.is_car().then(|| CarSetup::new(&road)),
            road,
            faults: Vec::new(),
        }
    }

    /// True when one of its suspensions needs the inverse network.
    pub fn uses_network(&self) -> bool {
        self.suspension.uses_network() || self.base.is_some_and(|b| b.uses_network())
    }

    /// The files a run of it reads, by the field path of the setting that names each
    /// (`road`, `network`: see [`setting_names`]): a
    /// `csv:` road profile and a network file. Parameter files are read when a scenario is
    /// resolved ([`ScenarioPatch::files`]), and their values are part of the scenario.
    pub fn files_read(&self) -> Vec<(&'static str, &std::path::Path)> {
        let road = match &self.road {
            RoadSpec::Csv { path } => Some(("road", path.as_path())),
            _ => None,
        };
        let network = match &self.network {
            Some(NetworkSource::File(path)) => Some(("network", path.as_path())),
            _ => None,
        };
        road.into_iter().chain(network).collect()
    }

    /// The same scenario with the inverse network `network`, kept only when a suspension
    /// uses it (so that the serialised scenario names no file it does not read).
    pub fn with_network(mut self, network: impl Into<NetworkSource>) -> Self {
        let network = network.into();
        self.network = self.uses_network().then_some(network);
        self
    }
}

/// The MR damper of a [`Scenario`]: any of the parametric models. Serialised untagged, so
/// that the modified Bouc-Wen model stays the bare parameter object `{"c0a": …, …}` it has
/// always been in `mrdamp simulate --format json`, while the others appear in the parameter
/// file form `{"model": "bouc-wen", "parameters": {…}}`. Read back by its form: a table with
/// `model` is a parameter file's, any other the modified Bouc-Wen parameters (so that a
/// missing or unknown parameter is named).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum MrDamper {
    /// The modified Bouc-Wen model (Table 4.1 by default).
    ModifiedBoucWen(ModifiedBoucWenParams),
    /// Any other model (a modified Bouc-Wen one is normalised to the variant above by
    /// [`MrDamper::from_model`]).
    Model(ParametricModel),
}

impl<'de> Deserialize<'de> for MrDamper {
    fn deserialize<De: serde::Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        use serde::de::Error as _;
        let value = serde_json::Value::deserialize(deserializer)?;
        if value.get("model").is_some() {
            ParametricModel::deserialize(value).map(Self::from_model).map_err(De::Error::custom)
        } else {
            ModifiedBoucWenParams::deserialize(value).map(Self::ModifiedBoucWen).map_err(De::Error::custom)
        }
    }
}

impl MrDamper {
    /// The damper of a parameter file.
    pub fn from_model(m: ParametricModel) -> Self {
        match m {
            ParametricModel::ModifiedBoucWen(p) => Self::ModifiedBoucWen(p),
            other => Self::Model(other),
        }
    }

    /// Its model and parameters.
    pub fn model(&self) -> ParametricModel {
        match self {
            Self::ModifiedBoucWen(p) => ParametricModel::ModifiedBoucWen(*p),
            Self::Model(m) => *m,
        }
    }
}

/// The outcome of a run: the scenario, every signal's metrics, and the record itself.
#[derive(Clone, Debug, Serialize)]
pub struct ScenarioResult {
    /// The resolved scenario.
    pub scenario: Scenario,
    /// PTP, RMS and max |·| of each reported signal, by name.
    pub metrics: BTreeMap<String, Metrics>,
    /// The time series (not serialised; written as CSV by the CLI).
    #[serde(skip)]
    pub record: Record,
    /// The names of the reported signals, in order.
    #[serde(skip)]
    pub signals: Vec<String>,
    /// For the seat: the record of the quarter car beneath it (not serialised).
    #[serde(skip)]
    pub vehicle_record: Option<Record>,
    /// For a run with faults: each fault's detection and fallback times.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub faults: Option<FaultReport>,
    /// The ride comfort ([`ScenarioResult::comfort`]), computed as the run went.
    #[serde(skip)]
    pub ride_comfort: Option<RunComfort>,
}

/// The outcome of a streamed run ([`run_streaming`]): a [`ScenarioResult`] without its records.
#[derive(Clone, Debug)]
pub struct RunSummary {
    /// The resolved scenario.
    pub scenario: Scenario,
    /// PTP, RMS and max |·| of each reported signal, by name.
    pub metrics: BTreeMap<String, Metrics>,
    /// The names of the reported signals, in order.
    pub signals: Vec<String>,
    /// The ride comfort (see [`ScenarioResult::comfort`]).
    pub comfort: Option<RunComfort>,
    /// For a run with faults: each fault's detection and fallback times.
    pub faults: Option<FaultReport>,
}

/// Where a run's samples go: the plant's own rows (all columns, or the reported signals only)
/// and, for the seat, the rows of the quarter car beneath it.
pub(crate) struct Sinks<'a> {
    pub(crate) rows: &'a mut dyn Sink,
    pub(crate) forward: Forward,
    pub(crate) vehicle: &'a mut (dyn Sink + Send),
}

impl Sinks<'_> {
    /// The summarising sink of the plant's own run: metrics of `signals`, comfort of the
    /// `comfort` columns.
    pub(crate) fn summarise(&mut self, signals: Vec<String>, comfort: &[&'static str]) -> Summarise<'_> {
        Summarise::new(signals, comfort, self.forward, &mut *self.rows)
    }
}

/// Runs the scenario, validated ([`Runnable`]), and keeps its records
/// ([`ScenarioResult::record`], and for the seat the quarter car's beneath it).
///
/// # Errors
/// Those of [`Scenario::validate`], and the engine's.
pub fn run(scenario: &impl Runnable) -> Result<ScenarioResult, Error> {
    let valid = scenario.validated()?;
    let scenario = &*valid;
    let (mut record, mut vehicle) = (Record::default(), Record::default());
    let sinks = Sinks { rows: &mut record, forward: Forward::All, vehicle: &mut vehicle };
    let summary = run_into(scenario, sinks)?;
    Ok(ScenarioResult {
        scenario: summary.scenario,
        metrics: summary.metrics,
        record,
        signals: summary.signals,
        vehicle_record: (scenario.plant == PlantKind::Seat).then_some(vehicle),
        faults: summary.faults,
        ride_comfort: summary.comfort,
    })
}

/// Runs the scenario without keeping its record: `rows` receives, sample by sample, `t` and
/// the reported signals ([`RunSummary::signals`], the columns `mrdamp simulate --out` writes);
/// the metrics and the comfort are computed as the run goes (the same bytes as [`run`]'s).
/// The memory does not grow with the duration, for the seat too: the quarter car beneath it
/// runs in step with it, in a second thread, its body motion streamed to the seat's base. The
/// scenario is validated first ([`Runnable`]).
///
/// # Errors
/// As [`run`], and the sink's own.
pub fn run_streaming(scenario: &impl Runnable, rows: &mut dyn Sink) -> Result<RunSummary, Error> {
    run_into(&*scenario.validated()?, Sinks { rows, forward: Forward::Reported, vehicle: &mut Discard })
}

/// The engine's entry: a validated scenario's run into `sinks`.
///
/// # Errors
/// Those of the run; a divergence, a non-finite demand or a non-finite metric as
/// [`Error::Unstable`], naming the settings changed from their defaults.
pub(crate) fn run_into(scenario: &ValidScenario, sinks: Sinks<'_>) -> Result<RunSummary, Error> {
    let summary = run_plant(scenario, sinks).map_err(|e| unstable::blamed(scenario, e))?;
    unstable::finite(scenario, summary)
}

/// [`run_into`]'s run, by plant.
fn run_plant(scenario: &ValidScenario, mut sinks: Sinks<'_>) -> Result<RunSummary, Error> {
    let model = scenario
        .mr_damper
        .map_or(ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::table_4_1()), |d| d.model());
    let mr = model.damper()?;
    if scenario.plant.is_car() {
        return vehicle::run_car(scenario, mr, sinks);
    }
    let sim = &scenario.sim;
    let road = scenario.road.build(sim.dt)?;
    let quarter = QuarterCar::new(scenario.quarter_car)?;
    let gains = &scenario.controllers;
    let reported = |names: &[&str]| {
        let mut names: Vec<String> = names.iter().map(|s| (*s).to_string()).collect();
        if scenario.suspension.uses_mr_damper() {
            names.extend(["voltage", "desired_force"].map(String::from));
        }
        if !scenario.faults.is_empty() {
            names.push("fail_safe".into());
        }
        names
    };
    match scenario.plant {
        PlantKind::Seat => seat::run_seat(scenario, (quarter, road), mr, sinks, &reported),
        _ => {
            let comfort = &["body_acceleration", "seat_acceleration"];
            let mut sum = sinks.summarise(reported(quarter.output_names()), comfort);
            let hardware = Hardware::one_damper(quarter, road, mr, gains.passive_damper(false));
            let report = ControllerSpec::of(scenario, Target::Vehicle).run(hardware, sim, &mut sum)?;
            Ok(summary_of(scenario, sum, None, report))
        }
    }
}

/// The summary of a finished run: the metrics and comfort `sum` kept (the body's comfort from
/// `body`, the quarter car beneath a seat, when given) and the fault report.
pub(crate) fn summary_of(
    scenario: &Scenario,
    sum: Summarise<'_>,
    body: Option<Result<Option<WeightedSummary>, Error>>,
    faults: Option<FaultReport>,
) -> RunSummary {
    let body = body.unwrap_or_else(|| sum.comfort("body_acceleration"));
    let comfort = comfort::run_comfort(body, sum.comfort("seat_acceleration"));
    RunSummary {
        scenario: scenario.clone(),
        metrics: sum.metrics(),
        signals: sum.into_signals(),
        comfort,
        faults,
    }
}

#[cfg(test)]
mod tests {
    use mrdamp_bouc_wen::BinghamParams;

    use super::*;

    #[test]
    fn mr_damper_keeps_the_bare_modified_form_and_tags_the_others() {
        // The default damper serialises exactly as the bare parameter struct always did.
        let p = ModifiedBoucWenParams::table_4_1();
        let d = MrDamper::from_model(ParametricModel::ModifiedBoucWen(p));
        assert_eq!(serde_json::to_string(&d).unwrap(), serde_json::to_string(&p).unwrap());
        let b = MrDamper::from_model(ParametricModel::Bingham(BinghamParams::equivalent_to_table_4_1()));
        let v = serde_json::to_value(b).unwrap();
        assert_eq!(v["model"], "bingham");
        for d in [d, b] {
            let back: MrDamper = serde_json::from_str(&serde_json::to_string(&d).unwrap()).unwrap();
            assert_eq!(back, d);
        }
    }
}
