#![doc = include_str!("../README.md")]
#![cfg_attr(not(feature = "std"), no_std)]
#![warn(missing_docs)]

mod command;
mod damper;
mod error;
pub mod maths;
pub mod narx;
mod system;

pub use command::{FAIL_SAFE, VEHICLE_V_MAX, VoltageCommand, thesis_sgn};
pub use damper::{
    ContinuousState, ContinuousStateParams, Heaviside, HeavisideParams, InverseModel, InverseRnn,
    InverseRnnParams, MAX_LEVELS, Signum, SignumParams,
};
pub use error::{Expected, ParameterError};
pub use narx::{Feedback, InverseNarx, NarxLayers, NarxWeights, ThesisInverseNarx, ThesisNarxWeights};
pub use system::{
    CornerProperties, Groundhook, GroundhookParams, Hybrid, HybridParams, PRESET_ZETA, Skyhook,
    SkyhookParams, SlidingMode, SlidingModeParams, SlidingTerms,
};

// The unit tests format errors; the harness links std even when the crate does not.
#[cfg(all(test, not(feature = "std")))]
extern crate std;
