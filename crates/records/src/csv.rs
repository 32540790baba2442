//! Reading and writing records as CSV text.

use std::fmt::Write as _;
use std::path::Path;

use mrdamp_core::{Error, short_number, shown};

use crate::bounds::{self, MIN_RECORD_SAMPLES, Varying};
use crate::quality::{TimeGap, find_gaps};
use crate::record::{DamperRecord, differentiate};
use crate::table::{CsvText, Row};
use crate::units::{ColumnMap, ColumnSpec};
use mrdamp_core::PhysicalRange;

/// A channel of a record, as a CSV column written by [`to_csv`] (SI units).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    /// `t` (s).
    Time,
    /// `x` (m).
    Displacement,
    /// `xdot` (m/s).
    Velocity,
    /// `voltage` (V).
    Voltage,
    /// `force` (N).
    Force,
    /// `temperature` (°C).
    Temperature,
}

impl Channel {
    /// The SI header name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Time => "t",
            Self::Displacement => "x",
            Self::Velocity => "xdot",
            Self::Voltage => "voltage",
            Self::Force => "force",
            Self::Temperature => "temperature",
        }
    }

    /// The SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::Time => "s",
            Self::Displacement => "m",
            Self::Velocity => "m/s",
            Self::Voltage => "V",
            Self::Force => "N",
            Self::Temperature => "degC",
        }
    }
}

/// The record's `channels` as CSV text (header of SI names, then one row per sample), with
/// Rust's shortest round-trip number formatting: the bytes are a deterministic function of
/// the values, and [`parse_csv`] reads every value back bit for bit.
///
/// # Errors
/// [`Error::InvalidParameter`] when [`Channel::Temperature`] is asked of a record without a
/// temperature channel.
pub fn to_csv(record: &DamperRecord, channels: &[Channel]) -> Result<String, Error> {
    let temperature = record.temperature.as_deref();
    if channels.contains(&Channel::Temperature) && temperature.is_none() {
        return Err(Error::invalid("channels", "temperature", "the record has no temperature channel"));
    }
    let names: Vec<&str> = channels.iter().map(|c| c.name()).collect();
    let mut s = String::with_capacity(16 * channels.len() * (record.len() + 1));
    s.push_str(&names.join(","));
    s.push('\n');
    for k in 0..record.len() {
        for (i, c) in channels.iter().enumerate() {
            let v = match c {
                Channel::Time => record.time(k),
                Channel::Displacement => record.x[k],
                Channel::Velocity => record.xdot[k],
                Channel::Voltage => record.voltage[k],
                Channel::Force => record.force[k],
                Channel::Temperature => temperature.map_or(f64::NAN, |t| t[k]),
            };
            // Writing to a String cannot fail.
            let _ = if i == 0 { write!(s, "{v}") } else { write!(s, ",{v}") };
        }
        s.push('\n');
    }
    Ok(s)
}

/// The columns of a parsed file, before the time base is settled.
struct Table {
    t: Vec<f64>,
    channels: DamperRecord,
    has_velocity: bool,
    rate: Option<f64>,
}

/// Where the channels of a [`ColumnMap`] are in a file's header.
pub(crate) struct Layout {
    /// The time column.
    pub it: usize,
    /// The velocity column, when the map names one and the file has it.
    pub ixd: Option<usize>,
    /// The temperature column, likewise.
    pub itemp: Option<usize>,
    /// The rate column (read on the first row only), likewise.
    pub irate: Option<usize>,
    /// The columns read on every row — index, factor to SI, physical range — in the order
    /// t, x, (xdot), voltage, force, (temperature).
    pub columns: Vec<(usize, f64, Option<PhysicalRange>)>,
    /// The positions in `columns` of the channels that must vary (x, the velocity column,
    /// force; [`crate::bounds`]), with their names.
    pub varying: Vec<(usize, Varying)>,
}

