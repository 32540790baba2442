//! The settings of `mrdamp simulate` and `mrdamp.simulate` as one typed value, a
//! [`ScenarioPatch`]: every setting optional (left out, it keeps the value of the scenario it
//! is applied to, [`crate::Scenario::apply`]), the names already parsed into their types at the front
//! end's edge ([`crate::setting_names::parse`] names a bad one by its path). With the
//! feature `clap` it is also the flags of `mrdamp simulate` (`clap::Args`), with their help
//! texts; a front end flattens it into its own command.
//!
//! The doc comment of each field is that flag's help text.

use std::path::PathBuf;

use mrdamp_core::Error;
use mrdamp_road::RoadName;
use serde::{Deserialize, Serialize};

use crate::setting_names::under;
use crate::{PlantKind, SlidingModeSettings, Suspension};

/// The settings of one run, each `None` when left out; `Default` leaves every one out.
/// Serialised with the names below (the sliding mode's under `sliding_mode`); unknown keys
/// are rejected.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct ScenarioPatch {
    /// The plant: quarter-car, seat, half-car or full-car.
    #[cfg_attr(feature = "clap", arg(long, value_parser = cli::plant()))]
    pub plant: Option<PlantKind>,
    /// The road: bump, random, band-limited, csv:PATH (a t,x profile in s and m), or
    /// iso8608:CLASS / iso8608:gd=G,w=W[,…] (see `mrdamp road --help`). Random and
    /// band-limited roads are built whole before the run (band-limited: one FFT over the
    /// duration, ≈ 0.9 GB at 10 000 s).
    #[cfg_attr(feature = "clap", arg(long, value_parser = cli::setting::<RoadName>("road")))]
    pub road: Option<RoadName>,
    /// Vehicle speed (m/s), within (0, 100], for bump (default 0.856), random and iso8608
    /// (default 20); for the half and full car on other roads, the forward speed that delays
    /// the rear wheels (default 20).
    #[cfg_attr(feature = "clap", arg(long))]
    pub speed: Option<f64>,
    /// Seed of the random, band-limited and iso8608 roads [default: 1].
    #[cfg_attr(feature = "clap", arg(long))]
    pub seed: Option<u64>,
    /// The plant's own suspension: passive, mr-passive, or SYSTEM+DAMPER with SYSTEM one of
    /// smc, skyhook, groundhook, hybrid (per corner on a car) or modal-skyhook (cars only) and
    /// DAMPER one of cs, hsf, sfm, inverse-rnn.
    #[cfg_attr(feature = "clap", arg(long, value_parser = cli::setting::<Suspension>("suspension")))]
    pub suspension: Option<Suspension>,
    /// For the seat: the suspension of the quarter car beneath it (default passive).
    #[cfg_attr(feature = "clap", arg(long, value_parser = cli::setting::<Suspension>("base")))]
    pub base: Option<Suspension>,
    /// The inverse network for `…+inverse-rnn`: a network file (JSON), trained at --dt
    /// (default: the shipped inverse-rnn, built into the binary).
    #[cfg_attr(feature = "clap", arg(long))]
    pub network: Option<PathBuf>,
    /// Simulated time (s); default 5 (bump), 10 (random, band-limited), the profile's length (csv).
    #[cfg_attr(feature = "clap", arg(long))]
    pub duration: Option<f64>,
    /// Controller sample interval (s), within [1e-6, 0.1] [default: 0.001].
    #[cfg_attr(feature = "clap", arg(long))]
    pub dt: Option<f64>,
    /// RK4 sub-steps per sample [default: 10].
    #[cfg_attr(feature = "clap", arg(long))]
    pub substeps: Option<usize>,
    /// The MR damper's model and parameters from a file (`{"model", "parameters"}` with model
    /// modified-bouc-wen, bouc-wen or bingham, e.g. written by `mrdamp identify`) instead of
    /// Table 4.1.
    #[cfg_attr(feature = "clap", arg(long))]
    pub damper_params: Option<PathBuf>,
    /// The sliding mode's settings (`--smc-lambda`, …; Table 6.2 by default).
    #[cfg_attr(feature = "clap", command(flatten))]
    pub sliding_mode: SlidingModePatch,
    /// For --plant half-car|full-car: the vehicle's parameters from a file (the form of
    /// fixtures/vehicles/sedan.json) instead of the shipped sedan.
    #[cfg_attr(feature = "clap", arg(long))]
    pub vehicle_params: Option<PathBuf>,
    /// Controller settings from a JSON file: any of the scenario's `controllers` fields
    /// (passive, skyhook, groundhook, hybrid, hsf, sfm, cs, inverse_rnn; each object partial)
    /// and `sliding_mode`, over the presets (or the --scenario file's); --smc-* override it.
    #[cfg_attr(feature = "clap", arg(long, value_name = "FILE"))]
    pub controller_params: Option<PathBuf>,
}

impl ScenarioPatch {
    /// The settings of a run of `plant` on `road` with `suspension`, every other one left out.
    pub fn new(plant: PlantKind, road: RoadName, suspension: Suspension) -> Self {
        Self { plant: Some(plant), road: Some(road), suspension: Some(suspension), ..Self::default() }
    }

    /// The files it names, by the field path of the setting that names each (`road`,
    /// `network`, `mr_damper`, `vehicle.params`, `controllers`: see [`crate::setting_names`]).
    pub fn files(&self) -> Vec<(&'static str, &std::path::Path)> {
        let road = match &self.road {
            Some(RoadName::Csv(path)) => Some(path.as_path()),
            _ => None,
        };
        [
            ("road", road),
            ("network", self.network.as_deref()),
            ("mr_damper", self.damper_params.as_deref()),
            ("vehicle.params", self.vehicle_params.as_deref()),
            ("controllers", self.controller_params.as_deref()),
        ]
        .into_iter()
        .filter_map(|(setting, path)| path.map(|p| (setting, p)))
        .collect()
    }
}

