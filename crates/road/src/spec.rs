//! A serialisable road description and the enum of every road, for the CLI and scenario files.

use crate::{
    BandLimitedRoad, BandLimitedRoadConfig, BaseMotion, Bump, BumpParams, Iso8608Profile, Iso8608Road,
    Iso8608Wheel, RandomRoad, RandomRoadConfig, SampledProfile, Side,
};
use mrdamp_core::{Error, Excitation, Result, Road};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::str::FromStr;

fn bump_speed() -> f64 {
    BumpParams::THESIS_SPEED
}
fn random_speed() -> f64 {
    RoadSpec::DEFAULT_SPEED
}
fn f_max() -> f64 {
    3.0
}
fn peak() -> f64 {
    0.02
}

/// A road as written in a scenario file, tagged by `kind`, e.g.
/// `{"kind": "bump", "speed": 1.712}`, `{"kind": "random", "seed": 1, "duration": 10}`,
/// `{"kind": "band-limited", "seed": 1, "duration": 50}`, `{"kind": "csv", "path": "r.csv"}`,
/// `{"kind": "iso8608", "profile": "C", "seed": 1, "speed": 20}`.
/// Omitted speeds, `f_max` and `peak` take the thesis values; unknown keys are rejected.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum RoadSpec {
    /// The thesis bump (eq 6.22) at `speed`.
    Bump {
        /// Vehicle speed (m/s); default `V₀` = 0.856 m/s.
        #[serde(default = "bump_speed")]
        speed: f64,
    },
    /// The thesis random road (eq 6.23) at `speed`, `ρ` = 0.45 1/m, `σ²` = 300e-6 m².
    Random {
        /// Experiment seed.
        seed: u64,
        /// Vehicle speed (m/s); default 20 m/s.
        #[serde(default = "random_speed")]
        speed: f64,
        /// Record length (s).
        duration: f64,
    },
    /// Band-limited Gaussian noise `[0, f_max]` scaled to `peak` (section 6.5.2).
    BandLimited {
        /// Experiment seed.
        seed: u64,
        /// Upper band edge (Hz); default 3 Hz.
        #[serde(default = "f_max")]
        f_max: f64,
        /// Largest |displacement| (m); default 0.02 m.
        #[serde(default = "peak")]
        peak: f64,
        /// Record length (s).
        duration: f64,
    },
    /// A `(t, x)` profile read from a CSV file (see [`SampledProfile::from_csv`]).
    Csv {
        /// Path of the CSV file.
        path: PathBuf,
    },
    /// An ISO 8608 road ([`Iso8608Road`], its left track), driven at `speed`.
    Iso8608 {
        /// The profile in its text form (`"C"`, `"gd=2.56e-4,w=2"`, …; `n` in cycles/m).
        profile: Iso8608Profile,
        /// Experiment seed.
        seed: u64,
        /// Vehicle speed (m/s); default 20 m/s.
        #[serde(default = "random_speed")]
        speed: f64,
    },
}

impl RoadSpec {
    /// Its name: the road it is with other settings ([`RoadName::with_defaults`] gives it
    /// back with the defaults).
    pub fn name(&self) -> RoadName {
        match self {
            Self::Bump { .. } => RoadName::Bump,
            Self::Random { .. } => RoadName::Random,
            Self::BandLimited { .. } => RoadName::BandLimited,
            Self::Csv { path } => RoadName::Csv(path.clone()),
            Self::Iso8608 { profile, .. } => RoadName::Iso8608(*profile),
        }
    }

    /// The default seed of the generated roads (random, band-limited, ISO 8608).
    pub const DEFAULT_SEED: u64 = 1;
    /// The default speed (m/s) of the random and ISO 8608 roads, and a car's forward speed on a
    /// road without a speed of its own: 20 m/s (72 km/h).
    pub const DEFAULT_SPEED: f64 = 20.0;
    /// The default length (s) of a generated road, and of a run on an ISO 8608 road.
    pub const DEFAULT_DURATION: f64 = 10.0;
    /// The default length (s) of a run over the bump, that of the thesis's bump runs (Tables
    /// 6.4, 6.5, 7.2): the bump is over by 1.43 s at V₀ and the body has settled by 5 s.
    pub const BUMP_DURATION: f64 = 5.0;

    /// The default length (s) of a run on this road: the bump's [`RoadSpec::BUMP_DURATION`],
    /// a generated road's own length, [`RoadSpec::DEFAULT_DURATION`] on an ISO 8608 road, a
    /// CSV profile's last time stamp (the file is read).
    ///
    /// # Errors
    /// Those of [`SampledProfile::from_csv`].
    pub fn default_duration(&self) -> Result<f64> {
        Ok(match self {
            Self::Bump { .. } => Self::BUMP_DURATION,
            Self::Random { duration, .. } | Self::BandLimited { duration, .. } => *duration,
            Self::Iso8608 { .. } => Self::DEFAULT_DURATION,
            Self::Csv { path } => SampledProfile::from_csv(path)?.times().last().copied().unwrap_or(0.0),
        })
    }

