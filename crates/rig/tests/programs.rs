//! The Table 5.1 program, determinism, and the batch/online equivalence.
#![allow(clippy::unwrap_used, missing_docs)]

use mrdamp_rig::{Program, Rig, RigConfig, to_csv};
use mrdamp_signal::{fft_magnitude, max_abs};
use std::f64::consts::PI;

#[test]
fn table_5_1_program_has_the_printed_ranges_and_pieces() {
    let p = Program::table_5_1(9).unwrap();
    assert_eq!(p.len(), 50_000);
    assert!((p.dt() - 1e-3).abs() < 1e-18);
    let (x, v) = (p.x(), p.voltage());
    // Displacement: ±0.02 m exactly at its peak.
    assert!((max_abs(x) - 0.02).abs() < 1e-15);
    // …and band-limited to 3 Hz: no energy above it beyond FFT round-off.
    let (f, mag) = fft_magnitude(x, p.dt()).unwrap();
    let above: f64 = f.iter().zip(&mag).filter(|(f, _)| **f > 3.0 + 1e-9).map(|(_, m)| m * m).sum();
    let total: f64 = mag.iter().map(|m| m * m).sum();
    assert!(above / total < 1e-20, "{}", above / total);
    // Voltage within [0, 5] V; 0–30 s noise around 2.5 V reaching one of the limits.
    assert!(v.iter().all(|v| (0.0..=5.0).contains(v)));
    let noise = &v[..30_000];
    let (lo, hi) = noise.iter().fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    assert!((lo - 0.0).abs() < 1e-12 || (hi - 5.0).abs() < 1e-12, "{lo} {hi}");
    assert!(lo >= 0.0 && hi <= 5.0 && hi - lo > 3.0);
    let m = noise.iter().sum::<f64>() / noise.len() as f64;
    assert!((m - 2.5).abs() < 1e-9, "mean {m}: the noise is zero-mean over its 30 s period");
    // The constant pieces and the final sinusoid, as printed.
    assert!(v[30_000..35_000].iter().all(|&v| v == 5.0));
    assert!(v[35_000..40_000].iter().all(|&v| v == 2.5));
    assert!(v[40_000..45_000].iter().all(|&v| v == 0.0));
    for (k, vk) in v.iter().enumerate().skip(45_000) {
        let t = k as f64 * 1e-3;
        assert!((vk - (2.5 + 2.5 * (4.0 * PI * t).sin())).abs() < 1e-12);
    }
    // A seed fixes the program.
    assert_eq!(p, Program::table_5_1(9).unwrap());
    assert_ne!(p.x(), Program::table_5_1(10).unwrap().x());
}

#[test]
fn a_seed_gives_the_same_bytes() {
    let program = Program::table_5_1(4).unwrap();
    let run = |seed: u64| {
        to_csv(&Rig::new(RigConfig::default().with_seed(seed)).unwrap().run(&program).unwrap()).unwrap()
    };
    let a = run(1);
    assert_eq!(a, run(1));
    assert_ne!(a, run(2));
    assert!(a.starts_with("t,x,voltage,force,temperature\n0,"));
    assert_eq!(a.lines().count(), 50_001);
}

#[test]
fn batch_run_equals_stepping_a_session() {
    let program = Program::validation(3, 2).unwrap();
    let rig = Rig::new(RigConfig::default().at_temperature(35.0).with_seed(8)).unwrap();
    let rec = rig.run(&program).unwrap();
    let (x, v) = (program.x(), program.voltage());
    let mut s = rig.session(x[0], v[0]).unwrap();
    assert_eq!(s.last().force, rec.force[0]);
    for k in 1..program.len() {
        let sample = s.step(x[k], v[k - 1]).unwrap();
        assert_eq!((sample.force, sample.x, sample.time), (rec.force[k], rec.x[k], rec.time(k)));
        assert_eq!(sample.temperature, 35.0);
    }
}

#[test]
fn session_rejects_bad_commands_and_temperatures() {
    let rig = Rig::new(RigConfig::default()).unwrap();
    let mut s = rig.session(0.0, 0.0).unwrap();
    let e = s.step(0.0, 6.0).unwrap_err();
    assert!(e.to_string().starts_with("voltage = 6"), "{e}");
    let e = s.step(f64::NAN, 1.0).unwrap_err();
    assert!(e.to_string().starts_with("x_command = NaN"), "{e}");
    assert_eq!(s.last().index, 0, "a rejected command leaves the session unchanged");
    let e = s.set_temperature(500.0).unwrap_err();
    assert!(e.to_string().starts_with("temperature = 500"), "{e}");
    // Cooling the damper mid-session raises its force from the next sample on.
    let mut warm = rig.session(0.0, 0.0).unwrap();
    s.step(0.001, 3.0).unwrap();
    warm.step(0.001, 3.0).unwrap();
    s.set_temperature(0.0).unwrap();
    assert_eq!(s.config().temperature, 0.0);
    let (fc, fw) = (s.step(0.0018, 3.0).unwrap().true_force, warm.step(0.0018, 3.0).unwrap().true_force);
    assert!(fc > fw && fw > 0.0, "cold {fc} warm {fw}");
    let e = rig.session(0.0, -1.0).unwrap_err();
    assert!(e.to_string().starts_with("v0 = -1"), "{e}");
    // A command beyond the actuator's speed limit saturates it: the head is sent 1 mm
    // (max_speed·dt) towards it per sample, each such sample counted, until it catches up.
    assert_eq!(s.saturated_samples(), 0);
    let start = s.last().x_command;
    let sample = s.step(0.5, 1.0).unwrap();
    assert!((sample.x_command - (start + 1e-3)).abs() < 1e-15, "{}", sample.x_command);
    assert_eq!(s.saturated_samples(), 1);
    let sample = s.step(start + 1.5e-3, 1.0).unwrap();
    assert!((sample.x_command - (start + 1.5e-3)).abs() < 1e-15, "within reach again");
    assert_eq!(s.saturated_samples(), 1);
    let fast = Program::new(1e-3, vec![0.0, 0.0005, 0.003], vec![0.0; 3]).unwrap();
    let e = rig.run(&fast).unwrap_err();
    assert!(e.to_string().starts_with("x[2] = 0.003: ramps at 2.500 m/s"), "{e}");
    let program = Program::new(2e-3, vec![0.0; 3], vec![0.0; 3]).unwrap();
    let e = rig.run(&program).unwrap_err();
    assert!(e.to_string().starts_with("program.dt = 0.002"), "{e}");
}

#[test]
fn record_slice_keeps_every_column_aligned() {
    let rec = Rig::new(RigConfig::default()).unwrap().run(&Program::validation(2, 0).unwrap()).unwrap();
    let s = rec.slice(100, 250);
    assert_eq!(s.len(), 150);
    assert_eq!((s.time(0), s.force[149]), (rec.time(100), rec.force[249]));
    let (a, b) = (s.truth.as_ref().unwrap(), rec.truth.as_ref().unwrap());
    assert_eq!((a.velocity[0], a.force[149]), (b.velocity[100], b.force[249]));
    assert!(rec.slice(1990, 5000).len() == 10 && rec.slice(3000, 4000).is_empty());
}
