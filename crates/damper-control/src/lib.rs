#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod narx;

pub use mrdamp_embedded_control::{
    ContinuousState, ContinuousStateParams, FAIL_SAFE, Heaviside, HeavisideParams, InverseModel, InverseRnn,
    InverseRnnParams, MAX_LEVELS, Signum, SignumParams, VEHICLE_V_MAX, thesis_sgn,
};
pub use narx::{InverseRnnController, NarxInverse};
