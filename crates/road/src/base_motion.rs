//! A prescribed base motion from a recorded trajectory (the seat base of eqs 7.1–7.2).

use mrdamp_core::{Error, Excitation, Result, Road, ensure_positive};

/// A base motion from uniformly sampled displacement `x_k` (m), velocity `v_k` (m/s) and
/// acceleration `a_k` (m/s²) at `t_k = k·dt` (s), as recorded from the body of a separately
/// simulated quarter car, to drive a seat.
///
/// Between samples, with `s = (t − t_k)/dt ∈ [0, 1]` and the cubic Hermite basis
/// `h₀₀ = 2s³ − 3s² + 1`, `h₁₀ = s³ − 2s² + s`, `h₀₁ = −2s³ + 3s²`, `h₁₁ = s³ − s²`:
/// - displacement `h₀₀ x_k + h₁₀ dt v_k + h₀₁ x_{k+1} + h₁₁ dt v_{k+1}` (error O(dt⁴)),
/// - velocity the same form in `(v, a)` (error O(dt⁴)),
/// - acceleration linear in `a` (error O(dt²)).
///
/// The interpolant passes through every sample exactly. Before `t = 0` the first and after
/// the last sample the last displacement is held, with zero velocity and acceleration.
///
/// Its streaming form, whose samples arrive as they are computed, is
/// [`StreamedBaseMotion`](crate::StreamedBaseMotion) (one rule for both).
#[derive(Clone, Debug, PartialEq)]
pub struct BaseMotion {
    dt: f64,
    x: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
}

fn check_finite(field: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(not_finite(field, i, values[i])),
        None => Ok(()),
    }
}

impl BaseMotion {
    /// A motion from the samples at interval `dt` (s).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `dt` is not finite and > 0, the three arrays differ
    /// in length or hold fewer than 2 samples, or a sample is not finite (naming its index).
    pub fn new(dt: f64, displacement: Vec<f64>, velocity: Vec<f64>, acceleration: Vec<f64>) -> Result<Self> {
        ensure_positive("dt", dt, "s")?;
        let n = displacement.len();
        if n < 2 {
            return Err(Error::invalid("displacement.len", n, "must be >= 2 (samples)"));
        }
        for (field, len) in [("velocity.len", velocity.len()), ("acceleration.len", acceleration.len())] {
            if len != n {
                return Err(Error::invalid(field, len, format!("must equal displacement.len = {n}")));
            }
        }
        check_finite("displacement", &displacement)?;
        check_finite("velocity", &velocity)?;
        check_finite("acceleration", &acceleration)?;
        Ok(Self { dt, x: displacement, v: velocity, a: acceleration })
    }

    /// A motion from a recorded sequence of excitations at interval `dt` (s).
    ///
    /// # Errors
    /// As [`BaseMotion::new`].
    pub fn from_excitations(dt: f64, samples: &[Excitation]) -> Result<Self> {
        Self::new(
            dt,
            samples.iter().map(|e| e.displacement).collect(),
            samples.iter().map(|e| e.velocity).collect(),
            samples.iter().map(|e| e.acceleration).collect(),
        )
    }

    /// The sample interval (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Number of samples (at least 2).
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Always false: a motion holds at least 2 samples.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Time of the last sample (s), `(len − 1)·dt`.
    pub fn duration(&self) -> f64 {
        (self.len() - 1) as f64 * self.dt
    }
}

impl Road for BaseMotion {
    fn excitation(&self, t: f64) -> Excitation {
        let sample =
            |k: usize| Excitation { displacement: self.x[k], velocity: self.v[k], acceleration: self.a[k] };
        match locate(self.dt, self.len(), t) {
            At::Before => held(self.x[0]),
            At::After => held(self.x[self.len() - 1]),
            At::Between(k, s) => hermite(self.dt, s, &sample(k), &sample(k + 1)),
        }
    }

    fn name(&self) -> &str {
        "prescribed"
    }
}

/// Where a time falls on a motion of `len ≥ 2` samples at interval `dt` (s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum At {
    /// Before `t = 0`: the first displacement, held.
    Before,
    /// After the last sample, `t > (len − 1)·dt`: the last displacement, held.
    After,
    /// In the interval from sample `k` (`k ≤ len − 2`) at `s = (t − t_k)/dt` (within [0, 1]
    /// up to round-off).
    Between(usize, f64),
}

/// Where `t` (s) falls on a motion of `len ≥ 2` samples at interval `dt` (s): the one rule
/// of [`BaseMotion`] and [`crate::StreamedBaseMotion`].
#[inline]
pub(crate) fn locate(dt: f64, len: usize, t: f64) -> At {
    if t < 0.0 {
        return At::Before;
    }
    if t > (len - 1) as f64 * dt {
        return At::After;
    }
    let pos = t / dt;
    let k = (pos.floor() as usize).min(len - 2);
    At::Between(k, pos - k as f64)
}

/// A displacement `x` (m) held, with zero velocity and acceleration.
pub(crate) fn held(x: f64) -> Excitation {
    Excitation { displacement: x, ..Excitation::default() }
}

/// The cubic Hermite interpolant at `s ∈ [0, 1]` between the samples `e0` and `e1` `dt` (s)
/// apart (see [`BaseMotion`]).
#[inline]
pub(crate) fn hermite(dt: f64, s: f64, e0: &Excitation, e1: &Excitation) -> Excitation {
    let (s2, s3) = (s * s, s * s * s);
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    let h = dt;
    let hermite = |p0: f64, d0: f64, p1: f64, d1: f64| h00 * p0 + h10 * h * d0 + h01 * p1 + h11 * h * d1;
    Excitation {
        displacement: hermite(e0.displacement, e0.velocity, e1.displacement, e1.velocity),
        velocity: hermite(e0.velocity, e0.acceleration, e1.velocity, e1.acceleration),
        acceleration: e0.acceleration + s * (e1.acceleration - e0.acceleration),
    }
}

