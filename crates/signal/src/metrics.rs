//! Scalar metrics of a sampled signal.
//!
//! Every metric is in the unit of the signal itself (m for a displacement, m/s² for an
//! acceleration, N for a force). A `NaN` sample makes the metric `NaN`, so that a diverged
//! record is never reported as a small number.

use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// Largest minus smallest sample (signal unit); 0 for an empty slice, `NaN` if any sample is
/// `NaN`. The peak-to-peak (PTP) value of the thesis tables (e.g. Table 6.4).
pub fn peak_to_peak(signal: &[f64]) -> f64 {
    Extremes::of(signal).peak_to_peak()
}

/// Root mean square `sqrt(Σ xᵢ² / N)` (signal unit); 0 for an empty slice.
pub fn rms(signal: &[f64]) -> f64 {
    SumOfSquares::of(signal).rms()
}

/// Largest absolute sample `max |xᵢ|` (signal unit); 0 for an empty slice, `NaN` if any
/// sample is `NaN`.
pub fn max_abs(signal: &[f64]) -> f64 {
    Extremes::of(signal).max_abs()
}

/// The running `Σ xᵢ²` and count of a signal, sample by sample: its RMS online, the same
/// bytes as [`rms`] of the whole signal (which folds through it).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SumOfSquares {
    n: usize,
    sum: f64,
}

impl SumOfSquares {
    /// The sums of `signal`.
    pub fn of(signal: &[f64]) -> Self {
        let mut s = Self::default();
        signal.iter().for_each(|&x| s.push(x));
        s
    }

    /// Adds one sample (signal unit).
    #[inline]
    pub fn push(&mut self, x: f64) {
        self.sum += x * x;
        self.n += 1;
    }

    /// `sqrt(Σ xᵢ² / N)` (signal unit); 0 before any sample.
    pub fn rms(&self) -> f64 {
        if self.n == 0 {
            return 0.0;
        }
        (self.sum / self.n as f64).sqrt()
    }
}

/// The running smallest, largest and largest absolute sample of a signal, and whether any
/// was `NaN`: [`peak_to_peak`] and [`max_abs`] online (both fold through it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremes {
    lo: f64,
    hi: f64,
    abs: f64,
    n: usize,
    nan: bool,
}

impl Default for Extremes {
    fn default() -> Self {
        Self { lo: f64::INFINITY, hi: f64::NEG_INFINITY, abs: 0.0, n: 0, nan: false }
    }
}

impl Extremes {
    /// The extremes of `signal`.
    pub fn of(signal: &[f64]) -> Self {
        let mut e = Self::default();
        signal.iter().for_each(|&x| e.push(x));
        e
    }

    /// Adds one sample (signal unit).
    #[inline]
    pub fn push(&mut self, x: f64) {
        self.nan |= x.is_nan();
        self.lo = self.lo.min(x);
        self.hi = self.hi.max(x);
        self.abs = self.abs.max(x.abs());
        self.n += 1;
    }

    /// Largest minus smallest sample; 0 before any sample, `NaN` after a `NaN` one.
    pub fn peak_to_peak(&self) -> f64 {
        match (self.n, self.nan) {
            (0, _) => 0.0,
            (_, true) => f64::NAN,
            _ => self.hi - self.lo,
        }
    }

    /// Largest absolute sample; 0 before any sample, `NaN` after a `NaN` one.
    pub fn max_abs(&self) -> f64 {
        if self.nan { f64::NAN } else { self.abs }
    }
}

/// Arithmetic mean `Σ xᵢ / N` (signal unit); `NaN` for an empty slice (undefined).
pub fn mean(signal: &[f64]) -> f64 {
    if signal.is_empty() {
        return f64::NAN;
    }
    signal.iter().sum::<f64>() / signal.len() as f64
}

/// Population standard deviation `sqrt(Σ (xᵢ − x̄)² / N)` (signal unit), the normalisation
/// that matches the integral of [`crate::welch_psd`]; `NaN` for an empty slice.
pub fn std_dev(signal: &[f64]) -> f64 {
    let m = mean(signal);
    if m.is_nan() {
        return f64::NAN;
    }
    (signal.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / signal.len() as f64).sqrt()
}

/// Normalised root-mean-square error `rms(pred − reference) / rms(reference)` (a fraction,
/// dimensionless).
///
/// # Errors
/// [`Error::InvalidParameter`] when the slices differ in length, are empty, or the reference
/// has zero RMS (the ratio is undefined).
pub fn nrmse(pred: &[f64], reference: &[f64]) -> Result<f64> {
    if pred.len() != reference.len() {
        return Err(Error::invalid(
            "pred.len",
            pred.len(),
            format!("must equal reference.len = {} (samples)", reference.len()),
        ));
    }
    if reference.is_empty() {
        return Err(Error::invalid("reference.len", 0, "must be >= 1 (samples)"));
    }
    let denom = rms(reference);
    if denom.is_nan() || denom <= 0.0 {
        return Err(Error::invalid("rms(reference)", denom, "must be > 0 (signal unit)"));
    }
    let err = pred.iter().zip(reference).map(|(p, r)| (p - r) * (p - r)).sum::<f64>() / pred.len() as f64;
    Ok(err.sqrt() / denom)
}

