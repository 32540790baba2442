//! Test helper: damper records made by simulating the Table 4.1 modified Bouc-Wen model under
//! a prescribed displacement (linear between samples) and a held voltage, RK4 with 10
//! sub-steps per 1 ms sample. No noise, no actuator lag: a clean stand-in for the rig.
#![allow(dead_code, clippy::unwrap_used)]

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::Damper;
use mrdamp_nn::{DamperRecord, LmConfig, NarxSpec, NetworkKind, ParallelStage, TrainConfig};
use mrdamp_signal::{band_limited_noise, stream};
use mrdamp_sim::prescribed::drive_record;

pub const DT: f64 = 1e-3;

/// Force record of the damper driven by `x` (m) and `v` (V) at interval [`DT`]: linear ramps
/// between samples ([`DamperRecord::from_ramps`]) through the one prescribed-motion driver.
pub fn simulate(x: &[f64], v: &[f64]) -> DamperRecord {
    let d = ModifiedBoucWen::table_4_1();
    let ramps = DamperRecord::from_ramps(DT, 0.0, x.to_vec(), v.to_vec(), vec![0.0; x.len()]).unwrap();
    let s0 = d.rest_state(x[0], v[0]);
    let force = drive_record(&d, &ramps, 10, f64::INFINITY, s0).unwrap().force;
    DamperRecord { force, ..ramps }
}

/// A shortened Table 5.1 record of `seconds` s (≥ 5): band-limited displacement 0–3 Hz,
/// ±0.02 m; voltage band-limited 0–4 Hz, 2.5 ± 2.5 V for the first 60 %, then 5 V, 2.5 V,
/// 0 V and 2.5 + 2.5 sin 4πt in equal parts, like Table 5.1.
pub fn training(seconds: f64, seed: u64) -> DamperRecord {
    let n = (seconds / DT).round() as usize;
    let x = band_limited_noise(n, DT, 0.0, 3.0, 0.02, &mut stream(seed, "test-x")).unwrap();
    let n_gwn = n * 6 / 10;
    let g = band_limited_noise(n_gwn, DT, 0.0, 4.0, 2.5, &mut stream(seed, "test-v")).unwrap();
    let q = (n - n_gwn) / 4;
    let v: Vec<f64> = (0..n)
        .map(|k| {
            let t = k as f64 * DT;
            if k < n_gwn {
                2.5 + g[k]
            } else if k < n_gwn + q {
                5.0
            } else if k < n_gwn + 2 * q {
                2.5
            } else if k < n_gwn + 3 * q {
                0.0
            } else {
                2.5 + 2.5 * (4.0 * std::f64::consts::PI * t).sin()
            }
        })
        .collect();
    simulate(&x, &v)
}

/// Table 5.2 validation set 1-like record: `x = A sin 4πt` for 2 s at constant `volts`.
pub fn sinusoid(amplitude: f64, volts: f64) -> DamperRecord {
    let n = 2000;
    let x: Vec<f64> =
        (0..n).map(|k| amplitude * (4.0 * std::f64::consts::PI * k as f64 * DT).sin()).collect();
    simulate(&x, &vec![volts; n])
}

/// The thesis's network of `kind` with two hidden layers of 8 neurons: small enough to train
/// in a test.
pub fn small(kind: NetworkKind) -> NarxSpec {
    NarxSpec { hidden: vec![8, 8], ..NarxSpec::thesis(kind) }
}

/// A short training: `sp` series-parallel iterations, then `stages`, stopping after 4 failed
/// validation checks.
pub fn quick(seed: u64, sp: usize, stages: Vec<ParallelStage>) -> TrainConfig {
    TrainConfig {
        series_parallel_iterations: sp,
        parallel_stages: stages,
        lm: LmConfig { max_fail: 4, ..LmConfig::default() },
        ..TrainConfig::standard(seed)
    }
}