    /// The speed (m/s) the road is driven at, if it carries one (bump, random, ISO 8608).
    pub fn speed(&self) -> Option<f64> {
        match self {
            Self::Bump { speed } | Self::Random { speed, .. } | Self::Iso8608 { speed, .. } => Some(*speed),
            Self::BandLimited { .. } | Self::Csv { .. } => None,
        }
    }

    /// Builds the road, sampling generated roads at `dt` (s).
    ///
    /// # Errors
    /// The errors of the concrete constructors (invalid parameters, unreadable CSV).
    pub fn build(&self, dt: f64) -> Result<AnyRoad> {
        Ok(match self {
            Self::Bump { speed } => AnyRoad::Bump(Bump::thesis(*speed)?),
            Self::Random { seed, speed, duration } => {
                let config = RandomRoadConfig { speed: *speed, ..RandomRoadConfig::thesis(*seed, *duration) };
                AnyRoad::Random(RandomRoad::new(config, dt)?)
            }
            Self::BandLimited { seed, f_max, peak, duration } => {
                let config =
                    BandLimitedRoadConfig { f_max: *f_max, peak: *peak, duration: *duration, seed: *seed };
                AnyRoad::BandLimited(BandLimitedRoad::new(config, dt)?)
            }
            Self::Csv { path } => AnyRoad::Sampled(SampledProfile::from_csv(path)?),
            Self::Iso8608 { profile, seed, speed } => {
                AnyRoad::Iso8608(Iso8608Road::new(*profile, *seed)?.wheel(Side::Left, *speed, 0.0)?)
            }
        })
    }
}

/// A road by its name, before its drive (speed, seed, length) is set: the one road grammar,
/// `bump`, `random`, `band-limited`, `csv:PATH` (a `t,x` profile in s and m),
/// `iso8608:CLASS` or `iso8608:gd=G,w=W[,…]` ([`Iso8608Profile`]'s text). Serialised as
/// that text.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub enum RoadName {
    /// `bump`.
    Bump,
    /// `random`.
    Random,
    /// `band-limited`.
    BandLimited,
    /// `csv:PATH`.
    Csv(PathBuf),
    /// `iso8608:…`.
    Iso8608(Iso8608Profile),
}

impl RoadName {
    /// The road names it takes, as an error lists them.
    pub const GRAMMAR: &'static str = "bump, random, band-limited, csv:PATH, iso8608:CLASS, iso8608:gd=…,w=…";

    /// The kind (`iso8608`, `csv`, …) a road name is written as, its parameters unchecked;
    /// `None` for a text that names no kind.
    pub fn kind_of(text: &str) -> Option<&'static str> {
        if text.strip_prefix("csv:").is_some() {
            return Some("csv");
        }
        if text.strip_prefix("iso8608:").is_some() {
            return Some("iso8608");
        }
        ["bump", "random", "band-limited"].into_iter().find(|k| *k == text)
    }

    /// The `kind` of its [`RoadSpec`] (`bump`, `random`, `band-limited`, `csv`, `iso8608`).
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Bump => "bump",
            Self::Random => "random",
            Self::BandLimited => "band-limited",
            Self::Csv(_) => "csv",
            Self::Iso8608(_) => "iso8608",
        }
    }

    /// The road with every setting its name leaves out at its default: the thesis speeds
    /// ([`BumpParams::THESIS_SPEED`], [`RoadSpec::DEFAULT_SPEED`]), [`RoadSpec::DEFAULT_SEED`],
    /// [`RoadSpec::DEFAULT_DURATION`], the band-limited road's 3 Hz and 0.02 m (§6.5.2).
    pub fn with_defaults(self) -> RoadSpec {
        let (seed, speed, duration) =
            (RoadSpec::DEFAULT_SEED, RoadSpec::DEFAULT_SPEED, RoadSpec::DEFAULT_DURATION);
        match self {
            Self::Bump => RoadSpec::Bump { speed: bump_speed() },
            Self::Random => RoadSpec::Random { seed, speed, duration },
            Self::BandLimited => RoadSpec::BandLimited { seed, f_max: f_max(), peak: peak(), duration },
            Self::Csv(path) => RoadSpec::Csv { path },
            Self::Iso8608(profile) => RoadSpec::Iso8608 { profile, seed, speed },
        }
    }
}

