#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod corners;
mod modal;
mod settings;

pub use corners::PerCorner;
pub use modal::{ModalSkyhook, ModalSkyhookParams};
pub use mrdamp_embedded_control::{
    CornerProperties, Groundhook, GroundhookParams, Hybrid, HybridParams, PRESET_ZETA, Skyhook,
    SkyhookParams, SlidingMode, SlidingModeParams, SlidingTerms,
};
pub use settings::SlidingModeSettings;
