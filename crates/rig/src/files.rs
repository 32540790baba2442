//! Record files: `FILE.csv` (header `t,x,v,force,temperature`) and the generator settings
//! beside it in `FILE.json`.

use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

use crate::{DamperInfo, ProgramSpec, RigConfig, RigRecord};

/// The CSV header of a record file, in order.
pub const CSV_COLUMNS: [&str; 5] = ["t", "x", "v", "force", "temperature"];

/// The unit of each CSV column, in order.
pub const CSV_UNITS: [&str; 5] = ["s", "m", "V", "N", "degC"];

/// A column of a record file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ColumnInfo {
    /// Header name.
    pub name: String,
    /// Unit.
    pub unit: String,
}

/// The generator settings written beside every record (`FILE.json` next to `FILE.csv`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RecordSettings {
    /// The generator and its version (`mrdamp-rig 0.1.0`).
    pub generator: String,
    /// The program that drove the rig.
    pub program: ProgramSpec,
    /// The rig's settings (including the temperature and the noise seed).
    pub config: RigConfig,
    /// The damper model at the reference temperature.
    pub damper: DamperInfo,
    /// Number of samples.
    pub samples: usize,
    /// The CSV columns and their units.
    pub columns: Vec<ColumnInfo>,
}

impl RecordSettings {
    /// Settings for a record of `samples` samples.
    pub fn new(program: ProgramSpec, config: RigConfig, damper: DamperInfo, samples: usize) -> Self {
        Self {
            generator: format!("mrdamp-rig {}", env!("CARGO_PKG_VERSION")),
            program,
            config,
            damper,
            samples,
            columns: CSV_COLUMNS
                .iter()
                .zip(CSV_UNITS)
                .map(|(n, u)| ColumnInfo { name: (*n).to_string(), unit: u.to_string() })
                .collect(),
        }
    }
}

/// The sidecar path of a record file: `FILE.json` for `FILE.csv`.
pub fn sidecar_path(csv: &Path) -> PathBuf {
    csv.with_extension("json")
}

/// The record as CSV text, with Rust's shortest round-trip number formatting (the bytes are
/// a deterministic function of the values).
pub fn to_csv(record: &RigRecord) -> String {
    let mut s = String::with_capacity(64 * (record.len() + 1));
    s.push_str(&CSV_COLUMNS.join(","));
    s.push('\n');
    for k in 0..record.len() {
        // Writing to a String cannot fail.
        let _ = writeln!(
            s,
            "{},{},{},{},{}",
            record.t[k], record.x[k], record.v[k], record.force[k], record.temperature[k]
        );
    }
    s
}

/// Parses a record from CSV text; `source` names it in errors.
///
/// The header must be `t,x,v,force,temperature`; every row needs five finite numbers; `t`
/// must be uniformly spaced (within 0.1 % of the interval) and increasing; at least two
/// rows. Blank lines are skipped and `\r\n` line ends accepted.
///
/// # Errors
/// [`Error::Data`] naming the source, the line (1-based), the column (1-based, with its
/// name) and what is wrong.
pub fn parse_csv(text: &str, source: &str) -> Result<RigRecord> {
    let err = |line: usize, msg: String| Error::data(source, format!("line {line}: {msg}"));
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim_end_matches('\r')));
    let Some((_, header)) = lines.by_ref().find(|(_, l)| !l.trim().is_empty()) else {
        return Err(Error::data(source, "empty file: expected the header `t,x,v,force,temperature`"));
    };
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    if names != CSV_COLUMNS {
        return Err(err(1, format!("header is `{header}`, expected `{}`", CSV_COLUMNS.join(","))));
    }
    let mut rec = RigRecord::default();
    for (line, l) in lines {
        if l.trim().is_empty() {
            continue;
        }
        let mut row = [0.0; 5];
        let mut count = 0;
        for (j, field) in l.split(',').enumerate() {
            if j >= 5 {
                count = j + 1;
                continue;
            }
            let f = field.trim();
            let value: f64 = f.parse().map_err(|_| {
                err(line, format!("column {} (`{}`): `{f}` is not a number", j + 1, CSV_COLUMNS[j]))
            })?;
            if !value.is_finite() {
                return Err(err(
                    line,
                    format!("column {} (`{}`): {value} is not finite", j + 1, CSV_COLUMNS[j]),
                ));
            }
            row[j] = value;
            count = j + 1;
        }
        if count != 5 {
            return Err(err(line, format!("{count} fields, expected 5 (`{}`)", CSV_COLUMNS.join(","))));
        }
        rec.t.push(row[0]);
        rec.x.push(row[1]);
        rec.v.push(row[2]);
        rec.force.push(row[3]);
        rec.temperature.push(row[4]);
        check_time(&rec.t, line).map_err(|m| err(line, m))?;
    }
    let n = rec.len();
    if n < 2 {
        return Err(Error::data(source, format!("{n} data rows, expected at least 2")));
    }
    rec.dt = (rec.t[n - 1] - rec.t[0]) / (n - 1) as f64;
    Ok(rec)
}

