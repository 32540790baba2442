//! The settings of `mrdamp simulate` and `mrdamp.simulate`, and their resolution into a
//! [`Scenario`]: written once here for the CLI and the Python package, so that both accept
//! the same settings, apply the same defaults and reject bad input for the same reason. The
//! field of every [`Error::InvalidParameter`] is the setting's path in the scenario
//! (`road`, `sim.duration`, `sliding_mode.m_0`, …), which each front end puts in its own
//! words ([`crate::setting_names::in_words`]: `--duration` on the command line, `duration`
//! in Python).
//!
//! A run is resolved from the settings alone ([`resolve`]) or onto a base scenario
//! ([`resolve_onto`], `mrdamp simulate --scenario FILE.toml`): every setting left out keeps
//! the base's value, every one given overrides it. The resolution is a sequence of small
//! steps in the CLI's order of checks (plant and suspensions, road and duration, engine,
//! network, controller parameters, sliding mode, vehicle, damper parameters); a new setting is one more field of
//! [`SimulateArgs`] and one more step.

use std::path::PathBuf;

use mrdamp_core::Error;
use mrdamp_plants::VehicleParams;
use mrdamp_sim::SimConfig;

use crate::setting_names::under;
use crate::{MrDamper, PlantKind, Scenario, SlidingModeSettings, Suspension, SystemKind, shipped};

mod road;

pub use road::{check_iso8608_drive, resolve_road};

/// The settings of one run by the names of `mrdamp simulate`'s flags, before resolution;
/// `None` is a flag left out (its default, or the base scenario's value). `Default` leaves
/// every flag out.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SimulateArgs {
    /// `quarter-car`, `seat`, `half-car` or `full-car` (required without a base).
    pub plant: Option<String>,
    /// `bump`, `random`, `band-limited`, `csv:PATH` (a `t,x` profile in s and m),
    /// `iso8608:CLASS` or `iso8608:gd=G,w=W[,…]` (required without a base). Given with a
    /// base, it replaces the base's road, with `speed`, `seed` and `duration` from these
    /// settings or the road's defaults.
    pub road: Option<String>,
    /// Vehicle speed (m/s), within (0, [`mrdamp_road::MAX_SPEED`]], for bump (default 0.856),
    /// random and iso8608 (default 20); for the
    /// half and full car on other roads, the forward speed that delays the rear wheels.
    pub speed: Option<f64>,
    /// Seed of the random, band-limited and iso8608 roads (default
    /// [`mrdamp_road::RoadSpec::DEFAULT_SEED`]).
    pub seed: Option<u64>,
    /// `passive`, `mr-passive` or `SYSTEM+DAMPER` (see [`Suspension`]; required without a base).
    pub suspension: Option<String>,
    /// For the seat: the suspension of the quarter car beneath it (default passive).
    pub base: Option<String>,
    /// The inverse network file for `…+inverse-rnn` (default: the shipped `inverse-rnn`).
    pub network: Option<PathBuf>,
    /// Simulated time (s); default 5 (bump), 10 (random, band-limited, iso8608), the
    /// profile's length (csv).
    pub duration: Option<f64>,
    /// Controller sample interval (s), default [`SimConfig::default`]'s.
    pub dt: Option<f64>,
    /// RK4 sub-steps per sample, default [`SimConfig::default`]'s.
    pub substeps: Option<usize>,
    /// A parameter file (`{"model", "parameters"}`) for the MR damper instead of Table 4.1.
    pub damper_params: Option<PathBuf>,
    /// The sliding mode's settings (`--smc-*`), each left out keeping Table 6.2's (or the
    /// base's) value.
    pub smc: SmcArgs,
    /// For the half and full car: a vehicle parameter file instead of the shipped sedan.
    pub vehicle_params: Option<PathBuf>,
    /// A JSON file of controller settings laid over the presets (or the base's): any of the
    /// scenario's `controllers` fields, and `sliding_mode` (under the `--smc-*` flags), see
    /// [`crate::apply_controller_params`].
    pub controller_params: Option<PathBuf>,
}

