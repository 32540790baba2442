#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod control;
mod damper;
mod error;
mod input;
mod laws;
mod one_corner;
mod plant;
mod ranges;
mod road;
mod sensors;
mod state;
mod vehicle;

pub use control::{ConstantVoltage, DamperController, NoController, SystemController};
pub use damper::{Damper, DamperEval, DamperKinematics};
pub use error::{
    Changed, Error, Result, ensure_finite, ensure_non_negative, ensure_positive, ensure_range, short_number,
};
pub use input::{SHOWN_CHARS, read_failure, read_text, shown, strip_bom};
/// What a damper controller commands for one sample; defined with the controllers that run
/// on an ECU (`mrdamp-embedded-control`).
pub use mrdamp_embedded_control::VoltageCommand;
pub use one_corner::ONE_CORNER;
pub use plant::{Excitation, Observation, Plant, PlantDynamics, PlantOutputs};
pub use ranges::PhysicalRange;
pub use road::Road;
pub use sensors::{IdealSensors, Sensors};
pub use state::StateVector;
pub use vehicle::{
    BodyMotion, Vehicle, VehicleController, VehicleDynamics, VehicleObservation, VehicleOutputs, WheelRoad,
};
