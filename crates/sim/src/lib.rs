#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod config;
mod engine;
pub mod fault;
pub mod integrate;
pub mod prescribed;
mod record;
mod sink;

pub use config::{DT_RANGE, SimConfig};
pub use engine::{
    CORNER_COLUMNS, ClosedLoop, LoopSample, RunningLoop, corner_column, simulate, simulate_into,
};
pub use prescribed::Sine;
pub use record::Record;
pub use sink::{CsvRows, Discard, MAX_RECORD_EVERY, Sink};
