//! Sensor defects in a measured record, detected and reported rather than hidden.
//!
//! Real damper records have defects: a load cell or displacement transducer that runs out of
//! range holds its extreme value (saturation), a transducer that was not zeroed adds an
//! offset, and a logger that drops samples leaves a hole in the time stamps (a gap) that a
//! resampling reader interpolates over. [`assess`] finds saturation and offsets,
//! [`find_gaps`] the gaps ([`DataQuality::with_gaps`] adds them); [`DataQuality::scored`] is
//! the mask that fitting and error figures use to leave saturated samples out (unless the
//! user keeps them) and the interpolated samples inside gaps (always: they were not measured).

use serde::{Deserialize, Serialize};

use crate::DamperRecord;

/// What counts as a defect.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct QualityConfig {
    /// A channel is saturated over a run of at least this many consecutive samples that all
    /// hold exactly the channel's largest (or smallest) value. A clipped sensor repeats its
    /// limit bit for bit; a natural turning point of a finely quantised signal repeats its
    /// peak for a few samples only, which is what the floor guards against (a very slow,
    /// coarsely quantised stroke can still reach it: keep saturated samples then).
    pub min_run: usize,
    /// A channel's mean is reported as an offset when it exceeds this fraction of the
    /// channel's RMS about its mean (a damper test's displacement and force swing about zero).
    pub offset_fraction: f64,
}

impl Default for QualityConfig {
    fn default() -> Self {
        Self { min_run: 8, offset_fraction: 0.5 }
    }
}

/// A run of samples in which a channel held its extreme value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SaturatedInterval {
    /// `force` or `x`.
    pub channel: String,
    /// Time of the run's first sample (s).
    pub start: f64,
    /// Time of the run's last sample (s).
    pub end: f64,
    /// Samples in the run.
    pub samples: usize,
    /// The value held (N for force, m for displacement).
    pub value: f64,
}

/// A channel whose mean is far from zero against its swing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Offset {
    /// `force` or `x`.
    pub channel: String,
    /// The channel's mean (N or m).
    pub mean: f64,
    /// The channel's RMS about its mean (N or m).
    pub rms_about_mean: f64,
}

/// A spacing of the time stamps counts as a gap when it exceeds this multiple of the
/// record's median spacing. A logger's jitter stays well within 2× (the median is immune to a
/// few long spacings); a dropped block of samples is a spacing of many periods. 5× marks a
/// hole of at least 4 missing samples and leaves jitter alone.
pub const GAP_FACTOR: f64 = 5.0;

/// A hole in a record's time stamps, over which a resampling reader interpolated.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TimeGap {
    /// The time stamp before the hole (s).
    pub start: f64,
    /// The time stamp after the hole (s).
    pub end: f64,
    /// `end − start` (s).
    pub duration: f64,
    /// Samples of the resampled record strictly inside the hole (interpolated, not measured).
    pub samples: usize,
    /// Index of the first of them in the resampled record (not serialised).
    #[serde(skip)]
    pub first: usize,
}

/// The gaps of the time stamps `t` (s, strictly increasing): every spacing larger than
/// [`GAP_FACTOR`] × the median spacing, with the samples of the grid `t[0] + k·dt`,
/// `k < len`, that fall strictly inside it (a grid point within 10⁻⁹·dt of a time stamp
/// counts as measured).
pub fn find_gaps(t: &[f64], dt: f64, len: usize) -> Vec<TimeGap> {
    if t.len() < 3 || dt.is_nan() || dt <= 0.0 {
        return Vec::new(); // one spacing is its own median
    }
    let mut spacings: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let median = {
        let mid = spacings.len() / 2;
        *spacings.select_nth_unstable_by(mid, f64::total_cmp).1
    };
    spacings.clear();
    let t0 = t[0];
    t.windows(2)
        .filter(|w| w[1] - w[0] > GAP_FACTOR * median)
        .map(|w| {
            let first = ((w[0] - t0) / dt + 1e-9).floor() as usize + 1;
            let end = (((w[1] - t0) / dt - 1e-9).ceil().max(0.0) as usize).min(len);
            TimeGap {
                start: w[0],
                end: w[1],
                duration: w[1] - w[0],
                samples: end.saturating_sub(first),
                first: first.min(len),
            }
        })
        .collect()
}

/// The defects found in a record: the `data_quality` object of the JSON outputs.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DataQuality {
    /// Samples in at least one saturated run (force or displacement).
    pub saturated_samples: usize,
    /// The saturated runs, in time order per channel.
    pub saturated: Vec<SaturatedInterval>,
    /// Channels with a large mean.
    pub offsets: Vec<Offset>,
    /// Samples in the record.
    pub samples: usize,
    /// Whether the saturated samples were left out of fitting and error figures.
    pub saturated_excluded: bool,
    /// Samples interpolated inside gaps of the time stamps (left out of fitting and error
    /// figures whether or not saturated samples are kept).
    #[serde(default)]
    pub gap_samples: usize,
    /// The gaps of the time stamps, in time order (empty for a uniformly sampled record).
    #[serde(default)]
    pub gaps: Vec<TimeGap>,
    /// Sample `k` is saturated (not serialised).
    #[serde(skip)]
    pub saturated_mask: Vec<bool>,
    /// Sample `k` lies inside a gap (not serialised; empty when there are none).
    #[serde(skip)]
    pub gap_mask: Vec<bool>,
}