/// The error of a non-finite sample: `field[index] = value`.
pub(crate) fn not_finite(field: &str, index: usize, value: f64) -> Error {
    Error::invalid(format!("{field}[{index}]"), value, "must be finite")
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const W: f64 = 2.0 * PI * 2.0; // 2 Hz (rad/s)

    /// Max errors (displacement, velocity, acceleration) of a sampled 2 Hz sine at `dt`,
    /// probed at 7 points inside every interval over 1 s.
    fn errors(dt: f64) -> (f64, f64, f64) {
        let n = (1.0 / dt).round() as usize + 1;
        let ts: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let m = BaseMotion::new(
            dt,
            ts.iter().map(|t| (W * t).sin()).collect(),
            ts.iter().map(|t| W * (W * t).cos()).collect(),
            ts.iter().map(|t| -W * W * (W * t).sin()).collect(),
        )
        .unwrap();
        let mut err = (0.0f64, 0.0f64, 0.0f64);
        for k in 0..n - 1 {
            for j in 1..8 {
                let t = (k as f64 + j as f64 / 8.0) * dt;
                let e = m.excitation(t);
                err.0 = err.0.max((e.displacement - (W * t).sin()).abs());
                err.1 = err.1.max((e.velocity - W * (W * t).cos()).abs());
                err.2 = err.2.max((e.acceleration + W * W * (W * t).sin()).abs());
            }
        }
        err
    }

    #[test]
    fn reproduces_a_sine_to_fourth_order() {
        // Cubic Hermite bound: |error| ≤ dt⁴/384 · max|f⁗|, with f⁗ = ω⁴ sin for x and
        // ω⁵ cos for v; linear interpolation of a: ≤ dt²/8 · ω⁴. At dt = 10 ms, ω = 4π:
        // 6.5e-7 m for x, far above round-off (1e-16), so the order is measurable.
        let (e1, e2) = (errors(0.01), errors(0.005));
        let bound = |dt: f64, d: f64| dt.powi(4) / 384.0 * W.powf(d) * (1.0 + 1e-6);
        assert!(e1.0 <= bound(0.01, 4.0) && e1.0 > 0.5 * bound(0.01, 4.0), "{e1:?}");
        assert!(e1.1 <= bound(0.01, 5.0), "{e1:?}");
        assert!(e1.2 <= 0.01f64.powi(2) / 8.0 * W.powi(4) * (1.0 + 1e-6), "{e1:?}");
        // Halving dt divides a 4th-order error by 16 and a 2nd-order one by 4 (the probes
        // are not at the exact error maxima, hence the ±25 % band).
        assert!((12.0..20.0).contains(&(e1.0 / e2.0)), "x ratio {}", e1.0 / e2.0);
        assert!((12.0..20.0).contains(&(e1.1 / e2.1)), "v ratio {}", e1.1 / e2.1);
        assert!((3.0..5.0).contains(&(e1.2 / e2.2)), "a ratio {}", e1.2 / e2.2);
    }

    #[test]
    fn exact_at_samples_and_held_outside() {
        let m = BaseMotion::new(0.5, vec![1.0, 2.0, 4.0], vec![0.1, 0.2, 0.3], vec![0.0, 1.0, 2.0]).unwrap();
        let e = m.excitation(0.5);
        assert_eq!((e.displacement, e.velocity, e.acceleration), (2.0, 0.2, 1.0));
        let e = m.excitation(1.0);
        assert_eq!((e.displacement, e.velocity, e.acceleration), (4.0, 0.3, 2.0));
        assert_eq!(m.excitation(-1.0), Excitation { displacement: 1.0, ..Excitation::default() });
        assert_eq!(m.excitation(1.5), Excitation { displacement: 4.0, ..Excitation::default() });
        assert_eq!((m.len(), m.duration(), m.is_empty()), (3, 1.0, false));
    }

    #[test]
    fn validation() {
        assert!(BaseMotion::new(0.0, vec![0.0; 2], vec![0.0; 2], vec![0.0; 2]).is_err());
        assert!(BaseMotion::new(1e-3, vec![0.0; 1], vec![0.0; 1], vec![0.0; 1]).is_err());
        let e = BaseMotion::new(1e-3, vec![0.0; 3], vec![0.0; 2], vec![0.0; 3]).unwrap_err();
        assert!(e.to_string().starts_with("velocity.len = 2"), "{e}");
        let e = BaseMotion::new(1e-3, vec![0.0; 3], vec![0.0; 3], vec![0.0, f64::NAN, 0.0]).unwrap_err();
        assert!(e.to_string().starts_with("acceleration[1] = NaN"), "{e}");
        let ex = [Excitation { displacement: 1.0, velocity: 2.0, acceleration: 3.0 }; 2];
        let m = BaseMotion::from_excitations(0.1, &ex).unwrap();
        let e = m.excitation(0.05);
        // Constant samples: the Hermite weights sum to 1 up to round-off.
        assert!((e.displacement - 1.0).abs() < 1e-15 && (e.velocity - 2.0).abs() < 1e-15, "{e:?}");
        assert!((e.acceleration - 3.0).abs() < 1e-15, "{e:?}");
    }
}
