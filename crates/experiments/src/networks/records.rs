//! Reading damper records from CSV for training and validation (`mrdamp train`,
//! `mrdamp validate --data`).

use std::path::Path;

use mrdamp_core::{Error, Result};
use mrdamp_nn::DamperRecord;
use serde::{Deserialize, Serialize};

/// Units of a CSV record.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Units {
    /// SI: `t` s, `x` m, `v` V, `force` N (the rig's records).
    Si,
    /// The Dyke 1996 file: `t` s, `D` cm, `Y` V, `F` N (displacement divided by 100).
    Dyke,
}

impl Units {
    /// The default column names `[t, x, v, force]` for these units.
    pub fn default_columns(self) -> [&'static str; 4] {
        match self {
            Self::Si => ["t", "x", "v", "force"],
            Self::Dyke => ["t", "D", "Y", "F"],
        }
    }

    fn x_scale(self) -> f64 {
        match self {
            Self::Si => 1.0,
            Self::Dyke => 0.01,
        }
    }
}

/// Reads a CSV with a header row; `columns` names the time, displacement, voltage and
/// force columns in that order (quotes around header names are ignored, empty trailing
/// fields allowed); the record is converted to SI and resampled to `dt` (s) by linear
/// interpolation.
///
/// # Errors
/// [`Error::Data`] naming the file and line for a missing column or a bad number;
/// [`Error::InvalidParameter`] for non-increasing time.
pub fn read_csv(path: &Path, columns: [&str; 4], units: Units, dt: f64) -> Result<DamperRecord> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::data(&name, e.to_string()))?;
    parse_csv(&text, &name, columns, units, dt)
}

/// [`read_csv`] from text.
///
/// # Errors
/// As [`read_csv`].
pub fn parse_csv(text: &str, name: &str, columns: [&str; 4], units: Units, dt: f64) -> Result<DamperRecord> {
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
    let header: Vec<String> = lines
        .next()
        .map(|(_, l)| l.split(',').map(|h| h.trim().trim_matches('"').to_string()).collect())
        .unwrap_or_default();
    let mut idx = [0usize; 4];
    for (i, c) in columns.iter().enumerate() {
        idx[i] = header.iter().position(|h| h == c).ok_or_else(|| {
            Error::data(name, format!("no column `{c}` in the header (columns: {})", header.join(",")))
        })?;
    }
    let mut cols: [Vec<f64>; 4] = Default::default();
    for (n, line) in lines {
        let fields: Vec<&str> = line.split(',').collect();
        for (i, &j) in idx.iter().enumerate() {
            let s = fields.get(j).map(|s| s.trim().trim_matches('"')).unwrap_or("");
            let v: f64 = s.parse().map_err(|_| {
                Error::data(name, format!("line {}: column `{}` = `{s}` is not a number", n + 1, columns[i]))
            })?;
            cols[i].push(v);
        }
    }
    if cols[0].len() < 2 {
        return Err(Error::data(name, format!("{} data rows; need >= 2", cols[0].len())));
    }
    let xs: Vec<f64> = cols[1].iter().map(|x| x * units.x_scale()).collect();
    let rec = DamperRecord::resample(&cols[0], &xs, &cols[2], &cols[3], dt)?;
    rec.validate()?;
    Ok(rec)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn reads_si_and_dyke_columns() {
        let si = "t,x,v,force,temperature\n0,0.001,1,10,20\n0.001,0.002,1,20,20\n0.002,0.003,2,30,20\n";
        let r = parse_csv(si, "a.csv", Units::Si.default_columns(), Units::Si, 1e-3).unwrap();
        assert_eq!(r.len(), 3);
        assert_eq!(r.force, vec![10.0, 20.0, 30.0]);
        // Dyke: D in cm, sampled at 2 kHz here, resampled to 1 ms (every other row).
        let dy = "\"t\",\"D\",\"Y\",\"F\",\n0,1.0,2.25,5,\n0.0005,1.5,2.25,6,\n0.001,2.0,2.25,7,\n";
        let r = parse_csv(dy, "d.csv", Units::Dyke.default_columns(), Units::Dyke, 1e-3).unwrap();
        assert_eq!(r.len(), 2);
        assert!((r.x[1] - 0.02).abs() < 1e-15 && (r.force[1] - 7.0).abs() < 1e-12);
        let e = parse_csv("t,x\n0,1\n", "b.csv", Units::Si.default_columns(), Units::Si, 1e-3).unwrap_err();
        assert!(e.to_string().contains("no column `v`"), "{e}");
        let e = parse_csv("t,x,v,force\n0,1,2,x\n", "c.csv", Units::Si.default_columns(), Units::Si, 1e-3)
            .unwrap_err();
        assert!(e.to_string().contains("line 2"), "{e}");
    }
}
