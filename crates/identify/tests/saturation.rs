#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions
//! A record whose load cell clips: the clipped samples are found, left out of the fit and
//! the error figures by default, and kept on request.

use mrdamp_bouc_wen::{Bingham, BinghamParams, ParametricModel};
use mrdamp_identify::synthetic::{SyntheticConfig, synthetic_record};
use mrdamp_identify::{DamperRecord, FitConfig, ModelKind, evaluate_scored, identify};

/// A Bingham damper's record with the force clipped at 80 % of its largest value.
fn clipped() -> (ParametricModel, DamperRecord, usize) {
    let truth = BinghamParams::equivalent_to_table_4_1();
    let mut rec = synthetic_record(
        &Bingham::new(truth).unwrap(),
        &SyntheticConfig { duration: 1.0, ..Default::default() },
    )
    .unwrap();
    let limit = 0.8 * rec.force.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    rec.force.iter_mut().for_each(|f| *f = f.min(limit));
    let clipped = rec.force.iter().filter(|&&f| f == limit).count();
    (ParametricModel::Bingham(truth), rec, clipped)
}

#[test]
fn the_true_model_scores_zero_once_clipped_samples_are_left_out() {
    let (truth, rec, clipped) = clipped();
    assert!(clipped > 20, "{clipped}");
    let left_out = evaluate_scored(&truth, &rec, 0.0, false).unwrap();
    assert_eq!(left_out.data_quality.saturated_samples, clipped);
    assert!(left_out.data_quality.saturated_excluded);
    assert_eq!(left_out.samples, rec.len() - clipped);
    let kept = evaluate_scored(&truth, &rec, 0.0, true).unwrap();
    assert_eq!(kept.samples, rec.len());
    assert!(!kept.data_quality.saturated_excluded);
    // The true model misses only the clipped samples: far better without them.
    assert!(left_out.nrmse < 0.2 * kept.nrmse, "{} vs {}", left_out.nrmse, kept.nrmse);
}

#[test]
fn identify_fits_around_the_clipped_samples_and_reports_them() {
    let (truth, rec, clipped) = clipped();
    let mut cfg = FitConfig::new(ModelKind::Bingham);
    cfg.de.population = 24;
    cfg.de.generations = 30;
    let r = identify(&rec, &cfg).unwrap();
    assert_eq!(r.data_quality.saturated_samples, clipped);
    assert_eq!(r.samples_fit, rec.len() - clipped);
    // Fitted without the clipped samples the parameters are the true ones.
    for ((n, v), (_, t)) in r.model.named().into_iter().zip(truth.named()) {
        assert!((v / t - 1.0).abs() < 0.02, "{n}: {v} vs {t}");
    }
    cfg.keep_saturated = true;
    let kept = identify(&rec, &cfg).unwrap();
    assert_eq!(kept.samples_fit, rec.len());
    assert!(kept.nrmse_fit > 10.0 * r.nrmse_fit, "{} vs {}", kept.nrmse_fit, r.nrmse_fit);
}
