#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod filter;
mod metrics;
mod weighting;

pub use filter::{RunningFilter, WeightingFilter};
pub use metrics::{
    AxisFactors, ComfortMetrics, MTVV_TAU, RunningSummary, WeightedSummary, crest_factor, mtvv, vdv,
    vibration_total_value,
};
pub use weighting::{Weighting, WeightingParams};