/// Checks the newest time against the spacing of the first two.
fn check_time(t: &[f64], _line: usize) -> std::result::Result<(), String> {
    let k = t.len() - 1;
    if k == 0 {
        return Ok(());
    }
    let dt = t[1] - t[0];
    if dt <= 0.0 {
        return Err(format!("column 1 (`t`): {} does not increase from {}", t[1], t[0]));
    }
    let expected = t[0] + k as f64 * dt;
    if (t[k] - expected).abs() > 1e-3 * dt {
        return Err(format!(
            "column 1 (`t`): {} breaks the uniform spacing {dt} s (expected {expected})",
            t[k]
        ));
    }
    Ok(())
}

/// Reads a record file (CSV).
///
/// # Errors
/// [`Error::Data`] naming the file when it cannot be read or is malformed (with line and
/// column, see [`parse_csv`]).
pub fn read_record(path: &Path) -> Result<RigRecord> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::data(&name, format!("cannot read: {e}")))?;
    parse_csv(&text, &name)
}

/// Reads the generator settings beside a record file (`FILE.json` for `FILE.csv`).
///
/// # Errors
/// [`Error::Data`] naming the JSON file, with serde's line and column, when it cannot be
/// read or parsed.
pub fn read_settings(csv: &Path) -> Result<RecordSettings> {
    let path = sidecar_path(csv);
    let name = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|e| Error::data(&name, format!("cannot read: {e}")))?;
    serde_json::from_str(&text).map_err(|e| Error::data(&name, e.to_string()))
}

/// Writes the record to `csv` and its settings to the sidecar `FILE.json`, atomically: both
/// go to `*.tmp` files first, which are renamed into place only when both are complete (the
/// JSON first, the CSV last). On failure the temporary files are removed and no output file
/// is touched.
///
/// # Errors
/// [`Error::InvalidParameter`] when `csv` ends in `.json` (it would be its own sidecar);
/// [`Error::Data`] naming the file on an I/O error.
pub fn write_record(csv: &Path, record: &RigRecord, settings: &RecordSettings) -> Result<()> {
    if csv.extension().is_some_and(|e| e.eq_ignore_ascii_case("json")) {
        return Err(Error::invalid("out", csv.display(), "must not end in .json (the sidecar's name)"));
    }
    let json_path = sidecar_path(csv);
    let json = serde_json::to_string_pretty(settings).map_err(|e| Error::data("settings", e.to_string()))?;
    let csv_tmp = tmp_path(csv);
    let json_tmp = tmp_path(&json_path);
    let result = (|| {
        write_file(&csv_tmp, to_csv(record).as_bytes())?;
        write_file(&json_tmp, format!("{json}\n").as_bytes())?;
        rename(&json_tmp, &json_path)?;
        rename(&csv_tmp, csv)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&csv_tmp);
        let _ = std::fs::remove_file(&json_tmp);
    }
    result
}

fn tmp_path(p: &Path) -> PathBuf {
    let mut s = p.as_os_str().to_owned();
    s.push(".tmp");
    PathBuf::from(s)
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    let io = |e: std::io::Error| Error::data(path.display().to_string(), format!("cannot write: {e}"));
    let mut f = std::fs::File::create(path).map_err(io)?;
    f.write_all(bytes).map_err(io)?;
    f.sync_all().map_err(io)
}

fn rename(from: &Path, to: &Path) -> Result<()> {
    std::fs::rename(from, to).map_err(|e| {
        Error::data(to.display().to_string(), format!("cannot rename {} into place: {e}", from.display()))
    })
}
