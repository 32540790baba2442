//! The Heaviside step function damper controller (HSF, "on-off"), thesis eq 5.8.

use crate::ParameterError;
use crate::command::{FAIL_SAFE, VEHICLE_V_MAX, VoltageCommand, clamped, validate_v_max};

/// Parameters of the Heaviside controller.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(deny_unknown_fields))]
pub struct HeavisideParams {
    /// The "on" voltage `V_max` (V), > 0.
    pub v_max: f64,
}

impl HeavisideParams {
    /// `V_max = 2 V`, the vehicle studies' value (§6.3.2.1), also used for the §5.7.5 study.
    pub const fn vehicle() -> Self {
        Self { v_max: VEHICLE_V_MAX }
    }
    /// Checks `v_max` finite and > 0 (V).
    ///
    /// # Errors
    /// [`ParameterError`] naming `v_max`.
    pub fn validate(&self) -> Result<(), ParameterError> {
        validate_v_max(self.v_max)
    }
}

/// `v = V_max·H{(F_d − F_a)·F_a}` (eq 5.8), with the measured force `F_a = obs.damper_force`.
///
/// `H(z) = 1` for `z > 0`, `0` for `z < 0`; at `z = 0` (the damper delivers exactly the
/// desired force, or no force) the voltage keeps its current value, as the thesis states.
/// The held value starts at 0 V and is the last command actually issued (0 V after a
/// fail-safe sample).
#[derive(Clone, Debug, PartialEq)]
pub struct Heaviside {
    p: HeavisideParams,
    held: f64,
}

impl Heaviside {
    /// A validated controller.
    ///
    /// # Errors
    /// When `p` is invalid ([`HeavisideParams::validate`]).
    pub fn new(p: HeavisideParams) -> Result<Self, ParameterError> {
        p.validate()?;
        Ok(Self { p, held: 0.0 })
    }
    /// Its parameters.
    pub fn params(&self) -> &HeavisideParams {
        &self.p
    }
    /// Forgets the held voltage (back to 0 V), as before a new run.
    pub fn reset(&mut self) {
        self.held = 0.0;
    }
    /// One sample of eq 5.8 for a desired force `f_d` (N) and a measured force `f_a` (N).
    #[inline]
    pub fn step(&mut self, f_d: f64, f_a: f64) -> VoltageCommand {
        if !(f_d.is_finite() && f_a.is_finite()) {
            self.held = 0.0;
            return FAIL_SAFE;
        }
        let z = (f_d - f_a) * f_a;
        if z > 0.0 {
            self.held = self.p.v_max;
        } else if z < 0.0 {
            self.held = 0.0;
        }
        clamped(self.held, self.p.v_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::string::ToString;

    #[test]
    fn on_off_and_hold() {
        let mut c = Heaviside::new(HeavisideParams::vehicle()).unwrap();
        // |F_a| < |F_d|, same sign: on.
        assert_eq!(c.step(500.0, 200.0).voltage, 2.0);
        // F_a = F_d: hold.
        assert_eq!(c.step(200.0, 200.0).voltage, 2.0);
        // |F_a| > |F_d|: off.
        assert_eq!(c.step(100.0, 200.0).voltage, 0.0);
        assert_eq!(c.step(0.0, 0.0).voltage, 0.0);
        // Opposite signs: off; negative forces work symmetrically.
        assert_eq!(c.step(-500.0, 200.0).voltage, 0.0);
        assert_eq!(c.step(-500.0, -200.0).voltage, 2.0);
    }

    #[test]
    fn non_finite_gives_fail_safe_and_resets_hold() {
        let mut c = Heaviside::new(HeavisideParams::vehicle()).unwrap();
        c.step(500.0, 200.0);
        assert_eq!(c.step(f64::NAN, 200.0), FAIL_SAFE);
        assert_eq!(c.step(500.0, f64::INFINITY), FAIL_SAFE);
        assert_eq!(c.step(200.0, 200.0), VoltageCommand { voltage: 0.0, fail_safe: false });
    }

    #[test]
    fn bad_v_max_is_named() {
        let e = Heaviside::new(HeavisideParams { v_max: -1.0 }).unwrap_err();
        assert!(e.to_string().starts_with("v_max = -1"), "{e}");
    }
}