/// The [`Layout`] of `map` in `csv`'s header.
///
/// # Errors
/// [`Error::Data`] at the header for a required column it lacks, or two columns of one
/// channel.
pub(crate) fn layout(csv: &CsvText<'_>, map: &ColumnMap) -> Result<Layout, Error> {
    let (it, ix, iv, iforce) = (
        csv.require(&map.time.names)?,
        csv.require(&map.displacement.names)?,
        csv.require(&map.voltage.names)?,
        csv.require(&map.force.names)?,
    );
    let optional = |s: &Option<ColumnSpec>| s.as_ref().map(|s| csv.column(&s.names)).transpose();
    let (ixd, itemp) = (optional(&map.velocity)?.flatten(), optional(&map.temperature)?.flatten());
    let irate = map.rate.as_ref().map(|r| csv.column(&[r])).transpose()?.flatten();
    let scale = |s: &Option<ColumnSpec>| s.as_ref().map_or(1.0, |s| s.scale);
    let vary = |channel, unit| Some(Varying { channel, unit });
    let present: Vec<_> = [
        (Some(it), map.time.scale, None, None),
        (Some(ix), map.displacement.scale, Some(PhysicalRange::DISPLACEMENT), vary("displacement", "m")),
        (ixd, scale(&map.velocity), Some(PhysicalRange::VELOCITY), vary("velocity", "m/s")),
        (Some(iv), map.voltage.scale, Some(PhysicalRange::VOLTAGE), None),
        (Some(iforce), map.force.scale, Some(PhysicalRange::FORCE), vary("force", "N")),
        (itemp, scale(&map.temperature), Some(PhysicalRange::TEMPERATURE), None),
    ]
    .into_iter()
    .filter_map(|(i, s, r, v)| i.map(|i| (i, s, r, v)))
    .collect();
    let varying = present.iter().enumerate().filter_map(|(k, c)| c.3.map(|v| (k, v))).collect();
    let columns = present.into_iter().map(|(i, s, r, _)| (i, s, r)).collect();
    Ok(Layout { it, ixd, itemp, irate, columns, varying })
}

/// The sample rate (Hz) of a file that gives it on its first data row, in column `j`: `None`
/// for a cell that is not a positive finite number (then the time column sets the interval).
///
/// # Errors
/// [`Error::Data`] naming the line and the column when `1/rate` is outside
/// [`PhysicalRange::SAMPLE_INTERVAL`].
pub(crate) fn file_rate(csv: &CsvText<'_>, row: &Row<'_>, j: usize) -> Result<Option<f64>, Error> {
    let rate = csv.text(row, j).parse::<f64>().ok().filter(|r| r.is_finite() && *r > 0.0);
    if let Some(r) = rate {
        bounds::check_sample_interval(1.0 / r).map_err(|m| {
            csv.at(
                row.line,
                format!(
                    "column {} (`{}`): a rate of {} Hz: {m}",
                    j + 1,
                    shown(csv.header[j]),
                    short_number(r)
                ),
            )
        })?;
    }
    Ok(rate)
}

/// The first channel of `varying` (positions in the layout's columns) that holds one value on
/// every one of `rows` rows: `first` and `varies` give, per position, the first row's value
/// and whether a later row differed.
pub(crate) fn constant_channel(
    csv: &CsvText<'_>,
    columns: &[(usize, f64, Option<PhysicalRange>)],
    varying: &[(usize, Varying)],
    first: impl Fn(usize) -> f64,
    varies: impl Fn(usize) -> bool,
    rows: usize,
) -> Result<(), Error> {
    match varying.iter().find(|(k, _)| !varies(*k)) {
        Some(&(k, v)) => {
            let j = columns[k].0;
            Err(csv.error(v.constant(j, csv.header[j], first(k), rows)))
        }
        None => Ok(()),
    }
}

/// How [`parse_table`] takes the time column.
#[derive(Clone, Copy)]
enum TimeBase {
    /// Uniformly spaced (unless the file gives its rate), the record's own.
    Uniform,
    /// Only increasing, to be resampled at this interval (s, positive).
    Resampled(f64),
}

