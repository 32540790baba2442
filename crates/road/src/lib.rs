#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod band_limited;
mod base_motion;
mod bump;
mod csv_profile;
mod delayed;
mod iso8608;
mod iso8608_road;
mod random;
mod sampled;
mod spec;
mod speed;
mod streamed_base_motion;
mod uniform;

pub use band_limited::{BandLimitedRoad, BandLimitedRoadConfig};
pub use base_motion::BaseMotion;
pub use bump::{Bump, BumpParams};
pub use delayed::{Delayed, SingleTrack, TwoTracks, wheelbase_delay};
pub use iso8608::{
    DEFAULT_LENGTH, DEFAULT_N_MAX, DEFAULT_N_MIN, Iso8608Class, Iso8608Profile, LENGTH_RANGE, N_RANGE, N0,
    Tracks, WAVINESS_RANGE,
};
pub use iso8608_road::{Iso8608Road, Iso8608Wheel, Side, SpatialTrack, TrackPoint, rear_delay};
pub use random::{RandomRoad, RandomRoadConfig};
pub use sampled::SampledProfile;
pub use spec::{AnyRoad, RoadName, RoadSpec};
pub use speed::{MAX_SPEED, ensure_speed};
pub use streamed_base_motion::StreamedBaseMotion;
pub use uniform::MAX_SAMPLES;