impl FromStr for RoadName {
    type Err = Error;
    fn from_str(text: &str) -> Result<Self> {
        if let Some(path) = text.strip_prefix("csv:") {
            if path.is_empty() {
                return Err(Error::invalid(
                    "road",
                    text,
                    "needs the path of a `t,x` profile file after `csv:`",
                ));
            }
            return Ok(Self::Csv(path.into()));
        }
        if let Some(profile) = text.strip_prefix("iso8608:") {
            let profile = profile.parse().map_err(|e: Error| Error::invalid("road", text, e.to_string()))?;
            return Ok(Self::Iso8608(profile));
        }
        match text {
            "bump" => Ok(Self::Bump),
            "random" => Ok(Self::Random),
            "band-limited" => Ok(Self::BandLimited),
            other => Err(Error::invalid("road", other, format!("must be one of {}", Self::GRAMMAR))),
        }
    }
}

/// The text it is parsed from: the kind, `csv:PATH`, or `iso8608:` and the profile's canonical
/// text ([`Iso8608Profile`]'s `Display`).
impl std::fmt::Display for RoadName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Csv(path) => write!(f, "csv:{}", path.display()),
            Self::Iso8608(profile) => write!(f, "iso8608:{profile}"),
            other => f.write_str(other.kind()),
        }
    }
}

impl From<RoadName> for String {
    fn from(name: RoadName) -> Self {
        name.to_string()
    }
}

impl TryFrom<String> for RoadName {
    type Error = Error;
    fn try_from(text: String) -> Result<Self> {
        text.parse()
    }
}

/// A road by name ([`RoadName`]) with its defaults ([`RoadName::with_defaults`]).
impl FromStr for RoadSpec {
    type Err = Error;
    fn from_str(text: &str) -> Result<Self> {
        text.parse::<RoadName>().map(RoadName::with_defaults)
    }
}

/// Any of the roads of this crate, dispatched by `match` (no `dyn`); for the CLI edge.
/// Generic code should take the concrete types.
#[derive(Clone, Debug, PartialEq)]
pub enum AnyRoad {
    /// See [`Bump`].
    Bump(Bump),
    /// See [`RandomRoad`].
    Random(RandomRoad),
    /// See [`BandLimitedRoad`].
    BandLimited(BandLimitedRoad),
    /// See [`SampledProfile`].
    Sampled(SampledProfile),
    /// See [`BaseMotion`].
    Prescribed(BaseMotion),
    /// See [`Iso8608Wheel`].
    Iso8608(Iso8608Wheel),
}

impl Road for AnyRoad {
    fn excitation(&self, t: f64) -> Excitation {
        match self {
            Self::Bump(r) => r.excitation(t),
            Self::Random(r) => r.excitation(t),
            Self::BandLimited(r) => r.excitation(t),
            Self::Sampled(r) => r.excitation(t),
            Self::Prescribed(r) => r.excitation(t),
            Self::Iso8608(r) => r.excitation(t),
        }
    }

