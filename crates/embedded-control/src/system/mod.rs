//! The system controllers (thesis §2.4.2.2, §6.3.1, §7.3.1): each sample they read the
//! suspension's sensors and ask for a damper force `f_d` (N), positive resisting extension.

mod corner_presets;
mod hooks;
mod sliding;

pub use corner_presets::CornerProperties;
pub use hooks::{Groundhook, GroundhookParams, Hybrid, HybridParams, PRESET_ZETA, Skyhook, SkyhookParams};
pub use sliding::{SlidingMode, SlidingModeParams, SlidingTerms};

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