impl SimulateArgs {
    /// The settings of a run of `plant` on `road` with `suspension`, every other flag left out.
    pub fn new(plant: impl Into<String>, road: impl Into<String>, suspension: impl Into<String>) -> Self {
        Self {
            plant: Some(plant.into()),
            road: Some(road.into()),
            suspension: Some(suspension.into()),
            ..Self::default()
        }
    }
}

/// The `--smc-*` settings of the sliding mode ([`SlidingModeSettings`]); `None` keeps the
/// value of Table 6.2 (or of the base scenario).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SmcArgs {
    /// `--smc-lambda`: sliding-surface slope λ (1/s), ≥ 0.
    pub lambda: Option<f64>,
    /// `--smc-mu`: mass-uncertainty bound μ, ≥ 1.
    pub mu: Option<f64>,
    /// `--smc-phi`: reaching-condition constant φ (m/s²), ≥ 0.
    pub phi: Option<f64>,
    /// `--smc-boundary`: boundary-layer width Φ (m/s), > 0.
    pub boundary: Option<f64>,
    /// `--smc-c-ref`: reference skyhook damping c_s,ref (N·s/m), > 0.
    pub c_ref: Option<f64>,
    /// `--smc-k-ref`: reference stiffness k_s,ref (N/m), > 0.
    pub k_ref: Option<f64>,
    /// `--smc-m0`: nominal body mass m_b0 (kg), > 0.
    pub m_0: Option<f64>,
    /// `--smc-m-ref`: reference-model mass m_b,ref (kg), > 0.
    pub m_ref: Option<f64>,
}

impl SmcArgs {
    /// Whether any setting is given.
    pub fn any(&self) -> bool {
        self.values().iter().any(Option::is_some)
    }

    /// Each setting's value, in the order of [`SlidingModeSettings`].
    fn values(&self) -> [Option<f64>; 8] {
        [self.lambda, self.mu, self.phi, self.boundary, self.c_ref, self.k_ref, self.m_0, self.m_ref]
    }

    /// `start` with the given settings replaced, validated.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the setting (`sliding_mode.m_0`) and its range.
    pub fn apply(&self, start: SlidingModeSettings) -> Result<SlidingModeSettings, Error> {
        let mut s = start;
        let slots = [
            &mut s.lambda,
            &mut s.mu,
            &mut s.phi,
            &mut s.boundary,
            &mut s.c_ref,
            &mut s.k_ref,
            &mut s.m_0,
            &mut s.m_ref,
        ];
        for (value, slot) in self.values().into_iter().zip(slots) {
            if let Some(v) = value {
                *slot = v;
            }
        }
        s.validate().map_err(|e| under("sliding_mode", e))?;
        Ok(s)
    }
}

/// The fields that errors of a run (not of its settings) name by the setting's leaf, which the
/// command line names by a flag of the same name (`dt` → `--dt`).
pub const SIMULATE_FLAGS: &[&str] = &["speed", "seed", "duration", "dt", "substeps"];

/// `s` parsed, a bad value reported under the setting `path`.
pub(crate) fn parse<T: std::str::FromStr<Err = Error>>(path: &str, s: &str) -> Result<T, Error> {
    s.parse().map_err(|e: Error| match e {
        Error::InvalidParameter { value, expected, .. } => Error::invalid(path, value, expected),
        other => other,
    })
}

/// The scenario of `mrdamp simulate`'s settings `a`, with the flags' defaults.
///
/// # Errors
/// [`Error::InvalidParameter`] whose field is the setting's path (`road`, `sim.duration`, …)
/// for a bad or missing value; [`Error::Data`] for an unreadable or malformed file: a road
/// profile by its path, a file setting by its path and the file (`mr_damper FILE`,
/// `vehicle.params FILE`, `controllers FILE`).
pub fn resolve(a: &SimulateArgs) -> Result<Scenario, Error> {
    resolve_with(a, None)
}

