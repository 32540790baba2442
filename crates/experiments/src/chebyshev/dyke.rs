//! The Dyke 1996 white-noise test of a real MR damper (NEES-2012-1158, DOI
//! 10.4231/D3V11VM6X): reading the converted CSV and the least-squares Chebyshev fit on a
//! time split.

use std::path::Path;

use mrdamp_chebyshev::{ChebyshevSeries, Range, fit_least_squares};
use mrdamp_core::{Error, Result};
use mrdamp_records::{
    ColumnMap, DamperRecord, DataQuality, QualityConfig, assess, parse_csv_every, read_csv_every,
};
use serde::{Deserialize, Serialize};

use super::FigureOfMerit;

/// Parses the converted CSV text (`"t","A","D","Y","fs","V","F",` header; trailing comma on
/// each row) with the column layout `map` (the record's own:
/// `ColumnMap::of(Units::Dyke)`, [`mrdamp_records::Units::Dyke`]) into SI units, keeping every `decimate`-th row
/// ([`DamperRecord::subsample`]); the rows are read one by one and only the kept ones held
/// ([`parse_csv_every`]), every row checked.
///
/// # Errors
/// [`Error::Data`] naming the line for a missing column or an unparsable number, or fewer
/// than 10 rows kept.
pub fn parse_dyke(text: &str, source: &str, map: &ColumnMap, decimate: usize) -> Result<DamperRecord> {
    kept_rows(parse_csv_every(text.as_bytes(), source, map, check(decimate)?)?, source)
}

/// Reads and parses the file at `path` as [`parse_dyke`] does, line by line, with the
/// column layout `map` (the Dyke record's own, `ColumnMap::of(Units::Dyke)`, or a copy's
/// under other names or units): the memory grows with the decimated record, not with the file.
///
/// # Errors
/// [`Error::Data`] when the file cannot be read or parsed.
pub fn read_dyke(path: &Path, map: &ColumnMap, decimate: usize) -> Result<DamperRecord> {
    let name = path.display().to_string();
    kept_rows(read_csv_every(path, map, check(decimate)?)?, &name)
}

fn check(decimate: usize) -> Result<usize> {
    if decimate == 0 {
        return Err(Error::invalid("decimate", 0, "must be >= 1 (keep every n-th row)"));
    }
    Ok(decimate)
}

fn kept_rows(r: DamperRecord, source: &str) -> Result<DamperRecord> {
    if r.len() < 10 {
        return Err(Error::data(source, format!("only {} data rows", r.len())));
    }
    Ok(r)
}

/// Settings of the Dyke least-squares fit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DykeChebyshevConfig {
    /// Keep every n-th row of the ≈ 3005 Hz file (3 gives ≈ 1 kHz, the thesis's Δ = 1 ms).
    pub decimate: usize,
    /// Fraction of the record (from its start) used for training; the rest validates.
    pub train_fraction: f64,
    /// Terms per variable (displacement, velocity, voltage).
    pub terms: Vec<usize>,
    /// Normalisation limits are the training data's extremes widened by this fraction of
    /// their span on each side.
    pub margin: f64,
}

impl Default for DykeChebyshevConfig {
    fn default() -> Self {
        Self { decimate: 3, train_fraction: 2.0 / 3.0, terms: vec![10, 10, 3], margin: 0.05 }
    }
}

/// A fit on the training part and the split it used.
#[derive(Clone, Debug, PartialEq)]
pub struct DykeFit {
    /// The series (displacement m, velocity m/s, voltage V → force N).
    pub series: ChebyshevSeries,
    /// Training part.
    pub train: DamperRecord,
    /// Validation part.
    pub validation: DamperRecord,
    /// The training part's defects ([`assess`]); `saturated_excluded` tells whether its
    /// saturated samples were left out of the least-squares rows.
    pub data_quality: DataQuality,
}

