#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod cpu;
pub mod de;
pub mod dense;
mod difference;
pub mod lm;
mod report;

pub use de::{DeConfig, DeResult, GenerationReport, Strategy};
pub use difference::{ForwardDifference, Residuals, central_difference_jacobian};
pub use lm::{Damping, LeastSquares, LmConfig, LmResult};
pub use report::{IterationReport, TerminationReason};
