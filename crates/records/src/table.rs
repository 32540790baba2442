//! The one policy of every CSV reader of mrdamp (damper records, signal columns, road
//! profiles):
//!
//! - a UTF-8 byte-order mark is accepted (and dropped), CRLF and LF line ends alike;
//! - blank lines and lines starting with `#` are skipped; the first other line is the header;
//! - columns are found by header name; quotes around names and cells and spaces around them
//!   are ignored; columns no reader asks for are ignored; no two columns share a name (a
//!   repeated name is refused at the header, naming both columns: which one is meant would
//!   be a guess), and so are two columns under two names of one channel (`v` and `voltage`),
//!   while columns without a name (a trailing comma) are left unread;
//! - **every** row has exactly as many fields as the header (an extra or a missing column is
//!   refused with its line), and every used cell is a finite number, within the channel's
//!   physical range where it has one ([`PhysicalRange`]);
//! - every error names the source (the file), the line and the column (by number and name),
//!   with the file's text escaped ([`mrdamp_core::shown`]: control characters never reach a
//!   terminal raw).

use mrdamp_core::{Error, PhysicalRange, shown};

/// A CSV text read by the policy of this module: its header, and its rows one by one.
pub struct CsvText<'a> {
    source: &'a str,
    /// The header's column names (trimmed, unquoted).
    pub header: Vec<&'a str>,
    /// The header's line (from 1).
    pub header_line: usize,
    header_text: &'a str,
    lines: Box<dyn Iterator<Item = (usize, &'a str)> + 'a>,
}

/// One data row: its line (from 1) and its fields, as many as the header's.
pub struct Row<'a> {
    /// The line (from 1).
    pub line: usize,
    fields: Vec<&'a str>,
}

/// A line without its line end (`\r` of a CRLF), or `None` for a blank or `#` comment line.
fn content(line: &str) -> Option<&str> {
    let line = line.trim_end_matches('\r');
    (!line.trim().is_empty() && !line.starts_with('#')).then_some(line)
}

/// The lines of a text read from `R` one at a time (a file far larger than memory): the
/// same lines, numbers and skips as [`CsvText::new`] (a UTF-8 BOM dropped, CRLF and LF
/// alike, blank and `#` comment lines skipped), each borrowed from one reused buffer.
pub struct CsvLines<'s, R> {
    reader: R,
    source: &'s str,
    buffer: String,
    line: usize,
}

impl<'s, R: std::io::BufRead> CsvLines<'s, R> {
    /// The lines of `reader`; `source` names it in errors.
    pub fn new(reader: R, source: &'s str) -> Self {
        Self { reader, source, buffer: String::new(), line: 0 }
    }

    /// The next line that is neither blank nor a comment, with its number (from 1).
    ///
    /// # Errors
    /// Naming the source and the line when it cannot be read: [`Error::Data`] for text that
    /// is not UTF-8, [`Error::Io`] for an I/O failure ([`mrdamp_core::read_failure`]).
    pub fn next_line(&mut self) -> Result<Option<(usize, &str)>, Error> {
        loop {
            self.buffer.clear();
            let read = self.reader.read_line(&mut self.buffer).map_err(|e| {
                mrdamp_core::read_failure(&format!("{}: line {}", self.source, self.line + 1), &e)
            })?;
            if read == 0 {
                return Ok(None);
            }
            self.line += 1;
            if self.current().is_some() {
                return Ok(self.current().map(|text| (self.line, text)));
            }
        }
    }

    /// The content of the line in the buffer (see [`content`]), the BOM dropped on line 1.
    fn current(&self) -> Option<&str> {
        let text = self.buffer.strip_suffix('\n').unwrap_or(&self.buffer);
        content(if self.line == 1 { text.strip_prefix('\u{feff}').unwrap_or(text) } else { text })
    }
}

/// Splits a line into trimmed, unquoted fields.
fn fields(line: &str) -> Vec<&str> {
    line.split(',').map(|f| f.trim().trim_matches('"')).collect()
}