/// Splits `rec` in time and fits the least-squares series on the first part, leaving out
/// the part's saturated samples ([`assess`] with [`QualityConfig::default`]) unless
/// `keep_saturated`. The normalisation ranges span every training sample (a prediction
/// stays within them on the samples left out, too).
///
/// # Errors
/// For a training fraction outside (0, 1), a split that leaves either part too small, or a
/// failed fit (fewer rows left than coefficients).
pub fn fit_dyke(rec: &DamperRecord, cfg: &DykeChebyshevConfig, keep_saturated: bool) -> Result<DykeFit> {
    if !(cfg.train_fraction > 0.0 && cfg.train_fraction < 1.0) {
        return Err(Error::invalid("train_fraction", cfg.train_fraction, "must be within (0, 1)"));
    }
    mrdamp_core::ensure_non_negative("margin", cfg.margin, "fraction of the span")?;
    let (train, validation) = split_dyke(rec, cfg)?;
    let names = ["displacement", "velocity", "voltage"];
    let ranges = [&train.x, &train.xdot, &train.voltage]
        .iter()
        .zip(names)
        .map(|(s, name)| {
            let (lo, hi) =
                s.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
            let pad = cfg.margin * (hi - lo);
            Range::new(name, lo - pad, hi + pad)
        })
        .collect::<Result<Vec<_>>>()?;
    let mut data_quality = assess(&train, &QualityConfig::default());
    let scored = data_quality.scored(!keep_saturated);
    let rows: Vec<usize> = (0..train.len()).filter(|&k| scored[k]).collect();
    let points: Vec<f64> = rows.iter().flat_map(|&k| [train.x[k], train.xdot[k], train.voltage[k]]).collect();
    let force: Vec<f64> = rows.iter().map(|&k| train.force[k]).collect();
    let series = fit_least_squares(ranges, cfg.terms.clone(), &points, &force)?;
    Ok(DykeFit { series, train, validation, data_quality })
}

/// The figures of `predicted` against the force of `part` (a part of the split), leaving
/// out the part's saturated samples ([`assess`] with [`QualityConfig::default`]) unless
/// `keep_saturated`, and the part's defects.
///
/// # Errors
/// When the lengths differ, every sample is saturated, or the force scored has zero RMS.
pub fn scored_merit(
    part: &DamperRecord,
    predicted: &[f64],
    keep_saturated: bool,
) -> Result<(FigureOfMerit, DataQuality)> {
    let mut data_quality = assess(part, &QualityConfig::default());
    let scored = data_quality.scored(!keep_saturated);
    let (reference, predicted): (Vec<f64>, Vec<f64>) = part
        .force
        .iter()
        .zip(predicted)
        .zip(&scored)
        .filter(|(_, s)| **s)
        .map(|((r, p), _)| (*r, *p))
        .unzip();
    Ok((FigureOfMerit::of(&reference, &predicted)?, data_quality))
}

/// The time split of `rec`: the first `train_fraction` of the samples, and the rest.
///
/// # Errors
/// For a fraction outside (0, 1) or a part with fewer than 10 samples.
pub fn split_dyke(rec: &DamperRecord, cfg: &DykeChebyshevConfig) -> Result<(DamperRecord, DamperRecord)> {
    if !(cfg.train_fraction > 0.0 && cfg.train_fraction < 1.0) {
        return Err(Error::invalid("train_fraction", cfg.train_fraction, "must be within (0, 1)"));
    }
    let split = (rec.len() as f64 * cfg.train_fraction).round() as usize;
    if split < 10 || rec.len() - split < 10 {
        return Err(Error::invalid(
            "train_fraction",
            cfg.train_fraction,
            "leaves fewer than 10 samples in a part",
        ));
    }
    Ok(rec.split_at(split))
}

/// The fit's prediction over `rec`.
pub fn predict(series: &ChebyshevSeries, rec: &DamperRecord) -> Vec<f64> {
    let mut e = series.evaluator();
    (0..rec.len()).map(|k| e.eval3(rec.x[k], rec.xdot[k], rec.voltage[k])).collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn dyke() -> ColumnMap {
        ColumnMap::of(mrdamp_records::Units::Dyke)
    }

    #[test]
    fn parses_units_and_decimates() {
        let text = "\"t\",\"A\",\"D\",\"Y\",\"fs\",\"V\",\"F\",\n\
                    0,1,2.0,2.25,3004.8,10,900,\n0.1,1,3.0,2.25,,20,910,\n"
            .to_string()
            + &(0..98).map(|k| format!("{},1,1.0,0.0,,-5,-100,\n", 0.2 + 0.1 * k as f64)).collect::<String>();
        let r = parse_dyke(&text, "test", &dyke(), 1).unwrap();
        assert_eq!(r.len(), 100);
        assert!((r.x[0] - 0.02).abs() < 1e-15 && (r.xdot[1] - 0.2).abs() < 1e-15 && r.force[1] == 910.0);
        assert_eq!(parse_dyke(&text, "test", &dyke(), 2).unwrap().len(), 50);
        let bad = text.replace("910", "x");
        let e = parse_dyke(&bad, "test", &dyke(), 1).unwrap_err();
        assert!(e.to_string().contains("line 3"), "{e}");
        assert!(parse_dyke("\"t\",\"D\"\n", "test", &dyke(), 1).is_err());
    }
}
