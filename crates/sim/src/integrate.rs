//! The one integrator of mrdamp: a classical Runge–Kutta (RK4) step and the one rule that
//! cuts a sample interval into stable sub-steps.

use mrdamp_core::{Error, StateVector};

/// The `h·λ` every sub-step keeps below for stability: the classical RK4 stability limit on
/// the real axis is `h·λ ≈ 2.785`; we keep a margin.
pub const RK4_STABILITY: f64 = 2.5;

/// Where in a step of length `h` a derivative is evaluated: the three distinct times of
/// classical RK4 (`t`, `t + h/2` twice, `t + h`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Node {
    /// The start of the step, `t`.
    Start,
    /// The middle, `t + h/2` (stages 2 and 3).
    Middle,
    /// The end, `t + h`.
    End,
}

/// One classical RK4 step of length `h` (s) of the state `y`; `derivative(node, y)` gives
/// `dy/dt` at the state `y` at the step's `node`. Inputs that vary with time (an
/// excitation, a prescribed motion) are looked up by `node`; inputs held over the step (a
/// command voltage) are captured by the closure.
#[inline(always)]
pub fn rk4<S: StateVector>(y: &S, h: f64, mut derivative: impl FnMut(Node, &S) -> S) -> S {
    let k1 = derivative(Node::Start, y);
    let k2 = derivative(Node::Middle, &y.add_scaled(0.5 * h, &k1));
    let k3 = derivative(Node::Middle, &y.add_scaled(0.5 * h, &k2));
    let k4 = derivative(Node::End, &y.add_scaled(h, &k3));
    y.add_scaled(h / 6.0, &k1)
        .add_scaled(h / 3.0, &k2)
        .add_scaled(h / 3.0, &k3)
        .add_scaled(h / 6.0, &k4)
        .flush_subnormal()
}

/// The sub-steps per sample interval `dt` (s) that keep `h·rate ≤ h_lambda` for a system
/// whose fastest linear rate is `rate` (s⁻¹): `⌈dt·rate/h_lambda⌉`, at least `min` (the
/// floor wins over `max`) and at most `max`; `max` when the count is not finite.
///
/// [`RK4_STABILITY`] as `h_lambda` is the stability rule ([`stable_substeps`]); a smaller
/// `h_lambda` is an accuracy target.
pub fn substeps(dt: f64, rate: f64, h_lambda: f64, min: usize, max: usize) -> usize {
    let n = (dt * rate / h_lambda).ceil();
    let n = if n.is_finite() { n.max(0.0) as usize } else { max };
    n.min(max).max(min)
}

/// The most sub-steps one sample is ever cut into.
pub const MAX_SUBSTEPS: usize = 10_000;

/// The stroke speed (m/s) at which a closed loop takes its damper's stiffness over a sample
/// that starts at the stroke speed `xdot` (m/s): `2·|ẋ| + 0.1`, a margin for the speed
/// reached within the sample (the 0.1 m/s counts a damper at rest at a small speed).
#[inline]
pub fn loop_speed(xdot: f64) -> f64 {
    2.0 * xdot.abs() + 0.1
}

/// The stroke speed (m/s) at which a replay along a known motion takes its damper's stiffness
/// over an interval whose largest stroke speed is `speed` (m/s): `1.2·speed`, a margin on a
/// speed that is known rather than foreseen.
#[inline]
pub fn replay_speed(speed: f64) -> f64 {
    1.2 * speed
}

/// The sub-steps of one closed-loop sample of length `dt` (s): the stability rule
/// ([`stable_substeps`]) for the fastest of the plant's rate `plant_rate` (1/s) and the
/// dampers' `damper_rate` (1/s, each at [`loop_speed`]), at least `min` and at most
/// [`MAX_SUBSTEPS`]. The engine, the vehicle engine, the damper FMU and the damper tests take
/// their sub-steps from it.
#[inline]
pub fn sample_substeps(dt: f64, plant_rate: f64, damper_rate: f64, min: usize) -> usize {
    stable_substeps(dt, plant_rate.max(damper_rate), min, MAX_SUBSTEPS)
}