impl<'a> CsvText<'a> {
    /// The header of `text` (`source` names it in errors; `example` is a header to suggest
    /// for an empty file).
    ///
    /// # Errors
    /// [`Error::Data`] for a text with no header row.
    pub fn new(text: &'a str, source: &'a str, example: &str) -> Result<Self, Error> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut lines = text.lines().enumerate().filter_map(|(i, l)| content(l).map(|l| (i + 1, l)));
        let mut csv = Self::with_header(lines.next(), source, example)?;
        csv.lines = Box::new(lines);
        Ok(csv)
    }

    /// A text read line by line elsewhere ([`CsvLines`]): its header (line and text, `None`
    /// for a file with none), with no rows of its own; the caller hands each data line to
    /// [`CsvText::row`].
    ///
    /// # Errors
    /// [`Error::Data`] for a text with no header row.
    pub fn with_header(
        header: Option<(usize, &'a str)>,
        source: &'a str,
        example: &str,
    ) -> Result<Self, Error> {
        let Some((header_line, header_text)) = header else {
            return Err(Error::data(
                source,
                format!("empty file: expected a header row such as `{example}`"),
            ));
        };
        let lines = Box::new(std::iter::empty());
        let csv = Self { source, header: fields(header_text), header_line, header_text, lines };
        // Unnamed columns are left unread; numbers are no names (a file without a header row,
        // which its reader reports as such).
        let named = |name: &&str| !name.is_empty() && name.parse::<f64>().is_err();
        let mut seen = std::collections::HashMap::with_capacity(csv.header.len());
        for (j, name) in csv.header.iter().enumerate().filter(|(_, name)| named(name)) {
            if let Some(i) = seen.insert(*name, j) {
                return Err(csv.at_header(format!(
                    "column {} (`{}`) repeats the name of column {}: every column needs a name of its own",
                    j + 1,
                    shown(name),
                    i + 1
                )));
            }
        }
        Ok(csv)
    }

    /// The index of the column named one of `names` (the names one channel may have), `None`
    /// when the header has none of them.
    ///
    /// # Errors
    /// [`Error::Data`] at the header's line when two columns bear names of `names` (`v` and
    /// `voltage`): which one holds the channel would be a guess.
    pub fn column(&self, names: &[impl AsRef<str>]) -> Result<Option<usize>, Error> {
        let mut found =
            (0..self.header.len()).filter(|&j| names.iter().any(|n| self.header[j] == n.as_ref()));
        match (found.next(), found.next()) {
            (Some(i), Some(j)) => Err(self.at_header(format!(
                "columns {} (`{}`) and {} (`{}`) both name one channel: keep one of them",
                i + 1,
                shown(self.header[i]),
                j + 1,
                shown(self.header[j])
            ))),
            (first, _) => Ok(first),
        }
    }

    /// The index of the column named one of `names`, or an error naming the header.
    ///
    /// # Errors
    /// [`Error::Data`] at the header's line: the header (escaped) and the names looked for;
    /// as [`CsvText::column`] for two columns of the channel.
    pub fn require(&self, names: &[impl AsRef<str>]) -> Result<usize, Error> {
        self.column(names)?.ok_or_else(|| {
            let wanted: Vec<String> = names.iter().map(|n| format!("`{}`", n.as_ref())).collect();
            self.at_header(format!("missing column {}", wanted.join(" or ")))
        })
    }

    /// An error at the header's line, showing the header.
    pub fn at_header(&self, message: impl std::fmt::Display) -> Error {
        Error::data(
            self.source,
            format!("line {}: header is `{}`: {message}", self.header_line, shown(self.header_text)),
        )
    }

    /// An error of the whole text (no one line: too few rows, a column that never varies).
    pub fn error(&self, message: impl std::fmt::Display) -> Error {
        Error::data(self.source, message.to_string())
    }

    /// An error at `line`.
    pub fn at(&self, line: usize, message: impl std::fmt::Display) -> Error {
        Error::data(self.source, format!("line {line}: {message}"))
    }

    /// The next data row, its field count checked against the header's.
    ///
    /// # Errors
    /// [`Error::Data`] naming the line, for a row with more or fewer fields than the header.
    pub fn next_row(&mut self) -> Option<Result<Row<'a>, Error>> {
        let (line, text) = self.lines.next()?;
        Some(self.row(line, text))
    }

    /// The data line `text` (line `line`, from 1) as a row, its field count checked against
    /// the header's.
    ///
    /// # Errors
    /// As [`CsvText::next_row`].
    pub fn row<'t>(&self, line: usize, text: &'t str) -> Result<Row<'t>, Error> {
        let fields = fields(text);
        if fields.len() != self.header.len() {
            let (n, m) = (fields.len(), self.header.len());
            let what = if n > m { "an extra column" } else { "a missing column" };
            return Err(self.at(
                line,
                format!("{n} fields, expected {m} ({what}; the header is `{}`)", shown(self.header_text)),
            ));
        }
        Ok(Row { line, fields })
    }

    /// The finite number in column `j` of `row`, within `range` when given.
    ///
    /// # Errors
    /// [`Error::Data`] naming the line and the column (number and name) and the cell.
    pub fn number(&self, row: &Row<'_>, j: usize, range: Option<&PhysicalRange>) -> Result<f64, Error> {
        self.scaled(row, j, 1.0, range)
    }

    /// [`CsvText::number`] multiplied by `scale` (to SI) before `range` is checked.
    ///
    /// # Errors
    /// As [`CsvText::number`].
    pub fn scaled(
        &self,
        row: &Row<'_>,
        j: usize,
        scale: f64,
        range: Option<&PhysicalRange>,
    ) -> Result<f64, Error> {
        let f = row.fields[j];
        let column = format!("column {} (`{}`)", j + 1, shown(self.header[j]));
        let value: f64 =
            f.parse().map_err(|_| self.at(row.line, format!("{column}: `{}` is not a number", shown(f))))?;
        if !value.is_finite() {
            return Err(self.at(row.line, format!("{column}: {value} is not finite")));
        }
        let value = value * scale;
        if let Some(r) = range {
            r.check(value).map_err(|m| self.at(row.line, format!("{column}: {m}")))?;
        }
        Ok(value)
    }

    /// The raw text of column `j` of `row`.
    pub fn text<'t>(&self, row: &Row<'t>, j: usize) -> &'t str {
        row.fields[j]
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn the_policy_holds_for_every_row() {
        let text = "\u{feff}# c\r\nt,\"x\"\r\n\r\n0,1\r\n1,-0.5\n";
        let mut csv = CsvText::new(text, "a.csv", "t,x").unwrap();
        assert_eq!((csv.header.clone(), csv.header_line), (vec!["t", "x"], 2));
        let mut got = Vec::new();
        while let Some(row) = csv.next_row() {
            let row = row.unwrap();
            got.push((row.line, csv.number(&row, 1, Some(&PhysicalRange::DISPLACEMENT)).unwrap()));
        }
        assert_eq!(got, [(4, 1.0), (5, -0.5)]);
        let err = |text: &str| {
            let mut csv = CsvText::new(text, "a.csv", "t,x").unwrap();
            let mut last = Ok(());
            while let Some(row) = csv.next_row() {
                last = row.and_then(|r| csv.number(&r, 1, Some(&PhysicalRange::DISPLACEMENT)).map(drop));
                if last.is_err() {
                    break;
                }
            }
            last.unwrap_err().to_string()
        };
        assert!(err("t,x\n0,1\n1,2,3\n").contains("a.csv: line 3: 3 fields, expected 2 (an extra column"));
        assert!(err("t,x\n0,1\n1\n").contains("line 3: 1 fields, expected 2 (a missing column"));
        assert!(err("t,x\n0,1e300\n").contains("line 2: column 2 (`x`): 1e300 m is outside"));
        assert!(err("t,x\n0,a\u{1b}b\n").contains("`a\\u{1b}b` is not a number"));
        let e = CsvText::new("t,\u{7}x\n", "a.csv", "t,x").unwrap().require(&["x"]).unwrap_err().to_string();
        assert!(e.contains("header is `t,\\u{7}x`: missing column `x`"), "{e}");
        // A repeated name is refused wherever it is; unnamed columns may repeat.
        let e = CsvText::new("t,x,\"x\"\n0,1,2\n", "a.csv", "t,x").err().unwrap().to_string();
        assert!(
            e.contains("a.csv: line 1: header is `t,x,\"x\"`: column 3 (`x`) repeats the name of column 2"),
            "{e}"
        );
        assert!(CsvText::new("t,x,,\n0,1,,\n", "a.csv", "t,x").is_ok());
        let csv = CsvText::new("t,v,x,voltage\n0,1,2,3\n", "a.csv", "t,x").unwrap();
        let e = csv.require(&["v", "voltage"]).unwrap_err().to_string();
        assert!(e.contains("columns 2 (`v`) and 4 (`voltage`) both name one channel"), "{e}");
        assert_eq!(csv.column(&["x", "position"]).unwrap(), Some(2));
    }
}
