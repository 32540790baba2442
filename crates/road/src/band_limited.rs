//! The band-limited Gaussian road of the HILS tests (thesis section 6.5.2).

use crate::uniform::{UniformSeries, interval_count};
use mrdamp_core::{Error, Excitation, Result, Road, ensure_positive};
use mrdamp_signal::{band_limited_noise, max_abs, stream};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Parameters of a [`BandLimitedRoad`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BandLimitedRoadConfig {
    /// Upper band edge (Hz); the band is `[0, f_max]`. Thesis: 3 Hz.
    pub f_max: f64,
    /// Largest |displacement| of the record (m). Thesis: 0.02 m.
    pub peak: f64,
    /// Length of the generated record (s); past it the last value is held.
    pub duration: f64,
    /// Experiment seed; the noise is drawn from `mrdamp_signal::stream(seed, "band-limited-road")`.
    pub seed: u64,
}

impl BandLimitedRoadConfig {
    /// The HILS road of section 6.5.2: 0–3 Hz, ±0.02 m, for `duration` (s).
    pub fn hils(seed: u64, duration: f64) -> Self {
        Self { f_max: 3.0, peak: 0.02, duration, seed }
    }

    /// Checks `f_max > 0` (Hz), `peak > 0` (m), `duration > 0` (s); the checks that need
    /// the sample interval are in [`BandLimitedRoad::new`].
    ///
    /// # Errors
    /// [`mrdamp_core::Error::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<()> {
        ensure_positive("f_max", self.f_max, "Hz")?;
        ensure_positive("peak", self.peak, "m")?;
        ensure_positive("duration", self.duration, "s")
    }
}

/// Band-limited Gaussian noise `[0, f_max]` Hz sampled at `dt`, linearly interpolated between
/// samples (velocity = segment slope, acceleration 0), 0 before `t = 0`, last value held after
/// the record.
///
/// Built by [`mrdamp_signal::band_limited_noise`] over the `N + 1` samples of the record, then
/// multiplied by a raised-cosine ramp `½(1 − cos(π t / T_r))` over the first
/// [`BandLimitedRoad::RAMP`] = `T_r` = 0.2 s so that the road starts at `x = 0` (the static
/// equilibrium of the vehicle), and finally rescaled so that `max |x| = peak` exactly. The
/// ramp adds a little energy outside the band during its 0.2 s (its spectrum is about
/// 1/T_r = 5 Hz wide); the rest of the record is strictly band-limited.
#[derive(Clone, Debug, PartialEq)]
pub struct BandLimitedRoad {
    config: BandLimitedRoadConfig,
    series: UniformSeries,
}

impl BandLimitedRoad {
    /// The random-stream name.
    pub const STREAM: &'static str = "band-limited-road";
    /// Length of the start ramp `T_r` (s).
    pub const RAMP: f64 = 0.2;

    /// Generates the road of `config` at the sample interval `dt` (s).
    ///
    /// # Errors
    /// When `config` is invalid, `dt` is not finite and > 0, the record would exceed
    /// [`crate::MAX_SAMPLES`], `f_max` exceeds the Nyquist frequency `1/(2 dt)`, or
    /// `f_max` is below the record's frequency resolution `1/(N·dt)` (the band would be empty).
    pub fn new(config: BandLimitedRoadConfig, dt: f64) -> Result<Self> {
        config.validate()?;
        let n = interval_count(config.duration, dt)?;
        let nyquist = 0.5 / dt;
        if config.f_max > nyquist {
            return Err(Error::invalid(
                "f_max",
                config.f_max,
                format!("must be <= the Nyquist frequency 1/(2 dt) = {nyquist} (Hz)"),
            ));
        }
        let samples = n + 1;
        let df = 1.0 / (samples as f64 * dt);
        if config.f_max < df {
            return Err(Error::invalid(
                "f_max",
                config.f_max,
                format!("must be >= 1/duration ≈ {df} (Hz) for the band to hold a frequency bin"),
            ));
        }
        let mut rng = stream(config.seed, Self::STREAM);
        let mut x = band_limited_noise(samples, dt, 0.0, config.f_max, 1.0, &mut rng)?;
        for (k, v) in x.iter_mut().enumerate() {
            let t = k as f64 * dt;
            if t < Self::RAMP {
                *v *= 0.5 * (1.0 - (PI * t / Self::RAMP).cos());
            }
        }
        let max = max_abs(&x);
        if !(max.is_finite() && max > 0.0) {
            return Err(Error::data("band-limited road", format!("ramped noise has max |x| = {max}")));
        }
        let scale = config.peak / max;
        x.iter_mut().for_each(|v| *v *= scale);
        Ok(Self { config, series: UniformSeries::new(dt, x) })
    }

    /// The configuration.
    pub fn config(&self) -> &BandLimitedRoadConfig {
        &self.config
    }

