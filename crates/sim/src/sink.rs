//! Where a run's samples go: the [`Sink`] the engines push every sample into, and the CSV
//! writer ([`CsvRows`]) that streams them to a file as they come.

use std::fmt::Write as _;
use std::io::Write;

use mrdamp_core::Error;

/// A receiver of a run's samples, one row per sample, pushed by [`crate::simulate_into`] as
/// the run goes: [`Record`](crate::Record) keeps them all, a [`CsvRows`] writes them out, an online summary keeps only running sums.
pub trait Sink {
    /// Called once before the first sample: the sample interval `dt` (s), the column names
    /// (`t` first, in row order) and the number of samples the run will push (a hint).
    ///
    /// # Errors
    /// When the sink cannot take these columns (a missing column it needs).
    fn begin(&mut self, dt: f64, names: &[String], samples: usize) -> Result<(), Error>;

    /// One sample: `row[0]` is time (s), then one value per column in the order of `begin`.
    ///
    /// # Errors
    /// When the sink fails (a write error); the run stops with this error.
    fn push(&mut self, row: &[f64]) -> Result<(), Error>;
}

impl<K: Sink + ?Sized> Sink for &mut K {
    fn begin(&mut self, dt: f64, names: &[String], samples: usize) -> Result<(), Error> {
        (**self).begin(dt, names, samples)
    }
    #[inline]
    fn push(&mut self, row: &[f64]) -> Result<(), Error> {
        (**self).push(row)
    }
}

/// Both sinks of a pair take every sample, the first first.
impl<A: Sink, B: Sink> Sink for (A, B) {
    fn begin(&mut self, dt: f64, names: &[String], samples: usize) -> Result<(), Error> {
        self.0.begin(dt, names, samples)?;
        self.1.begin(dt, names, samples)
    }
    #[inline]
    fn push(&mut self, row: &[f64]) -> Result<(), Error> {
        self.0.push(row)?;
        self.1.push(row)
    }
}

/// A sink that keeps nothing (a run whose summary is all that is wanted).
#[derive(Clone, Copy, Debug, Default)]
pub struct Discard;

impl Sink for Discard {
    fn begin(&mut self, _: f64, _: &[String], _: usize) -> Result<(), Error> {
        Ok(())
    }
    #[inline]
    fn push(&mut self, _: &[f64]) -> Result<(), Error> {
        Ok(())
    }
}

/// The largest `every` of [`CsvRows`] (and of `mrdamp simulate --record-every`): 10⁹ samples.
pub const MAX_RECORD_EVERY: usize = 1_000_000_000;

/// Writes chosen columns as CSV as the samples arrive: a header row (`t` first), then every
/// `every`-th sample (samples 0, `every`, 2·`every`, …). Values are written with Rust's
/// shortest round-trip formatting (a negative zero as `0`), so the bytes are deterministic;
/// [`Record::write_csv`](crate::Record::write_csv) writes through this same writer.
///
/// A write error is kept ([`CsvRows::take_io_error`]) and stops the run with an
/// [`Error::Data`] naming the output.
pub struct CsvRows<W: Write> {
    out: W,
    columns: Option<Vec<String>>,
    idx: Vec<usize>,
    every: usize,
    count: usize,
    line: String,
    io_error: Option<std::io::Error>,
}

impl<W: Write> CsvRows<W> {
    /// A writer of `columns` (besides `t`, which always comes first) of every `every`-th
    /// sample into `out`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] (field `record_every`) unless `1 ≤ every ≤` [`MAX_RECORD_EVERY`].
    pub fn new(out: W, columns: &[&str], every: usize) -> Result<Self, Error> {
        let mut csv = Self::every_column(out, every)?;
        csv.columns = Some(columns.iter().map(|c| (*c).to_string()).collect());
        Ok(csv)
    }

    /// A writer of every column it is given, in their order (`t` first), of every
    /// `every`-th sample into `out`.
    ///
    /// # Errors
    /// As [`CsvRows::new`].
    pub fn every_column(out: W, every: usize) -> Result<Self, Error> {
        if !(1..=MAX_RECORD_EVERY).contains(&every) {
            return Err(Error::invalid(
                "record_every",
                every,
                format!("must be within [1, {MAX_RECORD_EVERY}] (samples)"),
            ));
        }
        Ok(Self { out, columns: None, idx: Vec::new(), every, count: 0, line: String::new(), io_error: None })
    }

    /// The write error that stopped the run, if one did.
    pub fn take_io_error(&mut self) -> Option<std::io::Error> {
        self.io_error.take()
    }

    /// The writer, once every sample has been pushed.
    pub fn into_inner(self) -> W {
        self.out
    }

    fn write_line(&mut self) -> Result<(), Error> {
        self.line.push('\n');
        match self.out.write_all(self.line.as_bytes()) {
            Ok(()) => Ok(()),
            Err(e) => {
                let message = format!("write failed: {e}");
                self.io_error = Some(e);
                Err(Error::data("csv output", message))
            }
        }
    }
}

impl<W: Write> Sink for CsvRows<W> {
    fn begin(&mut self, _dt: f64, names: &[String], _samples: usize) -> Result<(), Error> {
        let mut idx = vec![0usize];
        match &self.columns {
            None => idx.extend(1..names.len()),
            Some(columns) => {
                for c in columns {
                    match names.iter().position(|n| n == c) {
                        Some(i) if i != 0 => idx.push(i),
                        Some(_) => {}
                        None => return Err(Error::data("csv output", format!("no column `{c}`"))),
                    }
                }
            }
        }
        self.line = idx.iter().map(|&i| names[i].as_str()).collect::<Vec<_>>().join(",");
        self.idx = idx;
        self.count = 0;
        self.write_line()
    }

    fn push(&mut self, row: &[f64]) -> Result<(), Error> {
        let keep = self.count.is_multiple_of(self.every);
        self.count += 1;
        if !keep {
            return Ok(());
        }
        self.line.clear();
        for (j, &i) in self.idx.iter().enumerate() {
            if j > 0 {
                self.line.push(',');
            }
            // `+ 0.0` writes a negative zero as `0`; writing into a `String` cannot fail.
            let _ = write!(self.line, "{}", row[i] + 0.0);
        }
        self.write_line()
    }
}
