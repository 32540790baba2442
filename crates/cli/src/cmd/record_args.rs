//! The record flags of `identify`, `evaluate`, `train` and `validate` (one declaration,
//! flattened into each), and reading the record they name.

use std::path::PathBuf;

use mrdamp_experiments::networks::records::{Measured, parse_csv};
use mrdamp_records::{ColumnMap, DataQuality, Units};

use crate::error::CliError;

/// `--data`, `--units`, `--columns` and `--keep-saturated`.
#[derive(Clone, Debug, clap::Args)]
pub struct RecordArgs {
    /// The record (CSV with a header row; a file, a named pipe or /dev/stdin). `identify` and
    /// `evaluate` need uniform time stamps, their interval within [1e-7, 1e4] s; `train` and
    /// `validate` resample onto the network's Δ = 1 ms by linear interpolation, into at most
    /// 100 samples per row of the file and 10000000 in all. Every record has at least 100
    /// samples (as read and as resampled), its displacement, velocity column and force vary,
    /// and no two columns share a name.
    #[arg(long)]
    pub data: PathBuf,
    /// Column layout and units of `--data` (converted to SI).
    #[arg(long, value_enum, default_value_t = Units::Si)]
    pub units: Units,
    /// Names of the time, displacement, voltage and force columns of `--data`, in that order
    /// (default `t,x,v,force`, where the voltage may also be `voltage`; `t,D,Y,F` with --units dyke).
    #[arg(long)]
    pub columns: Option<String>,
    /// Keep saturated samples (runs of a channel's extreme value, see `data_quality` in the
    /// output) in the fit and the error figures; by default they are left out. Samples
    /// interpolated inside gaps of the time stamps (a spacing over 5× the median) are left
    /// out either way: they were not measured.
    #[arg(long)]
    pub keep_saturated: bool,
}

impl RecordArgs {
    /// The column map of `--units` with the names of `--columns`.
    ///
    /// # Errors
    /// A usage error naming `--columns`.
    pub fn column_map(&self) -> Result<ColumnMap, CliError> {
        Ok(match &self.columns {
            None => ColumnMap::of(self.units),
            Some(_) => {
                let c = self.column_names()?;
                ColumnMap::with_names(self.units, [&c[0], &c[1], &c[2], &c[3]])
            }
        })
    }

    /// `--columns` as four names (the defaults of `--units` when absent).
    ///
    /// # Errors
    /// A usage error naming `--columns` unless it is four comma-separated non-empty names.
    pub fn column_names(&self) -> Result<[String; 4], CliError> {
        column_names(self.units, self.columns.as_deref())
    }

    /// The text of `--data`, whatever can be read as a file (a regular file, a named pipe,
    /// `/dev/stdin`), the path recorded as one of the command's inputs.
    ///
    /// # Errors
    /// A usage error naming `--data` for a path that names nothing readable; an I/O failure
    /// (exit 1) for a read that fails ([`CliError::unreadable`]).
    pub fn read_text(&self) -> Result<String, CliError> {
        let path = &self.data;
        crate::output::reads("--data", path)?;
        std::fs::read_to_string(path).map_err(|e| CliError::unreadable("--data", path, &e))
    }

    /// Reads `--data` resampled to `dt` (s) and assesses it (`train`, `validate`): the
    /// record, its `data_quality` (with the choice of `--keep-saturated` recorded) and the
    /// mask of the samples that fitting and error figures score. Warns on stderr of every
    /// defect found.
    ///
    /// # Errors
    /// A usage error for an unreadable file or bad `--columns`; the reader's error (naming the
    /// file and line) for a malformed one.
    pub fn read_resampled(
        &self,
        dt: f64,
        flags: &[&str],
    ) -> Result<(mrdamp_records::DamperRecord, DataQuality, Vec<bool>), CliError> {
        let cols = self.column_names()?;
        let text = self.read_text()?;
        let name = self.data.display().to_string();
        let Measured { record, mut data_quality } =
            parse_csv(&text, &name, [&cols[0], &cols[1], &cols[2], &cols[3]], self.units, dt)
                .map_err(|e| CliError::from_core(e, flags))?;
        let scored = data_quality.scored(!self.keep_saturated);
        for warning in data_quality.warnings() {
            note!("{warning}");
        }
        Ok((record, data_quality, scored))
    }
}

/// `--columns` (`columns`) as four names, the defaults of `units` when absent.
///
/// # Errors
/// A usage error naming `--columns` unless it is four comma-separated non-empty names.
pub fn column_names(units: Units, columns: Option<&str>) -> Result<[String; 4], CliError> {
    let Some(s) = columns else {
        return Ok(ColumnMap::of(units).required_names().map(String::from));
    };
    let parts: Vec<String> = s.split(',').map(|p| p.trim().to_string()).collect();
    match <[String; 4]>::try_from(parts) {
        Ok(c) if c.iter().all(|p| !p.is_empty()) => Ok(c),
        _ => {
            Err(CliError::usage("--columns", s, "must be four comma-separated column names: time,x,v,force"))
        }
    }
}
