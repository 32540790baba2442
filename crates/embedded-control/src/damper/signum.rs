//! The signum function damper controller (SFM), thesis eq 5.9.

use crate::command::{FAIL_SAFE, VEHICLE_V_MAX, VoltageCommand, clamped, thesis_sgn, validate_v_max};
use crate::{Expected, ParameterError};

/// Largest accepted number of voltage levels `N`.
pub const MAX_LEVELS: u32 = 1000;

/// Parameters of the signum function method.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(deny_unknown_fields))]
pub struct SignumParams {
    /// Number of voltage levels `N` (dimensionless), 1 ≤ N ≤ 1000.
    pub n: u32,
    /// The small negative constant `K` (dimensionless): the thresholds are `(1 + jK)·F_a`,
    /// `j = 0 … N−1`; `K < 0` and `1 + (N−1)K > 0`.
    pub k: f64,
    /// `V_max` (V), > 0.
    pub v_max: f64,
    /// Whether the factor `v_Sign2` of eq 5.9d is applied (the controller works without it).
    pub v_sign2: bool,
}

impl SignumParams {
    /// §5.7.2: N = 6, K = −0.001 (after the thesis's reference [48]), with the `v_Sign2`
    /// factor, and the vehicle studies' `V_max = 2 V` (§6.3.2.1).
    pub const fn section_5_7_2() -> Self {
        Self { n: 6, k: -0.001, v_max: VEHICLE_V_MAX, v_sign2: true }
    }
    /// [`SignumParams::section_5_7_2`] without the `v_Sign2` factor.
    pub const fn section_5_7_2_without_v_sign2() -> Self {
        Self { v_sign2: false, ..Self::section_5_7_2() }
    }
    /// Checks `1 ≤ n ≤ 1000`, `k` finite and < 0 with `1 + (n−1)k > 0`, `v_max` finite and > 0.
    ///
    /// # Errors
    /// [`ParameterError`] naming the first offending field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        if !(1..=MAX_LEVELS).contains(&self.n) {
            let expected = Expected::Within { lo: 1.0, hi: f64::from(MAX_LEVELS), unit: None };
            return Err(ParameterError::new("n", f64::from(self.n), expected));
        }
        ParameterError::ensure_finite("k", self.k)?;
        let lowest = 1.0 + f64::from(self.n - 1) * self.k;
        if self.k >= 0.0 || lowest <= 0.0 {
            let bound = if self.n > 1 { -1.0 / f64::from(self.n - 1) } else { f64::NEG_INFINITY };
            return Err(ParameterError::new("k", self.k, Expected::NegativeAbove { bound }));
        }
        validate_v_max(self.v_max)
    }
}

/// The signum function method, eq 5.9, with the measured force `F_a = obs.damper_force`:
///
/// - `w_j = (1 + sgn[{F_d − (1 + jK)F_a}·F_a])/2`, `j = 0 … N−1` (eq 5.9c; the sum of eq 5.9b
///   runs from `j = 0`, so `w_0` is the Heaviside test of eq 5.8, although the prose below it
///   says `j = 1 … N`; we follow the equation);
/// - `v_Sign1 = (V_max/N)·Σ w_j` (eq 5.9b);
/// - `v_Sign2 = 1 − {[(1 + sgn(v_Sign1 − V_max))/2] ∩ [(1 − sgn(F_a·Ḟ_a))/2]}` (eq 5.9d);
/// - `v = v_Sign1·v_Sign2` (eq 5.9a).
///
/// `sgn` is the thesis's ±1 signum ([`crate::thesis_sgn`], `sgn(0) = +1`). Since
/// `v_Sign1 ≤ V_max`, the first bracket of eq 5.9d is 1 exactly when every `w_j` is 1 (we
/// test that on the count, not on the floating-point sum); the second is 1 when `F_a·Ḟ_a < 0`,
/// i.e. the force magnitude is falling. So `v_Sign2 = 0` — the coil is switched off — only
/// when the controller asks for full voltage while `|F_a|` is decreasing.
///
/// `Ḟ_a` is estimated by the backward difference of consecutive samples; only its sign enters,
/// so the sample interval is not needed. On the first sample (and after a fail-safe sample)
/// there is no previous force and `Ḟ_a = 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Signum {
    p: SignumParams,
    prev_force: Option<f64>,
}

