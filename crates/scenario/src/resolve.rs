//! A [`ScenarioPatch`] applied to a scenario ([`Scenario::apply`]), and the one table of a
//! run's defaults ([`Scenario::default`]) that the settings of `mrdamp simulate` and
//! `mrdamp.simulate` are applied to ([`resolve`]): written once here for the CLI and the
//! Python package, so that both accept the same settings, apply the same defaults and reject
//! bad input for the same reason. The field of every [`Error::InvalidParameter`] is the
//! setting's path in the scenario (`road`, `sim.duration`, `sliding_mode.m_0`, …), which each
//! front end puts in its own words ([`crate::setting_names::in_words`]: `--duration` on the
//! command line, `duration` in Python).
//!
//! Every setting left out keeps the scenario's value, every one given overrides it. The
//! application is a sequence of small steps in the CLI's order of checks (plant and
//! suspensions, road and duration, engine, network, controller parameters, sliding mode,
//! vehicle, damper parameters); a new setting is one more field of [`ScenarioPatch`] and one
//! more step.

use mrdamp_core::Error;
use mrdamp_plants::VehicleParams;
use mrdamp_road::{RoadName, RoadSpec};
use mrdamp_sim::SimConfig;

use crate::setting_names::under;
use crate::{MrDamper, PlantKind, Scenario, ScenarioPatch, Suspension, SystemKind, shipped};

mod road;

pub use road::{check_iso8608_drive, resolve_road};

/// The fields that errors of a run (not of its settings) name by the setting's leaf, which the
/// command line names by a flag of the same name (`dt` → `--dt`).
pub const SIMULATE_FLAGS: &[&str] = &["speed", "seed", "duration", "dt", "substeps"];

/// The settings a run must be given when it has no base scenario, in the order they are
/// asked for.
const REQUIRED: [&str; 3] = ["plant", "suspension", "road"];

impl Default for Scenario {
    /// The one table of a run's defaults: the quarter car (Table 6.1) on the bump at the
    /// thesis speed V₀ = 0.856 m/s with the passive suspension, for
    /// [`RoadSpec::BUMP_DURATION`] (5 s) at [`SimConfig::default`]'s dt and sub-steps, with
    /// [`Scenario::new`]'s parameters (Tables 4.1, 6.2, section 7.2, the controllers'
    /// presets). It is what [`resolve`] gives for `quarter-car`, `bump` and `passive` alone;
    /// every other default of a run follows from its settings by [`Scenario::apply`] (a
    /// road's own defaults, [`mrdamp_road::RoadName::with_defaults`]).
    fn default() -> Self {
        let sim = SimConfig { duration: RoadSpec::BUMP_DURATION, ..SimConfig::default() };
        Scenario::new(PlantKind::QuarterCar, RoadName::Bump.with_defaults(), Suspension::Passive, None, sim)
    }
}

/// The scenario of the settings `patch` with the defaults ([`Scenario::default`] with the
/// patch applied); `plant`, `suspension` and `road` are required.
///
/// # Errors
/// [`Error::InvalidParameter`] whose field is the setting's path (`road`, `sim.duration`, …)
/// for a bad or missing value; [`Error::Data`] for an unreadable or malformed file: a road
/// profile by its path, a file setting by its path and the file (`mr_damper FILE`,
/// `vehicle.params FILE`, `controllers FILE`).
pub fn resolve(patch: &ScenarioPatch) -> Result<Scenario, Error> {
    let given = [patch.plant.is_some(), patch.suspension.is_some(), patch.road.is_some()];
    if let Some((path, _)) = REQUIRED.iter().zip(given).find(|(_, given)| !given) {
        return Err(Error::invalid(*path, "(none)", "is required (or a base scenario)"));
    }
    Scenario::default().apply(patch)
}

