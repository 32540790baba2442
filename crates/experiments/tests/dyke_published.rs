#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions
//! The published parameters of the Dyke-test damper (Spencer, Dyke, Sain & Carlson 1997,
//! Table 1; `ModifiedBoucWenParams::spencer_1997`) replayed on the measured white-noise
//! record, with the decimation, warm-up and split of `identification::dyke`. No fitting:
//! a few seconds. Prints the NRMSEs (`cargo test -p mrdamp-experiments --test
//! dyke_published -- --nocapture`).

use std::path::Path;

use mrdamp_bouc_wen::{ModifiedBoucWenParams, ParametricModel};
use mrdamp_experiments::identification::{DykeConfig, dyke_published, dyke_record, replay_on_split};

/// NRMSE of the least-squares line `F ≈ c·ẋ + f0` through the samples: the best linear
/// viscous damper with a preload, fitted to these very samples. Any model that describes
/// an MR damper at all must beat it; the measured force is far from linear in ẋ (yield,
/// hysteresis, the voltage), so this bound is generous (≈ 0.5 on this record).
fn affine_viscous_nrmse(xdot: &[f64], force: &[f64]) -> f64 {
    let n = xdot.len() as f64;
    let (mx, mf) = (xdot.iter().sum::<f64>() / n, force.iter().sum::<f64>() / n);
    let sxx: f64 = xdot.iter().map(|x| (x - mx) * (x - mx)).sum();
    let sxf: f64 = xdot.iter().zip(force).map(|(x, f)| (x - mx) * (f - mf)).sum();
    let c = sxx.recip() * sxf;
    let pred: Vec<f64> = xdot.iter().map(|x| mf + c * (x - mx)).collect();
    mrdamp_signal::nrmse(&pred, force).unwrap()
}

#[test]
fn published_parameters_describe_the_dyke_record() {
    let csv =
        mrdamp_experiments::report_ch45::dyke_record().expect("fixtures/data/dyke-1996 ships the record");
    let cfg = DykeConfig::default();
    let published = dyke_published(&csv, &cfg).unwrap();
    let rec = dyke_record(&csv, &cfg).unwrap();
    let split = rec.split_index(cfg.holdout).unwrap();
    let warm = (cfg.warmup / rec.dt).round() as usize;
    let hold = published.nrmse_holdout.unwrap();
    println!(
        "Spencer et al. 1997 on Dyke 1996: NRMSE fit part {:.4} ({} samples), hold-out {:.4} ({} samples), \
         {} RK4 sub-steps per sample",
        published.nrmse_fit, published.samples_fit, hold, published.samples_holdout, published.substeps
    );
    assert_eq!(published.samples_holdout, rec.len() - split);
    assert!(published.nrmse_fit.is_finite() && hold.is_finite());

    // The measurement's own bound: the best linear viscous damper fitted to each part.
    let lin_fit = affine_viscous_nrmse(&rec.xdot[warm..split], &rec.force[warm..split]);
    let lin_hold = affine_viscous_nrmse(&rec.xdot[split..], &rec.force[split..]);
    println!("best F = c·v + f0 on each part: {lin_fit:.4}, {lin_hold:.4}");
    assert!(published.nrmse_fit < lin_fit, "{} vs linear {lin_fit}", published.nrmse_fit);
    assert!(hold < lin_hold, "{hold} vs linear {lin_hold}");

    // The replay tells dampers apart: the thesis's (Table 4.1, a different Lord damper) does
    // worse on this record than the parameters published for this one.
    let other = replay_on_split(
        "Table 4.1",
        &ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::table_4_1()),
        &rec,
        cfg.holdout,
        cfg.warmup,
    )
    .unwrap();
    println!("Table 4.1 on Dyke 1996: {:.4}, {:.4}", other.nrmse_fit, other.nrmse_holdout.unwrap());
    assert!(other.nrmse_fit > published.nrmse_fit && other.nrmse_holdout.unwrap() > hold, "{other:?}");
}

#[test]
fn shipped_parameter_file_is_the_preset() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/parameters/spencer-1997.json");
    let m = ParametricModel::load(&path).unwrap();
    assert_eq!(m, ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::spencer_1997()));
}
