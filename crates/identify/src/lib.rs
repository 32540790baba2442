#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod csvio;
mod fit;
pub mod model;
pub mod record;
pub mod replay;
pub mod synthetic;

pub use csvio::{Units, read_record};
pub use fit::{FitConfig, FitProgress, FitResult, evaluate, identify, identify_with_observer};
pub use model::{ModelKind, Substeps, replay_model};
pub use record::{Motion, Record, VelocitySource};
