//! A damper test record: displacement, velocity, voltage and force at a fixed interval.

use mrdamp_core::{Error, ensure_positive};
use serde::{Deserialize, Serialize};

/// Samples of one damper test at the fixed interval `dt`, starting at `t0`.
///
/// All vectors have the same length (at least 3 samples).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Record {
    /// Sample interval (s).
    pub dt: f64,
    /// Time of the first sample (s).
    pub t0: f64,
    /// Relative displacement `x` (m), positive in extension.
    pub x: Vec<f64>,
    /// Relative velocity `ẋ` (m/s).
    pub xdot: Vec<f64>,
    /// Command voltage `v` (V), held over each interval.
    pub voltage: Vec<f64>,
    /// Measured force (N), positive when it resists extension.
    pub force: Vec<f64>,
    /// How the displacement moves between samples when the model is replayed.
    #[serde(default)]
    pub motion: Motion,
}

/// The displacement between two samples, as the replay reconstructs it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Motion {
    /// Cubic Hermite through `(x_k, ẋ_k)` and `(x_{k+1}, ẋ_{k+1})`: smooth motion, as a
    /// real actuator (or the rig with its actuator lag) produces.
    #[default]
    Hermite,
    /// Linear ramps at `(x_{k+1} − x_k)/dt` (first-order hold), as the virtual rig's head
    /// moves with its actuator lag off ([`Record::from_ramps`]).
    Linear,
}

/// Where a record's velocity comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum VelocitySource {
    /// The record's own velocity column.
    Recorded,
    /// Central differences of the displacement, `(x[k+1] − x[k−1]) / (2·dt)` (one-sided at
    /// the ends): second-order accurate, and it amplifies displacement noise by ≈ 0.71/dt.
    Differentiated,
}

/// Central differences of `x` at interval `dt` (one-sided first differences at the ends).
pub fn differentiate(x: &[f64], dt: f64) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|k| match k {
            _ if n < 2 => 0.0,
            0 => (x[1] - x[0]) / dt,
            k if k == n - 1 => (x[k] - x[k - 1]) / dt,
            k => (x[k + 1] - x[k - 1]) / (2.0 * dt),
        })
        .collect()
}

impl Record {
    /// A validated record; without `xdot` the velocity is [`differentiate`]d from `x`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `dt` is not finite and > 0, the lengths differ, there
    /// are fewer than 3 samples, or a sample is not finite (the message names column and row).
    pub fn new(
        dt: f64,
        t0: f64,
        x: Vec<f64>,
        xdot: Option<Vec<f64>>,
        voltage: Vec<f64>,
        force: Vec<f64>,
    ) -> Result<Self, Error> {
        ensure_positive("dt", dt, "s")?;
        let xdot = xdot.unwrap_or_else(|| differentiate(&x, dt));
        let r = Self { dt, t0, x, xdot, voltage, force, motion: Motion::Hermite };
        r.validate()?;
        Ok(r)
    }

    /// A record whose displacement ramps linearly between samples ([`Motion::Linear`]), with
    /// the velocity of sample `k` the slope of the ramp that ended there (0 at the first
    /// sample, which is at rest): the virtual rig's head motion without actuator lag.
    ///
    /// # Errors
    /// As [`Record::new`].
    pub fn from_ramps(
        dt: f64,
        t0: f64,
        x: Vec<f64>,
        voltage: Vec<f64>,
        force: Vec<f64>,
    ) -> Result<Self, Error> {
        ensure_positive("dt", dt, "s")?;
        let xdot = (0..x.len()).map(|k| if k == 0 { 0.0 } else { (x[k] - x[k - 1]) / dt }).collect();
        let mut r = Self::new(dt, t0, x, Some(xdot), voltage, force)?;
        r.motion = Motion::Linear;
        Ok(r)
    }

