#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod de;
mod fit;
pub mod lm;
pub mod model;
pub mod plot;
pub mod replay;
pub mod synthetic;

pub use fit::{FitConfig, FitResult, evaluate, identify};
pub use model::{ModelKind, Substeps, replay_model};
pub use mrdamp_records::{DamperRecord, Motion, VelocitySource};
