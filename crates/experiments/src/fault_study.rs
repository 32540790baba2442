//! The fault study: every controlled quarter-car suspension × every fault kind, on the thesis
//! bump and on the random road, and the full car's suspensions × every fault kind at one
//! corner on an ISO 8608 road, through the faulty sensor stage and the fail-safe supervisor
//! (`mrdamp_sim::fault`). For each run: the loss against the fault-free run (RMS body
//! acceleration, RMS dynamic tyre load), the detection and fallback latency, and the
//! invariants (voltage within `[0, V_max]` at every sample and corner; the car stays bounded).

use std::path::PathBuf;

use mrdamp_core::{DamperController, Error};
use mrdamp_road::{BumpParams, RoadSpec};
use mrdamp_scenario::{AnyDamperController, NetworkSource, PlantKind, Scenario, Suspension, run};
use mrdamp_signal::{max_abs, rms};
use mrdamp_sim::SimConfig;
use mrdamp_sim::fault::{Check, Fault};
use rayon::prelude::*;
use serde::Serialize;

/// The bound (m) on the body displacement a run must stay within to count as not diverged
/// (the bump is 35 mm high, the random road's σ about 17 mm).
pub const BODY_BOUND: f64 = 1.0;

/// Settings of the study.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FaultStudyConfig {
    /// Engine settings (durations below).
    pub sim: SimConfig,
    /// Bump run length (s), as Tables 6.4/6.5.
    pub bump_duration: f64,
    /// Random-road run length (s) and seed, as one seed of Table 6.6.
    pub random_duration: f64,
    /// Seed of the random road.
    pub random_seed: u64,
    /// The faults, one per kind, by short name.
    pub faults: Vec<(String, Fault)>,
    /// The controlled suspensions.
    pub suspensions: Vec<Suspension>,
    /// The inverse network for the `…+inverse-rnn` suspensions.
    pub network: PathBuf,
    /// The full-car block.
    pub car: CarFaults,
}

/// The full-car block of the study: each suspension with one fault of each kind at one
/// corner's sensors (or its coil's supply), the other corners healthy.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CarFaults {
    /// The road.
    pub road: RoadSpec,
    /// Its name in the study's rows.
    pub road_name: String,
    /// Run length (s).
    pub duration: f64,
    /// The faulted corner.
    pub corner: &'static str,
    /// The faults, one per kind, by the same short names as the quarter car's.
    pub faults: Vec<(String, Fault)>,
    /// The suspensions.
    pub suspensions: Vec<Suspension>,
}

impl FaultStudyConfig {
    /// The report's settings: every `SYSTEM+DAMPER` suspension of `mrdamp simulate`, the bump
    /// (5 s) and random road (10 s, seed 1), and one fault of each kind on every sensor at once
    /// from 0.7 s (on the bump's rising half) to the end: NaN, dropout (held, zero), stuck at
    /// 20 % of full scale, bias 10 %, noise σ 2 %, delay 20 ms, quantisation 1 % of full scale,
    /// and the coil's power loss.
    pub fn standard(network: PathBuf) -> Result<Self, Error> {
        let faults: Vec<(String, Fault)> = [
            ("nan", "all:nan@0.7"),
            ("dropout-hold", "all:dropout=hold@0.7"),
            ("dropout-zero", "all:dropout=zero@0.7"),
            ("stuck", "all:stuck=20%@0.7"),
            ("bias", "all:bias=10%@0.7"),
            ("noise", "all:noise=2%@0.7"),
            ("delay", "all:delay=0.02@0.7"),
            ("quantise", "all:quantise=1%@0.7"),
            ("power-loss", "power:loss@0.7"),
        ]
        .into_iter()
        .map(|(name, text)| Ok((name.to_string(), text.parse()?)))
        .collect::<Result<_, Error>>()?;
        let suspensions: Vec<Suspension> = Suspension::names()
            .iter()
            .filter_map(|n| n.parse().ok())
            .filter(|s| matches!(s, Suspension::Controlled(..)))
            .collect();
        let car = CarFaults::standard(&faults)?;
        Ok(Self {
            sim: SimConfig::default(),
            bump_duration: 5.0,
            random_duration: 10.0,
            random_seed: 1,
            faults,
            suspensions,
            network,
            car,
        })
    }

