//! The road and the duration of `mrdamp simulate`'s settings: `--road` with `--speed`,
//! `--seed` and `--duration` and their defaults, or a base scenario's road with those that
//! are given.

use std::path::Path;

use mrdamp_core::Error;
use mrdamp_road::{BumpParams, Iso8608Profile, RoadSpec, SampledProfile, ensure_speed};

use super::{DEFAULT_SEED, SimulateArgs, flagged, is_car};
use crate::{PlantKind, Scenario};

/// The default speed (m/s) of the random and ISO 8608 roads.
const ROAD_SPEED: f64 = 20.0;
/// The default duration (s) of the roads without a length of their own but the bump's.
const DURATION: f64 = 10.0;
/// The default duration (s) of the bump.
const BUMP_DURATION: f64 = 5.0;

fn check_duration(d: f64) -> Result<f64, Error> {
    if d.is_finite() && d > 0.0 {
        Ok(d)
    } else {
        Err(Error::invalid("--duration", d, "must be finite and > 0 (s)"))
    }
}

/// `--speed` given for a road that carries no speed: an error unless the plant is a car
/// (whose forward speed it then is).
fn speed_only_for(speed: Option<f64>, plant: Option<PlantKind>, kind: &str) -> Result<(), Error> {
    match speed {
        Some(s) if !plant.is_some_and(is_car) => Err(Error::invalid(
            "--speed",
            s,
            format!("applies only to --road bump|random|iso8608:…, not {kind}"),
        )),
        _ => Ok(()),
    }
}

/// `duration` (s) checked against a road profile's length, read from `path`.
fn csv_duration(path: &Path, duration: Option<f64>) -> Result<f64, Error> {
    let profile = SampledProfile::from_csv(path).map_err(flagged)?;
    let length = profile.times().last().copied().unwrap_or(0.0);
    let d = match duration {
        Some(d) => check_duration(d)?,
        None => length,
    };
    if d > length + 1e-12 {
        return Err(Error::invalid(
            "--duration",
            d,
            format!("must be within (0, {length}] s, the profile's length"),
        ));
    }
    Ok(d)
}

/// `--speed` if given (checked), else `default` (m/s).
fn speed_or(a: &SimulateArgs, default: f64) -> Result<f64, Error> {
    let speed = a.speed.unwrap_or(default);
    ensure_speed("--speed", speed)?;
    Ok(speed)
}

/// Checks that `speed` (m/s) is within the vehicle speeds and `duration` (s) positive and that the drive stays within
/// one period of the ISO 8608 road `profile` (errors name `--speed` and `--duration`).
///
/// # Errors
/// [`Error::InvalidParameter`] naming the flag.
pub fn check_iso8608_drive(profile: &Iso8608Profile, speed: f64, duration: f64) -> Result<(), Error> {
    ensure_speed("--speed", speed)?;
    if !(duration.is_finite() && duration > 0.0) {
        return Err(Error::invalid("--duration", duration, "must be finite and > 0 (s)"));
    }
    profile
        .check_distance(speed * duration)
        .map_err(|e| Error::invalid("--duration", duration, format!("with --speed {speed} m/s: {e}")))
}

/// The road and the duration (s) of the settings `road`, `speed`, `seed` and `duration` with
/// their defaults (as [`super::resolve`] does; `plant` only decides whether `--speed` may
/// go with a road that has no speed of its own).
///
/// # Errors
/// As [`super::resolve`], for those settings; `--road` is required.
pub fn resolve_road(a: &SimulateArgs) -> Result<(RoadSpec, f64), Error> {
    let plant = a.plant.as_deref().and_then(|p| p.parse().ok());
    let text = a.road.as_deref().ok_or_else(|| Error::invalid("--road", "(none)", "is required"))?;
    from_text(text, a, plant)
}

fn from_text(text: &str, a: &SimulateArgs, plant: Option<PlantKind>) -> Result<(RoadSpec, f64), Error> {
    let seed = a.seed.unwrap_or(DEFAULT_SEED);
    if let Some(path) = text.strip_prefix("csv:") {
        speed_only_for(a.speed, plant, "csv")?;
        let d = csv_duration(Path::new(path), a.duration)?;
        return Ok((RoadSpec::Csv { path: path.into() }, d));
    }
    if let Some(spec) = text.strip_prefix("iso8608:") {
        let profile: Iso8608Profile = spec
            .parse()
            .map_err(|e: Error| Error::invalid("--road", format!("iso8608:{spec}"), e.to_string()))?;
        let (speed, duration) = (a.speed.unwrap_or(ROAD_SPEED), a.duration.unwrap_or(DURATION));
        check_iso8608_drive(&profile, speed, duration)?;
        return Ok((RoadSpec::Iso8608 { profile, seed, speed }, duration));
    }
    match text {
        "bump" => Ok((
            RoadSpec::Bump { speed: speed_or(a, BumpParams::THESIS_SPEED)? },
            check_duration(a.duration.unwrap_or(BUMP_DURATION))?,
        )),
        "random" => {
            let d = check_duration(a.duration.unwrap_or(DURATION))?;
            Ok((RoadSpec::Random { seed, speed: speed_or(a, ROAD_SPEED)?, duration: d }, d))
        }
        "band-limited" => {
            speed_only_for(a.speed, plant, "band-limited")?;
            let d = check_duration(a.duration.unwrap_or(DURATION))?;
            Ok((RoadSpec::BandLimited { seed, f_max: 3.0, peak: 0.02, duration: d }, d))
        }
        other => Err(Error::invalid(
            "--road",
            other,
            "must be one of bump, random, band-limited, csv:PATH, iso8608:CLASS, iso8608:gd=…,w=…",
        )),
    }
}

/// The road and duration of a run of `plant`: `--road` (from the settings alone), else the
/// base's road with `--seed`, `--speed` and `--duration` where given.
pub(super) fn road_and_duration(
    a: &SimulateArgs,
    plant: PlantKind,
    base: Option<&Scenario>,
) -> Result<(RoadSpec, f64), Error> {
    let base = match (a.road.as_deref(), base) {
        (Some(text), _) => return from_text(text, a, Some(plant)),
        (None, None) => {
            return Err(Error::invalid(
                "--road",
                "(none)",
                "is required (or a base scenario, --scenario FILE)",
            ));
        }
        (None, Some(b)) => b,
    };
    let mut road = base.road.clone();
    let duration = match a.duration {
        Some(d) => check_duration(d)?,
        None => base.sim.duration,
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
            speed_only_for(a.speed, Some(plant), "band-limited")?;
            *seed = a.seed.unwrap_or(*seed);
            if a.duration.is_some() {
                *length = duration;
            }
        }
        RoadSpec::Csv { path } => {
            speed_only_for(a.speed, Some(plant), "csv")?;
            if a.duration.is_some() {
                csv_duration(path, Some(duration))?;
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
