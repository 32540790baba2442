#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod config;
mod engine;
pub mod fault;
pub mod integrate;
pub mod prescribed;
mod record;
mod sink;
mod vehicle;

pub use config::{DT_RANGE, SimConfig};
pub use engine::{ClosedLoop, LoopSample, RunningLoop, simulate, simulate_into};
pub use prescribed::Sine;
pub use record::Record;
pub use sink::{CsvRows, Discard, MAX_RECORD_EVERY, Sink};
pub use vehicle::{VehicleLoop, simulate_vehicle, simulate_vehicle_into};
