//! The Dyke 1996 white-noise test of a real MR damper (NEES-2012-1158, DOI
//! 10.4231/D3V11VM6X): reading the converted CSV and the least-squares Chebyshev fit on a
//! time split.

use std::path::Path;

use mrdamp_chebyshev::{ChebyshevSeries, Range, fit_least_squares};
use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// One record of the Dyke data in SI units, decimated.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DykeRecord {
    /// Time (s).
    pub t: Vec<f64>,
    /// Displacement (m) (the file's `D`, cm).
    pub x: Vec<f64>,
    /// Velocity (m/s) (the file's `V`, cm/s).
    pub v: Vec<f64>,
    /// Command voltage to the current driver (V) (the file's `Y`).
    pub voltage: Vec<f64>,
    /// Force (N) (the file's `F`).
    pub force: Vec<f64>,
}

impl DykeRecord {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }
    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
    fn slice(&self, a: usize, b: usize) -> Self {
        let s = |v: &Vec<f64>| v[a..b].to_vec();
        Self { t: s(&self.t), x: s(&self.x), v: s(&self.v), voltage: s(&self.voltage), force: s(&self.force) }
    }
}

/// Parses the converted CSV text (`"t","A","D","Y","fs","V","F",` header; trailing comma on
/// each row), keeping every `decimate`-th row.
///
/// # Errors
/// [`Error::Data`] naming the line for a missing column or an unparsable number.
pub fn parse_dyke(text: &str, source: &str, decimate: usize) -> Result<DykeRecord> {
    if decimate == 0 {
        return Err(Error::invalid("decimate", 0, "must be >= 1 (keep every n-th row)"));
    }
    let mut lines = text.lines();
    let header: Vec<String> =
        lines.next().unwrap_or("").split(',').map(|h| h.trim().trim_matches('"').to_string()).collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| Error::data(source, format!("no column `{name}` in the header")))
    };
    let (it, id, iy, iv, i_f) = (col("t")?, col("D")?, col("Y")?, col("V")?, col("F")?);
    let mut r = DykeRecord::default();
    for (n, line) in lines.enumerate() {
        if line.trim().is_empty() || n % decimate != 0 {
            continue;
        }
        let cells: Vec<&str> = line.split(',').collect();
        let num = |i: usize, name: &str| -> Result<f64> {
            let c = cells.get(i).map(|c| c.trim()).unwrap_or("");
            c.parse::<f64>().map_err(|_| {
                Error::data(source, format!("line {}: column `{name}` = `{c}` is not a number", n + 2))
            })
        };
        r.t.push(num(it, "t")?);
        r.x.push(num(id, "D")? * 1e-2);
        r.voltage.push(num(iy, "Y")?);
        r.v.push(num(iv, "V")? * 1e-2);
        r.force.push(num(i_f, "F")?);
    }
    if r.len() < 10 {
        return Err(Error::data(source, format!("only {} data rows", r.len())));
    }
    Ok(r)
}

/// Reads and parses the file at `path`.
///
/// # Errors
/// [`Error::Data`] when the file cannot be read or parsed.
pub fn read_dyke(path: &Path, decimate: usize) -> Result<DykeRecord> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::data(&name, e.to_string()))?;
    parse_dyke(&text, &name, decimate)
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
    pub train: DykeRecord,
    /// Validation part.
    pub validation: DykeRecord,
}

/// Splits `rec` in time and fits the least-squares series on the first part.
///
/// # Errors
/// For a training fraction outside (0, 1), a split that leaves either part too small, or a
/// failed fit.
pub fn fit_dyke(rec: &DykeRecord, cfg: &DykeChebyshevConfig) -> Result<DykeFit> {
    if !(cfg.train_fraction > 0.0 && cfg.train_fraction < 1.0) {
        return Err(Error::invalid("train_fraction", cfg.train_fraction, "must be within (0, 1)"));
    }
    mrdamp_core::ensure_non_negative("margin", cfg.margin, "fraction of the span")?;
    let (train, validation) = split_dyke(rec, cfg)?;
    let names = ["displacement", "velocity", "voltage"];
    let ranges = [&train.x, &train.v, &train.voltage]
        .iter()
        .zip(names)
        .map(|(s, name)| {
            let (lo, hi) =
                s.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
            let pad = cfg.margin * (hi - lo);
            Range::new(name, lo - pad, hi + pad)
        })
        .collect::<Result<Vec<_>>>()?;
    let points: Vec<f64> =
        (0..train.len()).flat_map(|k| [train.x[k], train.v[k], train.voltage[k]]).collect();
    let series = fit_least_squares(ranges, cfg.terms.clone(), &points, &train.force)?;
    Ok(DykeFit { series, train, validation })
}

/// The time split of `rec`: the first `train_fraction` of the samples, and the rest.
///
/// # Errors
/// For a fraction outside (0, 1) or a part with fewer than 10 samples.
pub fn split_dyke(rec: &DykeRecord, cfg: &DykeChebyshevConfig) -> Result<(DykeRecord, DykeRecord)> {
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
    Ok((rec.slice(0, split), rec.slice(split, rec.len())))
}

/// The fit's prediction over `rec`.
pub fn predict(series: &ChebyshevSeries, rec: &DykeRecord) -> Vec<f64> {
    let mut e = series.evaluator();
    (0..rec.len()).map(|k| e.eval3(rec.x[k], rec.v[k], rec.voltage[k])).collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn parses_units_and_decimates() {
        let text = "\"t\",\"A\",\"D\",\"Y\",\"fs\",\"V\",\"F\",\n\
                    0,1,2.0,2.25,3004.8,10,900,\n0.1,1,3.0,2.25,,20,910,\n"
            .to_string()
            + &"0.2,1,1.0,0.0,,-5,-100,\n".repeat(20);
        let r = parse_dyke(&text, "test", 1).unwrap();
        assert_eq!(r.len(), 22);
        assert!((r.x[0] - 0.02).abs() < 1e-15 && (r.v[1] - 0.2).abs() < 1e-15 && r.force[1] == 910.0);
        assert_eq!(parse_dyke(&text, "test", 2).unwrap().len(), 11);
        let bad = text.replace("910", "x");
        let e = parse_dyke(&bad, "test", 1).unwrap_err();
        assert!(e.to_string().contains("line 3"), "{e}");
        assert!(parse_dyke("\"t\",\"D\"\n", "test", 1).is_err());
    }
}