    /// Checks lengths (equal, ≥ 3) and that every sample is finite.
    pub fn validate(&self) -> Result<(), Error> {
        ensure_positive("dt", self.dt, "s")?;
        let n = self.x.len();
        if n < 3 {
            return Err(Error::invalid("samples", n, "must be >= 3"));
        }
        for (name, col) in [("xdot", &self.xdot), ("voltage", &self.voltage), ("force", &self.force)] {
            if col.len() != n {
                return Err(Error::invalid(
                    format!("{name}.len"),
                    col.len(),
                    format!("must equal x.len = {n}"),
                ));
            }
        }
        for (name, col) in
            [("x", &self.x), ("xdot", &self.xdot), ("voltage", &self.voltage), ("force", &self.force)]
        {
            if let Some(k) = col.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(format!("{name}[{k}]"), col[k], "must be finite"));
            }
        }
        Ok(())
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// `true` when the record holds no sample (never, for a validated record).
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Duration `(len − 1)·dt` (s).
    pub fn duration(&self) -> f64 {
        (self.len().saturating_sub(1)) as f64 * self.dt
    }

    /// The time of sample `k` (s).
    pub fn time(&self, k: usize) -> f64 {
        self.t0 + k as f64 * self.dt
    }

    /// Samples `range` as a record of their own.
    pub fn slice(&self, range: std::ops::Range<usize>) -> Self {
        let r = range.start.min(self.len())..range.end.min(self.len());
        Self {
            dt: self.dt,
            t0: self.time(r.start),
            x: self.x[r.clone()].to_vec(),
            xdot: self.xdot[r.clone()].to_vec(),
            voltage: self.voltage[r.clone()].to_vec(),
            force: self.force[r].to_vec(),
            motion: self.motion,
        }
    }

    /// The index where the hold-out part begins when the last `holdout` fraction of the
    /// samples is held out.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] (`holdout`) unless `0 ≤ holdout < 1` and both parts keep
    /// at least 3 samples (the hold-out part may be empty when `holdout = 0`).
    pub fn split_index(&self, holdout: f64) -> Result<usize, Error> {
        if !(holdout.is_finite() && (0.0..1.0).contains(&holdout)) {
            return Err(Error::invalid("holdout", holdout, "must be within [0, 1) (fraction)"));
        }
        let n = self.len();
        let k = ((1.0 - holdout) * n as f64).round() as usize;
        if k < 3 || (k < n && n - k < 3) {
            return Err(Error::invalid(
                "holdout",
                holdout,
                format!("leaves {k} fit and {} hold-out samples of {n}; each part needs >= 3", n - k),
            ));
        }
        Ok(k.min(n))
    }

    /// Every `factor`-th sample after a centred `factor`-point moving mean (zero phase), at
    /// `factor·dt`. For `factor = 3` the mean attenuates a component at frequency `f` by
    /// `sin(3πf·dt)/(3·sin(πf·dt))` (< 0.5 % at 50 Hz when `dt = 1/3005 s`).
    pub fn decimate(&self, factor: usize) -> Self {
        if factor <= 1 {
            return self.clone();
        }
        let n = self.len();
        let half = factor / 2;
        let avg = |col: &[f64], k: usize| {
            let lo = k.saturating_sub(half);
            let hi = (lo + factor).min(n);
            col[lo..hi].iter().sum::<f64>() / (hi - lo) as f64
        };
        let idx: Vec<usize> = (0..n).step_by(factor).collect();
        let pick = |col: &[f64]| idx.iter().map(|&k| avg(col, k)).collect::<Vec<_>>();
        Self {
            dt: self.dt * factor as f64,
            t0: self.t0,
            x: pick(&self.x),
            xdot: pick(&self.xdot),
            voltage: pick(&self.voltage),
            force: pick(&self.force),
            motion: self.motion,
        }
    }

    /// Characteristic magnitudes `(x_s (m), v_s (m/s), f_s (N), u_s (V))`: the largest
    /// absolute deviation of `x` from its mean, the largest `|ẋ|`, `|F|` and voltage,
    /// each floored at a tiny positive value so that ratios stay finite.
    pub fn scales(&self) -> (f64, f64, f64, f64) {
        let m = self.x.iter().sum::<f64>() / self.len().max(1) as f64;
        let xs = self.x.iter().fold(0.0f64, |a, v| a.max((v - m).abs())).max(1e-9);
        let vs = self.xdot.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1e-9);
        let fs = self.force.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1e-9);
        let us = self.voltage.iter().fold(0.0f64, |a, v| a.max(*v)).max(1e-9);
        (xs, vs, fs, us)
    }

    /// `max(voltage) − min(voltage)` (V).
    pub fn voltage_span(&self) -> f64 {
        let (lo, hi) =
            self.voltage.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
        hi - lo
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn differentiation_is_exact_for_quadratics_inside() {
        let dt = 0.01;
        let x: Vec<f64> = (0..10).map(|k| (k as f64 * dt).powi(2)).collect();
        let v = differentiate(&x, dt);
        for (k, vk) in v.iter().enumerate().take(9).skip(1) {
            assert!((vk - 2.0 * k as f64 * dt).abs() < 1e-12);
        }
    }

    #[test]
    fn validation_and_split() {
        assert!(Record::new(0.0, 0.0, vec![0.0; 4], None, vec![0.0; 4], vec![0.0; 4]).is_err());
        let e = Record::new(1e-3, 0.0, vec![0.0; 4], None, vec![0.0; 3], vec![0.0; 4]).unwrap_err();
        assert!(e.to_string().starts_with("voltage.len = 3"), "{e}");
        let e =
            Record::new(1e-3, 0.0, vec![0.0, f64::NAN, 0.0], None, vec![0.0; 3], vec![0.0; 3]).unwrap_err();
        assert!(e.to_string().starts_with("x[1] = NaN"), "{e}");
        let r = Record::new(1e-3, 0.0, vec![0.0; 100], None, vec![0.0; 100], vec![1.0; 100]).unwrap();
        assert_eq!(r.split_index(0.25).unwrap(), 75);
        assert_eq!(r.split_index(0.0).unwrap(), 100);
        assert!(r.split_index(1.0).is_err() && r.split_index(0.99).is_err() && r.split_index(-0.1).is_err());
        let d = r.decimate(3);
        assert_eq!(d.len(), 34);
        assert!((d.dt - 3e-3).abs() < 1e-15);
    }
}
