#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod metrics;
mod noise;
mod rng;
mod spectrum;

pub use metrics::{
    Extremes, Metrics, RunningMetrics, SumOfSquares, max_abs, mean, nrmse, peak_to_peak, rms, std_dev,
};
pub use noise::band_limited_noise;
pub use rand_chacha::ChaCha8Rng;
pub use rng::{Fnv1a64, fnv1a_64, standard_normal, stream, uniform};
pub use spectrum::{cosine_series, fft_magnitude, hann, welch_psd};
