//! A damper test record: displacement, voltage and force sampled at a fixed interval.

use mrdamp_core::Error;

use crate::narx::Direction;

/// Displacement `x` (m), command voltage `v` (V) and force `F` (N), sampled every `dt` (s).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DamperRecord {
    /// Sample interval Δ (s).
    pub dt: f64,
    /// Relative displacement (m).
    pub x: Vec<f64>,
    /// Command voltage (V).
    pub v: Vec<f64>,
    /// Measured force (N).
    pub force: Vec<f64>,
}

impl DamperRecord {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// `true` when the record has no samples.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Checks Δ > 0, equal channel lengths, at least 2 samples and finite values.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the channel and sample.
    pub fn validate(&self) -> Result<(), Error> {
        mrdamp_core::ensure_positive("dt", self.dt, "s")?;
        let n = self.x.len();
        if self.v.len() != n || self.force.len() != n {
            return Err(Error::invalid(
                "record lengths",
                format!("x {n}, v {}, force {}", self.v.len(), self.force.len()),
                "must be equal (samples)",
            ));
        }
        if n < 2 {
            return Err(Error::invalid("record.len", n, "must be >= 2 (samples)"));
        }
        for (name, s) in [("x", &self.x), ("v", &self.v), ("force", &self.force)] {
            if let Some(i) = s.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(format!("{name}[{i}]"), s[i], "must be finite"));
            }
        }
        Ok(())
    }

    /// The network channels `(exogenous 0, x, output)` for `direction`: `(v, x, F)` for a
    /// direct network, `(F, x, v)` for an inverse one.
    pub fn channels(&self, direction: Direction) -> (&[f64], &[f64], &[f64]) {
        match direction {
            Direction::Direct => (&self.v, &self.x, &self.force),
            Direction::Inverse => (&self.force, &self.x, &self.v),
        }
    }

    /// Samples `[from, to)` as a new record.
    ///
    /// # Errors
    /// When the range is empty or out of bounds.
    pub fn slice(&self, from: usize, to: usize) -> Result<Self, Error> {
        if from >= to || to > self.len() {
            return Err(Error::invalid(
                "range",
                format!("{from}..{to}"),
                format!("must lie in 0..{}", self.len()),
            ));
        }
        Ok(Self {
            dt: self.dt,
            x: self.x[from..to].to_vec(),
            v: self.v[from..to].to_vec(),
            force: self.force[from..to].to_vec(),
        })
    }

    /// Linear-interpolation resampling of a record sampled at times `t` (s, increasing)
    /// onto a uniform grid of interval `dt` (s) from `t[0]`.
    ///
    /// # Errors
    /// When lengths differ, `t` is not strictly increasing, or `dt` is not positive.
    pub fn resample(t: &[f64], x: &[f64], v: &[f64], force: &[f64], dt: f64) -> Result<Self, Error> {
        mrdamp_core::ensure_positive("dt", dt, "s")?;
        let n = t.len();
        if x.len() != n || v.len() != n || force.len() != n || n < 2 {
            return Err(Error::invalid("record lengths", n, "channels must have equal length >= 2"));
        }
        if let Some(i) =
            t.windows(2).position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(Error::invalid(format!("t[{}]", i + 1), t[i + 1], "must be strictly increasing (s)"));
        }
        // 1e-9 of a step absorbs round-off in t (e.g. t_k = k·dt read back from text).
        let m = ((t[n - 1] - t[0]) / dt + 1e-9).floor() as usize + 1;
        let mut out =
            Self { dt, x: Vec::with_capacity(m), v: Vec::with_capacity(m), force: Vec::with_capacity(m) };
        let mut j = 0;
        for k in 0..m {
            let tk = t[0] + k as f64 * dt;
            while j + 2 < n && t[j + 1] <= tk {
                j += 1;
            }
            let a = ((tk - t[j]) / (t[j + 1] - t[j])).clamp(0.0, 1.0);
            out.x.push(x[j] + a * (x[j + 1] - x[j]));
            out.v.push(v[j] + a * (v[j + 1] - v[j]));
            out.force.push(force[j] + a * (force[j + 1] - force[j]));
        }
        Ok(out)
    }
}
