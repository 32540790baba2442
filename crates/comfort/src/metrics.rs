//! The ISO 2631-1 evaluation values of a frequency-weighted acceleration (m/s²).

use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

use crate::{Weighting, WeightingFilter};

/// The integration time `τ` (s) of the running RMS behind the MTVV (ISO 2631-1 §6.3.1, 1 s).
pub const MTVV_TAU: f64 = 1.0;

fn root_mean_square(signal: &[f64]) -> f64 {
    PowerSums::of(signal).rms()
}

/// The vibration dose value `VDV = (∫ a_w⁴ dt)^(1/4)` (m/s^1.75 for `a_w` in m/s²) of the
/// weighted acceleration `weighted` sampled at `dt` (s), by the rectangle rule.
pub fn vdv(weighted: &[f64], dt: f64) -> f64 {
    PowerSums::of(weighted).vdv(dt)
}

/// The running `Σ a²`, `Σ a⁴` and count of a (weighted) acceleration: its RMS and VDV
/// online; [`vdv`] and the RMS of [`WeightedSummary`] and [`ComfortMetrics`] fold through it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct PowerSums {
    n: usize,
    squares: f64,
    fourth: f64,
}

impl PowerSums {
    fn of(signal: &[f64]) -> Self {
        let mut s = Self::default();
        signal.iter().for_each(|&a| s.push(a));
        s
    }

    #[inline]
    fn push(&mut self, a: f64) {
        self.squares += a * a;
        self.fourth += a.powi(4);
        self.n += 1;
    }

    /// `sqrt(Σ a² / N)` (m/s²); 0 before any sample.
    fn rms(&self) -> f64 {
        if self.n == 0 {
            return 0.0;
        }
        (self.squares / self.n as f64).sqrt()
    }

    /// `(Σ a⁴ · dt)^(1/4)` (m/s^1.75).
    fn vdv(&self, dt: f64) -> f64 {
        (self.fourth * dt).powf(0.25)
    }
}

/// [`WeightedSummary`] online: an acceleration (m/s²) pushed sample by sample through the
/// weighting filter ([`WeightingFilter::start`]) into running sums, in constant memory and
/// with the same bytes as [`WeightedSummary::of`] the whole record (which folds through it).
#[derive(Clone, Debug, PartialEq)]
pub struct RunningSummary {
    filter: crate::RunningFilter,
    sums: PowerSums,
    dt: f64,
}

impl RunningSummary {
    /// A summary at rest of an acceleration sampled at `dt` (s) under `weighting`.
    ///
    /// # Errors
    /// As [`WeightingFilter::new`].
    pub fn new(weighting: Weighting, dt: f64) -> Result<Self> {
        Ok(Self { filter: WeightingFilter::new(weighting, dt)?.start(), sums: PowerSums::default(), dt })
    }

    /// Adds the next acceleration sample (m/s²).
    #[inline]
    pub fn push(&mut self, acceleration: f64) {
        let weighted = self.filter.push(acceleration);
        self.sums.push(weighted);
    }

    /// `a_w` and VDV of the samples so far.
    pub fn summary(&self) -> WeightedSummary {
        WeightedSummary { a_w: self.sums.rms(), vdv: self.sums.vdv(self.dt) }
    }
}

/// The maximum transient vibration value (m/s²): the largest running RMS
/// `sqrt((1/τ) ∫_{t−τ}^{t} a_w² dt)` with `τ = 1 s` ([`MTVV_TAU`]), over every window of
/// `round(τ/dt)` samples that fits in the record (linear integration, ISO 2631-1 eq 3).
///
/// # Errors
/// [`Error::InvalidParameter`] (field `duration`) when the record is shorter than `τ`.
pub fn mtvv(weighted: &[f64], dt: f64) -> Result<f64> {
    let window = (MTVV_TAU / dt).round() as usize;
    if window == 0 || weighted.len() < window {
        return Err(Error::invalid(
            "duration",
            weighted.len() as f64 * dt,
            format!("must be >= {MTVV_TAU} s (the MTVV's integration time)"),
        ));
    }
    let mut prefix = Vec::with_capacity(weighted.len() + 1);
    prefix.push(0.0);
    let mut sum = 0.0;
    for a in weighted {
        sum += a * a;
        prefix.push(sum);
    }
    let best = (window..prefix.len()).map(|k| prefix[k] - prefix[k - window]).fold(0.0, f64::max);
    Ok((best / window as f64).sqrt())
}

