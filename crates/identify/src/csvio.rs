//! Reading test records from CSV: the SI layout the rig writes, and the Dyke (1996) layout.

use std::io::Read;

use mrdamp_core::Error;
use serde::{Deserialize, Serialize};

use crate::record::Record;

/// The column layout and units of a CSV record.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Units {
    /// Header row with `t` (s), `x` (m), the voltage as `v` or `voltage` (V) and `force`
    /// (N); optional velocity `xdot` or `velocity` (m/s). Other columns are ignored.
    Si,
    /// The Dyke (1996) white-noise test as converted (`fixtures/data/dyke-1996`): `t` (s),
    /// `D` displacement (cm), `Y` voltage (V), `V` velocity (cm/s), `F` force (N), `fs` the
    /// sampling rate (Hz) on the first row; converted to SI on reading.
    Dyke,
}

impl std::str::FromStr for Units {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "si" => Ok(Self::Si),
            "dyke" => Ok(Self::Dyke),
            other => Err(Error::invalid("units", other, "must be `si` or `dyke`")),
        }
    }
}

fn column(headers: &csv::StringRecord, names: &[&str]) -> Option<usize> {
    headers.iter().position(|h| names.iter().any(|n| h.trim() == *n))
}

fn need(headers: &csv::StringRecord, names: &[&str], source: &str) -> Result<usize, Error> {
    column(headers, names).ok_or_else(|| {
        let have: Vec<&str> = headers.iter().collect();
        Error::data(source, format!("missing column {} (header has {have:?})", names.join(" or ")))
    })
}

/// Reads a record from CSV text in the given layout; `source` names it in errors.
///
/// The sample interval is the mean spacing of `t` ((t_last − t_0)/(N − 1)); for
/// [`Units::Dyke`] it is `1/fs` when the `fs` cell is present. Without a velocity column the
/// velocity is differentiated from `x` ([`crate::record::differentiate`]).
///
/// # Errors
/// [`Error::Data`] naming the line and column of a missing column or a cell that is not a
/// number, or when `t` is not increasing; [`Error::InvalidParameter`] from [`Record::new`].
pub fn read_record<R: Read>(reader: R, units: Units, source: &str) -> Result<Record, Error> {
    let mut rdr =
        csv::ReaderBuilder::new().has_headers(true).flexible(true).trim(csv::Trim::All).from_reader(reader);
    let headers = rdr.headers().map_err(|e| Error::data(source, format!("cannot read header: {e}")))?.clone();
    let (it, ix, iv, ixd, iforce, scale) = match units {
        Units::Si => (
            need(&headers, &["t"], source)?,
            need(&headers, &["x"], source)?,
            need(&headers, &["v", "voltage"], source)?,
            column(&headers, &["xdot", "velocity"]),
            need(&headers, &["force", "F"], source)?,
            1.0,
        ),
        Units::Dyke => (
            need(&headers, &["t"], source)?,
            need(&headers, &["D"], source)?,
            need(&headers, &["Y"], source)?,
            column(&headers, &["V"]),
            need(&headers, &["F"], source)?,
            0.01,
        ),
    };
    let ifs = if units == Units::Dyke { column(&headers, &["fs"]) } else { None };
    let (mut t, mut x, mut v, mut xd, mut f) = (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut fs = None;
    for (row, rec) in rdr.records().enumerate() {
        let line = row + 2;
        let rec = rec.map_err(|e| Error::data(source, format!("line {line}: {e}")))?;
        if rec.iter().all(|c| c.is_empty()) {
            continue;
        }
        let cell = |i: usize, name: &str| -> Result<f64, Error> {
            let text = rec.get(i).unwrap_or("");
            text.parse::<f64>().map_err(|_| {
                Error::data(source, format!("line {line}, column `{name}`: `{text}` is not a number"))
            })
        };
        t.push(cell(it, "t")?);
        x.push(cell(ix, &headers[ix])? * scale);
        v.push(cell(iv, &headers[iv])?);
        f.push(cell(iforce, &headers[iforce])?);
        if let Some(i) = ixd {
            xd.push(cell(i, &headers[i])? * scale);
        }
        if let (Some(i), None) = (ifs, fs) {
            fs = rec.get(i).and_then(|c| c.parse::<f64>().ok()).filter(|v| v.is_finite() && *v > 0.0);
        }
    }
    if t.len() < 3 {
        return Err(Error::data(source, format!("{} data rows; a record needs >= 3", t.len())));
    }
    if let Some(k) = t.windows(2).position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater)) {
        return Err(Error::data(source, format!("line {}: t = {} does not increase", k + 3, t[k + 1])));
    }
    let n = t.len();
    let dt = match fs {
        Some(fs) => 1.0 / fs,
        None => (t[n - 1] - t[0]) / (n - 1) as f64,
    };
    Record::new(dt, t[0], x, ixd.map(|_| xd), v, f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn si_and_dyke_layouts() {
        let si = "t,x,v,force\n0,0.0,1.0,10\n0.001,0.001,1.0,11\n0.002,0.002,1.0,12\n0.003,0.003,1,13\n";
        let r = read_record(si.as_bytes(), Units::Si, "si.csv").unwrap();
        assert!((r.dt - 1e-3).abs() < 1e-15 && r.len() == 4);
        assert!((r.xdot[1] - 1.0).abs() < 1e-9, "differentiated velocity {:?}", r.xdot);
        let dyke = "\"t\",\"A\",\"D\",\"Y\",\"fs\",\"V\",\"F\",\n0,1,0.5,2.25,1000,10,900,\n0.001,1,0.6,2.25,,10,901,\n0.002,1,0.7,2.25,,10,902,\n";
        let r = read_record(dyke.as_bytes(), Units::Dyke, "d.csv").unwrap();
        assert!((r.x[0] - 0.005).abs() < 1e-15 && (r.xdot[0] - 0.1).abs() < 1e-15 && r.force[2] == 902.0);
        assert!((r.dt - 1e-3).abs() < 1e-15);
    }

    #[test]
    fn errors_name_line_and_column() {
        let bad = "t,x,v,force\n0,0,1,10\n0.001,abc,1,11\n0.002,0,1,12\n";
        let e = read_record(bad.as_bytes(), Units::Si, "b.csv").unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("`x`"), "{e}");
        let e = read_record("t,x,force\n0,0,1\n".as_bytes(), Units::Si, "b.csv").unwrap_err().to_string();
        assert!(e.contains("missing column v or voltage"), "{e}");
        let e =
            read_record("t,x,v,force\n0,0,1,1\n0,0,1,1\n1,0,1,1\n".as_bytes(), Units::Si, "b").unwrap_err();
        assert!(e.to_string().contains("does not increase"), "{e}");
    }
}
