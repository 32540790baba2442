#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod config;
mod engine;
pub mod fault;
pub mod integrate;
pub mod prescribed;
mod record;
mod vehicle;

pub use config::{DT_RANGE, SimConfig};
pub use engine::{ClosedLoop, LoopSample, RunningLoop, simulate};
pub use prescribed::Sine;
pub use record::Record;
pub use vehicle::{VehicleLoop, simulate_vehicle};