/// The crest factor `max |a_w| / a_w,rms` (dimensionless) of the weighted acceleration;
/// `NaN` for a zero signal.
pub fn crest_factor(weighted: &[f64]) -> f64 {
    let peak = weighted.iter().fold(0.0, |m: f64, a| m.max(a.abs()));
    peak / root_mean_square(weighted)
}

/// The weighted RMS and VDV of an acceleration, the pair `mrdamp simulate` reports.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WeightedSummary {
    /// Frequency-weighted RMS acceleration `a_w` (m/s²).
    pub a_w: f64,
    /// Vibration dose value (m/s^1.75).
    pub vdv: f64,
}

impl WeightedSummary {
    /// `a_w` and VDV of `acceleration` (m/s²) sampled at `dt` (s) under `weighting`.
    ///
    /// # Errors
    /// As [`WeightingFilter::new`].
    pub fn of(acceleration: &[f64], dt: f64, weighting: Weighting) -> Result<Self> {
        let mut running = RunningSummary::new(weighting, dt)?;
        acceleration.iter().for_each(|&a| running.push(a));
        Ok(running.summary())
    }
}

/// Every ISO 2631-1 evaluation value of one acceleration record.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ComfortMetrics {
    /// Frequency-weighted RMS acceleration `a_w` (m/s²).
    pub a_w: f64,
    /// Vibration dose value (m/s^1.75).
    pub vdv: f64,
    /// Maximum transient vibration value, the largest 1 s running RMS of `a_w` (m/s²).
    pub mtvv: f64,
    /// `max |a_w| / a_w` (dimensionless).
    pub crest_factor: f64,
    /// RMS of the unweighted acceleration (m/s²).
    pub rms: f64,
}

impl ComfortMetrics {
    /// The metrics of `acceleration` (m/s²) sampled at `dt` (s) under `weighting`; the filter
    /// starts from rest at the first sample.
    ///
    /// # Errors
    /// As [`WeightingFilter::new`] and [`mtvv`] (a record shorter than 1 s).
    pub fn of(acceleration: &[f64], dt: f64, weighting: Weighting) -> Result<Self> {
        let weighted = WeightingFilter::new(weighting, dt)?.apply(acceleration);
        Ok(Self {
            a_w: root_mean_square(&weighted),
            vdv: vdv(&weighted, dt),
            mtvv: mtvv(&weighted, dt)?,
            crest_factor: crest_factor(&weighted),
            rms: root_mean_square(acceleration),
        })
    }
}

/// The multiplying factors `k` of the translational axes in the vibration total value.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxisFactors {
    /// `k_x` (fore-aft).
    pub x: f64,
    /// `k_y` (lateral).
    pub y: f64,
    /// `k_z` (vertical).
    pub z: f64,
}

impl AxisFactors {
    /// Seat surface, comfort (ISO 2631-1 §8.2.2): `k_x = k_y = k_z = 1`.
    pub const SEAT_COMFORT: Self = Self { x: 1.0, y: 1.0, z: 1.0 };
    /// Seat surface, health (ISO 2631-1 §7.2.3): `k_x = k_y = 1.4`, `k_z = 1`.
    pub const SEAT_HEALTH: Self = Self { x: 1.4, y: 1.4, z: 1.0 };
}

