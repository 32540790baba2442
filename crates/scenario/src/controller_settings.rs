//! The gains and settings of every controller a scenario can build, and the passive
//! suspension's damping: the scenario's `controllers` object, listed in `mrdamp simulate
//! --format json` and set by `--controller-params FILE.json` (any subset of its fields, the
//! rest keeping their presets or the base scenario's values).
//!
//! On the quarter car and the seat (and the quarter car beneath the seat) every field is
//! used. On the half and full car the system controllers' gains are each corner's preset
//! scaled to the corner (`SkyhookParams::corner`, …) and the passive dampers are the
//! vehicle's `c_s`, so `skyhook`, `groundhook`, `hybrid` and `passive` must keep their
//! presets there ([`ControllerSettings::check_plant`]); the damper controllers' settings
//! apply to every corner.

use std::path::Path;

use mrdamp_bouc_wen::LinearViscous;
use mrdamp_core::{Error, ensure_non_negative};
use mrdamp_damper_control::{ContinuousStateParams, HeavisideParams, InverseRnnParams, SignumParams};
use mrdamp_system_control::{GroundhookParams, HybridParams, SkyhookParams, SlidingModeSettings};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::PlantKind;
use crate::setting_names::under;
use crate::value_tree::{merge_known, to_object};

/// The conventional dampers of the `passive` suspension on the quarter car and the seat.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PassiveDamping {
    /// The quarter car's damper `c_s` (N·s/m), finite and ≥ 0. Table 6.1: 980.
    pub quarter_car: f64,
    /// The seat's damper `c_s` (N·s/m), finite and ≥ 0. Section 7.2: 830.
    pub seat: f64,
}

impl PassiveDamping {
    /// Table 6.1 (quarter car, 980 N·s/m) and section 7.2 (seat, 830 N·s/m).
    pub const fn thesis() -> Self {
        Self { quarter_car: LinearViscous::table_6_1().c, seat: LinearViscous::seat_section_7_2().c }
    }
}

/// Every controller's settings, as a scenario lists them (`controllers`). Each default is its
/// preset, whose source is in its doc comment.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControllerSettings {
    /// The `passive` suspension's dampers ([`PassiveDamping::thesis`]: Table 6.1, section 7.2).
    pub passive: PassiveDamping,
    /// `skyhook+…` ([`SkyhookParams::quarter_car`]: `c_sky = 2ζ√(k_s·m_b0)`, ζ = 0.7, clipped;
    /// not a thesis value — the thesis gives no gains, §2.4.2.2).
    pub skyhook: SkyhookParams,
    /// `groundhook+…` ([`GroundhookParams::quarter_car`]: `c_gnd = 2ζ√((k_s + k_t)·m_w)`,
    /// ζ = 0.7, clipped; not a thesis value).
    pub groundhook: GroundhookParams,
    /// `hybrid+…` ([`HybridParams::quarter_car`]: α = 0.5 with the skyhook and groundhook
    /// presets' gains, clipped; not a thesis value).
    pub hybrid: HybridParams,
    /// `…+hsf`, Heaviside step function ([`HeavisideParams::vehicle`]: `V_max = 2 V`, §6.3.2.1).
    pub hsf: HeavisideParams,
    /// `…+sfm`, signum function method ([`SignumParams::section_5_7_2`]: N = 6, K = −0.001
    /// after the thesis's reference [48], with `v_Sign2`, `V_max = 2 V`).
    pub sfm: SignumParams,
    /// `…+cs`, continuous state ([`ContinuousStateParams::section_6_3_2`]: G = 0.0038 V/N,
    /// H = 1, `V_max = 2 V`, §5.7.5 and §6.3.2.1 after the thesis's reference [2]).
    pub cs: ContinuousStateParams,
    /// `…+inverse-rnn` ([`InverseRnnParams::vehicle`]: `V_max = 2 V`, §6.3.2.1); the network
    /// itself is the scenario's `network`.
    pub inverse_rnn: InverseRnnParams,
}

impl Default for ControllerSettings {
    /// Every preset (see the fields).
    fn default() -> Self {
        Self {
            passive: PassiveDamping::thesis(),
            skyhook: SkyhookParams::quarter_car(),
            groundhook: GroundhookParams::quarter_car(),
            hybrid: HybridParams::quarter_car(),
            hsf: HeavisideParams::vehicle(),
            sfm: SignumParams::section_5_7_2(),
            cs: ContinuousStateParams::section_6_3_2(),
            inverse_rnn: InverseRnnParams::vehicle(),
        }
    }
}

