//! A road profile given as `(t, x)` samples.

use mrdamp_core::{Error, Excitation, Result, Road};
use std::path::Path;

/// A displacement profile from samples `(t_i, x_i)` (s, m) with strictly increasing times,
/// uniform or not, linearly interpolated: displacement (m) linear on each segment, velocity
/// (m/s) the segment slope (right-continuous at the samples), acceleration 0. Before `t_0`
/// and after the last time the end displacement is held with zero velocity.
#[derive(Clone, Debug, PartialEq)]
pub struct SampledProfile {
    t: Vec<f64>,
    x: Vec<f64>,
}

impl SampledProfile {
    /// A profile from times `t` (s) and displacements `x` (m).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when the lengths differ, there are fewer than 2 samples, a
    /// value is not finite, or the times do not strictly increase (the field names the index).
    pub fn new(t: Vec<f64>, x: Vec<f64>) -> Result<Self> {
        if t.len() != x.len() {
            return Err(Error::invalid("x.len", x.len(), format!("must equal t.len = {}", t.len())));
        }
        if t.len() < 2 {
            return Err(Error::invalid("t.len", t.len(), "must be >= 2 (samples)"));
        }
        for (i, (ti, xi)) in t.iter().zip(&x).enumerate() {
            if !ti.is_finite() {
                return Err(Error::invalid(format!("t[{i}]"), ti, "must be finite (s)"));
            }
            if !xi.is_finite() {
                return Err(Error::invalid(format!("x[{i}]"), xi, "must be finite (m)"));
            }
        }
        for (i, w) in t.windows(2).enumerate() {
            if w[1] <= w[0] {
                return Err(Error::invalid(
                    format!("t[{}]", i + 1),
                    w[1],
                    format!("must be > t[{i}] = {} (s): times must strictly increase", w[0]),
                ));
            }
        }
        Ok(Self { t, x })
    }

    /// Reads a profile from a CSV file by the one CSV policy of `mrdamp_records::table`
    /// (cells trimmed and unquoted, blank and `#` lines skipped, optional UTF-8 BOM, CRLF;
    /// every row as many fields as the header). The first row is a header whose first column
    /// is `t` (time, s; any letter case). The displacement (m) is the first later column
    /// named `x`, `x_r` or `displacement` (any case), or else the second column; other
    /// columns are ignored. Every data row must hold a finite number in both columns, the
    /// displacement within ±1 m (`PhysicalRange::DISPLACEMENT`), with `t` strictly
    /// increasing, and there must be at least 2 data rows.
    ///
    /// # Errors
    /// [`Error::Data`] naming the file and, where there is one, the line: missing or
    /// unreadable file, no header row, a header whose first column is not `t`, fewer than 2
    /// columns or data rows, a row with more or fewer fields than the header, a non-numeric or non-finite cell, or times that do
    /// not strictly increase.
    pub fn from_csv(path: impl AsRef<Path>) -> Result<Self> {
        crate::csv_profile::read(path.as_ref())
    }

    /// The sample times (s).
    pub fn times(&self) -> &[f64] {
        &self.t
    }

    /// The sample displacements (m).
    pub fn displacements(&self) -> &[f64] {
        &self.x
    }
}

impl Road for SampledProfile {
    fn excitation(&self, t: f64) -> Excitation {
        let n = self.t.len();
        let (Some(&t0), Some(&t_end)) = (self.t.first(), self.t.last()) else {
            return Excitation::default();
        };
        if t < t0 {
            return Excitation { displacement: self.x[0], ..Excitation::default() };
        }
        if t >= t_end {
            return Excitation { displacement: self.x[n - 1], ..Excitation::default() };
        }
        // First index with t_i > t, minus one: the segment start; clamped for NaN safety.
        let k = self.t.partition_point(|&ti| ti <= t).saturating_sub(1).min(n - 2);
        let (ta, tb, xa, xb) = (self.t[k], self.t[k + 1], self.x[k], self.x[k + 1]);
        let slope = (xb - xa) / (tb - ta);
        Excitation { displacement: xa + slope * (t - ta), velocity: slope, acceleration: 0.0 }
    }

    fn name(&self) -> &str {
        "sampled"
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn non_uniform_interpolation() {
        let p = SampledProfile::new(vec![0.0, 1.0, 3.0], vec![0.0, 0.1, -0.1]).unwrap();
        let e = p.excitation(2.0);
        assert!((e.displacement - 0.0).abs() < 1e-15);
        assert!((e.velocity + 0.1).abs() < 1e-15);
        assert_eq!(p.excitation(1.0).displacement, 0.1);
        assert_eq!(p.excitation(-5.0), Excitation::default());
        assert_eq!(p.excitation(9.0), Excitation { displacement: -0.1, ..Excitation::default() });
        assert!(p.excitation(f64::NAN).displacement.is_nan());
    }

    #[test]
    fn rejects_bad_samples() {
        let e = SampledProfile::new(vec![0.0, 1.0, 1.0], vec![0.0; 3]).unwrap_err();
        assert!(e.to_string().starts_with("t[2] = 1: must be > t[1]"), "{e}");
        assert!(SampledProfile::new(vec![0.0], vec![0.0]).is_err());
        assert!(SampledProfile::new(vec![0.0, 1.0], vec![0.0]).is_err());
        assert!(SampledProfile::new(vec![0.0, 1.0], vec![0.0, f64::INFINITY]).is_err());
    }

    proptest! {
        #[test]
        fn interpolant_stays_within_sample_range(
            steps in proptest::collection::vec(1e-3f64..1.0, 1..30),
            xs in proptest::collection::vec(-1.0f64..1.0, 31),
            t in -1.0f64..40.0,
        ) {
            let mut t_acc = 0.0;
            let mut times = vec![0.0];
            for s in &steps { t_acc += s; times.push(t_acc); }
            let x = xs[..times.len()].to_vec();
            let (lo, hi) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(*v), h.max(*v)));
            let p = SampledProfile::new(times, x).unwrap();
            let d = p.excitation(t).displacement;
            // Linear interpolation is a convex combination; 1e-12 covers round-off.
            prop_assert!(d >= lo - 1e-12 && d <= hi + 1e-12);
        }
    }
}
