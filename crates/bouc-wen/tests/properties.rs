//! Invariants of the modified Bouc-Wen model under random valid parameters and inputs.

use mrdamp_bouc_wen::{ModifiedBoucWen, ModifiedBoucWenParams};
use mrdamp_core::{Damper, DamperKinematics};
use mrdamp_sim::prescribed::advance;
use proptest::prelude::*;

fn params() -> impl Strategy<Value = ModifiedBoucWenParams> {
    // Each parameter within a factor of ~3 of Table 4.1, n in [1, 3].
    let t = ModifiedBoucWenParams::table_4_1();
    (
        (0.3..3.0_f64, 0.3..3.0_f64, 0.3..3.0_f64, 0.3..3.0_f64, 0.3..3.0_f64),
        (0.3..3.0_f64, 0.3..3.0_f64, 0.3..3.0_f64, 0.3..3.0_f64, 1.0..3.0_f64),
    )
        .prop_map(move |((c0, c1, al, ga, be), (a, k0, k1, eta, n))| ModifiedBoucWenParams {
            c0a: t.c0a * c0,
            c0b: t.c0b * c0,
            c1a: t.c1a * c1,
            c1b: t.c1b * c1,
            alpha_a: t.alpha_a * al,
            alpha_b: t.alpha_b * al,
            gamma: t.gamma * ga,
            beta: t.beta * be,
            a: t.a * a,
            k0: t.k0 * k0,
            k1: t.k1 * k1,
            eta: t.eta * eta,
            n,
            x0: t.x0,
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Driven by x = A·sin(2πft) at a voltage in [0, 5] V, from a z inside the bound, the force
    /// stays finite and |z| ≤ (A/(β+γ))^(1/n). Integration: 20 000 RK4 steps of
    /// min(10 µs, 1/λ), λ the model's own bound on its fastest rate at the peak speed, so the
    /// check is of the model and not of an unstable step (small n makes the model very stiff);
    /// tolerance 1e-9 of the bound for rounding.
    #[test]
    fn z_stays_inside_its_bound_and_force_is_finite(
        p in params(), amp in 0.001..0.03_f64, freq in 0.5..8.0_f64, v in 0.0..5.0_f64, z0 in -1.0..1.0_f64,
    ) {
        let d = ModifiedBoucWen::new(p).unwrap();
        let bound = p.z_bound();
        let w = 2.0 * std::f64::consts::PI * freq;
        let h = 1e-5_f64.min(1.0 / d.max_rate(amp * w));
        let kin = |t: f64| DamperKinematics { x: amp * (w * t).sin(), xdot: amp * w * (w * t).cos() };
        let mut s = [0.0, z0 * bound, 0.0];
        let mut t = 0.0;
        for _ in 0..20_000 {
            s = advance(&d, &s, v, h, 1, |theta| kin(t + theta));
            t += h;
            let f = d.force(&s, kin(t), v);
            prop_assert!(f.is_finite(), "force {f} at t = {t}");
            prop_assert!(s[1].abs() <= bound * (1.0 + 1e-9), "z = {} beyond bound {bound} at t = {t}", s[1]);
        }
    }
}