    fn name(&self) -> &str {
        match self {
            Self::Bump(r) => r.name(),
            Self::Random(r) => r.name(),
            Self::BandLimited(r) => r.name(),
            Self::Sampled(r) => r.name(),
            Self::Prescribed(r) => r.name(),
            Self::Iso8608(r) => r.name(),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn json_forms_and_defaults() {
        let s: RoadSpec = serde_json::from_str(r#"{"kind":"bump"}"#).unwrap();
        assert_eq!(s, RoadSpec::Bump { speed: 0.856 });
        let s: RoadSpec = serde_json::from_str(r#"{"kind":"random","seed":3,"duration":2}"#).unwrap();
        assert_eq!(s, RoadSpec::Random { seed: 3, speed: 20.0, duration: 2.0 });
        let s: RoadSpec = serde_json::from_str(r#"{"kind":"band-limited","seed":3,"duration":5}"#).unwrap();
        assert_eq!(s, RoadSpec::BandLimited { seed: 3, f_max: 3.0, peak: 0.02, duration: 5.0 });
        let s = RoadSpec::Csv { path: "a.csv".into() };
        assert_eq!(serde_json::to_string(&s).unwrap(), r#"{"kind":"csv","path":"a.csv"}"#);
        assert!(serde_json::from_str::<RoadSpec>(r#"{"kind":"bump","sped":1}"#).is_err());
        assert!(serde_json::from_str::<RoadSpec>(r#"{"kind":"iso8608"}"#).is_err());
        let s: RoadSpec = serde_json::from_str(r#"{"kind":"iso8608","profile":"C","seed":2}"#).unwrap();
        assert_eq!(s, RoadSpec::Iso8608 { profile: "C".parse().unwrap(), seed: 2, speed: 20.0 });
        assert_eq!(
            serde_json::to_string(&s).unwrap(),
            r#"{"kind":"iso8608","profile":"C","seed":2,"speed":20.0}"#
        );
        let bad = serde_json::from_str::<RoadSpec>(r#"{"kind":"iso8608","profile":"Q","seed":2}"#);
        assert!(bad.unwrap_err().to_string().contains("iso8608 class = Q"));
    }

    #[test]
    fn names_parse_to_their_defaults() {
        let parsed = |t: &str| t.parse::<RoadSpec>().unwrap();
        assert_eq!(parsed("bump"), RoadSpec::Bump { speed: 0.856 });
        assert_eq!(parsed("random"), RoadSpec::Random { seed: 1, speed: 20.0, duration: 10.0 });
        assert_eq!(
            parsed("band-limited"),
            RoadSpec::BandLimited { seed: 1, f_max: 3.0, peak: 0.02, duration: 10.0 }
        );
        assert_eq!(parsed("csv:a/b.csv"), RoadSpec::Csv { path: "a/b.csv".into() });
        assert_eq!(
            parsed("iso8608:gd=6.4e-5,w=2"),
            RoadSpec::Iso8608 { profile: "gd=6.4e-5,w=2".parse().unwrap(), seed: 1, speed: 20.0 }
        );
        for (bad, needle) in [
            ("iso8608:Q", "road = iso8608:Q: iso8608 class = Q"),
            ("csv:", "road = csv:"),
            ("bus", "road = bus: must be one of bump"),
        ] {
            let e = bad.parse::<RoadSpec>().unwrap_err().to_string();
            assert!(e.starts_with(needle), "{bad}: {e}");
        }
        assert_eq!(parsed("bump").default_duration().unwrap(), 5.0);
        assert_eq!(parsed("iso8608:C").default_duration().unwrap(), 10.0);
        assert_eq!(parsed("random").speed(), Some(20.0));
        assert_eq!(parsed("band-limited").speed(), None);
        assert_eq!(RoadName::kind_of("iso8608:Q"), Some("iso8608"));
        assert_eq!(RoadName::kind_of("csv:"), Some("csv"));
        assert_eq!(RoadName::kind_of("bus"), None);
    }

    #[test]
    fn a_name_prints_as_it_parses() {
        for text in ["bump", "random", "band-limited", "csv:a/b.csv", "iso8608:C", "iso8608:gd=0.0001,w=2"] {
            let name: RoadName = text.parse().unwrap();
            assert_eq!(name.to_string(), text);
            let json = serde_json::to_string(&name).unwrap();
            assert_eq!(serde_json::from_str::<RoadName>(&json).unwrap(), name);
        }
        let e = serde_json::from_str::<RoadName>("\"bus\"").unwrap_err().to_string();
        assert!(e.starts_with("road = bus: must be one of"), "{e}");
    }

    #[test]
    fn builds_each_kind() {
        let bump = RoadSpec::Bump { speed: 1.712 }.build(1e-3).unwrap();
        assert_eq!(bump.name(), "bump");
        assert_eq!(bump, AnyRoad::Bump(Bump::thesis(1.712).unwrap()));
        let random = RoadSpec::Random { seed: 1, speed: 20.0, duration: 1.0 }.build(1e-3).unwrap();
        let direct = RandomRoad::new(RandomRoadConfig::thesis(1, 1.0), 1e-3).unwrap();
        assert_eq!(random.excitation(0.3), direct.excitation(0.3));
        let bl = RoadSpec::BandLimited { seed: 1, f_max: 3.0, peak: 0.02, duration: 5.0 };
        assert_eq!(bl.build(1e-3).unwrap().name(), "band-limited");
        assert!(RoadSpec::Bump { speed: -1.0 }.build(1e-3).is_err());
        assert!(RoadSpec::Random { seed: 1, speed: 20.0, duration: 1.0 }.build(0.0).is_err());
        let iso = RoadSpec::Iso8608 { profile: "C,length=512".parse().unwrap(), seed: 1, speed: 20.0 };
        assert_eq!(iso.build(1e-3).unwrap().name(), "iso8608");
        let slow = RoadSpec::Iso8608 { profile: "C,length=512".parse().unwrap(), seed: 1, speed: 0.0 };
        assert!(slow.build(1e-3).unwrap_err().to_string().starts_with("speed = 0"));
        let missing = RoadSpec::Csv { path: "/nonexistent/mrdamp.csv".into() };
        assert!(matches!(missing.build(1e-3), Err(mrdamp_core::Error::Data { .. })));
    }
}
