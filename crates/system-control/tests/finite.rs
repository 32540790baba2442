#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]
//! Every system controller gives a finite desired force and reference derivative for finite
//! observations, and a non-finite force (which the damper controllers turn into the
//! fail-safe) when a sensor value is non-finite.

use mrdamp_core::{DamperController, DamperKinematics, Observation, SystemController};
use mrdamp_damper_control::{ContinuousState, ContinuousStateParams};
use mrdamp_system_control::{
    Groundhook, GroundhookParams, Hybrid, HybridParams, Skyhook, SkyhookParams, SlidingMode,
    SlidingModeParams,
};
use proptest::prelude::*;

fn obs(v: [f64; 4]) -> Observation {
    Observation {
        upper_displacement: v[0],
        upper_velocity: v[1],
        lower_displacement: v[2],
        lower_velocity: v[3],
        damper: DamperKinematics { x: v[0] - v[2], xdot: v[1] - v[3] },
        ..Default::default()
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn finite_in_finite_out(
        v in prop::array::uniform4(-1.0..1.0f64),
        s in prop::array::uniform2(-1.0..1.0f64),
        seat in any::<bool>(),
    ) {
        let p = if seat { SlidingModeParams::seat_chosen() } else { SlidingModeParams::table_6_2() };
        let mut smc = SlidingMode::new(p).unwrap();
        let o = obs(v);
        prop_assert!(smc.desired_force(&s, &o).is_finite());
        prop_assert!(smc.derivative(&s, &o).iter().all(|d| d.is_finite()));
        prop_assert!(Skyhook::new(SkyhookParams::quarter_car()).unwrap().desired_force(&[], &o).is_finite());
        prop_assert!(Groundhook::new(GroundhookParams::quarter_car()).unwrap().desired_force(&[], &o).is_finite());
        prop_assert!(Hybrid::new(HybridParams::quarter_car()).unwrap().desired_force(&[], &o).is_finite());
    }

    #[test]
    fn a_non_finite_sensor_reaches_the_damper_controller_as_fail_safe(
        v in prop::array::uniform4(-1.0..1.0f64),
        which in 0usize..3,
        bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
    ) {
        let mut v = v;
        // x_b, ẋ_b, x_w: the sliding-mode inputs.
        v[which] = bad;
        let o = Observation { damper_force: 100.0, ..obs(v) };
        let mut smc = SlidingMode::new(SlidingModeParams::table_6_2()).unwrap();
        let f_d = smc.desired_force(&[0.0, 0.0], &o);
        prop_assert!(!f_d.is_finite());
        let mut cs = ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap();
        let cmd = cs.command(f_d, &o);
        prop_assert!(cmd.fail_safe && cmd.voltage == 0.0);
    }
}
