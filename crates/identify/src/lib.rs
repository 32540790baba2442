#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod csvio;
pub mod de;
mod fit;
pub mod lm;
pub mod model;
pub mod record;
pub mod replay;
pub mod synthetic;

pub use csvio::{Units, read_record};
pub use fit::{FitConfig, FitResult, evaluate, identify};
pub use model::{ModelKind, Substeps, replay_model};
pub use record::{Motion, Record, VelocitySource};