/// Parses the header and rows, with the time column as `base` asks: uniformly spaced (unless
/// the map names a rate column present in the file), or increasing and resampled. The policy
/// is [`crate::table`]'s; each channel's values (in SI) must lie within its [`PhysicalRange`];
/// the bounds are [`crate::bounds`]' (for a resampled record, its grid's size is checked here,
/// before it is allocated).
fn parse_table(text: &str, source: &str, map: &ColumnMap, base: TimeBase) -> Result<Table, Error> {
    let mut csv = CsvText::new(text, source, &map.required_names().join(","))?;
    let Layout { it, ixd, itemp, irate, columns, varying } = layout(&csv, map)?;
    let uniform = matches!(base, TimeBase::Uniform);
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); columns.len()];
    let mut rate = None;
    let (mut last_line, mut longest) = (0, (0.0, 0));
    let time_column = format!("column {} (`{}`)", it + 1, shown(csv.header[it]));
    while let Some(row) = csv.next_row() {
        let row = row?;
        for (c, (j, s, range)) in cols.iter_mut().zip(&columns) {
            c.push(csv.scaled(&row, *j, *s, range.as_ref())?);
        }
        // The rate, on the first data row (no line read before it).
        if let (Some(j), 0) = (irate, last_line) {
            rate = file_rate(&csv, &row, j)?;
        }
        check_time(&cols[0], uniform && rate.is_none())
            .map_err(|m| csv.at(row.line, format!("{time_column}: {m}")))?;
        if let [.., a, b] = cols[0][..]
            && b - a > longest.0
        {
            longest = (b - a, row.line);
        }
        last_line = row.line;
    }
    let n = cols[0].len();
    if n < MIN_RECORD_SAMPLES {
        return Err(csv.error(bounds::too_short(n)));
    }
    let varies = |k: usize| cols[k].iter().any(|v| *v != cols[k][0]);
    constant_channel(&csv, &columns, &varying, |k| cols[k][0], varies, n)?;
    if let TimeBase::Resampled(dt) = base {
        let t = &cols[0];
        let m = bounds::resampled_len(t[0], t[n - 1], dt, n).map_err(|m| {
            let (gap, line) = longest;
            let gap = short_number(gap);
            csv.at(
                last_line,
                format!("{time_column}: {m}; the longest spacing, {gap} s, ends at line {line}"),
            )
        })?;
        if m < MIN_RECORD_SAMPLES {
            return Err(csv.error(format!(
                "resampled at {} s the record holds {m} samples, expected at least {MIN_RECORD_SAMPLES}: a \
                 shorter record is too short to fit or score",
                short_number(dt)
            )));
        }
    }
    let mut it = cols.into_iter();
    let mut next = || it.next().unwrap_or_default();
    let t = next();
    let x = next();
    let xdot = if ixd.is_some() { next() } else { vec![0.0; n] };
    let (voltage, force) = (next(), next());
    let temperature = itemp.map(|_| next());
    let channels =
        DamperRecord { dt: 1.0, t0: t[0], x, xdot, voltage, force, temperature, ..Default::default() };
    Ok(Table { t, channels, has_velocity: ixd.is_some(), rate })
}

/// Checks the newest time: increasing, and with `uniform` on the spacing of the first two
/// (within 0.1 % of the interval).
pub(crate) fn check_time(t: &[f64], uniform: bool) -> Result<(), String> {
    let k = t.len() - 1;
    if k == 0 {
        return Ok(());
    }
    check_time_at([t[0], t[1]], t[k - 1], t[k], k, uniform)
}

/// [`check_time`] of sample `k ≥ 1` at `t` after `previous`, from the first two times
/// `first` (what a reader that keeps no column needs).
pub(crate) fn check_time_at(
    first: [f64; 2],
    previous: f64,
    t: f64,
    k: usize,
    uniform: bool,
) -> Result<(), String> {
    if t <= previous {
        return Err(format!("{t} does not increase from {previous}"));
    }
    let dt = first[1] - first[0];
    let expected = first[0] + k as f64 * dt;
    if uniform && k == 1 {
        bounds::check_sample_interval(dt)
            .map_err(|m| format!("{} s after {} s: {m}", short_number(t), short_number(previous)))?;
    }
    if uniform && (t - expected).abs() > 1e-3 * dt {
        return Err(format!("{t} breaks the uniform spacing {dt} s (expected {expected})"));
    }
    Ok(())
}

/// The sample interval (s) of `n ≥ 2` rows from `first` to `last` whose first spacing is
/// `first_step`: `1/rate` when the file gives its rate, otherwise the mean spacing (the
/// first spacing when the two agree to 10⁻⁹, so that `t_k = k·dt` reads back exactly).
pub(crate) fn interval(rate: Option<f64>, first: f64, first_step: f64, last: f64, n: usize) -> f64 {
    match rate {
        Some(r) => 1.0 / r,
        None => {
            let mean = (last - first) / (n - 1) as f64;
            if (first_step - mean).abs() <= 1e-9 * mean { first_step } else { mean }
        }
    }
}

