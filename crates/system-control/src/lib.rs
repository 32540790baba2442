#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod corner_presets;
mod corners;
mod hooks;
mod modal;
mod settings;
mod sliding;

pub use corner_presets::CornerProperties;
pub use corners::PerCorner;
pub use hooks::{Groundhook, GroundhookParams, Hybrid, HybridParams, Skyhook, SkyhookParams};
pub use modal::{ModalSkyhook, ModalSkyhookParams};
pub use settings::SlidingModeSettings;
pub use sliding::{SlidingMode, SlidingModeParams};

/// The signum with `sgn(0) = 0`: on the sliding surface (`S = 0`) no switching action.
#[inline]
pub(crate) fn sgn0(z: f64) -> f64 {
    if z > 0.0 {
        1.0
    } else if z < 0.0 {
        -1.0
    } else {
        0.0
    }
}
