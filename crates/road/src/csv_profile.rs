//! Reading a [`SampledProfile`] from a CSV file by the one CSV policy of
//! [`mrdamp_records::table`] (BOM and CRLF accepted, `#` comments and blank lines skipped,
//! every row as many fields as the header, every cell finite); every malformed input is an
//! `Error::Data` naming the file and the line.

use crate::SampledProfile;
use mrdamp_core::{Error, Result};
use mrdamp_records::{CsvText, PhysicalRange};
use std::path::Path;

/// Header names accepted for the displacement column (compared ignoring case).
const DISPLACEMENT_NAMES: [&str; 3] = ["x", "x_r", "displacement"];

/// The displacement column of the header: the one named as one of [`DISPLACEMENT_NAMES`]
/// (two such columns are refused: which one is meant would be a guess), else the second.
fn displacement_column(csv: &CsvText<'_>) -> Result<usize> {
    let first = csv.header[0];
    if first.parse::<f64>().is_ok() {
        return Err(csv.at_header(format!(
            "no header row (first cell `{first}` is a number); the first row must name the columns, starting with `t`"
        )));
    }
    if !first.eq_ignore_ascii_case("t") {
        return Err(csv.at_header(format!(
            "the first column must be `t` (time, s), found `{}`",
            mrdamp_core::shown(first)
        )));
    }
    if csv.header.len() < 2 {
        return Err(
            csv.at_header(format!("needs at least 2 columns (t, displacement), found {}", csv.header.len()))
        );
    }
    let mut named = (1..csv.header.len())
        .filter(|&i| DISPLACEMENT_NAMES.iter().any(|n| csv.header[i].eq_ignore_ascii_case(n)));
    match (named.next(), named.next()) {
        (Some(i), Some(j)) => Err(csv.at_header(format!(
            "columns {} (`{}`) and {} (`{}`) both name the displacement: keep one of them",
            i + 1,
            mrdamp_core::shown(csv.header[i]),
            j + 1,
            mrdamp_core::shown(csv.header[j])
        ))),
        (first, _) => Ok(first.unwrap_or(1)),
    }
}

/// Parses the text into times (s) and displacements (m, within
/// [`PhysicalRange::DISPLACEMENT`]).
fn parse(text: &str, source: &str) -> Result<(Vec<f64>, Vec<f64>)> {
    let mut csv = CsvText::new(text, source, "t,x")?;
    let col = displacement_column(&csv)?;
    let (mut t, mut x) = (Vec::new(), Vec::new());
    while let Some(row) = csv.next_row() {
        let row = row?;
        let ti = csv.number(&row, 0, None)?;
        let xi = csv.number(&row, col, Some(&PhysicalRange::DISPLACEMENT))?;
        if let Some(&prev) = t.last()
            && ti <= prev
        {
            return Err(csv.at(
                row.line,
                format!(
                    "t = {ti} s is not greater than the previous t = {prev} s (times must strictly increase)"
                ),
            ));
        }
        t.push(ti);
        x.push(xi);
    }
    if t.len() < 2 {
        return Err(Error::data(source, format!("needs at least 2 data rows, found {}", t.len())));
    }
    Ok((t, x))
}

/// Reads `path`; see [`SampledProfile::from_csv`].
pub(crate) fn read(path: &Path) -> Result<SampledProfile> {
    let source = path.display().to_string();
    let text = mrdamp_core::read_text(path)?;
    let (t, x) = parse(&text, &source)?;
    // `parse` already checked everything `new` checks; map any residue to a data error too.
    SampledProfile::new(t, x).map_err(|e| Error::data(&source, e.to_string()))
}

#[cfg(test)]
#[path = "csv_profile_tests.rs"]
mod tests;
