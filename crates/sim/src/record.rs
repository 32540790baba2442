//! Recorded time series of a run.

use std::io::Write;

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

    /// Appends one sample: `row[0]` is time, then one value per column.
    #[inline]
    pub(crate) fn push(&mut self, row: &[f64]) {
        for (column, value) in self.columns.iter_mut().zip(row) {
            column.push(*value);
        }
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

    /// Writes the chosen columns as CSV, `t` first, with a header row. Values are written
    /// with Rust's shortest round-trip formatting, so the bytes are deterministic.
    pub fn write_csv<W: Write>(&self, mut w: W, columns: &[&str]) -> std::io::Result<()> {
        let mut idx = vec![0usize];
        for c in columns {
            match self.names.iter().position(|n| n == c) {
                Some(i) if i != 0 => idx.push(i),
                Some(_) => {}
                None => {
                    return Err(std::io::Error::new(
                        std::io::ErrorKind::InvalidInput,
                        format!("no column `{c}`"),
                    ));
                }
            }
        }
        let header: Vec<&str> = idx.iter().map(|&i| self.names[i].as_str()).collect();
        writeln!(w, "{}", header.join(","))?;
        let mut line = String::new();
        for k in 0..self.len() {
            line.clear();
            for (j, &i) in idx.iter().enumerate() {
                if j > 0 {
                    line.push(',');
                }
                // `+ 0.0` writes a negative zero as `0`.
                line.push_str(&format!("{}", self.columns[i][k] + 0.0));
            }
            writeln!(w, "{line}")?;
        }
        Ok(())
    }
}