impl DataQuality {
    /// Which samples fitting and error figures score: all of them, or (when `exclude` and a
    /// channel saturated) all but the saturated ones. Records the choice in
    /// [`DataQuality::saturated_excluded`].
    ///
    /// Samples inside gaps ([`DataQuality::gap_samples`]) are never scored: they were
    /// interpolated, not measured, so keeping saturated samples does not keep them.
    pub fn scored(&mut self, exclude: bool) -> Vec<bool> {
        self.saturated_excluded = exclude && self.saturated_samples > 0;
        let mut scored = if self.saturated_excluded {
            self.saturated_mask.iter().map(|s| !s).collect()
        } else {
            vec![true; self.samples]
        };
        for (s, g) in scored.iter_mut().zip(&self.gap_mask) {
            *s &= !g;
        }
        scored
    }

    /// Adds the gaps of the time stamps (from [`find_gaps`], on the grid of this record).
    #[must_use]
    pub fn with_gaps(mut self, gaps: Vec<TimeGap>) -> Self {
        let mut mask = vec![false; self.samples];
        for g in &gaps {
            let end = (g.first + g.samples).min(self.samples);
            mask[g.first.min(end)..end].iter_mut().for_each(|m| *m = true);
        }
        self.gap_samples = mask.iter().filter(|&&m| m).count();
        self.gap_mask = if self.gap_samples > 0 { mask } else { Vec::new() };
        self.gaps = gaps;
        self
    }

    /// One line per defect, for stderr (empty when the record is clean).
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        for s in &self.saturated {
            out.push(format!(
                "warning: `{}` holds its extreme {:.6} for {} samples ({:.4}–{:.4} s): saturated sensor?",
                s.channel, s.value, s.samples, s.start, s.end
            ));
        }
        if self.saturated_samples > 0 {
            out.push(format!(
                "warning: {} of {} samples are saturated; {}",
                self.saturated_samples,
                self.samples,
                if self.saturated_excluded {
                    "they are left out of fitting and error figures (--keep-saturated keeps them)"
                } else {
                    "they are kept (--keep-saturated)"
                }
            ));
        }
        for g in &self.gaps {
            out.push(format!(
                "warning: the time stamps jump from {:.4} s to {:.4} s ({:.4} s, over {GAP_FACTOR}× the median \
                 spacing): a gap, interpolated over by {} samples",
                g.start, g.end, g.duration, g.samples
            ));
        }
        if !self.gaps.is_empty() {
            out.push(format!(
                "warning: {} of {} samples lie in gaps of the time stamps; they are left out of fitting and \
                 error figures (--keep-saturated does not keep them: they were not measured)",
                self.gap_samples, self.samples
            ));
        }
        for o in &self.offsets {
            out.push(format!(
                "warning: `{}` has mean {:.6} against an RMS of {:.6} about it: an offset?",
                o.channel, o.mean, o.rms_about_mean
            ));
        }
        out
    }
}

/// The defects of `record` under `cfg`.
pub fn assess(record: &DamperRecord, cfg: &QualityConfig) -> DataQuality {
    let n = record.force.len();
    let mut q = DataQuality { samples: n, saturated_mask: vec![false; n], ..DataQuality::default() };
    for (channel, values) in [("force", &record.force), ("x", &record.x)] {
        for (start, len) in extreme_runs(values, cfg.min_run.max(2)) {
            q.saturated_mask[start..start + len].iter_mut().for_each(|m| *m = true);
            q.saturated.push(SaturatedInterval {
                channel: channel.into(),
                start: record.t0 + start as f64 * record.dt,
                end: record.t0 + (start + len - 1) as f64 * record.dt,
                samples: len,
                value: values[start],
            });
        }
        if let Some(o) = offset(channel, values, cfg.offset_fraction) {
            q.offsets.push(o);
        }
    }
    q.saturated_samples = q.saturated_mask.iter().filter(|&&s| s).count();
    q
}

/// `(start, length)` of every run of at least `min_run` samples equal to the largest or
/// the smallest value of `values`.
fn extreme_runs(values: &[f64], min_run: usize) -> Vec<(usize, usize)> {
    let (lo, hi) =
        values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    if lo >= hi || lo.is_nan() || hi.is_nan() {
        return Vec::new(); // constant (or empty): nothing to saturate against
    }
    let mut runs = Vec::new();
    let mut k = 0;
    while k < values.len() {
        let v = values[k];
        if v == lo || v == hi {
            let len = values[k..].iter().take_while(|&&w| w == v).count();
            if len >= min_run {
                runs.push((k, len));
            }
            k += len;
        } else {
            k += 1;
        }
    }
    runs
}