    fn roads(&self) -> [(&'static str, RoadSpec, f64); 2] {
        [
            ("bump", RoadSpec::Bump { speed: BumpParams::THESIS_SPEED }, self.bump_duration),
            (
                "random",
                RoadSpec::Random { seed: self.random_seed, speed: 20.0, duration: self.random_duration },
                self.random_duration,
            ),
        ]
    }
}

impl CarFaults {
    /// The full car (the sedan) on ISO 8608 class C at 20 m/s for 10 s (seed 1), each
    /// per-corner suspension with CS (the sliding mode, skyhook, groundhook and hybrid at every
    /// corner) and the modal skyhook, with each of the quarter car's faults (`standard`) at the
    /// front-left corner only (`all_fl:…`, `power_fl:loss`).
    ///
    /// # Errors
    /// None in practice (the texts are fixed).
    pub fn standard(quarter_car_faults: &[(String, Fault)]) -> Result<Self, Error> {
        let corner = "fl";
        let faults =
            quarter_car_faults.iter().map(|(name, f)| (name.clone(), Fault { corner: Some(corner), ..*f }));
        let suspensions = ["smc+cs", "skyhook+cs", "groundhook+cs", "hybrid+cs", "modal-skyhook+cs"]
            .into_iter()
            .map(str::parse)
            .collect::<Result<_, Error>>()?;
        Ok(Self {
            road: "iso8608:C".parse()?,
            road_name: "iso8608:C".to_string(),
            duration: 10.0,
            corner,
            faults: faults.collect(),
            suspensions,
        })
    }
}

/// The columns a study's run reads on a plant: body acceleration, the tyre load (at the faulted
/// corner of a car), the body's displacement (heave at the centre of mass of a car) and the
/// voltage at each corner.
struct Columns {
    tyre_load: String,
    body_displacement: &'static str,
    voltages: Vec<String>,
}

impl Columns {
    fn of(plant: PlantKind, corner: &str) -> Self {
        match plant {
            PlantKind::FullCar => Self {
                tyre_load: format!("dynamic_tyre_load_{corner}"),
                body_displacement: "z",
                voltages: ["fl", "fr", "rl", "rr"].map(|c| format!("voltage_{c}")).to_vec(),
            },
            _ => Self {
                tyre_load: "dynamic_tyre_load".into(),
                body_displacement: "body_displacement",
                voltages: vec!["voltage".into()],
            },
        }
    }
}

/// One run of the study.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FaultRun {
    /// The plant.
    pub plant: String,
    /// The suspension.
    pub suspension: String,
    /// `bump` or `random` (the quarter car), the car block's road name (the full car).
    pub road: String,
    /// The fault's short name (`none` for the fault-free run).
    pub fault: String,
    /// The fault in the grammar of `--fault` (empty for the fault-free run).
    pub spec: String,
    /// RMS body acceleration (m/s²).
    pub rms_body_acceleration: f64,
    /// RMS dynamic tyre load (N).
    pub rms_dynamic_tyre_load: f64,
    /// Change of the RMS body acceleration against the fault-free run (fraction).
    pub body_acceleration_change: f64,
    /// Change of the RMS dynamic tyre load (at the faulted corner of a car) against the
    /// fault-free run (fraction).
    pub tyre_load_change: f64,
    /// Detection − fault start (s); `None`: not detected.
    pub detection_latency: Option<f64>,
    /// Fallback − detection (s).
    pub fallback_latency: Option<f64>,
    /// The check that found it.
    pub check: Option<Check>,
    /// Detections before the fault began or on no faulted sensor (false alarms).
    pub false_alarms: usize,
    /// The smallest and largest commanded voltage (V) over every corner.
    pub voltage_range: (f64, f64),
    /// The damper controller's `V_max` (V).
    pub v_max: f64,
    /// `max |x_b|` (m; the heave `z` at the centre of mass of a car).
    pub max_body_displacement: f64,
    /// Both invariants held: voltage within `[0, V_max]` at every sample, the run finished
    /// with `max |x_b|` within [`BODY_BOUND`].
    pub invariants_hold: bool,
}

/// The study's result.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FaultStudy {
    /// Its settings.
    pub config: FaultStudyConfig,
    /// Every run: per suspension and road, the fault-free run first, then each fault.
    pub runs: Vec<FaultRun>,
}

impl FaultStudy {
    /// True when every run kept both invariants.
    pub fn all_invariants_hold(&self) -> bool {
        self.runs.iter().all(|r| r.invariants_hold)
    }
}

fn column<'a>(r: &'a mrdamp_sim::Record, name: &str) -> Result<&'a [f64], Error> {
    r.column(name).ok_or_else(|| Error::data("fault study record", format!("no `{name}`")))
}

/// One case of the study: a plant with a suspension on a road, fault-free and with each fault.
struct Case<'a> {
    plant: PlantKind,
    suspension: Suspension,
    road_name: &'a str,
    road: RoadSpec,
    duration: f64,
    faults: &'a [(String, Fault)],
    columns: Columns,
}