impl ControllerSettings {
    /// Checks every field against the range in its controller's doc comment.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending field by its path
    /// (`skyhook.c_sky`, `sfm.k`, `passive.seat`), its value and valid range.
    pub fn validate(&self) -> Result<(), Error> {
        ensure_non_negative("passive.quarter_car", self.passive.quarter_car, "N·s/m")?;
        ensure_non_negative("passive.seat", self.passive.seat, "N·s/m")?;
        self.skyhook.validate().map_err(|e| under("skyhook", e.into()))?;
        self.groundhook.validate().map_err(|e| under("groundhook", e.into()))?;
        self.hybrid.validate().map_err(|e| under("hybrid", e.into()))?;
        self.hsf.validate().map_err(|e| under("hsf", e.into()))?;
        self.sfm.validate().map_err(|e| under("sfm", e.into()))?;
        self.cs.validate().map_err(|e| under("cs", e.into()))?;
        self.inverse_rnn.validate().map_err(|e| under("inverse_rnn", e.into()))
    }

    /// Checks that the settings a plant does not use keep their presets: on the half and
    /// full car the system controllers' gains are scaled to each corner and the passive
    /// dampers are the vehicle's, so changing them there would be ignored — refused instead.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the changed field (`skyhook`, `passive`, …).
    pub fn check_plant(&self, plant: PlantKind) -> Result<(), Error> {
        if !plant.is_car() {
            return Ok(());
        }
        let preset = Self::default();
        let changed = [
            ("passive", self.passive != preset.passive, "the vehicle's front.c_s and rear.c_s"),
            ("skyhook", self.skyhook != preset.skyhook, "each corner's scaled preset"),
            ("groundhook", self.groundhook != preset.groundhook, "each corner's scaled preset"),
            ("hybrid", self.hybrid != preset.hybrid, "each corner's scaled preset"),
        ];
        match changed.into_iter().find(|(_, changed, _)| *changed) {
            None => Ok(()),
            Some((field, _, instead)) => Err(Error::invalid(
                field,
                "(changed)",
                format!("applies only to the quarter-car and seat plants; a {} uses {instead}", plant.name()),
            )),
        }
    }

    /// The quarter car's (`seat = false`) or the seat's passive damper.
    pub fn passive_damper(&self, seat: bool) -> LinearViscous {
        LinearViscous { c: if seat { self.passive.seat } else { self.passive.quarter_car } }
    }
}

/// A `--controller-params` file: the fields of the scenario's `controllers` object (any
/// subset, each object partial), and optionally `sliding_mode` (the scenario's field of that
/// name, as the `--smc-*` flags set it), laid over `controllers` and `sliding_mode`.
///
/// # Errors
/// [`Error::Data`] from `name` for text that is not a JSON object, an unknown field (by its
/// path), a value of the wrong type, or one out of range (field, value and valid range).
pub fn apply_controller_params(
    name: &str,
    text: &str,
    controllers: &mut ControllerSettings,
    sliding_mode: &mut SlidingModeSettings,
) -> Result<(), Error> {
    let bad = |message: String| Error::data(name, message);
    let value: Value = serde_json::from_str(mrdamp_core::strip_bom(text))
        .map_err(|e| bad(format!("not valid JSON: {e}")))?;
    let Value::Object(mut given) = value else {
        return Err(bad("must be a JSON object of the scenario's `controllers` fields".into()));
    };
    if let Some(smc) = given.remove("sliding_mode") {
        *sliding_mode = laid_over(*sliding_mode, "sliding_mode.", smc).map_err(bad)?;
    }
    *controllers = laid_over(*controllers, "", Value::Object(given)).map_err(bad)?;
    let in_file = |e: Error| match e {
        Error::InvalidParameter { field, value, expected } => bad(format!("{field} = {value}: {expected}")),
        other => other,
    };
    sliding_mode.validate().map_err(|e| match e {
        Error::InvalidParameter { field, value, expected } => {
            bad(format!("sliding_mode.{field} = {value}: {expected}"))
        }
        other => other,
    })?;
    controllers.validate().map_err(in_file)
}

