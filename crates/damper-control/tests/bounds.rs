#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]
//! Invariants of every damper controller: the voltage is within [0, V_max] and never NaN,
//! and a non-finite sensor value gives the fail-safe command.

use mrdamp_core::{DamperController, DamperKinematics, Observation};
use mrdamp_damper_control::{
    ContinuousState, ContinuousStateParams, Heaviside, HeavisideParams, InverseModel, InverseRnn,
    InverseRnnParams, Signum, SignumParams,
};
use proptest::prelude::*;

/// A stand-in inverse model with unbounded output, so that the clamp is exercised.
struct Wild(f64);
impl InverseModel for Wild {
    fn step(&mut self, f: f64, x: f64) -> f64 {
        self.0 = 1e-2 * f - 1e3 * x + 0.9 * self.0;
        self.0
    }
    fn reset(&mut self) {
        self.0 = 0.0;
    }
}

fn obs(force: f64, x: f64) -> Observation {
    Observation { damper_force: force, damper: DamperKinematics { x, xdot: 0.0 }, ..Default::default() }
}

/// Finite values across many magnitudes, with exact zeros and both signs.
fn value() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), Just(-0.0), -1e4..1e4f64, -1e300..1e300f64, (-1.0..1.0f64).prop_map(|x| x * 1e-9)]
}

/// Any value, including NaN and ±∞.
fn any_value() -> impl Strategy<Value = f64> {
    prop_oneof![4 => value(), 1 => Just(f64::NAN), 1 => Just(f64::INFINITY), 1 => Just(f64::NEG_INFINITY)]
}

fn controllers(v_max: f64, n: u32, v_sign2: bool) -> Vec<Box<dyn DamperController>> {
    vec![
        Box::new(Heaviside::new(HeavisideParams { v_max }).unwrap()),
        Box::new(Signum::new(SignumParams { n, k: -0.001, v_max, v_sign2 }).unwrap()),
        Box::new(ContinuousState::new(ContinuousStateParams { g: 0.0038, h: 1.0, v_max }).unwrap()),
        Box::new(InverseRnn::new(Wild(0.0), InverseRnnParams { v_max }).unwrap()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn voltage_within_bounds_and_fail_safe_exactly_on_bad_input(
        v_max in 0.01..10.0f64,
        n in 1u32..20,
        v_sign2 in any::<bool>(),
        samples in prop::collection::vec((any_value(), any_value(), any_value()), 1..60),
    ) {
        for (i, mut c) in controllers(v_max, n, v_sign2).into_iter().enumerate() {
            prop_assert_eq!(c.v_max(), v_max);
            for &(f_d, f_a, x) in &samples {
                let cmd = c.command(f_d, &obs(f_a, x));
                prop_assert!(!cmd.voltage.is_nan());
                prop_assert!((0.0..=v_max).contains(&cmd.voltage), "controller {}: {:?}", i, cmd);
                // The inverse RNN reads x, not the force sensor; the others read F_a.
                let sensor = if i == 3 { x } else { f_a };
                let bad = !(f_d.is_finite() && sensor.is_finite());
                if bad {
                    prop_assert!(cmd.fail_safe && cmd.voltage == 0.0, "controller {}: {:?}", i, cmd);
                } else if i != 3 {
                    prop_assert!(!cmd.fail_safe, "controller {}: {:?}", i, cmd);
                }
            }
        }
    }

    /// Eq 5.10: CS is zero whenever the error and the measured force have opposite signs,
    /// and proportional otherwise.
    #[test]
    fn continuous_state_is_proportional_when_active(f_d in -5e3..5e3f64, f_a in -5e3..5e3f64) {
        let c = ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap();
        let voltage = c.step(f_d, f_a).voltage;
        let raw = 0.0038 * (f_d - f_a) * if f_a >= 0.0 { 1.0 } else { -1.0 };
        prop_assert!((voltage - raw.clamp(0.0, 2.0)).abs() < 1e-12);
    }

    /// SFM without v_Sign2 takes only the N + 1 levels j·V_max/N, and never exceeds HSF's
    /// on-decision: when HSF is off (|F_a| ≥ |F_d| with the same sign, or opposite signs),
    /// SFM is off or at a fraction of V_max.
    #[test]
    fn signum_levels(f_d in -5e3..5e3f64, f_a in -5e3..5e3f64) {
        let mut s = Signum::new(SignumParams::section_5_7_2_without_v_sign2()).unwrap();
        let voltage = s.step(f_d, f_a).voltage;
        let level = voltage / 2.0 * 6.0;
        prop_assert!((level - level.round()).abs() < 1e-9, "{}", voltage);
        if (f_d - f_a) * f_a > 0.0 {
            prop_assert_eq!(voltage, 2.0);
        }
    }
}
