//! Reading damper records from CSV for training and validation (`mrdamp train`,
//! `mrdamp validate --data`).

use std::path::Path;

use mrdamp_core::Result;
use mrdamp_nn::DamperRecord;
pub use mrdamp_records::Units;
use mrdamp_records::{ColumnMap, parse_csv_resampled, read_csv_resampled};

/// Reads a CSV with a header row; `columns` names the time, displacement, voltage and
/// force columns in that order ([`ColumnMap::with_names`]; the defaults are
/// [`ColumnMap::required_names`] of the units); the record is converted to SI and resampled
/// to `dt` (s) by linear interpolation ([`mrdamp_records::read_csv_resampled`]).
///
/// # Errors
/// [`mrdamp_core::Error::Data`] naming the file and line for a missing column, a bad number
/// or non-increasing time.
pub fn read_csv(path: &Path, columns: [&str; 4], units: Units, dt: f64) -> Result<DamperRecord> {
    read_csv_resampled(path, &ColumnMap::with_names(units, columns), dt)
}

/// [`read_csv`] from text.
///
/// # Errors
/// As [`read_csv`].
pub fn parse_csv(text: &str, name: &str, columns: [&str; 4], units: Units, dt: f64) -> Result<DamperRecord> {
    parse_csv_resampled(text, name, &ColumnMap::with_names(units, columns), dt)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const SI: [&str; 4] = ["t", "x", "v", "force"];
    const DYKE: [&str; 4] = ["t", "D", "Y", "F"];

    #[test]
    fn reads_si_and_dyke_columns() {
        let si = "t,x,v,force,temperature\n0,0.001,1,10,20\n0.001,0.002,1,20,20\n0.002,0.003,2,30,20\n";
        let r = parse_csv(si, "a.csv", SI, Units::Si, 1e-3).unwrap();
        assert_eq!(r.len(), 3);
        assert_eq!(r.force, vec![10.0, 20.0, 30.0]);
        // Dyke: D in cm, sampled at 2 kHz here, resampled to 1 ms (every other row).
        let dy = "\"t\",\"D\",\"Y\",\"F\",\n0,1.0,2.25,5,\n0.0005,1.5,2.25,6,\n0.001,2.0,2.25,7,\n";
        let r = parse_csv(dy, "d.csv", DYKE, Units::Dyke, 1e-3).unwrap();
        assert_eq!(r.len(), 2);
        assert!((r.x[1] - 0.02).abs() < 1e-15 && (r.force[1] - 7.0).abs() < 1e-12);
        let e = parse_csv("t,x\n0,1\n", "b.csv", SI, Units::Si, 1e-3).unwrap_err();
        assert!(e.to_string().contains("missing column `v`"), "{e}");
        let e = parse_csv("t,x,v,force\n0,1,2,x\n", "c.csv", SI, Units::Si, 1e-3).unwrap_err();
        assert!(e.to_string().contains("line 2"), "{e}");
    }
}
