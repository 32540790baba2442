//! Fault injection through the sensor stage, and the fail-safe that answers it.
//!
//! - [`Fault`]: one fault, parsed from `TARGET[_CORNER]:KIND[=VALUE]@START[-END]` (see
//!   [`Fault`]'s grammar): sensor NaN, dropout (held or zero), stuck-at, bias, seeded noise,
//!   delay, quantisation, on one sensor or all, and the coil's power loss, at one corner of a
//!   vehicle or at every corner;
//! - [`FaultySensors`]: a [`mrdamp_core::Sensors`] stage applying one corner's sensor faults;
//! - [`PowerCut`]: a damper-controller wrapper forcing 0 V while the power is lost;
//! - [`FailSafe`]: the damper controller's supervisor — it validates the sensed observation
//!   with a [`SensorMonitor`] and commands passive (0 V, flagged) from the sample of detection;
//! - [`SystemGuard`]: keeps a system controller's reference model finite;
//! - [`FaultReport`]: each fault's detection and fallback times.
//!
//! The engine does not change: a faulty run is a [`crate::ClosedLoop`] with a
//! `FaultySensors` at each corner, the system controller's corners in `SystemGuard(…)` and
//! `PowerCut::new(FailSafe::new(…), …)` around each corner's damper controller.

mod monitor;
mod report;
mod sensors;
mod spec;
mod supervise;

pub use monitor::{Check, MonitorSettings, SensorMonitor, SensorRanges};
pub use report::{CornerLog, FalseAlarm, FaultOutcome, FaultReport};
pub use sensors::FaultySensors;
pub use spec::{Dropout, Fault, FaultKind, FaultTarget, KIND_SYNTAX, Level, MAX_DELAY, Sensor};
pub use supervise::{Detection, FailSafe, PowerCut, SupervisorLog, SystemGuard};