impl Signum {
    /// A validated controller.
    ///
    /// # Errors
    /// When `p` is invalid ([`SignumParams::validate`]).
    pub fn new(p: SignumParams) -> Result<Self, ParameterError> {
        p.validate()?;
        Ok(Self { p, prev_force: None })
    }
    /// Its parameters.
    pub fn params(&self) -> &SignumParams {
        &self.p
    }
    /// Forgets the previous force sample, as before a new run.
    pub fn reset(&mut self) {
        self.prev_force = None;
    }
    /// One sample of eq 5.9 for a desired force `f_d` (N) and a measured force `f_a` (N).
    #[inline]
    pub fn step(&mut self, f_d: f64, f_a: f64) -> VoltageCommand {
        if !(f_d.is_finite() && f_a.is_finite()) {
            self.prev_force = None;
            return FAIL_SAFE;
        }
        let f_a_dot = self.prev_force.map_or(0.0, |prev| f_a - prev);
        self.prev_force = Some(f_a);
        let mut on = 0u32;
        for j in 0..self.p.n {
            let threshold = 1.0 + f64::from(j) * self.p.k;
            if thesis_sgn((f_d - threshold * f_a) * f_a) > 0.0 {
                on += 1;
            }
        }
        let v_sign1 = self.p.v_max * f64::from(on) / f64::from(self.p.n);
        let v_sign2 = if self.p.v_sign2 {
            let at_max = on == self.p.n;
            let falling = thesis_sgn(f_a * f_a_dot) < 0.0;
            if at_max && falling { 0.0 } else { 1.0 }
        } else {
            1.0
        };
        clamped(v_sign1 * v_sign2, self.p.v_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::string::ToString;

    #[test]
    fn levels_between_thresholds() {
        let mut c = Signum::new(SignumParams::section_5_7_2_without_v_sign2()).unwrap();
        // F_d >> F_a: all six on.
        assert_eq!(c.step(1000.0, 100.0).voltage, 2.0);
        // F_d << F_a: all off.
        assert_eq!(c.step(10.0, 100.0).voltage, 0.0);
        // F_d = 0.9975·F_a: thresholds 1, .999, .998, .997, .996, .995 → j = 3, 4, 5 on.
        let voltage = c.step(99.75, 100.0).voltage;
        assert!((voltage - 1.0).abs() < 1e-12, "{voltage}");
        // Negative forces: the same by symmetry.
        let voltage = c.step(-99.75, -100.0).voltage;
        assert!((voltage - 1.0).abs() < 1e-12, "{voltage}");
    }

    #[test]
    fn v_sign2_switches_off_full_voltage_while_force_falls() {
        let mut with = Signum::new(SignumParams::section_5_7_2()).unwrap();
        let mut without = Signum::new(SignumParams::section_5_7_2_without_v_sign2()).unwrap();
        // First sample: no Ḟ_a yet → v_Sign2 = 1.
        assert_eq!(with.step(1000.0, 300.0).voltage, 2.0);
        without.step(1000.0, 300.0);
        // |F_a| falls (300 → 250) with F_d >> F_a: v_Sign2 = 0 only with the factor.
        assert_eq!(with.step(1000.0, 250.0).voltage, 0.0);
        assert_eq!(without.step(1000.0, 250.0).voltage, 2.0);
        // |F_a| rises: on again.
        assert_eq!(with.step(1000.0, 260.0).voltage, 2.0);
        // Below full voltage the factor does nothing even when |F_a| falls.
        let voltage = with.step(259.35, 259.9).voltage;
        assert!(voltage > 0.0 && voltage < 2.0, "{voltage}");
    }

    #[test]
    fn validation_names_fields() {
        let bad = |p: SignumParams| Signum::new(p).unwrap_err().to_string();
        let p = SignumParams::section_5_7_2();
        assert!(bad(SignumParams { n: 0, ..p }).starts_with("n = 0"));
        assert!(bad(SignumParams { k: 0.001, ..p }).starts_with("k = 0.001"));
        assert!(bad(SignumParams { k: -0.5, ..p }).starts_with("k = -0.5"));
        assert!(bad(SignumParams { v_max: f64::NAN, ..p }).starts_with("v_max = NaN"));
        assert!(Signum::new(SignumParams { n: 1, k: -5.0, ..p }).is_ok());
    }

    #[test]
    fn fail_safe_forgets_previous_force() {
        let mut c = Signum::new(SignumParams::section_5_7_2()).unwrap();
        c.step(1000.0, 300.0);
        assert_eq!(c.step(1000.0, f64::NAN), FAIL_SAFE);
        // No previous force: Ḟ_a = 0, so full voltage even though 250 < 300.
        assert_eq!(c.step(1000.0, 250.0).voltage, 2.0);
    }
}
