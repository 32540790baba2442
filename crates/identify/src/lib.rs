#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod fit;
pub mod model;
pub mod replay;
pub mod synthetic;

pub use fit::{
    Evaluation, FitConfig, FitProgress, FitResult, evaluate, evaluate_scored, identify,
    identify_with_observer,
};
pub use model::{ModelKind, Substeps, model_substeps, replay_model, replay_model_scheduled};
pub use mrdamp_records::{DamperRecord, DataQuality, Motion, VelocitySource};