/// `start` with the (partial) tree `over` laid onto it; `prefix` heads the paths in errors.
fn laid_over<T: Serialize + serde::de::DeserializeOwned>(
    start: T,
    prefix: &str,
    over: Value,
) -> Result<T, String> {
    let Value::Object(over) = over else {
        return Err(format!("{}: must be an object", prefix.trim_end_matches('.')));
    };
    let mut tree: Map<String, Value> = to_object(&start);
    merge_known(&mut tree, over, prefix)?;
    serde_path_to_error::deserialize(Value::Object(tree)).map_err(|e| {
        let path = e.path().to_string();
        format!("{prefix}{path}: {}", e.into_inner())
    })
}

/// Reads and applies a `--controller-params` file ([`apply_controller_params`]).
///
/// # Errors
/// [`Error::Data`] from the path when it cannot be read, and those of
/// [`apply_controller_params`].
pub fn load_controller_params(
    path: &Path,
    controllers: &mut ControllerSettings,
    sliding_mode: &mut SlidingModeSettings,
) -> Result<(), Error> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| mrdamp_core::read_failure(&name, &e))?;
    apply_controller_params(&name, &text, controllers, sliding_mode)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn applied(text: &str) -> Result<(ControllerSettings, SlidingModeSettings), String> {
        let (mut c, mut s) = (ControllerSettings::default(), SlidingModeSettings::table_6_2());
        apply_controller_params("g.json", text, &mut c, &mut s).map_err(|e| e.to_string())?;
        Ok((c, s))
    }

    #[test]
    fn defaults_are_the_presets_and_validate() {
        let c = ControllerSettings::default();
        c.validate().unwrap();
        assert_eq!(c.passive_damper(false), LinearViscous::table_6_1());
        assert_eq!(c.passive_damper(true), LinearViscous::seat_section_7_2());
        // An older scenario without the object, or with part of it, keeps the presets.
        let partial: ControllerSettings = serde_json::from_str(r#"{"hsf": {"v_max": 1.5}}"#).unwrap();
        assert_eq!(partial, ControllerSettings { hsf: HeavisideParams { v_max: 1.5 }, ..c });
    }

    #[test]
    fn a_file_sets_any_subset_and_names_bad_fields() {
        let (c, s) = applied(r#"{"skyhook": {"c_sky": 3000}, "sliding_mode": {"lambda": 60}}"#).unwrap();
        assert_eq!(c.skyhook, SkyhookParams { c_sky: 3000.0, clipped: true });
        assert_eq!(c.groundhook, GroundhookParams::quarter_car());
        assert_eq!(s.lambda, 60.0);
        assert_eq!(s.mu, SlidingModeSettings::table_6_2().mu);
        for (text, needles) in [
            (r#"{"skyhook": {"c_sky": -1}}"#, &["g.json", "skyhook.c_sky = -1", ">= 0"][..]),
            (r#"{"sfm": {"k": 0.5}}"#, &["sfm.k = 0.5"]),
            (r#"{"hybrid": {"alpha": 2}}"#, &["hybrid.alpha = 2", "[0, 1]"]),
            (r#"{"passive": {"seat": -5}}"#, &["passive.seat = -5"]),
            (r#"{"sliding_mode": {"mu": 0.5}}"#, &["sliding_mode.mu = 0.5", "within [1, 1000]"]),
            (r#"{"skyhok": {}}"#, &["skyhok", "unknown field"]),
            (r#"{"cs": {"gain": 1}}"#, &["cs.gain", "unknown field"]),
            (r#"{"sliding_mode": {"lamda": 1}}"#, &["sliding_mode.lamda", "unknown field"]),
            (r#"{"cs": {"g": "big"}}"#, &["cs.g", "invalid type"]),
            (r#"{"sfm": {"n": 0}}"#, &["sfm.n = 0"]),
            ("[1]", &["g.json", "JSON object"]),
            ("{", &["g.json", "not valid JSON"]),
        ] {
            let e = applied(text).unwrap_err();
            for n in needles {
                assert!(e.contains(n), "{text}: {e} lacks {n}");
            }
        }
    }

    #[test]
    fn cars_refuse_the_gains_they_do_not_use() {
        let c = ControllerSettings {
            cs: ContinuousStateParams { g: 0.01, ..ContinuousStateParams::section_6_3_2() },
            ..Default::default()
        };
        c.check_plant(PlantKind::FullCar).unwrap();
        let sky = ControllerSettings { skyhook: SkyhookParams { c_sky: 1.0, clipped: true }, ..c };
        sky.check_plant(PlantKind::QuarterCar).unwrap();
        let e = sky.check_plant(PlantKind::HalfCar).unwrap_err().to_string();
        assert!(e.contains("skyhook") && e.contains("half-car"), "{e}");
    }
}
