//! The road and the duration of `mrdamp simulate`'s settings: `--road` with `--speed`,
//! `--seed` and `--duration` and their defaults, or a base scenario's road with those that
//! are given.

use std::path::Path;

use mrdamp_core::Error;
use mrdamp_road::{Iso8608Profile, RoadSpec, SampledProfile, ensure_speed};

use crate::{PlantKind, Scenario, ScenarioPatch};

fn check_duration(d: f64) -> Result<f64, Error> {
    if d.is_finite() && d > 0.0 {
        Ok(d)
    } else {
        Err(Error::invalid("sim.duration", d, "must be finite and > 0 (s)"))
    }
}

/// `--speed` given for a road that carries no speed: an error unless the plant is a car
/// (whose forward speed it then is).
fn speed_only_for(speed: Option<f64>, plant: Option<PlantKind>, kind: &str) -> Result<(), Error> {
    match speed {
        Some(s) if !plant.is_some_and(PlantKind::is_car) => Err(Error::invalid(
            "road.speed",
            s,
            format!("applies only to the bump, random and iso8608 roads, not {kind}"),
        )),
        _ => Ok(()),
    }
}

/// `duration` (s) checked against the length of the road profile read from `path`.
fn check_csv_duration(path: &Path, duration: f64) -> Result<(), Error> {
    let profile = SampledProfile::from_csv(path)?;
    let length = profile.times().last().copied().unwrap_or(0.0);
    if duration > length + 1e-12 {
        return Err(Error::invalid(
            "sim.duration",
            duration,
            format!("must be within (0, {length}] s, the profile's length"),
        ));
    }
    Ok(())
}

/// `--speed` if given (checked), else `default` (m/s).
fn speed_or(a: &ScenarioPatch, default: f64) -> Result<f64, Error> {
    let speed = a.speed.unwrap_or(default);
    ensure_speed("road.speed", speed)?;
    Ok(speed)
}

/// Checks that `speed` (m/s) is within the vehicle speeds and `duration` (s) positive and that the drive stays within
/// one period of the ISO 8608 road `profile`.
///
/// # Errors
/// [`Error::InvalidParameter`] naming `road.speed` or `sim.duration`.
pub fn check_iso8608_drive(profile: &Iso8608Profile, speed: f64, duration: f64) -> Result<(), Error> {
    ensure_speed("road.speed", speed)?;
    if !(duration.is_finite() && duration > 0.0) {
        return Err(Error::invalid("sim.duration", duration, "must be finite and > 0 (s)"));
    }
    profile
        .check_distance(speed * duration)
        .map_err(|e| Error::invalid("sim.duration", duration, format!("at the speed {speed} m/s: {e}")))
}

/// The road and the duration (s) of the settings `road`, `speed`, `seed` and `duration` with
/// their defaults (as [`super::resolve`] does; the patch's `plant` only decides whether
/// `--speed` may go with a road that has no speed of its own).
///
/// # Errors
/// As [`super::resolve`], for those settings; `--road` is required.
pub fn resolve_road(a: &ScenarioPatch) -> Result<(RoadSpec, f64), Error> {
    if a.road.is_none() {
        return Err(Error::invalid("road", "(none)", "is required"));
    }
    road_and_duration(a, a.plant, None)
}

/// The road and duration of a run of `plant`: `--road` (its name with the road's defaults),
/// else the base's road, with `--seed`, `--speed` and `--duration` where given.
pub(super) fn road_and_duration(
    a: &ScenarioPatch,
    plant: Option<PlantKind>,
    base: Option<&Scenario>,
) -> Result<(RoadSpec, f64), Error> {
    let (mut road, base_duration) = match (&a.road, base) {
        (Some(name), _) => (name.clone().with_defaults(), None),
        (None, Some(b)) => (b.road.clone(), Some(b.sim.duration)),
        (None, None) => {
            return Err(Error::invalid("road", "(none)", "is required (or a base scenario)"));
        }
    };
    if road.speed().is_none() {
        let kind = if matches!(road, RoadSpec::Csv { .. }) { "csv" } else { "band-limited" };
        speed_only_for(a.speed, plant, kind)?;
    }
    let duration = match (a.duration, base_duration) {
        (Some(d), _) => check_duration(d)?,
        (None, Some(d)) => d,
        (None, None) => road.default_duration()?,
    };
    match &mut road {
        RoadSpec::Bump { speed } => *speed = speed_or(a, *speed)?,
        RoadSpec::Random { seed, speed, duration: length } => {
            *seed = a.seed.unwrap_or(*seed);
            *speed = speed_or(a, *speed)?;
            if a.duration.is_some() {
                *length = duration;
            }
        }
        RoadSpec::BandLimited { seed, duration: length, .. } => {
            *seed = a.seed.unwrap_or(*seed);
            if a.duration.is_some() {
                *length = duration;
            }
        }
        RoadSpec::Csv { path } => {
            if a.duration.is_some() {
                check_csv_duration(path, duration)?;
            }
        }
        RoadSpec::Iso8608 { profile, seed, speed } => {
            *seed = a.seed.unwrap_or(*seed);
            *speed = a.speed.unwrap_or(*speed);
            check_iso8608_drive(profile, *speed, duration)?;
        }
    }
    Ok((road, duration))
}
