//! The settings of `mrdamp simulate` by flag name, and their resolution into a [`Scenario`]:
//! written once here for the CLI and the Python package, so that both accept the same names,
//! apply the same defaults and reject bad input with the same message.

use std::path::{Path, PathBuf};

use mrdamp_core::Error;
use mrdamp_road::{BumpParams, RoadSpec, SampledProfile};
use mrdamp_sim::SimConfig;

use crate::{MrDamper, PlantKind, Scenario, Suspension};

/// The settings of one run by the names of `mrdamp simulate`'s flags, before resolution.
/// [`SimulateArgs::new`] gives the flags' defaults.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulateArgs {
    /// `quarter-car` or `seat`.
    pub plant: String,
    /// `bump`, `random`, `band-limited` or `csv:PATH` (a `t,x` profile in s and m).
    pub road: String,
    /// Vehicle speed (m/s) for bump (default 0.856) and random (default 20).
    pub speed: Option<f64>,
    /// Seed of the random and band-limited roads (default 1).
    pub seed: u64,
    /// `passive`, `mr-passive` or `SYSTEM+DAMPER` (see [`Suspension`]).
    pub suspension: String,
    /// For the seat: the suspension of the quarter car beneath it (default passive).
    pub base: Option<String>,
    /// The inverse network for `…+inverse-rnn` (default: the one passed to [`resolve`]).
    pub network: Option<PathBuf>,
    /// Simulated time (s); default 5 (bump), 10 (random, band-limited), the profile's length (csv).
    pub duration: Option<f64>,
    /// Controller sample interval (s), default 1 ms.
    pub dt: f64,
    /// RK4 sub-steps per sample (default 10).
    pub substeps: usize,
    /// A parameter file (`{"model", "parameters"}`) for the MR damper instead of Table 4.1.
    pub damper_params: Option<PathBuf>,
}

impl SimulateArgs {
    /// The settings with every optional flag at its default.
    pub fn new(plant: impl Into<String>, road: impl Into<String>, suspension: impl Into<String>) -> Self {
        Self {
            plant: plant.into(),
            road: road.into(),
            speed: None,
            seed: 1,
            suspension: suspension.into(),
            base: None,
            network: None,
            duration: None,
            dt: 1e-3,
            substeps: 10,
            damper_params: None,
        }
    }
}

/// The settings whose library errors name a flag of the same name (`dt` → `--dt`).
const FLAGS: &[&str] = &["speed", "seed", "duration", "dt", "substeps"];

/// An error of the library with its field renamed to the flag (`dt` → `--dt`).
fn flagged(e: Error) -> Error {
    match e {
        Error::InvalidParameter { field, value, expected } if FLAGS.contains(&field.as_str()) => {
            Error::InvalidParameter { field: format!("--{field}"), value, expected }
        }
        other => other,
    }
}

fn parse<T: std::str::FromStr<Err = Error>>(flag: &str, s: &str) -> Result<T, Error> {
    s.parse().map_err(|e: Error| match e {
        Error::InvalidParameter { value, expected, .. } => Error::invalid(flag, value, expected),
        other => flagged(other),
    })
}

