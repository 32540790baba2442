//! The rig's sensor and actuator models: load-cell noise, LVDT quantisation, actuator lag,
//! and the temperature law's effect on the force.
#![allow(clippy::unwrap_used, missing_docs)]

use mrdamp_rig::{Program, Rig, RigConfig};
use mrdamp_signal::{mean, rms, std_dev};

#[test]
fn load_cell_noise_has_the_configured_statistics() {
    // 50 000 samples of σ = 0.5 % of 2.5 kN = 12.5 N. Standard errors: of the mean
    // σ/√N = 0.056 N, of the standard deviation σ/√(2N) = 0.32 %, of the lag-1
    // autocorrelation of white noise 1/√N = 0.0045. Tolerances: mean 0.3 N (5.4 SE), std
    // 2 % (6 SE), autocorrelation 0.025 (5.6 SE); a noise scaled by the wrong factor or
    // coloured by a filter fails them.
    let cfg = RigConfig { displacement_resolution: 0.0, actuator_tau: 0.0, ..RigConfig::default() };
    let rec = Rig::new(cfg.with_seed(5)).unwrap().run(&Program::table_5_1(2).unwrap()).unwrap();
    let truth = rec.truth.as_ref().unwrap();
    let e: Vec<f64> = rec.force.iter().zip(&truth.force).map(|(m, t)| m - t).collect();
    let sigma = cfg.noise_std();
    assert!((sigma - 12.5).abs() < 1e-12);
    assert!(mean(&e).abs() < 0.3, "mean {}", mean(&e));
    let s = std_dev(&e);
    assert!((s / sigma - 1.0).abs() < 0.02, "std {s} vs {sigma}");
    let m = mean(&e);
    let r1 = e.windows(2).map(|w| (w[0] - m) * (w[1] - m)).sum::<f64>() / (e.len() as f64 * s * s);
    assert!(r1.abs() < 0.025, "lag-1 autocorrelation {r1}");
    // Noise is the only difference: the displacement is exact here.
    assert_eq!(rec.x, truth.x);
}

#[test]
fn displacement_is_quantised_to_the_lvdt_step() {
    let cfg = RigConfig::default();
    let q = cfg.displacement_resolution;
    assert!((q - 0.1 / 65536.0).abs() < 1e-20);
    let rec = Rig::new(cfg).unwrap().run(&Program::validation(2, 0).unwrap()).unwrap();
    let truth = rec.truth.as_ref().unwrap();
    for (x, xt) in rec.x.iter().zip(&truth.x) {
        assert!((x - xt).abs() <= 0.5 * q * (1.0 + 1e-9), "{x} vs {xt}");
        let steps = x / q;
        assert!((steps - steps.round()).abs() < 1e-6, "{x} is not a multiple of {q}");
    }
}

#[test]
fn actuator_lag_step_response() {
    // Command: 0, then 1 mm from the next sample on (a 1 m/s ramp, the actuator's limit). The command ramps over the first
    // interval, then holds; the head follows τ·ẋ_h = x_c − x_h. Closed form: at the end of
    // the ramp x_h(Δ) = X·(1 − (τ/Δ)(1 − e^{−Δ/τ})), afterwards
    // x_h(t) = X − (X − x_h(Δ))·e^{−(t−Δ)/τ}. The rig evaluates the same solution in its own
    // form, so they agree to round-off (1e-12 of X).
    let (big_x, tau, dt) = (0.001, 5e-3, 1e-3);
    let n = 100;
    let x: Vec<f64> = (0..n).map(|k| if k == 0 { 0.0 } else { big_x }).collect();
    let program = Program::new(dt, x, vec![0.0; n]).unwrap();
    let cfg = RigConfig { actuator_tau: tau, ..RigConfig::ideal() };
    let rec = Rig::new(cfg).unwrap().run(&program).unwrap();
    let xh1 = big_x * (1.0 - tau / dt * (1.0 - (-dt / tau).exp()));
    for k in 1..n {
        let t = k as f64 * dt;
        let expected = big_x - (big_x - xh1) * (-(t - dt) / tau).exp();
        assert!((rec.x[k] - expected).abs() < 1e-12 * big_x, "k {k}: {} vs {expected}", rec.x[k]);
    }
    // Rise to 63.2 %: τ after the ramp's midpoint, i.e. at ≈ τ + Δ/2 = 5.5 ms; the samples
    // are 1 ms apart, so the first sample above 63.2 % is at 6 ms.
    let k63 = rec.x.iter().position(|&x| x >= (1.0 - (-1.0f64).exp()) * big_x).unwrap();
    assert_eq!(k63, 6);
    // The velocity is continuous and peaks at the end of the ramp.
    let v = &rec.truth.as_ref().unwrap().velocity;
    let kmax = (0..n).max_by(|&a, &b| v[a].total_cmp(&v[b])).unwrap();
    assert_eq!(kmax, 1);
}

#[test]
fn force_falls_with_temperature_most_below_40_c() {
    // Validation set 1 (A = 8 mm, 3 V) on the ideal rig at 0, 20, 40, 60 °C (Fig 5.17).
    let program = Program::validation(1, 0).unwrap();
    let rms_at = |t: f64| {
        let rec = Rig::new(RigConfig::ideal().at_temperature(t)).unwrap().run(&program).unwrap();
        rms(&rec.force)
    };
    let f: Vec<f64> = [0.0, 20.0, 40.0, 60.0].iter().map(|&t| rms_at(t)).collect();
    assert!(f.windows(2).all(|w| w[1] < w[0]), "{f:?}");
    assert!(f[0] - f[2] > 3.0 * (f[2] - f[3]), "{f:?}");
    // At the reference temperature the law changes nothing.
    let reference =
        Rig::new(RigConfig { temperature_law: mrdamp_rig::TemperatureLaw::none(), ..RigConfig::ideal() })
            .unwrap()
            .run(&program)
            .unwrap();
    assert!((rms(&reference.force) - f[1]).abs() < 1e-9 * f[1]);
}
