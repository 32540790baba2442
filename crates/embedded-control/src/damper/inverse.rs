//! The inverse-RNN damper controller, thesis Fig 5.20 and eqs 6.13–6.14.

use crate::ParameterError;
use crate::command::{FAIL_SAFE, VEHICLE_V_MAX, VoltageCommand, clamped, validate_v_max};

/// A free-running inverse damper model: each sample it reads the desired force and the
/// damper's relative displacement and estimates the voltage that makes the damper deliver
/// that force. It keeps its own tapped delay lines (eq 6.13: `f_d`, `x` and two delays each,
/// and its own previous six outputs `v̂`), normalisation included.
pub trait InverseModel {
    /// One free-run step at sample `k`: the desired force `f_desired` (N) and the relative
    /// displacement `x` (m) in, the estimated voltage `v̂` (V) out, unclamped. The model feeds
    /// its own output back (parallel / free-run form).
    fn step(&mut self, f_desired: f64, x: f64) -> f64;
    /// Clears the delay lines: zero initial conditions (eq 6.13d, `v'_k = 0` for `k < 1`).
    fn reset(&mut self);
    /// Told the voltage (V) actually applied after clamping, right after each
    /// [`InverseModel::step`]. A parallel (RNN) model ignores it — the default; a
    /// series-parallel (FNN) model feeds it back as its true output.
    fn applied(&mut self, voltage: f64) {
        let _ = voltage;
    }
}

#[cfg(feature = "std")]
impl<M: InverseModel + ?Sized> InverseModel for std::boxed::Box<M> {
    #[inline]
    fn step(&mut self, f_desired: f64, x: f64) -> f64 {
        (**self).step(f_desired, x)
    }
    fn reset(&mut self) {
        (**self).reset();
    }
    fn applied(&mut self, voltage: f64) {
        (**self).applied(voltage);
    }
}

/// Parameters of the inverse-RNN controller (the network itself is the model).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(deny_unknown_fields))]
pub struct InverseRnnParams {
    /// `V_max` (V), > 0: the network's estimate is clamped to `[0, V_max]`.
    pub v_max: f64,
}

impl InverseRnnParams {
    /// `V_max = 2 V`, the vehicle studies' value (§6.3.2.1).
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

/// The inverse-RNN damper controller: `v = sat_[0, V_max](v̂)` with `v̂` the free-run output
/// of an [`InverseModel`] fed with the desired force and the relative displacement
/// `obs.damper.x` — no force sensor (`obs.damper_force` is never read).
///
/// The network's fed-back output is its own unclamped estimate (the form it was trained in,
/// eq 6.13c); only the command is clamped. A non-finite desired force or displacement gives
/// the fail-safe command and the model is not stepped (its delay lines hold their last finite
/// samples); a non-finite network output gives the fail-safe too.
#[derive(Clone, Debug)]
pub struct InverseRnn<M> {
    model: M,
    p: InverseRnnParams,
}

impl<M: InverseModel> InverseRnn<M> {
    /// A controller around `model`, reset to zero initial conditions.
    ///
    /// # Errors
    /// When `p` is invalid ([`InverseRnnParams::validate`]).
    pub fn new(mut model: M, p: InverseRnnParams) -> Result<Self, ParameterError> {
        p.validate()?;
        model.reset();
        Ok(Self { model, p })
    }
    /// Its parameters.
    pub fn params(&self) -> &InverseRnnParams {
        &self.p
    }
    /// The wrapped model.
    pub fn model(&self) -> &M {
        &self.model
    }
    /// Zero initial conditions, as before a new run.
    pub fn reset(&mut self) {
        self.model.reset();
    }
    /// One sample for a desired force `f_d` (N) and relative displacement `x` (m).
    #[inline]
    pub fn step(&mut self, f_d: f64, x: f64) -> VoltageCommand {
        if !(f_d.is_finite() && x.is_finite()) {
            return FAIL_SAFE;
        }
        let voltage = self.model.step(f_d, x);
        let cmd = if voltage.is_finite() { clamped(voltage, self.p.v_max) } else { FAIL_SAFE };
        self.model.applied(cmd.voltage);
        cmd
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stand-in model: `v̂ = 0.01·f_d + 100·x + 0.5·v̂_prev`.
    struct Linear(f64);
    impl InverseModel for Linear {
        fn step(&mut self, f: f64, x: f64) -> f64 {
            self.0 = 0.01 * f + 100.0 * x + 0.5 * self.0;
            self.0
        }
        fn reset(&mut self) {
            self.0 = 0.0;
        }
    }

    #[test]
    fn clamps_and_feeds_back_raw() {
        let mut c = InverseRnn::new(Linear(7.0), InverseRnnParams::vehicle()).unwrap();
        assert_eq!(c.model().0, 0.0, "reset on construction");
        let cmd = c.step(100.0, 0.0);
        assert_eq!(cmd, VoltageCommand { voltage: 1.0, fail_safe: false });
        // Raw 3.0 + 0.5 → clamped to 2 V; the model keeps its raw 3.5.
        assert_eq!(c.step(300.0, 0.0).voltage, 2.0);
        assert_eq!(c.model().0, 3.5);
        assert_eq!(c.step(-1000.0, 0.0).voltage, 0.0);
    }

    #[test]
    fn non_finite_inputs_fail_safe_without_stepping() {
        let mut c = InverseRnn::new(Linear(0.0), InverseRnnParams::vehicle()).unwrap();
        c.step(100.0, 0.0);
        assert_eq!(c.step(f64::NAN, 0.0), FAIL_SAFE);
        assert_eq!(c.step(0.0, f64::INFINITY), FAIL_SAFE);
        assert_eq!(c.model().0, 1.0);
        assert!(InverseRnn::new(Linear(0.0), InverseRnnParams { v_max: 0.0 }).is_err());
    }
}
