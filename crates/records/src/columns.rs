//! Reading one named signal column of a uniformly sampled CSV file (an acceleration record
//! for the comfort metrics, say), with the same rules as the damper records.

use std::path::Path;

use mrdamp_core::Error;

use crate::csv::check_time;
use crate::table::CsvText;

/// One uniformly sampled signal read from a CSV file: the values of one column (in the
/// file's unit, e.g. m/s²) at `t0 + k·dt` (s).
#[derive(Clone, Debug, PartialEq)]
pub struct SampledColumn {
    /// The column's header name.
    pub name: String,
    /// Sample interval (s).
    pub dt: f64,
    /// Time of the first sample (s).
    pub t0: f64,
    /// The samples.
    pub values: Vec<f64>,
}

/// Parses the column `column` of CSV `text` against the time column `t` (s); `source` names
/// the text in errors. See [`parse_columns`] for the rules.
///
/// # Errors
/// [`Error::Data`] naming the source and the line (and the column).
pub fn parse_column(text: &str, source: &str, column: &str) -> Result<SampledColumn, Error> {
    let mut columns = parse_columns(text, source, &[column])?;
    columns.pop().ok_or_else(|| Error::data(source, format!("no column `{column}`")))
}

/// Parses the columns `names` of CSV `text` (every column but `t` when `names` is empty)
/// against the time column `t` (s); `source` names the text in errors. The layout rules are
/// [`crate::table`]'s, as for [`crate::parse_csv`]: columns found by header name (quotes ignored), a UTF-8 BOM,
/// CRLF line ends, blank and `#` comment lines accepted, every row as many fields as the
/// header, every used cell a finite number, `t` increasing and uniform within 0.1 % of its
/// first interval, that interval within [`mrdamp_core::PhysicalRange::SAMPLE_INTERVAL`], at
/// least 2 rows. `dt` is the mean spacing (the first spacing when the two agree to 10⁻⁹).
///
/// # Errors
/// [`Error::Data`] naming the source and the line (and the column).
pub fn parse_columns(text: &str, source: &str, names: &[&str]) -> Result<Vec<SampledColumn>, Error> {
    let example = names.first().copied().unwrap_or("x");
    let mut csv = CsvText::new(text, source, &format!("t,{example}"))?;
    let it = csv.require(&["t"])?;
    let used: Vec<usize> = if names.is_empty() {
        (0..csv.header.len()).filter(|&j| j != it && !csv.header[j].is_empty()).collect()
    } else {
        names.iter().map(|n| csv.require(&[n])).collect::<Result<_, _>>()?
    };
    if used.is_empty() {
        return Err(csv.at_header("no column besides `t`"));
    }
    let mut t = Vec::new();
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); used.len()];
    while let Some(row) = csv.next_row() {
        let row = row?;
        t.push(csv.number(&row, it, None)?);
        for (out, &j) in values.iter_mut().zip(&used) {
            out.push(csv.number(&row, j, None)?);
        }
        check_time(&t, true).map_err(|m| csv.at(row.line, format!("column {} (`t`): {m}", it + 1)))?;
    }
    let n = t.len();
    if n < 2 {
        return Err(Error::data(source, format!("{n} data rows, expected at least 2")));
    }
    let mean = (t[n - 1] - t[0]) / (n - 1) as f64;
    let first = t[1] - t[0];
    let dt = if (first - mean).abs() <= 1e-9 * mean { first } else { mean };
    Ok(used
        .iter()
        .zip(values)
        .map(|(&j, values)| SampledColumn { name: csv.header[j].to_string(), dt, t0: t[0], values })
        .collect())
}

/// Reads the column `column` of the CSV file `path`; see [`parse_column`].
///
/// # Errors
/// [`Error::Data`] naming the file when it cannot be read or is malformed.
pub fn read_column(path: &Path, column: &str) -> Result<SampledColumn, Error> {
    let text = mrdamp_core::read_text(path)?;
    parse_column(&text, &path.display().to_string(), column)
}

/// Reads the columns `names` of the CSV file `path` (every column but `t` when empty); see
/// [`parse_columns`].
///
/// # Errors
/// [`Error::Data`] naming the file when it cannot be read or is malformed.
pub fn read_columns(path: &Path, names: &[&str]) -> Result<Vec<SampledColumn>, Error> {
    let text = mrdamp_core::read_text(path)?;
    parse_columns(&text, &path.display().to_string(), names)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_named_column() {
        let text = "\u{feff}# an acceleration\r\nt,\"body_acceleration\",x\r\n0,0.5,9\r\n\r\n0.001,-0.25,9\r\n0.002,1e-3,9\r\n";
        let c = parse_column(text, "a.csv", "body_acceleration").unwrap();
        assert_eq!((c.dt, c.t0, c.values.as_slice()), (0.001, 0.0, &[0.5, -0.25, 1e-3][..]));
        assert_eq!(c.name, "body_acceleration");
    }

    #[test]
    fn errors_name_the_file_line_and_column() {
        let e = |text: &str| parse_column(text, "a.csv", "a").unwrap_err().to_string();
        assert!(
            e("t,b\n0,1\n1,2\n").contains("line 1: header is `t,b`: missing column `a`"),
            "{}",
            e("t,b\n0,1\n")
        );
        assert!(e("t,a\n0,1\n1,x\n").contains("line 3: column 2 (`a`): `x` is not a number"));
        assert!(e("t,a\n0,1\n1,2,3\n").contains("line 3: 3 fields, expected 2"));
        assert!(e("t,a\n0,1\n1,2\n3,4\n").contains("line 4: column 1 (`t`)"));
        assert!(e("t,a\n0,1\n").contains("1 data rows, expected at least 2"));
        assert!(e("").contains("empty file"));
        assert!(e("t,a\n0,1\n1,inf\n").contains("is not finite"));
        let missing = read_column(Path::new("/nonexistent/mrdamp.csv"), "a").unwrap_err().to_string();
        assert!(missing.contains("cannot read"), "{missing}");
    }

    #[test]
    fn reads_several_columns_or_all_but_t() {
        let text = "x,t,force\n1,0,10\n2,0.5,20\n3,1,30\n";
        let all = parse_columns(text, "a.csv", &[]).unwrap();
        assert_eq!(all.iter().map(|c| c.name.as_str()).collect::<Vec<_>>(), ["x", "force"]);
        assert_eq!((all[1].dt, all[1].values.as_slice()), (0.5, &[10.0, 20.0, 30.0][..]));
        let one = parse_columns(text, "a.csv", &["force", "x"]).unwrap();
        assert_eq!((one[0].name.as_str(), one[1].values[2]), ("force", 3.0));
        assert!(
            parse_columns("t\n0\n1\n", "a.csv", &[]).unwrap_err().to_string().contains("no column besides")
        );
    }
}