/// The road and the duration (s) of the settings `road`, `speed`, `seed` and `duration`, with
/// their defaults; as [`resolve`] does.
///
/// # Errors
/// As [`resolve`], for those settings.
pub fn resolve_road(a: &SimulateArgs) -> Result<(RoadSpec, f64), Error> {
    let speed_only_for = |kind: &str| -> Result<(), Error> {
        match a.speed {
            Some(s) => {
                Err(Error::invalid("--speed", s, format!("applies only to --road bump|random, not {kind}")))
            }
            None => Ok(()),
        }
    };
    let check_duration = |d: f64| -> Result<f64, Error> {
        if d.is_finite() && d > 0.0 {
            Ok(d)
        } else {
            Err(Error::invalid("--duration", d, "must be finite and > 0 (s)"))
        }
    };
    if let Some(path) = a.road.strip_prefix("csv:") {
        speed_only_for("csv")?;
        let profile = SampledProfile::from_csv(path).map_err(flagged)?;
        let length = profile.times().last().copied().unwrap_or(0.0);
        let d = match a.duration {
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
        return Ok((RoadSpec::Csv { path: path.into() }, d));
    }
    match a.road.as_str() {
        "bump" => Ok((
            RoadSpec::Bump { speed: a.speed.unwrap_or(BumpParams::THESIS_SPEED) },
            check_duration(a.duration.unwrap_or(5.0))?,
        )),
        "random" => {
            let d = check_duration(a.duration.unwrap_or(10.0))?;
            Ok((RoadSpec::Random { seed: a.seed, speed: a.speed.unwrap_or(20.0), duration: d }, d))
        }
        "band-limited" => {
            speed_only_for("band-limited")?;
            let d = check_duration(a.duration.unwrap_or(10.0))?;
            Ok((RoadSpec::BandLimited { seed: a.seed, f_max: 3.0, peak: 0.02, duration: d }, d))
        }
        other => Err(Error::invalid("--road", other, "must be one of bump, random, band-limited, csv:PATH")),
    }
}

/// The scenario of `mrdamp simulate`'s settings; `default_network` is the inverse network
/// used when `a.network` is `None` (the caller knows where the shipped one lives).
///
/// # Errors
/// [`Error::InvalidParameter`] whose field is the flag (`--road`, `--duration`, …) for a bad
/// value; [`Error::Data`] for an unreadable or malformed file (`csv:PATH`, `--damper-params`,
/// the message starting with the flag).
pub fn resolve(a: &SimulateArgs, default_network: &Path) -> Result<Scenario, Error> {
    let plant: PlantKind = parse("--plant", &a.plant)?;
    let suspension: Suspension = parse("--suspension", &a.suspension)?;
    let base: Option<Suspension> = a.base.as_deref().map(|b| parse("--base", b)).transpose()?;
    if plant == PlantKind::QuarterCar
        && let Some(b) = &a.base
    {
        return Err(Error::invalid("--base", b, "applies only to --plant seat"));
    }
    let (road, duration) = resolve_road(a)?;
    let sim = SimConfig { dt: a.dt, substeps: a.substeps, duration, ..SimConfig::default() };
    sim.validate().map_err(flagged)?;
    let network = a.network.clone().unwrap_or_else(|| default_network.to_path_buf());
    let mut scenario = Scenario::new(plant, road, suspension, base, sim).with_network(network);
    if let Some(p) = &a.damper_params {
        let model = mrdamp_bouc_wen::ParametricModel::load(p)
            .map_err(|e| Error::data(format!("--damper-params {}", p.display()), e.to_string()))?;
        if scenario.mr_damper.is_none() {
            return Err(Error::invalid(
                "--damper-params",
                p.display(),
                "applies only to a suspension with an MR damper (not passive)",
            ));
        }
        scenario.mr_damper = Some(MrDamper::from_model(model));
    }
    Ok(scenario)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn message(a: &SimulateArgs) -> String {
        resolve(a, Path::new("net.json")).unwrap_err().to_string()
    }

    #[test]
    fn defaults_are_the_flags_defaults() {
        let s =
            resolve(&SimulateArgs::new("quarter-car", "random", "skyhook+cs"), Path::new("n.json")).unwrap();
        assert_eq!(s.road, RoadSpec::Random { seed: 1, speed: 20.0, duration: 10.0 });
        assert_eq!((s.sim.dt, s.sim.substeps, s.sim.duration), (1e-3, 10, 10.0));
        assert_eq!(s.network, None, "no network for a suspension that does not use it");
        let s = resolve(&SimulateArgs::new("seat", "bump", "smc+inverse-rnn"), Path::new("n.json")).unwrap();
        assert_eq!(s.network.as_deref(), Some(Path::new("n.json")));
        assert_eq!(s.base, Some(Suspension::Passive));
        assert_eq!(s.sim.duration, 5.0);
    }

    #[test]
    fn bad_input_names_the_flag() {
        let a = SimulateArgs::new("quarter-car", "bump", "passive");
        assert!(
            message(&SimulateArgs { suspension: "sky".into(), ..a.clone() })
                .starts_with("--suspension = sky:")
        );
        assert!(message(&SimulateArgs { plant: "bus".into(), ..a.clone() }).starts_with("--plant = bus:"));
        assert_eq!(
            message(&SimulateArgs { duration: Some(-1.0), ..a.clone() }),
            "--duration = -1: must be finite and > 0 (s)"
        );
        assert!(message(&SimulateArgs { dt: 0.0, ..a.clone() }).starts_with("--dt = 0:"));
        assert!(message(&SimulateArgs { base: Some("passive".into()), ..a.clone() }).starts_with("--base"));
        let missing = PathBuf::from("/nonexistent/params.json");
        let m = message(&SimulateArgs { damper_params: Some(missing), suspension: "mr-passive".into(), ..a });
        assert!(m.starts_with("--damper-params /nonexistent/params.json: "), "{m}");
    }
}
