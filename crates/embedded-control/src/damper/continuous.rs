//! The continuous-state damper controller (CS), thesis eqs 5.10 and 6.12.

use crate::ParameterError;
use crate::command::{FAIL_SAFE, VEHICLE_V_MAX, VoltageCommand, clamped, thesis_sgn, validate_v_max};

/// Parameters of the continuous-state controller.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(deny_unknown_fields))]
pub struct ContinuousStateParams {
    /// Gain `G` (V/N), > 0.
    pub g: f64,
    /// Force feedback gain `H` (`B` in eq 5.10; dimensionless), > 0.
    pub h: f64,
    /// `V_max` (V), > 0.
    pub v_max: f64,
}

impl ContinuousStateParams {
    /// §5.7.5 and §6.3.2.1: `G = 0.0038 V/N`, `H = 1`, `V_max = 2 V` (from the thesis's
    /// reference [2]).
    pub const fn section_6_3_2() -> Self {
        Self { g: 0.0038, h: 1.0, v_max: VEHICLE_V_MAX }
    }
    /// Checks `g`, `h`, `v_max` finite and > 0.
    ///
    /// # Errors
    /// [`ParameterError`] naming the first offending field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::ensure_positive("g", self.g, "V/N")?;
        ParameterError::ensure_positive("h", self.h, "dimensionless")?;
        validate_v_max(self.v_max)
    }
}

/// `v = sat_[0, V_max](G·(F_d − H·F_a)·sgn(F_a))` (eqs 5.10 / 6.12), with the measured force
/// `F_a = obs.damper_force` and the thesis's ±1 signum (`sgn(0) = +1`). Memoryless.
#[derive(Clone, Debug, PartialEq)]
pub struct ContinuousState {
    p: ContinuousStateParams,
}

impl ContinuousState {
    /// A validated controller.
    ///
    /// # Errors
    /// When `p` is invalid ([`ContinuousStateParams::validate`]).
    pub fn new(p: ContinuousStateParams) -> Result<Self, ParameterError> {
        p.validate()?;
        Ok(Self { p })
    }
    /// Its parameters.
    pub fn params(&self) -> &ContinuousStateParams {
        &self.p
    }
    /// One sample of eq 6.12 for a desired force `f_d` (N) and a measured force `f_a` (N).
    #[inline]
    pub fn step(&self, f_d: f64, f_a: f64) -> VoltageCommand {
        if !(f_d.is_finite() && f_a.is_finite()) {
            return FAIL_SAFE;
        }
        clamped(self.p.g * (f_d - self.p.h * f_a) * thesis_sgn(f_a), self.p.v_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::string::ToString;

    #[test]
    fn proportional_then_saturated() {
        let c = ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap();
        // 0.0038·(300 − 200) = 0.38 V.
        assert!((c.step(300.0, 200.0).voltage - 0.38).abs() < 1e-12);
        assert!((c.step(-300.0, -200.0).voltage - 0.38).abs() < 1e-12);
        assert_eq!(c.step(3000.0, 200.0).voltage, 2.0);
        assert_eq!(c.step(100.0, 200.0).voltage, 0.0);
        assert_eq!(c.step(-100.0, 200.0).voltage, 0.0);
        assert_eq!(c.step(f64::NEG_INFINITY, 200.0), FAIL_SAFE);
    }

    #[test]
    fn validation_names_fields() {
        let p = ContinuousStateParams::section_6_3_2();
        let e = ContinuousState::new(ContinuousStateParams { g: 0.0, ..p }).unwrap_err();
        assert!(e.to_string().starts_with("g = 0"), "{e}");
        let e = ContinuousState::new(ContinuousStateParams { h: -1.0, ..p }).unwrap_err();
        assert!(e.to_string().starts_with("h = -1"), "{e}");
    }
}