    /// The samples (m) at `t_k = k·dt`.
    pub fn samples(&self) -> &[f64] {
        self.series.samples()
    }

    /// The sample interval (s).
    pub fn dt(&self) -> f64 {
        self.series.dt()
    }
}

impl Road for BandLimitedRoad {
    fn excitation(&self, t: f64) -> Excitation {
        self.series.eval(t)
    }

    fn name(&self) -> &str {
        "band-limited"
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use mrdamp_signal::welch_psd;

    #[test]
    fn starts_at_zero_with_exact_peak_and_band() {
        let dt = 1e-3;
        let road = BandLimitedRoad::new(BandLimitedRoadConfig::hils(9, 50.0), dt).unwrap();
        let x = road.samples();
        assert_eq!(x.len(), 50_001);
        assert_eq!(x[0], 0.0);
        assert_eq!(road.excitation(0.0).displacement, 0.0);
        // Scaling to the peak is exact up to a few ulps.
        assert!((max_abs(x) - 0.02).abs() < 1e-17);
        // Welch PSD (Hann, 4 s segments) of the whole record, ramp included: the ramp is C¹
        // and short, and the Hann sidelobes of 0–3 Hz content fall off fast, so above 10 Hz
        // lies less than 1e-6 of the power; white noise at 1 ms would put 98 % there.
        let (f, p) = welch_psd(x, dt, 4096, 2048).unwrap();
        let total: f64 = p.iter().sum();
        let high: f64 = f.iter().zip(&p).filter(|(fi, _)| **fi > 10.0).map(|(_, v)| v).sum();
        assert!(high / total < 1e-6, "high-frequency fraction {}", high / total);
    }

    #[test]
    fn is_the_ramped_and_rescaled_signal_noise() {
        // x_k = c · ramp(t_k) · noise_k with one constant c for every k, where noise is the
        // signal crate's band-limited noise from the same stream (its band limit is tested
        // there); 1e-12 relative allows for the two multiplications' round-off only.
        let dt = 1e-3;
        let road = BandLimitedRoad::new(BandLimitedRoadConfig::hils(9, 10.0), dt).unwrap();
        let mut rng = stream(9, BandLimitedRoad::STREAM);
        let noise = band_limited_noise(10_001, dt, 0.0, 3.0, 1.0, &mut rng).unwrap();
        let x = road.samples();
        let c = x[5000] / noise[5000];
        for (k, (xk, nk)) in x.iter().zip(&noise).enumerate() {
            let t = k as f64 * dt;
            let ramp = if t < 0.2 { 0.5 * (1.0 - (PI * t / 0.2).cos()) } else { 1.0 };
            assert!((xk - c * ramp * nk).abs() <= 1e-12 * 0.02, "k = {k}");
        }
    }

    #[test]
    fn ramp_then_noise() {
        let road = BandLimitedRoad::new(BandLimitedRoadConfig::hils(4, 20.0), 1e-3).unwrap();
        let x = road.samples();
        // Over the ramp |x_k| ≤ ramp(t_k)·peak·s, where s = 1/max|ramped noise| ≥ 1 is the
        // final rescale; s ≤ 1.25 unless the noise peaked inside the first 0.2 s (about a 1 %
        // chance in a 20 s record; not so for this seed). A missing or wrong ramp fails.
        for (k, v) in x[..200].iter().enumerate() {
            let ramp = 0.5 * (1.0 - (PI * k as f64 * 1e-3 / 0.2).cos());
            assert!(v.abs() <= 1.25 * 0.02 * ramp, "x[{k}] = {v}");
        }
        // After the ramp the record is not negligible.
        assert!(max_abs(&x[200..]) > 0.005);
        let a = BandLimitedRoad::new(BandLimitedRoadConfig::hils(4, 20.0), 1e-3).unwrap();
        let b = BandLimitedRoad::new(BandLimitedRoadConfig::hils(5, 20.0), 1e-3).unwrap();
        assert_eq!(a.samples(), x);
        assert_ne!(b.samples(), x);
    }

    #[test]
    fn validation() {
        let c = BandLimitedRoadConfig::hils(1, 10.0);
        // Nyquist at dt = 0.2 s is 2.5 Hz < 3 Hz.
        assert!(BandLimitedRoad::new(c, 0.2).unwrap_err().to_string().starts_with("f_max = 3"));
        // 0.1 s record: frequency resolution ≈ 10 Hz > 3 Hz.
        let c = BandLimitedRoadConfig::hils(1, 0.1);
        assert!(BandLimitedRoad::new(c, 1e-3).unwrap_err().to_string().starts_with("f_max"));
        let c = BandLimitedRoadConfig { peak: 0.0, ..BandLimitedRoadConfig::hils(1, 10.0) };
        assert!(BandLimitedRoad::new(c, 1e-3).unwrap_err().to_string().starts_with("peak"));
    }
}
