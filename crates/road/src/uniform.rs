//! Uniformly sampled displacement records with linear interpolation (shared by the random and
//! band-limited roads).

use mrdamp_core::{Error, Excitation, Result, ensure_positive};

/// The most samples a generated road may hold (400 MB of `f64`), so that a mistyped duration
/// or time step gives an error instead of exhausting memory.
pub const MAX_SAMPLES: usize = 50_000_000;

/// The number of intervals `N = ⌈duration/dt⌉` covering `[0, duration]` (s) at `dt` (s); the
/// record then has `N + 1` samples at `t_k = k·dt`. A quotient within 1e-9 relative of an
/// integer is taken as that integer, so that 10 s at 1 ms gives exactly 10 000 intervals.
///
/// # Errors
/// [`Error::InvalidParameter`] for a non-positive `dt` or `duration`, or more than
/// [`MAX_SAMPLES`] samples.
pub(crate) fn interval_count(duration: f64, dt: f64) -> Result<usize> {
    ensure_positive("dt", dt, "s")?;
    ensure_positive("duration", duration, "s")?;
    let q = duration / dt;
    let n = if (q - q.round()).abs() <= 1e-9 * q { q.round() } else { q.ceil() };
    if !n.is_finite() || n >= MAX_SAMPLES as f64 {
        return Err(Error::invalid(
            "duration",
            duration,
            format!("with dt = {dt} s gives {n} samples, more than {MAX_SAMPLES}"),
        ));
    }
    Ok((n as usize).max(1))
}

/// A displacement record `x_k` (m) at `t_k = k·dt` (s), k = 0..len, len ≥ 2.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct UniformSeries {
    dt: f64,
    x: Vec<f64>,
}

impl UniformSeries {
    /// Wraps `x` (m) sampled at `dt` (s); the callers guarantee `dt > 0` and `x.len() ≥ 2`.
    pub(crate) fn new(dt: f64, x: Vec<f64>) -> Self {
        Self { dt, x }
    }

    /// The samples (m).
    pub(crate) fn samples(&self) -> &[f64] {
        &self.x
    }

    /// The sample interval (s).
    pub(crate) fn dt(&self) -> f64 {
        self.dt
    }

    /// Linear interpolation at `t` (s): displacement (m) on the segment `[t_k, t_{k+1}]`
    /// containing `t`, velocity (m/s) the segment slope (right-continuous at the samples),
    /// acceleration 0. Before `t_0 = 0` and after the last sample the end value is held with
    /// zero velocity. A `NaN` time gives a `NaN` displacement.
    pub(crate) fn eval(&self, t: f64) -> Excitation {
        let n = self.x.len();
        let last = self.x.last().copied().unwrap_or(0.0);
        let first = self.x.first().copied().unwrap_or(0.0);
        let t_end = (n.saturating_sub(1)) as f64 * self.dt;
        if t < 0.0 || n < 2 {
            return Excitation { displacement: first, ..Excitation::default() };
        }
        if t >= t_end {
            return Excitation { displacement: last, ..Excitation::default() };
        }
        let pos = t / self.dt;
        // `pos ≥ 0` here, so truncation by `as` is `floor` (without a libm call where the
        // target has no rounding instruction); `as` saturates (NaN → 0); the clamp keeps
        // k + 1 within the record.
        let k = (pos as usize).min(n - 2);
        let (x0, x1) = (self.x[k], self.x[k + 1]);
        let frac = pos - k as f64;
        Excitation { displacement: x0 + frac * (x1 - x0), velocity: (x1 - x0) / self.dt, acceleration: 0.0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interval_counts() {
        assert_eq!(interval_count(10.0, 1e-3).ok(), Some(10_000));
        assert_eq!(interval_count(1.0, 0.3).ok(), Some(4));
        assert_eq!(interval_count(1e-6, 1e-3).ok(), Some(1));
        assert!(interval_count(1e9, 1e-3).is_err());
        assert!(interval_count(-1.0, 1e-3).is_err());
        assert!(interval_count(1.0, 0.0).is_err());
    }

    #[test]
    fn linear_interpolation_and_holds() {
        let s = UniformSeries::new(0.5, vec![0.0, 1.0, -1.0]);
        let e = s.eval(0.25);
        assert_eq!((e.displacement, e.velocity, e.acceleration), (0.5, 2.0, 0.0));
        let e = s.eval(0.5);
        assert_eq!((e.displacement, e.velocity), (1.0, -4.0));
        assert_eq!(s.eval(-1.0), Excitation::default());
        let e = s.eval(1.0);
        assert_eq!((e.displacement, e.velocity), (-1.0, 0.0));
        assert!(s.eval(f64::NAN).displacement.is_nan());
    }
}