/// Runs the study on the rayon pool (the result does not depend on the thread count).
///
/// # Errors
/// A network that does not load, or a fault-free run that fails. A faulty run that diverges
/// is not an error: it is a run whose invariants do not hold.
pub fn fault_study(cfg: &FaultStudyConfig) -> Result<FaultStudy, Error> {
    let network = NetworkSource::from(cfg.network.clone());
    let roads = cfg.roads();
    let mut cases: Vec<Case<'_>> = Vec::new();
    for s in &cfg.suspensions {
        for (road_name, road, duration) in &roads {
            let (road, duration, faults) = (road.clone(), *duration, &cfg.faults[..]);
            let columns = Columns::of(PlantKind::QuarterCar, "");
            cases.push(Case {
                plant: PlantKind::QuarterCar,
                suspension: *s,
                road_name,
                road,
                duration,
                faults,
                columns,
            });
        }
    }
    let car = &cfg.car;
    for s in &car.suspensions {
        cases.push(Case {
            plant: PlantKind::FullCar,
            suspension: *s,
            road_name: &car.road_name,
            road: car.road.clone(),
            duration: car.duration,
            faults: &car.faults,
            columns: Columns::of(PlantKind::FullCar, car.corner),
        });
    }
    let runs: Vec<Vec<FaultRun>> =
        cases.par_iter().map(|case| study_case(case, cfg.sim, &network)).collect::<Result<_, Error>>()?;
    Ok(FaultStudy { config: cfg.clone(), runs: runs.into_iter().flatten().collect() })
}

fn study_case(case: &Case<'_>, sim: SimConfig, network: &NetworkSource) -> Result<Vec<FaultRun>, Error> {
    let Case { plant, suspension, road_name, columns, .. } = case;
    let sim = SimConfig { duration: case.duration, ..sim };
    let scenario =
        Scenario::new(*plant, case.road.clone(), *suspension, None, sim).with_network(network.clone());
    let v_max = match suspension {
        Suspension::Controlled(_, d) | Suspension::ModalSkyhook(d) => {
            AnyDamperController::new(*d, &scenario.controllers, Some(network))?.v_max()
        }
        _ => 0.0,
    };
    let base = run(&scenario)?;
    let base_ba = rms(column(&base.record, "body_acceleration")?);
    let base_dtl = rms(column(&base.record, &columns.tyre_load)?);
    let mut out = Vec::new();
    let none = (String::from("none"), None);
    for (name, fault) in std::iter::once(none).chain(case.faults.iter().map(|(n, f)| (n.clone(), Some(*f)))) {
        let faulty = Scenario { faults: fault.into_iter().collect(), ..scenario.clone() };
        let result = if fault.is_some() { run(&faulty) } else { Ok(base.clone()) };
        let row = match result {
            Ok(r) => {
                let ba = rms(column(&r.record, "body_acceleration")?);
                let dtl = rms(column(&r.record, &columns.tyre_load)?);
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for name in &columns.voltages {
                    for v in column(&r.record, name)? {
                        (lo, hi) = (lo.min(*v), hi.max(*v));
                    }
                }
                let x_b = max_abs(column(&r.record, columns.body_displacement)?);
                let outcome = r.faults.as_ref().and_then(|f| f.faults.first().cloned());
                FaultRun {
                    plant: plant.name().to_string(),
                    suspension: suspension.to_string(),
                    road: road_name.to_string(),
                    fault: name,
                    spec: fault.map(|f| f.to_string()).unwrap_or_default(),
                    rms_body_acceleration: ba,
                    rms_dynamic_tyre_load: dtl,
                    body_acceleration_change: ba / base_ba - 1.0,
                    tyre_load_change: dtl / base_dtl - 1.0,
                    detection_latency: outcome.as_ref().and_then(|o| o.detection_latency),
                    fallback_latency: outcome.as_ref().and_then(|o| o.fallback_latency),
                    check: outcome.as_ref().and_then(|o| o.check),
                    false_alarms: r.faults.as_ref().map_or(0, |f| f.unattributed.len()),
                    voltage_range: (lo, hi),
                    v_max,
                    max_body_displacement: x_b,
                    invariants_hold: lo >= 0.0 && hi <= v_max && x_b.is_finite() && x_b <= BODY_BOUND,
                }
            }
            Err(Error::Diverged { .. }) => FaultRun {
                plant: plant.name().to_string(),
                suspension: suspension.to_string(),
                road: road_name.to_string(),
                fault: name,
                spec: fault.map(|f| f.to_string()).unwrap_or_default(),
                rms_body_acceleration: f64::NAN,
                rms_dynamic_tyre_load: f64::NAN,
                body_acceleration_change: f64::NAN,
                tyre_load_change: f64::NAN,
                detection_latency: None,
                fallback_latency: None,
                check: None,
                false_alarms: 0,
                voltage_range: (f64::NAN, f64::NAN),
                v_max,
                max_body_displacement: f64::INFINITY,
                invariants_hold: false,
            },
            Err(other) => return Err(other),
        };
        out.push(row);
    }
    Ok(out)
}
