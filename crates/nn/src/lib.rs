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
pub use train::{ParallelStage, TrainConfig, TrainProgress, nguyen_widrow, train, train_with_observer};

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
