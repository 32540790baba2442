#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions
//! Identification from the virtual rig's records of the Table 4.1 damper: the first seconds
//! of the Table 5.1 training program (band-limited displacement 0–3 Hz, ±0.02 m; voltage
//! band-limited 0–4 Hz around 2.5 V). The rig's CSV carries no velocity, so the fit
//! differentiates the measured displacement, as it would for a real rig file.

use mrdamp_bouc_wen::{ModifiedBoucWenParams, ParametricModel};
use mrdamp_identify::{DamperRecord, FitConfig, FitResult, ModelKind, identify};
use mrdamp_rig::{Program, Rig, RigConfig};

/// The rig's record; with the actuator lag off the head ramps linearly between samples, and
/// the replay is told so ([`DamperRecord::from_ramps`]).
fn rig_record(config: RigConfig, seconds: f64) -> DamperRecord {
    let p = Program::table_5_1(3).unwrap();
    let n = (seconds / p.dt()).round() as usize + 1;
    let short = Program::new(p.dt(), p.x()[..n].to_vec(), p.voltage()[..n].to_vec()).unwrap();
    let r = Rig::new(config).unwrap().run(&short).unwrap().into_record();
    if config.actuator_tau == 0.0 {
        DamperRecord::from_ramps(r.dt, r.t0, r.x, r.voltage, r.force).unwrap()
    } else {
        DamperRecord::new(r.dt, r.t0, r.x, None, r.voltage, r.force).unwrap()
    }
}

fn fit(rec: &DamperRecord) -> FitResult {
    let mut c = FitConfig::new(ModelKind::ModifiedBoucWen);
    c.de.population = 32;
    c.de.generations = 60;
    c.holdout = 0.2;
    identify(rec, &c).unwrap()
}

#[test]
fn ideal_rig_recovers_table_4_1_within_one_percent() {
    let r = fit(&rig_record(RigConfig::ideal(), 2.0));
    let truth = ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::table_4_1()).named();
    for ((n, v), (_, t)) in r.model.named().into_iter().zip(truth) {
        assert!((v / t - 1.0).abs() < 0.01, "{n}: {v} vs {t} ({r:?})");
    }
    assert!(r.nrmse_holdout.unwrap() < 0.01, "{:?}", r.nrmse_holdout);
}

#[test]
fn noisy_rig_recovers_table_4_1_within_three_standard_errors() {
    // The default rig: load-cell noise 0.5 % of 2500 N (σ = 12.5 N, white), a 16-bit LVDT
    // over 0.1 m and a 5 ms actuator lag (the fit sees the measured head motion, so the lag
    // only changes the excitation). Same 3-SE criterion as the synthetic test.
    let r = fit(&rig_record(RigConfig::default(), 3.0));
    let truth = ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::table_4_1()).named();
    for ((n, v), (_, t)) in r.model.named().into_iter().zip(truth) {
        let Some(se) = r.standard_errors[n] else { continue };
        assert!(((v - t) / se).abs() < 3.0, "{n}: {v} vs {t}, se {se}");
    }
    assert!((r.residual_std / 12.5 - 1.0).abs() < 0.1, "σ = {}", r.residual_std);
}