/// The three metrics the thesis tables report for one response signal, in the signal's unit
/// (e.g. SWS in m, BA in m/s², DTL in N).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Peak-to-peak value (signal unit), see [`peak_to_peak`].
    pub ptp: f64,
    /// Root mean square (signal unit), see [`rms`].
    pub rms: f64,
    /// Largest absolute value (signal unit), see [`max_abs`].
    pub max_abs: f64,
}

impl Metrics {
    /// The metrics of `signal` (signal unit), folded through [`RunningMetrics`].
    pub fn of(signal: &[f64]) -> Self {
        let mut m = RunningMetrics::default();
        signal.iter().for_each(|&x| m.push(x));
        m.metrics()
    }
}

/// [`Metrics`] online, sample by sample: the same bytes as [`Metrics::of`] of the whole
/// signal (which folds through it), in constant memory.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunningMetrics {
    extremes: Extremes,
    squares: SumOfSquares,
}

impl RunningMetrics {
    /// Adds one sample (signal unit).
    #[inline]
    pub fn push(&mut self, x: f64) {
        self.extremes.push(x);
        self.squares.push(x);
    }

    /// The metrics of the samples so far.
    pub fn metrics(&self) -> Metrics {
        Metrics {
            ptp: self.extremes.peak_to_peak(),
            rms: self.squares.rms(),
            max_abs: self.extremes.max_abs(),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn known_values() {
        let x = [1.0, -3.0, 2.0, 4.0];
        assert_eq!(peak_to_peak(&x), 7.0);
        assert_eq!(max_abs(&x), 4.0);
        assert_eq!(mean(&x), 1.0);
        // Σx² = 1 + 9 + 4 + 16 = 30; rms = sqrt(7.5).
        assert!((rms(&x) - 7.5f64.sqrt()).abs() < 1e-15);
        // deviations 0, −4, 1, 3: Σ = 26, population variance 6.5.
        assert!((std_dev(&x) - 6.5f64.sqrt()).abs() < 1e-15);
        let m = Metrics::of(&x);
        assert_eq!((m.ptp, m.max_abs), (7.0, 4.0));
    }

    #[test]
    fn empty_and_nan_inputs() {
        assert_eq!((peak_to_peak(&[]), rms(&[]), max_abs(&[])), (0.0, 0.0, 0.0));
        assert!(mean(&[]).is_nan() && std_dev(&[]).is_nan());
        let bad = [1.0, f64::NAN, 2.0];
        assert!(peak_to_peak(&bad).is_nan() && max_abs(&bad).is_nan() && rms(&bad).is_nan());
    }

    #[test]
    fn nrmse_values_and_errors() {
        let r = [1.0, -1.0, 1.0, -1.0];
        assert_eq!(nrmse(&r, &r).unwrap(), 0.0);
        // pred = 1.1·r: error rms 0.1, reference rms 1.
        let p: Vec<f64> = r.iter().map(|x| 1.1 * x).collect();
        assert!((nrmse(&p, &r).unwrap() - 0.1).abs() < 1e-12);
        assert!(matches!(nrmse(&p[..3], &r), Err(Error::InvalidParameter { .. })));
        assert!(nrmse(&[], &[]).is_err());
        assert!(nrmse(&[1.0], &[0.0]).is_err());
    }

    #[test]
    fn metrics_round_trip_json() {
        let m = Metrics { ptp: 0.07, rms: 0.01, max_abs: 0.035 };
        let s = serde_json::to_string(&m).unwrap();
        assert_eq!(s, r#"{"ptp":0.07,"rms":0.01,"max_abs":0.035}"#);
        assert_eq!(serde_json::from_str::<Metrics>(&s).unwrap(), m);
    }

    proptest! {
        #[test]
        fn online_metrics_are_the_batch_formulas_bit_for_bit(
            x in proptest::collection::vec(prop_oneof![-1e3f64..1e3, Just(0.0), Just(-0.0)], 0..300)
        ) {
            // The formulas as they stood before the running forms (one pass each over the
            // whole slice): the online fold must give the same bits, or a streamed run's
            // metrics would differ from a recorded one's.
            let ptp = if x.is_empty() { 0.0 } else {
                let (lo, hi) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
                hi - lo
            };
            let rms = if x.is_empty() { 0.0 } else { (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt() };
            let max_abs = x.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
            let m = Metrics::of(&x);
            prop_assert_eq!(m.ptp.to_bits(), ptp.to_bits());
            prop_assert_eq!(m.rms.to_bits(), rms.to_bits());
            prop_assert_eq!(m.max_abs.to_bits(), max_abs.to_bits());
            let mut running = RunningMetrics::default();
            for &v in &x {
                running.push(v);
            }
            prop_assert_eq!(running.metrics(), m);
        }

        #[test]
        fn metric_relations(x in proptest::collection::vec(-1e3f64..1e3, 1..200)) {
            let (p, r, a, s) = (peak_to_peak(&x), rms(&x), max_abs(&x), std_dev(&x));
            // Slack of 1e-9 relative covers summation round-off only.
            let eps = 1e-9 * (1.0 + a);
            prop_assert!(p >= 0.0);
            prop_assert!(p <= 2.0 * a + eps);
            prop_assert!(r <= a + eps);
            // Popoviciu: variance ≤ (max − min)² / 4.
            prop_assert!(s <= p / 2.0 + eps);
            // rms² = mean² + std².
            let m = mean(&x);
            prop_assert!((r * r - (m * m + s * s)).abs() <= 1e-9 * (1.0 + a * a));
        }
    }
}