/// The vibration total value `a_v = sqrt(k_x² a_wx² + k_y² a_wy² + k_z² a_wz²)` (m/s²) of the
/// weighted RMS accelerations of the three axes (Wd for x and y, Wk for z; pass 0 for an axis
/// that is not measured) with the factors `k` (ISO 2631-1 eq 10).
pub fn vibration_total_value(a_wx: f64, a_wy: f64, a_wz: f64, k: AxisFactors) -> f64 {
    ((k.x * a_wx).powi(2) + (k.y * a_wy).powi(2) + (k.z * a_wz).powi(2)).sqrt()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// `amplitude·sin(2πft)` for `duration` s at `dt`.
    fn sine(amplitude: f64, f: f64, duration: f64, dt: f64) -> Vec<f64> {
        (0..(duration / dt).round() as usize)
            .map(|k| amplitude * (2.0 * PI * f * k as f64 * dt).sin())
            .collect()
    }

    #[test]
    fn sine_values_are_analytic() {
        // A·sin over T = 10 s (whole periods of 5 Hz): ∫ sin⁴ = 3T/8, so VDV = A (3T/8)^¼;
        // every 1 s window holds whole periods, so MTVV = A/√2; crest factor √2. The rectangle
        // rule on whole periods of a trigonometric polynomial is exact up to round-off.
        let (a, dt) = (2.0, 1e-3);
        let x = sine(a, 5.0, 10.0, dt);
        assert!((vdv(&x, dt) - a * (3.0 * 10.0 / 8.0f64).powf(0.25)).abs() < 1e-9);
        assert!((mtvv(&x, dt).unwrap() - a / 2f64.sqrt()).abs() < 1e-9);
        assert!((crest_factor(&x) - 2f64.sqrt()).abs() < 1e-6);
        // A burst: 1 s of the sine inside 9 s of rest. MTVV sees the burst's RMS, a_w is
        // diluted by √9 … √10, VDV only counts the burst.
        let mut burst = vec![0.0; 9000];
        burst[4000..5000].copy_from_slice(&x[..1000]);
        assert!((mtvv(&burst, dt).unwrap() - a / 2f64.sqrt()).abs() < 1e-9);
        assert!((vdv(&burst, dt) - a * (3.0 / 8.0f64).powf(0.25)).abs() < 1e-9);
        assert!(crest_factor(&burst) > 4.0);
        let short = mtvv(&x[..999], dt).unwrap_err().to_string();
        assert!(short.starts_with("duration = 0.999: must be >= 1 s"), "{short}");
    }

    #[test]
    fn metrics_of_a_record_and_their_json_names() {
        let dt = 1e-3;
        let x = sine(1.0, 8.0, 30.0, dt);
        let m = ComfortMetrics::of(&x, dt, Weighting::Wk).unwrap();
        // Wk(8 Hz) = 1.036 (ISO 2631-1 Table 3); the start-up transient (< 1 s of 30) and
        // the digital filter's 0.1 % shift at 8 Hz stay well inside 1 %.
        assert!((m.a_w / (1.036 / 2f64.sqrt()) - 1.0).abs() < 0.01, "{m:?}");
        assert!((m.rms - 1.0 / 2f64.sqrt()).abs() < 1e-9);
        assert!(m.mtvv >= m.a_w && m.crest_factor > 1.3);
        let s = WeightedSummary::of(&x, dt, Weighting::Wk).unwrap();
        assert_eq!((s.a_w, s.vdv), (m.a_w, m.vdv));
        let v = serde_json::to_value(m).unwrap();
        for key in ["a_w", "vdv", "mtvv", "crest_factor", "rms"] {
            assert!(v[key].is_number(), "{key}");
        }
        assert!(ComfortMetrics::of(&x, 0.01, Weighting::Wk).is_err());
    }

    #[test]
    fn running_summary_is_the_batch_summary_bit_for_bit() {
        // The batch formulas as they stood before the running sums: RMS and VDV over the
        // whole weighted record.
        let (dt, x) = (1e-3, sine(1.3, 4.0, 7.0, 1e-3));
        let weighted = WeightingFilter::new(Weighting::Wk, dt).unwrap().apply(&x);
        let a_w = (weighted.iter().map(|a| a * a).sum::<f64>() / weighted.len() as f64).sqrt();
        let vdv_batch = (weighted.iter().map(|a| a.powi(4)).sum::<f64>() * dt).powf(0.25);
        let mut running = RunningSummary::new(Weighting::Wk, dt).unwrap();
        x.iter().for_each(|&a| running.push(a));
        let s = running.summary();
        assert_eq!((s.a_w.to_bits(), s.vdv.to_bits()), (a_w.to_bits(), vdv_batch.to_bits()));
        assert_eq!(WeightedSummary::of(&x, dt, Weighting::Wk).unwrap(), s);
    }

    #[test]
    fn vibration_total_value_uses_the_k_factors() {
        assert_eq!(vibration_total_value(0.3, 0.4, 0.0, AxisFactors::SEAT_COMFORT), 0.5);
        let health = vibration_total_value(0.3, 0.4, 1.2, AxisFactors::SEAT_HEALTH);
        assert!((health - ((1.4f64 * 0.3).powi(2) + (1.4f64 * 0.4).powi(2) + 1.44).sqrt()).abs() < 1e-15);
        assert_eq!(vibration_total_value(0.0, 0.0, 0.7, AxisFactors::SEAT_HEALTH), 0.7);
    }
}
