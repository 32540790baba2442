#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod data;
mod mlp;
mod narx;
mod network;
mod problem;
mod train;

pub use mlp::{Mlp, MlpScratch};
pub use mrdamp_optim::LmConfig;
pub use mrdamp_records::DamperRecord;
pub use narx::{Direction, Feedback, NarxSpec, NarxState, NetworkKind, Normalisation};
pub use network::{IterationLog, Narx, Provenance, StageSummary};
pub use train::{
    ParallelStage, TrainConfig, TrainProgress, nguyen_widrow, train, train_scored, train_with_observer,
};

/// NRMSE of a prediction against the reference over samples `1..` (sample 0 is the initial
/// condition, not a prediction): `rms(ŷ − y)/rms(y)`, a fraction.
///
/// # Errors
/// When the lengths differ, there are fewer than 2 samples, or `rms(y) = 0`.
pub fn prediction_nrmse(pred: &[f64], reference: &[f64]) -> Result<f64, mrdamp_core::Error> {
    if pred.len() < 2 || reference.len() != pred.len() {
        return Err(mrdamp_core::Error::invalid(
            "prediction length",
            pred.len(),
            format!("must equal reference length {} and be >= 2", reference.len()),
        ));
    }
    mrdamp_signal::nrmse(&pred[1..], &reference[1..])
}

/// [`prediction_nrmse`] over the samples `k ≥ 1` with `scored[k]` (all of them for `None`):
/// the error figure that leaves saturated or unmeasured samples out.
///
/// # Errors
/// As [`prediction_nrmse`], and when `scored` is not as long as `reference` or scores fewer
/// than 2 samples.
pub fn prediction_nrmse_scored(
    pred: &[f64],
    reference: &[f64],
    scored: Option<&[bool]>,
) -> Result<f64, mrdamp_core::Error> {
    let Some(scored) = scored else { return prediction_nrmse(pred, reference) };
    if scored.len() != reference.len() {
        return Err(mrdamp_core::Error::invalid(
            "scored.len",
            scored.len(),
            format!("must equal the record length {}", reference.len()),
        ));
    }
    if pred.len() != reference.len() {
        return prediction_nrmse(pred, reference);
    }
    let keep = |v: &[f64]| -> Vec<f64> { (1..v.len()).filter(|&k| scored[k]).map(|k| v[k]).collect() };
    let (p, r) = (keep(pred), keep(reference));
    if p.len() < 2 {
        return Err(mrdamp_core::Error::invalid("scored samples", p.len(), "must be >= 2"));
    }
    mrdamp_signal::nrmse(&p, &r)
}
