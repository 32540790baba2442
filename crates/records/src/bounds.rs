//! The bounds every record reader holds a file to, beside the CSV policy of [`crate::table`]:
//! no number in a file sizes the memory or the work of what reads it, and a damper record
//! has enough samples, and enough variation, to be fitted and scored.
//!
//! - A uniform time base's sample interval (the first spacing of `t`, or `1/rate` where the
//!   file gives its rate) lies within [`PhysicalRange::SAMPLE_INTERVAL`], checked at the row
//!   that sets it: whatever reads the record sizes its work by `1/dt` (a spectrum's
//!   frequencies, a 1 s window).
//! - A record resampled onto a grid of interval `dt` ([`crate::parse_csv_resampled`]) holds
//!   at most [`MAX_RESAMPLED_PER_ROW`] samples per data row of the file and
//!   [`MAX_RESAMPLED_SAMPLES`] in all ([`resampled_len`]), checked before the grid is
//!   allocated: the grid's size is the span of the time stamps over `dt`, and one time stamp
//!   far beyond the others would otherwise set it.
//! - A damper record holds at least [`MIN_RECORD_SAMPLES`] samples, as read and as
//!   resampled, and its displacement, its velocity column (when it has one) and its force
//!   each vary: a record without motion or without force has nothing to fit or score.
//!
//! Column files of signals ([`crate::parse_columns`]) keep their own minimum of 2 rows (a
//! plot of a few samples is still a plot) and may hold a constant column (a held voltage).

use mrdamp_core::{PhysicalRange, short_number};

/// The fewest samples of a damper record, as read and as resampled: 0.1 s at 1 kHz. Fewer
/// leave nothing to split into a fitted part and a hold-out part, or to score.
pub const MIN_RECORD_SAMPLES: usize = 100;

/// The most samples a resampled record may hold per data row of its file: upsampling a
/// 100 Hz logger onto 1 ms is 10 per row, which leaves room for gaps in the time stamps
/// (interpolated over) ten times as long as the record's rows span.
pub const MAX_RESAMPLED_PER_ROW: usize = 100;

/// The most samples a resampled record may hold: 10⁷, 2.8 h at 1 ms, whose channels take
/// ≈ 0.5 GB.
pub const MAX_RESAMPLED_SAMPLES: usize = 10_000_000;

/// The samples of the grid `t0 + k·dt` (`k ≥ 0`) up to `t_last` (10⁻⁹ of a step absorbs
/// round-off in `t`, e.g. `t_k = k·dt` read back from text) of a record of `rows` time
/// stamps from `t0` to `t_last`.
///
/// # Errors
/// The message, for the caller to place (file, line), when the grid would hold more than
/// [`MAX_RESAMPLED_PER_ROW`]` · rows` or [`MAX_RESAMPLED_SAMPLES`] samples (or `dt` is not
/// positive): it is computed before anything is allocated.
pub fn resampled_len(t0: f64, t_last: f64, dt: f64, rows: usize) -> Result<usize, String> {
    let m = ((t_last - t0) / dt + 1e-9).floor() + 1.0;
    let bound = rows.saturating_mul(MAX_RESAMPLED_PER_ROW).min(MAX_RESAMPLED_SAMPLES);
    if dt > 0.0 && m.is_finite() && m <= bound as f64 {
        // Within `bound`, a usize: the cast is exact.
        return Ok(m as usize);
    }
    Err(format!(
        "resampled at {} s from t = {} s to t = {} s the record would hold {} samples, beyond the {bound} \
         allowed (at most {MAX_RESAMPLED_PER_ROW} per data row, of {rows} rows here, and \
         {MAX_RESAMPLED_SAMPLES} in all)",
        short_number(dt),
        short_number(t0),
        short_number(t_last),
        short_number(m)
    ))
}

/// `Ok` when `dt` (s) is a sample interval within [`PhysicalRange::SAMPLE_INTERVAL`].
///
/// # Errors
/// The message, for the caller to place (file, line, column).
pub fn check_sample_interval(dt: f64) -> Result<(), String> {
    PhysicalRange::SAMPLE_INTERVAL.check(dt).map_err(|m| format!("the sample interval: {m}"))
}

/// The message for a record of `rows` rows too short to fit or score.
pub(crate) fn too_short(rows: usize) -> String {
    format!(
        "{rows} data rows, expected at least {MIN_RECORD_SAMPLES}: a shorter record is too short to fit or \
         score"
    )
}

/// A channel of a damper record that must vary: its name in messages and its SI unit.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Varying {
    /// `displacement`, `velocity` or `force`.
    pub channel: &'static str,
    /// `m`, `m/s` or `N`.
    pub unit: &'static str,
}

impl Varying {
    /// The message for this channel, in column `j` named `name`, holding `value` on every
    /// one of `rows` rows.
    pub(crate) fn constant(self, j: usize, name: &str, value: f64, rows: usize) -> String {
        let Self { channel, unit } = self;
        format!(
            "column {} (`{}`): the {channel} is {} {unit} on all {rows} rows: a record whose {channel} does \
             not vary has nothing to fit or score",
            j + 1,
            mrdamp_core::shown(name),
            short_number(value)
        )
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn the_resampled_grid_is_bounded_before_it_is_allocated() {
        assert_eq!(resampled_len(0.0, 1.999, 1e-3, 2000), Ok(2000));
        assert_eq!(resampled_len(0.5, 0.5 + 99.0 * 0.01, 1e-3, 100), Ok(991));
        let e = resampled_len(0.0, 1e7, 1e-3, 2001).unwrap_err();
        assert!(e.contains("1e10 samples, beyond the 200100 allowed"), "{e}");
        assert!(e.contains("at most 100 per data row, of 2001 rows here, and 10000000 in all"), "{e}");
        assert!(resampled_len(0.0, 1e9, 1e-3, 10_000_000).unwrap_err().contains("beyond the 10000000"));
        assert!(resampled_len(0.0, 1.0, 1e-320, 2).is_err());
        assert!(resampled_len(0.0, 1.0, 0.0, 2).is_err());
        assert!(resampled_len(0.0, 1.0, f64::NAN, 2).is_err());
    }

    #[test]
    fn sample_intervals_and_messages() {
        assert!(check_sample_interval(1e-3).is_ok() && check_sample_interval(1e-7).is_ok());
        let e = check_sample_interval(1e-320).unwrap_err();
        assert!(e.starts_with("the sample interval: 1e-320 s is outside the physical range"), "{e}");
        assert!(check_sample_interval(1e5).is_err());
        assert!(too_short(2).starts_with("2 data rows, expected at least 100"));
        let v = Varying { channel: "force", unit: "N" };
        assert!(v.constant(3, "F", 5.0, 7).starts_with("column 4 (`F`): the force is 5 N on all 7 rows"));
    }
}
