//! Recorded time series of a run.

use std::io::Write;

use mrdamp_core::Error;

use crate::{CsvRows, Sink};

/// Signals recorded at every sample, column by column, with time first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Record {
    /// Sample interval (s).
    pub dt: f64,
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
}

impl Record {
    /// An empty record with the given column names (time excluded), reserving `capacity`
    /// samples in each so that pushing never allocates.
    pub fn with_columns(dt: f64, names: impl IntoIterator<Item = String>, capacity: usize) -> Self {
        let mut names: Vec<String> = std::iter::once("t".to_string()).chain(names).collect();
        names.shrink_to_fit();
        let columns = names.iter().map(|_| Vec::with_capacity(capacity)).collect();
        Self { dt, names, columns }
    }

    /// Column names, `t` first.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// A column by name (`t` for time).
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names.iter().position(|n| n == name).map(|i| self.columns[i].as_slice())
    }

    /// The columns by name, `t` first, handed over without a copy.
    pub fn into_columns(self) -> impl Iterator<Item = (String, Vec<f64>)> {
        self.names.into_iter().zip(self.columns)
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// True when no sample was recorded.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Writes the chosen columns as CSV, `t` first, with a header row, through the streaming
    /// writer [`CsvRows`] (every sample), so that a record written whole and a run streamed
    /// to a file give the same bytes.
    pub fn write_csv<W: Write>(&self, w: W, columns: &[&str]) -> std::io::Result<()> {
        let invalid = |e: Error| std::io::Error::new(std::io::ErrorKind::InvalidInput, e.to_string());
        let mut csv = CsvRows::new(w, columns, 1).map_err(invalid)?;
        let replay = |csv: &mut CsvRows<W>| -> Result<(), Error> {
            csv.begin(self.dt, &self.names, self.len())?;
            let mut row = vec![0.0; self.columns.len()];
            for k in 0..self.len() {
                for (value, column) in row.iter_mut().zip(&self.columns) {
                    *value = column[k];
                }
                csv.push(&row)?;
            }
            Ok(())
        };
        match replay(&mut csv) {
            Ok(()) => Ok(()),
            Err(e) => Err(csv.take_io_error().unwrap_or_else(|| invalid(e))),
        }
    }
}

/// A record keeps every sample: `begin` names its columns (reserving `samples` in each, so
/// that pushing never allocates), `push` appends a row.
impl Sink for Record {
    fn begin(&mut self, dt: f64, names: &[String], samples: usize) -> Result<(), Error> {
        self.dt = dt;
        self.names = names.to_vec();
        self.columns = names.iter().map(|_| Vec::with_capacity(samples)).collect();
        Ok(())
    }

    #[inline]
    fn push(&mut self, row: &[f64]) -> Result<(), Error> {
        for (column, value) in self.columns.iter_mut().zip(row) {
            column.push(*value);
        }
        Ok(())
    }
}