/// The sliding mode's settings ([`SlidingModeSettings`], flags `--smc-*`); each left out
/// keeps the value of Table 6.2 (or of the scenario the patch is applied to).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct SlidingModePatch {
    /// Sliding-surface slope λ (1/s), ≥ 0 (Table 6.2: 120).
    #[cfg_attr(
        feature = "clap",
        arg(long = "smc-lambda", value_name = "SMC_LAMBDA", allow_negative_numbers = true)
    )]
    pub lambda: Option<f64>,
    /// Mass-uncertainty bound μ, ≥ 1 (Table 6.2: 1.25).
    #[cfg_attr(feature = "clap", arg(long = "smc-mu", value_name = "SMC_MU", allow_negative_numbers = true))]
    pub mu: Option<f64>,
    /// Reaching-condition constant φ (m/s²), ≥ 0 (Table 6.2: 1).
    #[cfg_attr(
        feature = "clap",
        arg(long = "smc-phi", value_name = "SMC_PHI", allow_negative_numbers = true)
    )]
    pub phi: Option<f64>,
    /// Boundary-layer width Φ (m/s), > 0 (Table 6.2: 1).
    #[cfg_attr(
        feature = "clap",
        arg(long = "smc-boundary", value_name = "SMC_BOUNDARY", allow_negative_numbers = true)
    )]
    pub boundary: Option<f64>,
    /// Reference skyhook damping c_s,ref (N·s/m), > 0 (Table 6.2: 128625).
    #[cfg_attr(
        feature = "clap",
        arg(long = "smc-c-ref", value_name = "SMC_C_REF", allow_negative_numbers = true)
    )]
    pub c_ref: Option<f64>,
    /// Reference stiffness k_s,ref (N/m), > 0 (Table 6.2: 50000).
    #[cfg_attr(
        feature = "clap",
        arg(long = "smc-k-ref", value_name = "SMC_K_REF", allow_negative_numbers = true)
    )]
    pub k_ref: Option<f64>,
    /// Nominal body mass m_b0 (kg), > 0 (Table 6.2: 200).
    #[cfg_attr(feature = "clap", arg(long = "smc-m0", value_name = "SMC_M0", allow_negative_numbers = true))]
    pub m_0: Option<f64>,
    /// Reference-model mass m_b,ref (kg), > 0 (Table 6.2: 200).
    #[cfg_attr(
        feature = "clap",
        arg(long = "smc-m-ref", value_name = "SMC_M_REF", allow_negative_numbers = true)
    )]
    pub m_ref: Option<f64>,
}

impl SlidingModePatch {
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

/// The value parsers of the flags: the types' own `FromStr`, a bad value named by its
/// setting's flag (`--road = bus: …`).
#[cfg(feature = "clap")]
mod cli {
    use std::str::FromStr;

    use clap::builder::{PossibleValuesParser, TypedValueParser};
    use mrdamp_core::Error;

    use crate::PlantKind;
    use crate::setting_names::{FrontEnd, in_words, parse};

    /// `--plant`: one of [`PlantKind::NAMES`] (listed by clap's help and errors).
    pub(super) fn plant() -> impl TypedValueParser<Value = PlantKind> {
        PossibleValuesParser::new(PlantKind::NAMES).try_map(|s| s.parse::<PlantKind>())
    }

    /// The flag of the setting `path`, parsed by `T`'s `FromStr`; an error is the library's,
    /// in the command line's words.
    pub(super) fn setting<T: FromStr<Err = Error> + Clone + Send + Sync + 'static>(
        path: &'static str,
    ) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync + 'static {
        move |text| parse(path, text).map_err(|e| in_words(e, FrontEnd::Cli).to_string())
    }
}

/// The patch of a run of the named plant, road and suspension (the unit tests' shorthand).
#[cfg(test)]
#[allow(clippy::unwrap_used)]
pub(crate) fn named(plant: &str, road: &str, suspension: &str) -> ScenarioPatch {
    ScenarioPatch::new(plant.parse().unwrap(), road.parse().unwrap(), suspension.parse().unwrap())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn the_serde_form_has_the_settings_names_and_rejects_others() {
        let p: ScenarioPatch = serde_json::from_str(
            r#"{"plant": "seat", "road": "iso8608:C", "base": "skyhook+cs", "seed": 3,
                "sliding_mode": {"m_0": 250}}"#,
        )
        .unwrap();
        assert_eq!(p.plant, Some(PlantKind::Seat));
        assert_eq!(p.road, Some("iso8608:C".parse().unwrap()));
        assert_eq!(p.base, Some("skyhook+cs".parse().unwrap()));
        assert_eq!((p.seed, p.sliding_mode.m_0), (Some(3), Some(250.0)));
        let back: ScenarioPatch = serde_json::from_value(serde_json::to_value(&p).unwrap()).unwrap();
        assert_eq!(back, p);
        let e = serde_json::from_str::<ScenarioPatch>(r#"{"plnat": "seat"}"#).unwrap_err().to_string();
        assert!(e.contains("unknown field `plnat`"), "{e}");
        let e = serde_json::from_str::<ScenarioPatch>(r#"{"plant": "bus"}"#).unwrap_err().to_string();
        assert!(e.contains("unknown variant `bus`"), "{e}");
        assert!(serde_json::from_str::<ScenarioPatch>(r#"{"sliding_mode": {"m0": 1}}"#).is_err());
    }
}
