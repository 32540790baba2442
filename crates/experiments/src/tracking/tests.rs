use super::*;

fn short() -> TrackingConfig {
    TrackingConfig { duration: 1.5, ..TrackingConfig::default() }
}

#[test]
fn every_conventional_controller_runs_with_finite_bounded_metrics() {
    let cfg = short();
    let s = study(&cfg, &[TrackController::Hsf, TrackController::Sfm, TrackController::Cs], None).unwrap();
    assert_eq!(s.signals.x.len(), cfg.samples() + 1);
    for run in &s.runs {
        let m = &run.metrics;
        for v in [m.force_nrmse, m.peak_error, m.mean_voltage, m.rms_voltage, m.voltage_total_variation_per_s]
        {
            assert!(v.is_finite() && v >= 0.0, "{m:?}");
        }
        assert!(run.voltage.iter().all(|v| (0.0..=2.0).contains(v)));
        assert!(m.rms_voltage >= m.mean_voltage);
        assert!((m.mean_power_w - m.rms_voltage * m.rms_voltage / 5.0).abs() < 1e-12);
        assert_eq!(run.fail_safe_samples, 0);
        assert_eq!(run.voltage.len(), cfg.samples());
    }
    // HSF is on-off; SFM takes levels j·V_max/6.
    assert!(s.runs[0].voltage.iter().all(|&v| v == 0.0 || v == 2.0));
    assert!(s.runs[1].voltage.iter().all(|&v| ((v * 3.0) - (v * 3.0).round()).abs() < 1e-9));
}

#[test]
fn cs_voltage_is_eq_5_10_of_the_measured_force() {
    let cfg = short();
    let sig = signals(&cfg).unwrap();
    let run = run_controller(&cfg, &sig, TrackController::Cs, None).unwrap();
    let cs = ContinuousState::new(cfg.cs).unwrap();
    for k in 0..run.voltage.len() {
        assert_eq!(run.voltage[k], cs.step(sig.f_d[k], run.force[k]).voltage, "k = {k}");
    }
}

#[test]
fn deterministic_per_seed_and_seed_matters() {
    let a = signals(&short()).unwrap();
    let b = signals(&short()).unwrap();
    let c = signals(&TrackingConfig { seed: 2, ..short() }).unwrap();
    assert_eq!(a, b);
    assert_ne!(a.x, c.x);
}

#[test]
fn switch_and_total_variation_by_hand() {
    let cfg = TrackingConfig::default();
    // 0 → 2 → 2 → 0.1 → 0.15: steps 2, 0, 1.9, 0.05; switches ≥ 0.2 V: 2.
    let v = [0.0, 2.0, 2.0, 0.1, 0.15];
    let f = [1.0; 5];
    let m = metrics("x", &v, &f, &[2.0; 5], 0.001, 2.0, &cfg).unwrap();
    assert!((m.voltage_total_variation_per_s - 3.95 / 0.005).abs() < 1e-9);
    assert!((m.switches_per_s - 2.0 / 0.005).abs() < 1e-9);
    assert!((m.force_nrmse - 0.5).abs() < 1e-12);
    assert!((m.peak_error - 1.0).abs() < 1e-12);
}

#[test]
fn inverse_rnn_needs_a_network_and_a_stand_in_model_runs() {
    let cfg = short();
    let sig = signals(&cfg).unwrap();
    let e = run_controller(&cfg, &sig, TrackController::InverseRnn, None).unwrap_err();
    assert!(e.to_string().starts_with("network = none"), "{e}");
    /// A crude quasi-static inverse: v = clamp(|F|/400 N/V), reading no force sensor.
    struct Crude;
    impl mrdamp_damper_control::InverseModel for Crude {
        fn step(&mut self, f: f64, _x: f64) -> f64 {
            f.abs() / 400.0
        }
        fn reset(&mut self) {}
    }
    let mut ctl = mrdamp_damper_control::InverseRnn::new(Crude, cfg.inverse_rnn).unwrap();
    let run = run_with(&cfg, &sig, "crude", &mut ctl).unwrap();
    assert!(run.metrics.force_nrmse.is_finite());
}

#[test]
fn bad_settings_are_named() {
    let e = signals(&TrackingConfig { duration: 0.0, ..short() }).unwrap_err();
    assert!(e.to_string().starts_with("duration = 0"), "{e}");
    let e = "foo".parse::<TrackController>().unwrap_err();
    assert!(e.to_string().starts_with("controller = foo"), "{e}");
    assert_eq!("inverse-rnn".parse::<TrackController>().unwrap(), TrackController::InverseRnn);
}
