//! For random valid configurations and programs, the measured force stays finite.
#![allow(clippy::unwrap_used, missing_docs)]

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::Damper;
use mrdamp_rig::{Program, Rig, RigConfig};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    #[test]
    fn measured_force_is_finite(
        dt in 2e-4f64..2e-3,
        extra_substeps in 0usize..5,
        noise in 0.0f64..0.02,
        resolution in 0.0f64..1e-4,
        tau in 0.0f64..0.02,
        temperature in -40.0f64..150.0,
        seed in any::<u64>(),
        amplitude_fraction in 0.0f64..1.0,
        frequency in 0.1f64..8.0,
        voltage in 0.0f64..5.0,
        steps in prop::collection::vec((-1.0f64..1.0, 0.0f64..5.0), 2..40),
    ) {
        // The smallest stable sub-step count for this dt at the coldest temperature (the
        // damper's fastest rate barely depends on temperature), plus a random margin.
        let rate = ModifiedBoucWen::table_4_1().max_rate(1.0) * 1.05;
        let substeps = (dt * rate / 2.5).ceil() as usize + extra_substeps;
        let cfg = RigConfig {
            dt, substeps, noise_fraction: noise, displacement_resolution: resolution,
            actuator_tau: tau, temperature, seed, ..RigConfig::default()
        };
        let rig = Rig::new(cfg).unwrap();
        // A sinusoid of 0.2 s, up to 30 mm and 0.9 m/s (within the actuator's 1 m/s) …
        let amplitude = amplitude_fraction * 0.03f64.min(0.9 / (2.0 * std::f64::consts::PI * frequency));
        let n = (0.2 / dt).round() as usize;
        let sine = Program::new(dt, (0..n).map(|k| amplitude * (2.0 * std::f64::consts::PI * frequency * k as f64 * dt).sin()).collect(), vec![voltage; n]).unwrap();
        let rec = rig.run(&sine).unwrap();
        prop_assert!(rec.force.iter().all(|f| f.is_finite()));
        // … and a random staircase of commands and voltages, stepped online.
        // Each step moves by a random fraction of the largest ramp the actuator follows.
        let mut s = rig.session(0.0, 0.0).unwrap();
        let mut x = 0.0;
        for (fraction, v) in steps {
            x += fraction * cfg.max_speed * dt;
            let sample = s.step(x, v).unwrap();
            prop_assert!(sample.force.is_finite() && sample.x.is_finite() && sample.velocity.is_finite());
        }
    }
}