/// The scenario `base` with the settings given in `a` overriding it (`mrdamp simulate
/// --scenario FILE.toml`); with every setting left out, `base` itself. `base` is taken as
/// valid (`crate::read_scenario` checks a file's).
///
/// # Errors
/// As [`resolve`], for the settings given.
pub fn resolve_onto(base: &Scenario, a: &SimulateArgs) -> Result<Scenario, Error> {
    resolve_with(a, Some(base))
}

/// A required setting: given, else the base's, else an error naming its path.
fn required<T>(path: &str, given: Option<Result<T, Error>>, base: Option<T>) -> Result<T, Error> {
    match (given, base) {
        (Some(v), _) => v,
        (None, Some(b)) => Ok(b),
        (None, None) => Err(Error::invalid(path, "(none)", "is required (or a base scenario)")),
    }
}

fn resolve_with(a: &SimulateArgs, base: Option<&Scenario>) -> Result<Scenario, Error> {
    let plant: PlantKind =
        required("plant", a.plant.as_deref().map(|p| parse("plant", p)), base.map(|b| b.plant))?;
    let suspension: Suspension = required(
        "suspension",
        a.suspension.as_deref().map(|s| parse("suspension", s)),
        base.map(|b| b.suspension),
    )?;
    let seat_base: Option<Suspension> = match &a.base {
        Some(b) => Some(parse("base", b)?),
        None => base.and_then(|b| b.base),
    };
    if plant != PlantKind::Seat
        && let Some(b) = &a.base
    {
        return Err(Error::invalid("base", b, "applies only to the seat plant"));
    }
    let (road, duration) = road::road_and_duration(a, Some(plant), base)?;
    let start = base.map_or_else(SimConfig::default, |b| b.sim);
    let sim = SimConfig {
        dt: a.dt.unwrap_or(start.dt),
        substeps: a.substeps.unwrap_or(start.substeps),
        duration,
        ..start
    };
    sim.validate().map_err(|e| under("sim", e))?;
    let mut scenario = Scenario::new(plant, road, suspension, seat_base, sim);
    if let Some(b) = base {
        inherit(&mut scenario, b);
    }
    network(&mut scenario, a, base)?;
    controller_params(&mut scenario, a)?;
    sliding_mode(&mut scenario, a)?;
    vehicle(&mut scenario, a, base)?;
    damper_params(&mut scenario, a)?;
    Ok(scenario)
}

/// Keeps what the base says beyond the flags (plant parameters, the damper, the sliding
/// mode, the vehicle) wherever it still applies to the resolved plant and suspensions.
fn inherit(s: &mut Scenario, base: &Scenario) {
    s.quarter_car = base.quarter_car;
    if s.seat.is_some() && base.seat.is_some() {
        s.seat = base.seat;
    }
    if s.mr_damper.is_some() && base.mr_damper.is_some() {
        s.mr_damper = base.mr_damper;
    }
    s.sliding_mode = base.sliding_mode;
    s.controllers = base.controllers;
    if let (Some(v), Some(b)) = (s.vehicle.as_mut(), base.vehicle.as_ref()) {
        v.params = b.params.clone();
    }
}

/// The inverse network: `--network`, else the base's, else the shipped one; read and checked
/// before any work. An error when one is given but no suspension uses it.
fn network(s: &mut Scenario, a: &SimulateArgs, base: Option<&Scenario>) -> Result<(), Error> {
    if s.uses_network() {
        let (source, _) = match (&a.network, base.and_then(|b| b.network.clone())) {
            (None, Some(from_base)) => shipped::checked_inverse("network", from_base, s.sim.dt)?,
            (path, _) => shipped::inverse_network("network", path.as_deref(), s.sim.dt)?,
        };
        s.network = Some(source);
    } else if let Some(p) = &a.network {
        return Err(Error::invalid("network", p.display(), "applies only to a …+inverse-rnn suspension"));
    }
    Ok(())
}

