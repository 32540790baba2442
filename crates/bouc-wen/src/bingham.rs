//! The Bingham viscoplastic damper model (thesis Fig 2.7).

use mrdamp_core::{
    Damper, DamperEval, DamperKinematics, Error, ensure_finite, ensure_non_negative, ensure_positive,
};
use serde::{Deserialize, Serialize};

use crate::ModifiedBoucWenParams;
use crate::bouc_wen::{high_velocity_limit, linearise};

/// Parameters of the Bingham model, `F = c0·ẋ + f_c·sgn(ẋ) + f0`, with
/// `c0 = c0a + c0b·u`, `f_c = fca + fcb·u` and `u̇ = −η(u − v)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BinghamParams {
    /// Post-yield viscous damping at 0 V (N·s/m).
    pub c0a: f64,
    /// Its voltage coefficient (N·s/(m·V)).
    pub c0b: f64,
    /// Yield (friction) force at 0 V (N).
    pub fca: f64,
    /// Its voltage coefficient (N/V).
    pub fcb: f64,
    /// Force offset (N), the accumulator's preload.
    pub f0: f64,
    /// Voltage filter rate η (s⁻¹).
    pub eta: f64,
}

impl BinghamParams {
    /// Derived from Table 4.1 (not fitted): the modified model's high-velocity damping, its
    /// hysteretic force at saturated `z` as the yield force, and `f0 = −k1·x0`.
    pub fn equivalent_to_table_4_1() -> Self {
        let m = ModifiedBoucWenParams::table_4_1();
        let zb = m.z_bound();
        let (c0a, c0b) = linearise(|u| high_velocity_limit(&m, u).0);
        let (fca, fcb) = linearise(|u| high_velocity_limit(&m, u).1 * zb);
        Self { c0a, c0b, fca, fcb, f0: -m.k1 * m.x0, eta: m.eta }
    }

    /// The parameters as `(name, value)` pairs.
    pub fn named(&self) -> [(&'static str, f64); 6] {
        [
            ("c0a", self.c0a),
            ("c0b", self.c0b),
            ("fca", self.fca),
            ("fcb", self.fcb),
            ("f0", self.f0),
            ("eta", self.eta),
        ]
    }

    /// Checks every parameter's physical sign.
    pub fn validate(&self) -> Result<(), Error> {
        ensure_positive("eta", self.eta, "s^-1")?;
        for (name, v) in [("c0a", self.c0a), ("c0b", self.c0b), ("fca", self.fca), ("fcb", self.fcb)] {
            ensure_non_negative(name, v, "SI")?;
        }
        ensure_finite("f0", self.f0)
    }
}

/// The Bingham damper; state `[u (V)]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bingham {
    p: BinghamParams,
}

impl Bingham {
    /// A validated model.
    pub fn new(p: BinghamParams) -> Result<Self, Error> {
        p.validate()?;
        Ok(Self { p })
    }
    /// Its parameters.
    pub fn params(&self) -> &BinghamParams {
        &self.p
    }
}

impl Damper for Bingham {
    type State = [f64; 1];
    fn state_names(&self) -> &'static [&'static str] {
        &["u"]
    }
    fn rest_state(&self, _: f64, v: f64) -> [f64; 1] {
        [v]
    }
    #[inline]
    fn evaluate(&self, s: &[f64; 1], k: DamperKinematics, v: f64) -> DamperEval<[f64; 1]> {
        let p = &self.p;
        let u = s[0];
        let sgn = if k.xdot > 0.0 {
            1.0
        } else if k.xdot < 0.0 {
            -1.0
        } else {
            0.0
        };
        let force = (p.c0a + p.c0b * u) * k.xdot + (p.fca + p.fcb * u) * sgn + p.f0;
        DamperEval { force, derivative: [-p.eta * (u - v)] }
    }
    fn max_rate(&self, _: f64) -> f64 {
        self.p.eta
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_presets_are_valid_and_physical() {
        let b = BinghamParams::equivalent_to_table_4_1();
        assert!(b.validate().is_ok());
        // c0·c1/(c0+c1) at 0 V = 784·14649/15433 ≈ 744.2 N·s/m.
        assert!((b.c0a - 784.0 * 14649.0 / 15433.0).abs() < 1e-9);
        assert!(crate::BoucWenParams::equivalent_to_table_4_1().validate().is_ok());
    }
}
