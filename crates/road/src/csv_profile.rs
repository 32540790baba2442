//! Reading a [`SampledProfile`] from a CSV file; every malformed input is an `Error::Data`
//! naming the file and the line.

use crate::SampledProfile;
use mrdamp_core::{Error, Result};
use std::path::Path;

/// Header names accepted for the displacement column (compared ignoring case).
const DISPLACEMENT_NAMES: [&str; 3] = ["x", "x_r", "displacement"];

/// The text of a cell, or a `line N: …` message.
fn cell(rec: &csv::ByteRecord, i: usize) -> std::result::Result<&str, String> {
    let line = line_of(rec);
    let bytes = rec
        .get(i)
        .ok_or_else(|| format!("line {line}: expected at least {} fields, found {}", i + 1, rec.len()))?;
    std::str::from_utf8(bytes).map_err(|_| format!("line {line}: field {} is not valid UTF-8", i + 1))
}

fn line_of(rec: &csv::ByteRecord) -> u64 {
    rec.position().map_or(0, csv::Position::line)
}

/// A finite number from the cell `i` of `rec`, the column called `name` in messages.
fn number(rec: &csv::ByteRecord, i: usize, name: &str) -> std::result::Result<f64, String> {
    let text = cell(rec, i)?;
    let line = line_of(rec);
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => Err(format!("line {line}: column `{name}`: {v} is not finite")),
        Err(_) => Err(format!("line {line}: column `{name}`: `{text}` is not a number")),
    }
}

/// Reads the header, chooses the displacement column and returns (index, name).
fn header(rec: &csv::ByteRecord) -> std::result::Result<(usize, String), String> {
    let line = line_of(rec);
    let first = cell(rec, 0)?.trim_start_matches('\u{feff}').trim();
    if first.parse::<f64>().is_ok() {
        return Err(format!(
            "line {line}: no header row (first cell `{first}` is a number); the first row must name the columns, starting with `t`"
        ));
    }
    if !first.eq_ignore_ascii_case("t") {
        return Err(format!("line {line}: the first column must be `t` (time, s), found `{first}`"));
    }
    if rec.len() < 2 {
        return Err(format!("line {line}: needs at least 2 columns (t, displacement), found {}", rec.len()));
    }
    let mut names = Vec::with_capacity(rec.len());
    for i in 0..rec.len() {
        names.push(cell(rec, i)?.to_owned());
    }
    let chosen = (1..names.len())
        .find(|&i| DISPLACEMENT_NAMES.iter().any(|n| names[i].eq_ignore_ascii_case(n)))
        .unwrap_or(1);
    Ok((chosen, names[chosen].clone()))
}

/// Parses the whole file into times (s) and displacements (m).
fn parse(file: std::fs::File) -> std::result::Result<(Vec<f64>, Vec<f64>), String> {
    let mut reader =
        csv::ReaderBuilder::new().has_headers(false).flexible(true).trim(csv::Trim::All).from_reader(file);
    let mut records = reader.byte_records();
    let head = match records.next() {
        None => return Err("no header row: the file is empty".to_owned()),
        Some(r) => r.map_err(|e| csv_message(&e))?,
    };
    let (col, name) = header(&head)?;
    let (mut t, mut x) = (Vec::new(), Vec::new());
    for rec in records {
        let rec = rec.map_err(|e| csv_message(&e))?;
        let ti = number(&rec, 0, "t")?;
        let xi = number(&rec, col, &name)?;
        if let Some(&prev) = t.last()
            && ti <= prev
        {
            return Err(format!(
                "line {}: t = {ti} s is not greater than the previous t = {prev} s (times must strictly increase)",
                line_of(&rec)
            ));
        }
        t.push(ti);
        x.push(xi);
    }
    if t.len() < 2 {
        return Err(format!("needs at least 2 data rows, found {}", t.len()));
    }
    Ok((t, x))
}

/// A csv-crate error as a `line N: …` message where it knows the line.
fn csv_message(e: &csv::Error) -> String {
    match e.position() {
        Some(p) => format!("line {}: {e}", p.line()),
        None => e.to_string(),
    }
}

/// Reads `path`; see [`SampledProfile::from_csv`].
pub(crate) fn read(path: &Path) -> Result<SampledProfile> {
    let source = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|e| Error::data(&source, format!("cannot open: {e}")))?;
    let (t, x) = parse(file).map_err(|m| Error::data(&source, m))?;
    // `parse` already checked everything `new` checks; map any residue to a data error too.
    SampledProfile::new(t, x).map_err(|e| Error::data(&source, e.to_string()))
}

#[cfg(test)]
#[path = "csv_profile_tests.rs"]
mod tests;
