#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod config;
mod engine;
mod record;

pub use config::SimConfig;
pub use engine::{ClosedLoop, simulate};
pub use record::Record;
