//! The ideal rig (no noise, quantisation or lag) against direct RK4 simulations of the
//! damper, written here independently of the rig's code.
#![allow(clippy::unwrap_used, missing_docs)]

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::{Damper, DamperKinematics, StateVector};
use mrdamp_rig::{Program, Rig, RigConfig};
use mrdamp_signal::{max_abs, rms};
use std::f64::consts::PI;

/// Direct RK4 of the damper's states over `[0, T]` with kinematics `kin(t)` and the voltage
/// `volt(t)`, `m` RK4 steps per sample interval `dt`; returns the force at every sample.
fn direct(
    d: &ModifiedBoucWen,
    n: usize,
    dt: f64,
    m: usize,
    kin: &dyn Fn(usize, f64) -> (f64, f64),
    volt: &dyn Fn(usize) -> f64,
    v0: f64,
) -> Vec<f64> {
    let (x0, _) = kin(0, 0.0);
    let mut y = d.rest_state(x0, v0);
    let mut out = vec![d.force(&y, DamperKinematics { x: x0, xdot: 0.0 }, v0)];
    let h = dt / m as f64;
    for k in 0..n - 1 {
        let v = volt(k);
        let f = |y: &[f64; 3], th: f64| {
            let (x, xdot) = kin(k, th);
            d.evaluate(y, DamperKinematics { x, xdot }, v).derivative
        };
        for j in 0..m {
            let th = j as f64 * h;
            let k1 = f(&y, th);
            let k2 = f(&y.add_scaled(h / 2.0, &k1), th + h / 2.0);
            let k3 = f(&y.add_scaled(h / 2.0, &k2), th + h / 2.0);
            let k4 = f(&y.add_scaled(h, &k3), th + h);
            for i in 0..3 {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        let (x, xdot) = kin(k, dt);
        out.push(d.force(&y, DamperKinematics { x, xdot }, v));
    }
    out
}

#[test]
fn ideal_rig_equals_direct_rk4_on_the_same_kinematics() {
    // Same kinematics (the command linear between samples), same 10 RK4 steps per sample:
    // the two computations differ only in the order of floating-point operations, so they
    // agree to round-off (measured: 1.7e-14 of the peak); 1e-11 of the peak leaves a margin
    // of ~600, and any modelling difference (a voltage held one sample late, a wrong stage
    // time) is ≥ 1e-3 of the peak.
    let program = Program::validation(3, 11).unwrap();
    let rec = Rig::new(RigConfig::ideal()).unwrap().run(&program).unwrap();
    let (x, v, dt) = (program.x(), program.voltage(), program.dt());
    let d = ModifiedBoucWen::table_4_1();
    let kin = |k: usize, th: f64| {
        if k + 1 >= x.len() {
            return (x[k], 0.0);
        }
        let s = (x[k + 1] - x[k]) / dt;
        (x[k] + s * th, s)
    };
    let f = direct(&d, x.len(), dt, 10, &kin, &|k| v[k], v[0]);
    let peak = max_abs(&f);
    let worst = f.iter().zip(&rec.force).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(worst <= 1e-11 * peak, "worst {worst} N of peak {peak} N");
    // With no noise the measured force is the true force, and the head is the command.
    assert_eq!(rec.force, rec.truth.as_ref().unwrap().force);
    assert_eq!(rec.x, x);
}

#[test]
fn ideal_rig_tracks_the_continuous_sinusoid() {
    // Against the exact sinusoidal kinematics x = A sin ωt, ẋ = Aω cos ωt, integrated with
    // 100 RK4 steps per ms (a converged reference: halving it changes the force by < 1e-6
    // of the peak). The rig's head is linear between 1 ms samples, so its velocity differs
    // from the true one by up to Aω²·dt/2 = ωdt/2 ≈ 0.63 % of the velocity amplitude at
    // 2 Hz. The force error is bounded by the same relative order (measured 0.28 %: the
    // velocity error alternates in sign within each interval and partly averages out), so
    // the bound is ωdt/2 = 0.63 % of the force RMS. A timing error of one sample (a voltage
    // or displacement applied 1 ms late) gives ≈ 2.1 %, so we also check that a reference
    // shifted by 1 ms is at least 3 times worse.
    let (a, f_hz) = (0.008, 2.0);
    let w = 2.0 * PI * f_hz;
    let program = Program::sinusoid(a, f_hz, 1.5, 1.0).unwrap();
    let rec = Rig::new(RigConfig::ideal()).unwrap().run(&program).unwrap();
    let d = ModifiedBoucWen::table_4_1();
    let dt = program.dt();
    let exact = |shift: f64| {
        move |k: usize, th: f64| {
            let t = k as f64 * dt + th - shift;
            (a * (w * t).sin(), a * w * (w * t).cos())
        }
    };
    let kin = exact(0.0);
    let f_ref = direct(&d, program.len(), dt, 100, &kin, &|_| 1.5, 1.5);
    // Skip the first 0.1 s: the rig starts from rest (ẋ = 0 at t = 0) while the sinusoid's
    // velocity starts at Aω; the reference below starts the same way.
    let err: Vec<f64> = f_ref.iter().zip(&rec.force).skip(100).map(|(a, b)| a - b).collect();
    let rel = rms(&err) / rms(&f_ref[100..]);
    assert!(rel < w * dt / 2.0, "relative RMS error {rel}");
    let kin_late = exact(dt);
    let f_late = direct(&d, program.len(), dt, 100, &kin_late, &|_| 1.5, 1.5);
    let err_late: Vec<f64> = f_late.iter().zip(&rec.force).skip(100).map(|(a, b)| a - b).collect();
    let rel_late = rms(&err_late) / rms(&f_ref[100..]);
    assert!(rel_late > 3.0 * rel, "a 1 ms shift gives {rel_late}, the rig {rel}");
}
