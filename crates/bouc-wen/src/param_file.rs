//! The JSON parameter file shared by every command that takes a damper model.
//!
//! ```json
//! {"model": "modified-bouc-wen", "parameters": {"c0a": 784.0, ...}, ...}
//! ```
//! `model` is `modified-bouc-wen`, `bouc-wen` or `bingham`; `parameters` holds every field
//! of [`ModifiedBoucWenParams`], [`BoucWenParams`] or [`BinghamParams`] by name (SI units).
//! Any other top-level key (an identification's `standard_errors`, `nrmse_fit`, …) is
//! ignored, so the output of `mrdamp identify` loads as it is.

use mrdamp_core::{Damper, DamperEval, DamperKinematics, Error};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::{Bingham, BinghamParams, BoucWen, BoucWenParams, ModifiedBoucWen, ModifiedBoucWenParams};

/// One of the three parametric damper models with its parameters; the `model` tag of the
/// parameter file selects the variant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", content = "parameters", rename_all = "kebab-case")]
pub enum ParametricModel {
    /// The modified Bouc-Wen model (thesis eqs 4.1–4.7).
    ModifiedBoucWen(ModifiedBoucWenParams),
    /// The Bouc-Wen model (thesis Fig 2.8).
    BoucWen(BoucWenParams),
    /// The Bingham model (thesis Fig 2.7).
    Bingham(BinghamParams),
}

/// The `model` names of the parameter file, in the order of [`ParametricModel`]'s variants.
pub const MODEL_NAMES: [&str; 3] = ["modified-bouc-wen", "bouc-wen", "bingham"];

fn parse_params<T: DeserializeOwned>(source: &str, value: serde_json::Value) -> Result<T, Error> {
    serde_json::from_value(value).map_err(|e| Error::data(source, format!("parameters: {e}")))
}

impl ParametricModel {
    /// The file's `model` name (`modified-bouc-wen`, `bouc-wen`, `bingham`).
    pub fn name(&self) -> &'static str {
        match self {
            Self::ModifiedBoucWen(_) => MODEL_NAMES[0],
            Self::BoucWen(_) => MODEL_NAMES[1],
            Self::Bingham(_) => MODEL_NAMES[2],
        }
    }

    /// The parameters as `(name, value)` pairs, in declaration order.
    pub fn named(&self) -> Vec<(&'static str, f64)> {
        match self {
            Self::ModifiedBoucWen(p) => p.named().to_vec(),
            Self::BoucWen(p) => p.named().to_vec(),
            Self::Bingham(p) => p.named().to_vec(),
        }
    }

    /// Checks every parameter's physical sign (the variant's `validate`).
    pub fn validate(&self) -> Result<(), Error> {
        match self {
            Self::ModifiedBoucWen(p) => p.validate(),
            Self::BoucWen(p) => p.validate(),
            Self::Bingham(p) => p.validate(),
        }
    }

    /// Parses and validates a parameter file's text; `source` names it in errors.
    ///
    /// # Errors
    /// [`Error::Data`] when the text is not JSON, `model` is missing or unknown, or
    /// `parameters` lacks a field or holds a non-number; [`Error::InvalidParameter`] when a
    /// parameter has the wrong sign.
    pub fn from_json_str(text: &str, source: &str) -> Result<Self, Error> {
        let value: serde_json::Value = serde_json::from_str(mrdamp_core::strip_bom(text))
            .map_err(|e| Error::data(source, format!("not valid JSON: {e}")))?;
        let Some(obj) = value.as_object() else {
            return Err(Error::data(source, "must be a JSON object with keys `model` and `parameters`"));
        };
        let model = obj.get("model").and_then(|m| m.as_str()).ok_or_else(|| {
            Error::data(source, format!("missing string key `model` (one of {MODEL_NAMES:?})"))
        })?;
        let params = obj
            .get("parameters")
            .cloned()
            .ok_or_else(|| Error::data(source, "missing object key `parameters`"))?;
        let m = match model {
            "modified-bouc-wen" => Self::ModifiedBoucWen(parse_params(source, params)?),
            "bouc-wen" => Self::BoucWen(parse_params(source, params)?),
            "bingham" => Self::Bingham(parse_params(source, params)?),
            other => {
                return Err(Error::invalid("model", other, format!("must be one of {MODEL_NAMES:?}")));
            }
        };
        m.validate()?;
        Ok(m)
    }

    /// Reads, parses and validates the parameter file at `path`.
    ///
    /// # Errors
    /// As [`ParametricModel::from_json_str`], and [`Error::Data`] when the file cannot be read.
    pub fn load(path: &std::path::Path) -> Result<Self, Error> {
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| mrdamp_core::read_failure(&source, &e))?;
        Self::from_json_str(&text, &source)
    }

    /// The file form `{"model": …, "parameters": {…}}`.
    pub fn to_json(&self) -> serde_json::Value {
        let params: serde_json::Map<String, serde_json::Value> =
            self.named().into_iter().map(|(k, v)| (k.to_string(), serde_json::json!(v))).collect();
        serde_json::json!({ "model": self.name(), "parameters": params })
    }

    /// The damper, validated.
    pub fn damper(&self) -> Result<ParametricDamper, Error> {
        Ok(match self {
            Self::ModifiedBoucWen(p) => ParametricDamper::ModifiedBoucWen(ModifiedBoucWen::new(*p)?),
            Self::BoucWen(p) => ParametricDamper::BoucWen(BoucWen::new(*p)?),
            Self::Bingham(p) => ParametricDamper::Bingham(Bingham::new(*p)?),
        })
    }
}