impl Scenario {
    /// This scenario with the settings given in `patch` overriding it (`mrdamp simulate
    /// --scenario FILE.toml`); with every setting left out, the scenario itself. A road given
    /// replaces this scenario's road, with `speed`, `seed` and `duration` from the patch or the
    /// road's defaults. The scenario is taken as valid (`crate::read_scenario` checks a
    /// file's); the result is to be validated ([`Scenario::validate`]) before it runs.
    ///
    /// # Errors
    /// As [`resolve`], for the settings given.
    pub fn apply(&self, patch: &ScenarioPatch) -> Result<Scenario, Error> {
        let (a, base) = (patch, self);
        let plant = a.plant.unwrap_or(base.plant);
        let suspension = a.suspension.unwrap_or(base.suspension);
        if plant != PlantKind::Seat
            && let Some(b) = &a.base
        {
            return Err(Error::invalid("base", b, "applies only to the seat plant"));
        }
        let seat_base = a.base.or(base.base);
        let (road, duration) = road::road_and_duration(a, Some(plant), Some(base))?;
        let sim = SimConfig {
            dt: a.dt.unwrap_or(base.sim.dt),
            substeps: a.substeps.unwrap_or(base.sim.substeps),
            duration,
            ..base.sim
        };
        sim.validate().map_err(|e| under("sim", e))?;
        let mut scenario = Scenario::new(plant, road, suspension, seat_base, sim);
        inherit(&mut scenario, base);
        network(&mut scenario, a, base)?;
        controller_params(&mut scenario, a)?;
        sliding_mode(&mut scenario, a)?;
        vehicle(&mut scenario, a, base)?;
        damper_params(&mut scenario, a)?;
        Ok(scenario)
    }
}

/// Keeps what the base says beyond the flags (plant parameters, the damper, the sliding
/// mode, the faults, the vehicle) wherever it still applies to the resolved plant and
/// suspensions.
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
    s.faults.clone_from(&base.faults);
    if let (Some(v), Some(b)) = (s.vehicle.as_mut(), base.vehicle.as_ref()) {
        v.params = b.params.clone();
    }
}

/// The inverse network: `--network`, else the base's, else the shipped one; read and checked
/// before any work. An error when one is given but no suspension uses it.
fn network(s: &mut Scenario, a: &ScenarioPatch, base: &Scenario) -> Result<(), Error> {
    if s.uses_network() {
        let (source, _) = match (&a.network, base.network.clone()) {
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
fn controller_params(s: &mut Scenario, a: &ScenarioPatch) -> Result<(), Error> {
    let Some(p) = &a.controller_params else { return Ok(()) };
    crate::load_controller_params(p, &mut s.controllers, &mut s.sliding_mode).map_err(|e| match e {
        Error::Data { message, .. } => Error::data(format!("controllers {}", p.display()), message),
        other => other,
    })
}

/// The sliding mode's settings: the `--smc-*` flags over Table 6.2 (or the base's), an
/// error when one is given but no suspension uses the sliding mode.
fn sliding_mode(s: &mut Scenario, a: &ScenarioPatch) -> Result<(), Error> {
    let smc = |x: Suspension| matches!(x, Suspension::Controlled(SystemKind::Smc, _));
    if a.sliding_mode.any() && !(smc(s.suspension) || s.base.is_some_and(smc)) {
        return Err(Error::invalid(
            "sliding_mode",
            s.suspension,
            "applies only when the suspension or the seat's base is smc+DAMPER",
        ));
    }
    s.sliding_mode = a.sliding_mode.apply(s.sliding_mode)?;
    Ok(())
}

/// The flags that apply only to some plants, and the vehicle of a car: its parameters from
/// `--vehicle-params` (or the base's) and, on a road without a speed of its own, the forward
/// speed from `--speed` (or the base's, default [`mrdamp_road::RoadSpec::DEFAULT_SPEED`]).
fn vehicle(s: &mut Scenario, a: &ScenarioPatch, base: &Scenario) -> Result<(), Error> {
    if let Some(p) = a.vehicle_params.as_ref().filter(|_| !s.plant.is_car()) {
        return Err(Error::invalid(
            "vehicle.params",
            p.display(),
            "applies only to the half-car and full-car plants",
        ));
    }
    let sliding_mode_path = if a.sliding_mode.any() { "sliding_mode" } else { "controllers.sliding_mode" };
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
        } else if let Some(from_base) = base.vehicle.as_ref().and_then(|v| v.speed) {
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
fn damper_params(s: &mut Scenario, a: &ScenarioPatch) -> Result<(), Error> {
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