fn offset(channel: &str, values: &[f64], fraction: f64) -> Option<Offset> {
    let n = values.len() as f64;
    if values.is_empty() {
        return None;
    }
    let mean = values.iter().sum::<f64>() / n;
    let rms = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
    (mean.abs() > fraction * rms).then(|| Offset { channel: channel.into(), mean, rms_about_mean: rms })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn sine_record(n: usize) -> DamperRecord {
        let dt = 1e-3;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let x: Vec<f64> = t.iter().map(|t| 0.01 * (2.0 * std::f64::consts::PI * 2.0 * t).sin()).collect();
        let xdot: Vec<f64> = t
            .iter()
            .map(|t| 0.04 * std::f64::consts::PI * (2.0 * std::f64::consts::PI * 2.0 * t).cos())
            .collect();
        let force = xdot.iter().map(|v| 1000.0 * v).collect();
        DamperRecord { dt, t0: 0.0, x, xdot, voltage: vec![0.0; n], force, ..DamperRecord::default() }
    }

    #[test]
    fn a_clean_sine_has_no_defects() {
        let q = assess(&sine_record(2000), &QualityConfig::default());
        assert_eq!(q.saturated_samples, 0);
        assert!(q.saturated.is_empty() && q.offsets.is_empty(), "{q:?}");
        assert!(q.warnings().is_empty());
    }

    #[test]
    fn clipped_force_is_found_with_its_interval_and_excluded() {
        let mut r = sine_record(2000);
        let limit = 100.0;
        r.force.iter_mut().for_each(|f| *f = f.min(limit));
        let mut q = assess(&r, &QualityConfig::default());
        let clipped = r.force.iter().filter(|&&f| f == limit).count();
        assert!(clipped > 100);
        assert_eq!(q.saturated_samples, clipped);
        assert!(q.saturated.iter().all(|s| s.channel == "force" && s.value == limit));
        let first = q.saturated.iter().find(|s| s.start > 0.0).unwrap();
        assert_eq!(r.force[(first.start / r.dt).round() as usize], limit);
        assert!(r.force[(first.start / r.dt).round() as usize - 1] < limit);
        let scored = q.scored(true);
        assert!(q.saturated_excluded);
        assert_eq!(scored.iter().filter(|s| !**s).count(), clipped);
        assert!(q.scored(false).iter().all(|s| *s));
        assert!(!q.saturated_excluded);
    }

    #[test]
    fn short_repeats_at_a_peak_are_not_saturation() {
        let mut r = sine_record(2000);
        let peak = r.x.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let k = r.x.iter().position(|&x| x == peak).unwrap();
        r.x[k + 1] = peak; // two equal samples at the turning point
        assert_eq!(assess(&r, &QualityConfig::default()).saturated_samples, 0);
    }

    #[test]
    fn a_displacement_offset_is_reported() {
        let mut r = sine_record(2000);
        r.x.iter_mut().for_each(|x| *x += 0.02);
        let q = assess(&r, &QualityConfig::default());
        assert_eq!(q.offsets.len(), 1);
        assert_eq!(q.offsets[0].channel, "x");
        assert!((q.offsets[0].mean - 0.02).abs() < 1e-4);
    }

    #[test]
    fn a_hole_in_the_time_stamps_is_a_gap_with_its_interpolated_samples() {
        // 1 ms stamps with jitter of ±0.3 ms, then 20 ms missing after t = 0.1 s.
        let mut t: Vec<f64> =
            (0..=100).map(|k| k as f64 * 1e-3 + if k % 2 == 1 { 3e-4 } else { 0.0 }).collect();
        t.extend((0..100).map(|k| 0.120 + k as f64 * 1e-3));
        let len = ((t[t.len() - 1] - t[0]) / 1e-3 + 1e-9).floor() as usize + 1;
        let gaps = find_gaps(&t, 1e-3, len);
        assert_eq!(gaps.len(), 1, "{gaps:?}");
        let g = &gaps[0];
        assert_eq!((g.start, g.end), (0.1, 0.12));
        assert!((g.duration - 0.02).abs() < 1e-12);
        // Grid points 0.101 … 0.119 s lie strictly inside.
        assert_eq!((g.first, g.samples), (101, 19));
        let mut q = assess(&sine_record(len), &QualityConfig::default()).with_gaps(gaps);
        assert_eq!(q.gap_samples, 19);
        let scored = q.scored(false);
        assert!(!scored[101] && !scored[119] && scored[100] && scored[120]);
        assert_eq!(scored.iter().filter(|s| !**s).count(), 19);
        assert!(q.warnings().iter().any(|w| w.contains("0.1000 s to 0.1200 s")), "{:?}", q.warnings());
        // Jitter alone is no gap.
        assert!(find_gaps(&t[..100], 1e-3, 100).is_empty());
    }
}