/// Any of the three parametric dampers behind one [`Damper`] type, for the command-line edge
/// (the hot loops stay generic). The state is padded to the modified model's three states:
/// `[y, z, u]`, `[z, u, 0]` or `[u, 0, 0]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParametricDamper {
    /// See [`ModifiedBoucWen`].
    ModifiedBoucWen(ModifiedBoucWen),
    /// See [`BoucWen`].
    BoucWen(BoucWen),
    /// See [`Bingham`].
    Bingham(Bingham),
}

impl Damper for ParametricDamper {
    type State = [f64; 3];
    fn state_names(&self) -> &'static [&'static str] {
        match self {
            Self::ModifiedBoucWen(_) => &["y", "z", "u"],
            Self::BoucWen(_) => &["z", "u", "unused"],
            Self::Bingham(_) => &["u", "unused", "unused"],
        }
    }
    fn rest_state(&self, x: f64, v: f64) -> [f64; 3] {
        match self {
            Self::ModifiedBoucWen(d) => d.rest_state(x, v),
            Self::BoucWen(d) => {
                let s = d.rest_state(x, v);
                [s[0], s[1], 0.0]
            }
            Self::Bingham(d) => [d.rest_state(x, v)[0], 0.0, 0.0],
        }
    }
    // Always inlined: in the engines' RK4 stages the match folds into the caller, as the
    // concrete model's evaluation does.
    #[inline(always)]
    fn evaluate(&self, s: &[f64; 3], k: DamperKinematics, v: f64) -> DamperEval<[f64; 3]> {
        match self {
            Self::ModifiedBoucWen(d) => d.evaluate(s, k, v),
            Self::BoucWen(d) => {
                let e = d.evaluate(&[s[0], s[1]], k, v);
                DamperEval { force: e.force, derivative: [e.derivative[0], e.derivative[1], 0.0] }
            }
            Self::Bingham(d) => {
                let e = d.evaluate(&[s[0]], k, v);
                DamperEval { force: e.force, derivative: [e.derivative[0], 0.0, 0.0] }
            }
        }
    }
    fn max_rate(&self, max_speed: f64) -> f64 {
        match self {
            Self::ModifiedBoucWen(d) => d.max_rate(max_speed),
            Self::BoucWen(d) => d.max_rate(max_speed),
            Self::Bingham(d) => d.max_rate(max_speed),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_extra_keys_ignored() {
        let m = ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::table_4_1());
        let mut v = m.to_json();
        v["nrmse_fit"] = serde_json::json!(0.01);
        v["standard_errors"] = serde_json::json!({"c0a": 1.0});
        let back = ParametricModel::from_json_str(&v.to_string(), "test").unwrap();
        assert_eq!(back, m);
        // The serde form is the same file format.
        let via_serde: ParametricModel = serde_json::from_value(m.to_json()).unwrap();
        assert_eq!(via_serde, m);
        // serde_json's default float parser may miss the last binary digit: compare to 1e-15.
        for b in [
            ParametricModel::BoucWen(BoucWenParams::equivalent_to_table_4_1()),
            ParametricModel::Bingham(BinghamParams::equivalent_to_table_4_1()),
        ] {
            let back = ParametricModel::from_json_str(&b.to_json().to_string(), "t").unwrap();
            assert_eq!(back.name(), b.name());
            for ((n, x), (_, y)) in back.named().into_iter().zip(b.named()) {
                assert!((x - y).abs() <= 1e-15 * y.abs(), "{n}: {x} vs {y}");
            }
        }
    }

    #[test]
    fn errors_name_the_problem() {
        let e =
            ParametricModel::from_json_str(r#"{"model": "spring", "parameters": {}}"#, "f.json").unwrap_err();
        assert!(e.to_string().starts_with("model = spring"), "{e}");
        let e = ParametricModel::from_json_str(r#"{"model": "bingham", "parameters": {"c0a": 1}}"#, "f.json")
            .unwrap_err();
        assert!(e.to_string().contains("missing field"), "{e}");
        let mut v = ParametricModel::Bingham(BinghamParams::equivalent_to_table_4_1()).to_json();
        v["parameters"]["eta"] = serde_json::json!(-3.0);
        let e = ParametricModel::from_json_str(&v.to_string(), "f.json").unwrap_err();
        assert!(e.to_string().starts_with("eta = -3"), "{e}");
        assert!(ParametricModel::from_json_str("[1]", "f.json").is_err());
        assert!(ParametricModel::from_json_str("{", "f.json").is_err());
    }

    #[test]
    fn padded_damper_matches_the_model() {
        let p = BoucWenParams::equivalent_to_table_4_1();
        let d = ParametricModel::BoucWen(p).damper().unwrap();
        let b = BoucWen::new(p).unwrap();
        let k = DamperKinematics { x: 0.01, xdot: 0.1 };
        let e = d.evaluate(&[0.001, 1.0, 0.0], k, 2.0);
        let f = b.evaluate(&[0.001, 1.0], k, 2.0);
        assert_eq!(e.force, f.force);
        assert_eq!(e.derivative[..2], f.derivative[..]);
    }
}
