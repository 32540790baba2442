//! Slicing, splitting, decimating, resampling and the characteristic scales of a record.

use std::ops::Range;

use mrdamp_core::Error;

use crate::record::DamperRecord;

impl DamperRecord {
    /// Applies `f` to every channel (the temperature when present), keeping the time base.
    fn map_channels(&self, dt: f64, t0: f64, f: impl Fn(&[f64]) -> Vec<f64>) -> Self {
        Self {
            dt,
            t0,
            x: f(&self.x),
            xdot: f(&self.xdot),
            voltage: f(&self.voltage),
            force: f(&self.force),
            temperature: self.temperature.as_deref().map(&f),
            motion: self.motion,
        }
    }

    /// Samples `range` (clamped to the record) as a record of their own.
    pub fn slice(&self, range: Range<usize>) -> Self {
        let end = range.end.min(self.len());
        let r = range.start.min(end)..end;
        self.map_channels(self.dt, self.time(r.start), |c| c[r.clone()].to_vec())
    }

    /// The first `at` samples and the rest (`at` clamped to the record).
    pub fn split_at(&self, at: usize) -> (Self, Self) {
        (self.slice(0..at), self.slice(at..self.len()))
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
        self.map_channels(self.dt * factor as f64, self.t0, |c| idx.iter().map(|&k| avg(c, k)).collect())
    }

    /// Every `step`-th sample as it is (no filtering), at `step·dt`; `step ≤ 1` keeps all.
    pub fn subsample(&self, step: usize) -> Self {
        let step = step.max(1);
        self.map_channels(self.dt * step as f64, self.t0, |c| c.iter().copied().step_by(step).collect())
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

    /// Linear-interpolation resampling of channels sampled at times `t` (s, strictly
    /// increasing) onto the uniform grid `t[0] + k·dt` up to `t[last]`. The channels are
    /// `x`, `xdot`, `voltage`, `force` and the optional temperature, as in the record.
    ///
    /// # Errors
    /// When `dt` is not positive, `t` is not strictly increasing, a length differs from
    /// `t`'s (at least 2 samples), or the grid would be beyond the bounds of
    /// [`crate::resampled_len`] (checked before it is allocated).
    pub fn resample(t: &[f64], channels: &Self, dt: f64) -> Result<Self, Error> {
        mrdamp_core::ensure_positive("dt", dt, "s")?;
        let n = t.len();
        if n < 2 || channels.len() != n {
            return Err(Error::invalid(
                "record lengths",
                format!("t {n}, channels {}", channels.len()),
                "must be equal and >= 2 (samples)",
            ));
        }
        if let Some(i) =
            t.windows(2).position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(Error::invalid(format!("t[{}]", i + 1), t[i + 1], "must be strictly increasing (s)"));
        }
        let m = crate::bounds::resampled_len(t[0], t[n - 1], dt, n)
            .map_err(|m| Error::invalid("dt", dt, format!("must not resample the record so finely: {m}")))?;
        // For every grid point, the interval `j` of `t` it falls in and the fraction `a`.
        let mut at = Vec::with_capacity(m);
        let mut j = 0;
        for k in 0..m {
            let tk = t[0] + k as f64 * dt;
            while j + 2 < n && t[j + 1] <= tk {
                j += 1;
            }
            at.push((j, ((tk - t[j]) / (t[j + 1] - t[j])).clamp(0.0, 1.0)));
        }
        let out = channels
            .map_channels(dt, t[0], |c| at.iter().map(|&(j, a)| c[j] + a * (c[j + 1] - c[j])).collect());
        out.validate()?;
        Ok(out)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn ramp(n: usize) -> DamperRecord {
        let x: Vec<f64> = (0..n).map(|k| k as f64).collect();
        DamperRecord::new(1e-3, 0.5, x.clone(), None, vec![1.0; n], x).unwrap()
    }

    #[test]
    fn split_decimate_and_subsample() {
        let r = ramp(100);
        assert_eq!(r.split_index(0.25).unwrap(), 75);
        assert_eq!(r.split_index(0.0).unwrap(), 100);
        assert!(r.split_index(1.0).is_err() && r.split_index(0.99).is_err() && r.split_index(-0.1).is_err());
        let d = r.decimate(3);
        assert_eq!(d.len(), 34);
        assert!((d.dt - 3e-3).abs() < 1e-15);
        assert_eq!(d.x[1], 3.0, "the centred mean of 2, 3, 4");
        let s = r.subsample(3);
        assert_eq!((s.len(), s.x[1], s.t0), (34, 3.0, 0.5));
        let (a, b) = r.split_at(60);
        assert_eq!((a.len(), b.len(), b.x[0]), (60, 40, 60.0));
        assert!((b.t0 - 0.56).abs() < 1e-12);
        assert_eq!(r.slice(98..200).len(), 2);
        assert_eq!(r.voltage_span(), 0.0);
        let (xs, vs, fs, us) = r.scales();
        assert_eq!((xs, fs, us), (49.5, 99.0, 1.0));
        assert!((vs - 1000.0).abs() < 1e-9);
    }

    #[test]
    fn resampling_interpolates_onto_the_grid() {
        let t = [0.0, 0.0005, 0.001];
        let ch = DamperRecord { x: vec![1.0, 1.5, 2.0], ..ramp(3) };
        let r = DamperRecord::resample(&t, &ch, 1e-3).unwrap();
        assert_eq!((r.len(), r.x.clone(), r.t0), (2, vec![1.0, 2.0], 0.0));
        let r = DamperRecord::resample(&t, &ch, 2.5e-4).unwrap();
        assert_eq!(r.x, [1.0, 1.25, 1.5, 1.75, 2.0]);
        assert!(DamperRecord::resample(&[0.0, 0.0, 1.0], &ch, 1e-3).is_err());
        assert!(DamperRecord::resample(&t[..2], &ch, 1e-3).is_err());
        // A grid sized by a far time stamp is refused before it is allocated.
        let e = DamperRecord::resample(&[0.0, 0.0005, 1e7], &ch, 1e-3).unwrap_err().to_string();
        assert!(e.contains("1e10 samples, beyond the 300 allowed"), "{e}");
    }
}
