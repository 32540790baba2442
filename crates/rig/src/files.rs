//! Record files: `FILE.csv` (header `t,x,voltage,force,temperature`) and the generator settings
//! beside it in `FILE.json`.

use std::io::Write;
use std::path::{Path, PathBuf};

use mrdamp_core::{Error, Result};
use mrdamp_records::{Channel, ColumnMap, Units};
use serde::{Deserialize, Serialize};

use crate::{DamperInfo, ProgramSpec, RigConfig, RigRecord};

/// The CSV header of a record file, in order. Files written before the voltage column was
/// renamed call it `v`; they read as well.
pub const CSV_COLUMNS: [&str; 5] = ["t", "x", "voltage", "force", "temperature"];

/// The unit of each CSV column, in order.
pub const CSV_UNITS: [&str; 5] = ["s", "m", "V", "N", "degC"];

/// The channels of a record file, in order.
const CHANNELS: [Channel; 5] =
    [Channel::Time, Channel::Displacement, Channel::Voltage, Channel::Force, Channel::Temperature];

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

/// The record as CSV text (header [`CSV_COLUMNS`]), with Rust's shortest round-trip number
/// formatting (the bytes are a deterministic function of the values).
///
/// # Errors
/// [`Error::InvalidParameter`] when the record has no temperature channel.
pub fn to_csv(record: &RigRecord) -> Result<String> {
    mrdamp_records::to_csv(record, &CHANNELS)
}

/// Parses a record from CSV text; `source` names it in errors.
///
/// The columns `t,x,voltage,force,temperature` (SI, found by name; the voltage may be called
/// `v`, as in older files) are read by [`mrdamp_records::parse_csv`] with
/// [`Units::Si`]: every row needs as many fields as the header and finite numbers, `t` must
/// be uniformly spaced (within 0.1 % of the interval) and increasing, with the bounds of
/// [`mrdamp_records::bounds`] (at least [`mrdamp_records::MIN_RECORD_SAMPLES`] rows, `x` and
/// the force varying).
/// Blank lines are skipped and `\r\n` line ends accepted.
///
/// # Errors
/// [`Error::Data`] naming the source, the line (1-based), the column (1-based, with its
/// name) and what is wrong.
pub fn parse_csv(text: &str, source: &str) -> Result<RigRecord> {
    let record = mrdamp_records::parse_csv(text, source, &ColumnMap::of(Units::Si))?;
    Ok(RigRecord { record, truth: None })
}

/// Reads a record file (CSV).
///
/// # Errors
/// [`Error::Data`] naming the file when it cannot be read or is malformed (with line and
/// column, see [`parse_csv`]).
pub fn read_record(path: &Path) -> Result<RigRecord> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| mrdamp_core::read_failure(&name, &e))?;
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
    let text = std::fs::read_to_string(&path).map_err(|e| mrdamp_core::read_failure(&name, &e))?;
    serde_json::from_str(mrdamp_core::strip_bom(&text)).map_err(|e| Error::data(&name, e.to_string()))
}

/// Writes the record to `csv` and its settings to the sidecar `FILE.json`, atomically: both
/// go to uniquely named temporary files beside them first (`.NAME.PID-N.tmp`, created
/// new, never replacing a file), which are renamed into place only when both are complete
/// (the JSON first, the CSV last). The `mrdamp` CLI writes through its own checked outputs. On failure the temporary files are removed and no output file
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
        write_file(&csv_tmp, to_csv(record)?.as_bytes())?;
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

/// A temporary name beside `p`, unique to this process and call (`.NAME.PID-N.tmp`); it is
/// created with `create_new`, so an existing file of that name is never overwritten.
fn tmp_path(p: &Path) -> PathBuf {
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = p.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
    p.with_file_name(format!(".{name}.{}-{n}.tmp", std::process::id()))
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    let io = |e: std::io::Error| Error::data(path.display().to_string(), format!("cannot write: {e}"));
    let mut f = std::fs::OpenOptions::new().write(true).create_new(true).open(path).map_err(io)?;
    f.write_all(bytes).map_err(io)?;
    f.sync_all().map_err(io)
}

fn rename(from: &Path, to: &Path) -> Result<()> {
    std::fs::rename(from, to).map_err(|e| {
        Error::data(to.display().to_string(), format!("cannot rename {} into place: {e}", from.display()))
    })
}