/// [`substeps`] with the stability rule `h·rate ≤` [`RK4_STABILITY`].
pub fn stable_substeps(dt: f64, rate: f64, min: usize, max: usize) -> usize {
    substeps(dt, rate, RK4_STABILITY, min, max)
}

/// Checks that `substeps` sub-steps per interval `dt` (s) are stable for a system whose
/// fastest rate is `rate` (s⁻¹): `(dt/substeps)·rate ≤` [`RK4_STABILITY`].
///
/// # Errors
/// [`Error::InvalidParameter`] naming `substeps` and the smallest stable value.
pub fn check_stability(dt: f64, substeps: usize, rate: f64) -> Result<(), Error> {
    let step = dt / substeps as f64;
    if rate.is_finite() && step * rate > RK4_STABILITY {
        let min = stable_substeps(dt, rate, 1, usize::MAX);
        if min > MAX_SUBSTEPS {
            let dt_max = MAX_SUBSTEPS as f64 * RK4_STABILITY / rate;
            return Err(Error::invalid(
                "substeps",
                substeps,
                format!(
                    "the fastest rate {rate:.3e} 1/s (the damper's or the plant's parameters) is too \
                     fast for any sub-step count up to {MAX_SUBSTEPS} at dt = {dt} s; it needs \
                     dt <= {dt_max:.3e} s with substeps = {MAX_SUBSTEPS}, or slower dynamics"
                ),
            ));
        }
        return Err(Error::invalid(
            "substeps",
            substeps,
            format!(
                "the sub-step {step:.3e} s is too coarse for the fastest rate {rate:.0} 1/s \
                 (h·rate <= {RK4_STABILITY}); with dt = {dt} s use substeps >= {min}"
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn a_decaying_state_never_lingers_in_subnormal_numbers() {
        // y' = −y from 1 for 740 s passes e^{−708} (the smallest normal double) into the
        // subnormal range; every step's result is normal or exactly zero.
        let mut y = [1.0_f64];
        for _ in 0..7400 {
            y = rk4(&y, 0.1, |_, s| [-s[0]]);
            assert!(!y[0].is_subnormal(), "y = {:e}", y[0]);
        }
        assert_eq!(y[0], 0.0);
    }

    #[test]
    fn rk4_is_fourth_order_on_exponential_decay() {
        // y' = −y: one step of h gives the Taylor series of e^{−h} to h⁴/24.
        let h = 0.1;
        let y = rk4(&[1.0], h, |_, y| [-y[0]]);
        let taylor = 1.0 - h + h * h / 2.0 - h.powi(3) / 6.0 + h.powi(4) / 24.0;
        assert!((y[0] - taylor).abs() < 1e-15, "{}", y[0]);
        // A time-varying input by node: y' = t on [0, 1] integrates exactly to 1/2.
        let y = rk4(&[0.0], 1.0, |n, _| match n {
            Node::Start => [0.0],
            Node::Middle => [0.5],
            Node::End => [1.0],
        });
        assert!((y[0] - 0.5).abs() < 1e-15);
    }

    #[test]
    fn substep_rule_has_floor_and_ceiling() {
        assert_eq!(stable_substeps(1e-3, 20_000.0, 1, 100), 8);
        assert_eq!(stable_substeps(1e-3, 20_000.0, 10, 100), 10);
        assert_eq!(stable_substeps(1e-3, 2e9, 1, 100), 100);
        assert_eq!(stable_substeps(1e-3, f64::INFINITY, 1, 100), 100);
        assert_eq!(substeps(1e-3, 1000.0, 0.5, 4, 200), 4);
        assert_eq!(substeps(1e-3, 10_000.0, 0.5, 4, 200), 20);
        assert!(check_stability(1e-3, 8, 20_000.0).is_ok());
        let e = check_stability(1e-3, 1, 20_000.0).unwrap_err().to_string();
        assert!(e.starts_with("substeps = 1") && e.contains("substeps >= 8"), "{e}");
    }
}
