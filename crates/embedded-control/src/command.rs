//! What a damper controller commands, and the conventions every damper controller shares.

use crate::error::ParameterError;

/// `V_max` of the vehicle studies (V), thesis §6.3.2.1.
pub const VEHICLE_V_MAX: f64 = 2.0;

/// What a damper controller commands for one sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VoltageCommand {
    /// Command voltage (V), within [0, V_max].
    pub voltage: f64,
    /// True when a sensor value was missing or non-finite and the fail-safe (0 V) was used.
    pub fail_safe: bool,
}

/// The fail-safe command: 0 V (the MR damper becomes a passive damper) with the flag set.
pub const FAIL_SAFE: VoltageCommand = VoltageCommand { voltage: 0.0, fail_safe: true };

/// The thesis's signum function (§5.7.2): "taking values of either 1 or −1", so `sgn(0) = +1`.
///
/// The ±1 convention is what makes the brackets `(1 ± sgn(·))/2` of eq 5.9 logical 0/1
/// values; at `z = 0` it agrees with the Heaviside limit `H(0⁺) = 1` of eq 5.8.
#[inline]
pub fn thesis_sgn(z: f64) -> f64 {
    if z >= 0.0 { 1.0 } else { -1.0 }
}

/// A normal (not fail-safe) command: `voltage` (V) clamped to `[0, v_max]`. A NaN `voltage`
/// (it cannot arise from finite inputs, but the guard costs nothing) gives the fail-safe.
#[inline]
pub(crate) fn clamped(voltage: f64, v_max: f64) -> VoltageCommand {
    if voltage.is_nan() {
        FAIL_SAFE
    } else {
        VoltageCommand { voltage: voltage.clamp(0.0, v_max), fail_safe: false }
    }
}

/// Checks `V_max` (V): finite and > 0.
pub(crate) fn validate_v_max(v_max: f64) -> Result<(), ParameterError> {
    ParameterError::ensure_positive("v_max", v_max, "V")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sgn_is_plus_minus_one() {
        assert_eq!(thesis_sgn(0.0), 1.0);
        assert_eq!(thesis_sgn(-0.0), 1.0);
        assert_eq!(thesis_sgn(-1e-300), -1.0);
        assert_eq!(thesis_sgn(5.0), 1.0);
    }

    #[test]
    fn clamped_bounds_and_nan() {
        assert_eq!(clamped(3.0, 2.0).voltage, 2.0);
        assert_eq!(clamped(-1.0, 2.0).voltage, 0.0);
        assert_eq!(clamped(f64::NAN, 2.0), FAIL_SAFE);
    }
}