/// `--controller-params`: the controllers' settings (and the sliding mode's) from a file,
/// over the presets or the base's.
fn controller_params(s: &mut Scenario, a: &SimulateArgs) -> Result<(), Error> {
    let Some(p) = &a.controller_params else { return Ok(()) };
    crate::load_controller_params(p, &mut s.controllers, &mut s.sliding_mode).map_err(|e| match e {
        Error::Data { message, .. } => Error::data(format!("controllers {}", p.display()), message),
        other => other,
    })
}

/// The sliding mode's settings: the `--smc-*` flags over Table 6.2 (or the base's), an
/// error when one is given but no suspension uses the sliding mode.
fn sliding_mode(s: &mut Scenario, a: &SimulateArgs) -> Result<(), Error> {
    let smc = |x: Suspension| matches!(x, Suspension::Controlled(SystemKind::Smc, _));
    if a.smc.any() && !(smc(s.suspension) || s.base.is_some_and(smc)) {
        return Err(Error::invalid(
            "sliding_mode",
            s.suspension,
            "applies only when the suspension or the seat's base is smc+DAMPER",
        ));
    }
    s.sliding_mode = a.smc.apply(s.sliding_mode)?;
    Ok(())
}

/// The flags that apply only to some plants, and the vehicle of a car: its parameters from
/// `--vehicle-params` (or the base's) and, on a road without a speed of its own, the forward
/// speed from `--speed` (or the base's, default [`mrdamp_road::RoadSpec::DEFAULT_SPEED`]).
fn vehicle(s: &mut Scenario, a: &SimulateArgs, base: Option<&Scenario>) -> Result<(), Error> {
    if let Some(p) = a.vehicle_params.as_ref().filter(|_| !s.plant.is_car()) {
        return Err(Error::invalid(
            "vehicle.params",
            p.display(),
            "applies only to the half-car and full-car plants",
        ));
    }
    let sliding_mode_path = if a.smc.any() { "sliding_mode" } else { "controllers.sliding_mode" };
    crate::vehicle::check_plant_rules(s.plant, s.suspension, &s.sliding_mode, sliding_mode_path)?;
    if !s.plant.is_car() {
        return Ok(());
    }
    s.controllers.check_plant(s.plant).map_err(|e| under("controllers", e))?;
    let own_speed = s.road.speed().is_some();
    let Some(vehicle) = s.vehicle.as_mut() else { return Ok(()) };
    if let Some(p) = &a.vehicle_params {
        vehicle.params = VehicleParams::load(p).map_err(|e| file_error("vehicle.params", p, e))?;
    }
    if !own_speed {
        if let Some(speed) = a.speed {
            mrdamp_road::ensure_speed("vehicle.speed", speed)?;
            vehicle.speed = Some(speed);
        } else if let Some(from_base) = base.and_then(|b| b.vehicle.as_ref()).and_then(|v| v.speed) {
            vehicle.speed = Some(from_base);
        }
    }
    Ok(())
}

/// The error of the file `p` given for the setting `path`, named by both: an I/O failure
/// stays one ([`Error::Io`]), anything else is the file's content ([`Error::Data`]).
fn file_error(path: &str, p: &std::path::Path, e: Error) -> Error {
    let source = format!("{path} {}", p.display());
    match e {
        Error::Io { message, .. } => Error::Io { path: source, message },
        e => Error::data(source, e.to_string()),
    }
}

/// `--damper-params`: the MR damper's model and parameters from a file.
fn damper_params(s: &mut Scenario, a: &SimulateArgs) -> Result<(), Error> {
    let Some(p) = &a.damper_params else { return Ok(()) };
    let model = mrdamp_bouc_wen::ParametricModel::load(p).map_err(|e| file_error("mr_damper", p, e))?;
    if s.mr_damper.is_none() {
        return Err(Error::invalid(
            "mr_damper",
            p.display(),
            "applies only to a suspension with an MR damper (not passive)",
        ));
    }
    s.mr_damper = Some(MrDamper::from_model(model));
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests;
