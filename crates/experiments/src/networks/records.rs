//! Reading damper records from CSV for training and validation (`mrdamp train`,
//! `mrdamp validate --data`).

use std::path::Path;

use mrdamp_core::Result;
use mrdamp_nn::DamperRecord;
pub use mrdamp_records::Units;
use mrdamp_records::{
    ColumnMap, DataQuality, QualityConfig, TimeGap, assess, parse_csv_resampled_with_gaps,
    read_csv_resampled_with_gaps,
};

/// A measured record and its defects.
#[derive(Clone, Debug)]
pub struct Measured {
    /// The record, in SI, resampled.
    pub record: DamperRecord,
    /// Saturated runs and offsets ([`assess`]) and the gaps of the time stamps that the
    /// resampling interpolated over ([`mrdamp_records::find_gaps`]).
    pub data_quality: DataQuality,
}

impl Measured {
    fn new((record, gaps): (DamperRecord, Vec<TimeGap>)) -> Self {
        let data_quality = assess(&record, &QualityConfig::default()).with_gaps(gaps);
        Self { record, data_quality }
    }
}

/// Reads a CSV with a header row; `columns` names the time, displacement, voltage and
/// force columns in that order ([`ColumnMap::with_names`]; the defaults are
/// [`ColumnMap::required_names`] of the units); the record is converted to SI, resampled
/// to `dt` (s) by linear interpolation ([`mrdamp_records::read_csv_resampled_with_gaps`]) and
/// assessed.
///
/// # Errors
/// [`mrdamp_core::Error::Data`] naming the file and line for a missing column, a bad number
/// or non-increasing time.
pub fn read_csv(path: &Path, columns: [&str; 4], units: Units, dt: f64) -> Result<Measured> {
    read_csv_resampled_with_gaps(path, &ColumnMap::with_names(units, columns), dt).map(Measured::new)
}

/// [`read_csv`] from text.
///
/// # Errors
/// As [`read_csv`].
pub fn parse_csv(text: &str, name: &str, columns: [&str; 4], units: Units, dt: f64) -> Result<Measured> {
    parse_csv_resampled_with_gaps(text, name, &ColumnMap::with_names(units, columns), dt).map(Measured::new)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const SI: [&str; 4] = ["t", "x", "v", "force"];
    const DYKE: [&str; 4] = ["t", "D", "Y", "F"];

    #[test]
    fn reads_si_and_dyke_columns() {
        let si: String = std::iter::once("t,x,v,force,temperature".to_string())
            .chain((0..100).map(|k| {
                format!("{},{},{},{},20", k as f64 * 1e-3, 0.001 * (k % 9) as f64, 1 + k % 2, 10 * (k + 1))
            }))
            .map(|l| l + "\n")
            .collect();
        let r = parse_csv(&si, "a.csv", SI, Units::Si, 1e-3).unwrap().record;
        assert_eq!(r.len(), 100);
        assert_eq!(r.force[..3], [10.0, 20.0, 30.0]);
        // Dyke: D in cm, sampled at 2 kHz here, resampled to 1 ms (every other row).
        let dy: String = std::iter::once("\"t\",\"D\",\"Y\",\"F\",".to_string())
            .chain(
                (0..200)
                    .map(|k| format!("{},{},2.25,{},", k as f64 * 5e-4, 1.0 + 0.5 * (k % 20) as f64, 5 + k)),
            )
            .map(|l| l + "\n")
            .collect();
        let r = parse_csv(&dy, "d.csv", DYKE, Units::Dyke, 1e-3).unwrap().record;
        assert_eq!(r.len(), 100);
        assert!((r.x[1] - 0.02).abs() < 1e-15 && (r.force[1] - 7.0).abs() < 1e-12);
        let e = parse_csv("t,x\n0,1\n", "b.csv", SI, Units::Si, 1e-3).unwrap_err();
        assert!(e.to_string().contains("missing column `v`"), "{e}");
        let e = parse_csv("t,x,v,force\n0,1,2,x\n", "c.csv", SI, Units::Si, 1e-3).unwrap_err();
        assert!(e.to_string().contains("line 2"), "{e}");
    }

    #[test]
    fn a_gap_and_a_clipped_force_are_in_the_data_quality() {
        let mut csv = String::from("t,x,v,force\n");
        for k in 0..400 {
            if (200..230).contains(&k) {
                continue; // 30 ms missing
            }
            let t = k as f64 * 1e-3;
            let f = (1000.0 * (10.0 * t).sin()).min(800.0);
            csv.push_str(&format!("{t},{},{},{f}\n", 0.01 * (10.0 * t).cos(), 1.0 + t));
        }
        let m = parse_csv(&csv, "g.csv", SI, Units::Si, 1e-3).unwrap();
        let q = &m.data_quality;
        assert_eq!(q.gaps.len(), 1, "{q:?}");
        assert_eq!((q.gaps[0].start, q.gaps[0].end), (0.199, 0.23));
        assert_eq!(q.gap_samples, 30);
        assert!(q.saturated_samples > 8 && q.saturated.iter().all(|s| s.channel == "force"), "{q:?}");
    }
}