/// Parses a record from CSV text in the layout `map`; `source` names it in errors.
///
/// The layout rules are [`crate::table`]'s, the one policy of every CSV reader: columns
/// found by header name (quotes around names and cells ignored, a UTF-8 BOM, CRLF line ends,
/// blank lines and `#` comment lines accepted); every row as many fields as the header (an
/// extra column is refused), every used cell a finite number within its channel's physical
/// range ([`PhysicalRange`]: x within ±1 m, the voltage within [−1, 12] V, …). The sample
/// interval is `1/rate` when the map's rate column holds a value on the first row (then `t`
/// need only increase), otherwise `t` must be uniformly spaced (within 0.1 % of the first
/// interval) and the interval is its mean spacing (the first spacing when the two agree to
/// 10⁻⁹, so that `t_k = k·dt` written by [`to_csv`] reads back exactly). Without a velocity
/// column the velocity is [`differentiate`]d from `x`. The bounds are [`crate::bounds`]': the
/// interval within [`PhysicalRange::SAMPLE_INTERVAL`], at least [`MIN_RECORD_SAMPLES`] data
/// rows, and a displacement, velocity column and force that vary.
///
/// # Errors
/// [`Error::Data`] naming the source and the line (and the column, by number and name).
pub fn parse_csv(text: &str, source: &str, map: &ColumnMap) -> Result<DamperRecord, Error> {
    let Table { t, channels, has_velocity, rate } = parse_table(text, source, map, TimeBase::Uniform)?;
    let n = t.len();
    let dt = interval(rate, t[0], t[1] - t[0], t[n - 1], n);
    let xdot = has_velocity.then_some(channels.xdot);
    let rec = DamperRecord::new(dt, t[0], channels.x, xdot, channels.voltage, channels.force)
        .map_err(|e| Error::data(source, e.to_string()))?;
    match channels.temperature {
        Some(temp) => rec.with_temperature(temp).map_err(|e| Error::data(source, e.to_string())),
        None => Ok(rec),
    }
}

/// [`parse_csv`] for a file whose time stamps need not be uniform (only increasing): the
/// channels are resampled by linear interpolation onto `t[0] + k·dt` (`dt` in s) first.
/// Without a velocity column the velocity is differentiated from the resampled `x`. The
/// resampled record holds at least [`MIN_RECORD_SAMPLES`] samples, and at most
/// [`crate::MAX_RESAMPLED_PER_ROW`] per data row and [`crate::MAX_RESAMPLED_SAMPLES`] in all
/// ([`crate::resampled_len`], checked before the grid is allocated).
///
/// # Errors
/// As [`parse_csv`]; [`Error::Data`] naming the last line (and the line ending the longest
/// spacing) for a grid beyond the bounds; [`Error::InvalidParameter`] for a `dt` that is not
/// positive.
pub fn parse_csv_resampled(
    text: &str,
    source: &str,
    map: &ColumnMap,
    dt: f64,
) -> Result<DamperRecord, Error> {
    parse_csv_resampled_with_gaps(text, source, map, dt).map(|(rec, _)| rec)
}

/// [`parse_csv_resampled`], with the gaps of the time stamps ([`find_gaps`]) that the
/// interpolation covered, on the resampled grid (for [`crate::DataQuality::with_gaps`]).
///
/// # Errors
/// As [`parse_csv_resampled`].
pub fn parse_csv_resampled_with_gaps(
    text: &str,
    source: &str,
    map: &ColumnMap,
    dt: f64,
) -> Result<(DamperRecord, Vec<TimeGap>), Error> {
    mrdamp_core::ensure_positive("dt", dt, "s")?;
    let Table { t, channels, has_velocity, .. } = parse_table(text, source, map, TimeBase::Resampled(dt))?;
    let mut rec =
        DamperRecord::resample(&t, &channels, dt).map_err(|e| Error::data(source, e.to_string()))?;
    if !has_velocity {
        rec.xdot = differentiate(&rec.x, dt);
    }
    let gaps = find_gaps(&t, dt, rec.len());
    Ok((rec, gaps))
}

fn read_text(path: &Path) -> Result<String, Error> {
    mrdamp_core::read_text(path)
}

/// Reads a record file; see [`parse_csv`].
///
/// # Errors
/// [`Error::Data`] naming the file when it cannot be read or is malformed.
pub fn read_csv(path: &Path, map: &ColumnMap) -> Result<DamperRecord, Error> {
    parse_csv(&read_text(path)?, &path.display().to_string(), map)
}

/// Reads a record file and resamples it; see [`parse_csv_resampled`].
///
/// # Errors
/// [`Error::Data`] naming the file when it cannot be read or is malformed.
pub fn read_csv_resampled(path: &Path, map: &ColumnMap, dt: f64) -> Result<DamperRecord, Error> {
    parse_csv_resampled(&read_text(path)?, &path.display().to_string(), map, dt)
}

/// Reads a record file and resamples it, with the gaps of its time stamps; see
/// [`parse_csv_resampled_with_gaps`].
///
/// # Errors
/// [`Error::Data`] naming the file when it cannot be read or is malformed.
pub fn read_csv_resampled_with_gaps(
    path: &Path,
    map: &ColumnMap,
    dt: f64,
) -> Result<(DamperRecord, Vec<TimeGap>), Error> {
    parse_csv_resampled_with_gaps(&read_text(path)?, &path.display().to_string(), map, dt)
}
