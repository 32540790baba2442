//! The data sets of Table 4.2 and the weaving of their tests into grid forces (§4.4, last
//! paragraph): one constant-voltage surface per voltage, read at the grid points of eq 4.17.

use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

use mrdamp_records::DamperRecord;

use crate::{ChebyshevSeries, Grid, Range, SineTest, Surface, SurfacePoint};

/// Frequency of the amplitude families, `A sin(4πt)` (Hz).
pub const FAMILY_FREQUENCY: f64 = 2.0;
/// Voltage of the 2-D data sets 1 and 2 (V), Table 4.2.
pub const SET_2D_VOLTAGE: f64 = 1.5;
/// Test length of every data set (s), Table 4.2.
pub const TIME_SPAN: f64 = 2.0;

/// A data set of Table 4.2.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "set")]
pub enum DataSet {
    /// Set 1: `A sin(4πt)`, `A = (0.02 : 0.02 : 1)·10⁻² m` (50 amplitudes), 1.5 V, 2 s (2-D).
    Set1,
    /// Set 2: `A sin(2kπt)`, `k = (0.2 : 0.2 : 10) Hz` (50 frequencies), 1.5 V, 2 s (2-D).
    /// Tables 4.2 and 4.3 print no amplitude (`sin(2kπt)`); it is a parameter here (m).
    Set2 {
        /// Displacement amplitude (m): not printed in the thesis.
        amplitude: f64,
    },
    /// Set 3: set 1's 50 amplitudes at each of `V = (0.5 : 0.5 : 5) V` (3-D).
    Set3,
}

impl DataSet {
    /// The 50 amplitudes of footnote a (m).
    pub fn amplitudes() -> Vec<f64> {
        (1..=50).map(|i| f64::from(i) * 0.02e-2).collect()
    }

    /// The 50 frequencies of footnote b (Hz).
    pub fn frequencies() -> Vec<f64> {
        (1..=50).map(|i| f64::from(i) * 0.2).collect()
    }

    /// The 10 voltages of footnote c (V).
    pub fn voltages_3d() -> Vec<f64> {
        (1..=10).map(|i| f64::from(i) * 0.5).collect()
    }

    /// 2 or 3 variables.
    pub fn dim(&self) -> usize {
        if matches!(self, Self::Set3) { 3 } else { 2 }
    }

    /// Checks set 2's amplitude (finite, > 0).
    pub fn validate(&self) -> Result<()> {
        if let Self::Set2 { amplitude } = self {
            mrdamp_core::ensure_positive("set2.amplitude", *amplitude, "m")?;
        }
        Ok(())
    }

    /// Every test of the set, in the order of the footnotes (voltage slowest for set 3).
    pub fn tests(&self) -> Vec<SineTest> {
        let sine =
            |amplitude, frequency, voltage| SineTest { amplitude, frequency, voltage, duration: TIME_SPAN };
        match *self {
            Self::Set1 => {
                Self::amplitudes().into_iter().map(|a| sine(a, FAMILY_FREQUENCY, SET_2D_VOLTAGE)).collect()
            }
            Self::Set2 { amplitude } => {
                Self::frequencies().into_iter().map(|f| sine(amplitude, f, SET_2D_VOLTAGE)).collect()
            }
            Self::Set3 => Self::voltages_3d()
                .into_iter()
                .flat_map(|v| Self::amplitudes().into_iter().map(move |a| sine(a, FAMILY_FREQUENCY, v)))
                .collect(),
        }
    }

    /// The normalisation limits of eq 4.11, fixed beforehand from the tests' design envelope:
    /// `x ∈ ±A_max`, `ẋ ∈ ±2π f_max A_max`, and for set 3 `v ∈ [0.5, 5] V`.
    pub fn ranges(&self) -> Vec<Range> {
        let (a, f) = match *self {
            Self::Set1 | Self::Set3 => (0.01, FAMILY_FREQUENCY),
            Self::Set2 { amplitude } => (amplitude, 10.0),
        };
        let vmax = 2.0 * std::f64::consts::PI * f * a;
        let mut r = vec![Range { min: -a, max: a }, Range { min: -vmax, max: vmax }];
        if matches!(self, Self::Set3) {
            r.push(Range { min: 0.5, max: 5.0 });
        }
        r
    }
}

/// How the tests are woven into grid forces.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WeaveConfig {
    /// Normalisation limits (eq 4.11): displacement (m), velocity (m/s) and, in 3-D, voltage (V).
    pub ranges: Vec<Range>,
    /// Grid points per variable (`Q_η, Q_ω[, Q_ψ]`, eq 4.17).
    pub points: Vec<usize>,
    /// Samples of each record before this time (s) are left out of the surface (the start-up
    /// transient from rest); 0 keeps the whole record.
    pub settle: f64,
}

/// The result of weaving: the grid, its forces and the Chebyshev series fitted to them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WovenFit {
    /// The quadrature grid (eq 4.17).
    pub grid: Grid,
    /// Forces at the grid points (N), row-major as [`Grid::fit`] expects.
    pub grid_forces: Vec<f64>,
    /// How many grid points (of each constant-voltage surface) fell outside the convex hull
    /// of the samples and took the nearest-boundary value.
    pub outside_hull: usize,
    /// The series of eq 4.18.
    pub series: ChebyshevSeries,
}

/// Builds one constant-voltage surface from every sample after `settle` of `records`.
pub fn weave_surface(
    records: &[&DamperRecord],
    x_range: Range,
    v_range: Range,
    settle: f64,
) -> Result<Surface> {
    let mut pts = Vec::new();
    for r in records {
        r.validate()?;
        let skip = (settle / r.dt).round() as usize;
        pts.extend((skip..r.len()).map(|k| SurfacePoint { x: r.x[k], xdot: r.xdot[k], force: r.force[k] }));
    }
    Surface::new(&pts, x_range, v_range)
}

/// Weaves constant-voltage `records` into the grid forces of `cfg` and fits `terms` (eq 4.18).
///
/// 2-D (`cfg.ranges.len() == 2`): one surface from all records. 3-D: one surface per
/// distinct record voltage; the grid force at a voltage node `v_s` is interpolated linearly
/// in voltage between the two surfaces that bracket it (exact when a surface sits at `v_s`;
/// nodes beyond the outermost surfaces take the outermost surface).
///
/// # Errors
/// When a record is inconsistent or not at constant voltage, a surface is degenerate, 3-D
/// has fewer than two voltages, or `terms` exceeds the grid.
pub fn weave_fit(records: &[DamperRecord], cfg: &WeaveConfig, terms: &[usize]) -> Result<WovenFit> {
    let grid = Grid::new(cfg.ranges.clone(), cfg.points.clone())?;
    mrdamp_core::ensure_non_negative("settle", cfg.settle, "s")?;
    let (xs, vs) = (grid.physical_nodes(0), grid.physical_nodes(1));
    let read = |s: &Surface, out: &mut Vec<f64>| {
        let mut outside = 0;
        for &x in &xs {
            for &v in &vs {
                if !s.contains(x, v) {
                    outside += 1;
                }
                out.push(s.value(x, v));
            }
        }
        outside
    };
    let (grid_forces, outside_hull) = if grid.ranges.len() == 2 {
        let s = weave_surface(&records.iter().collect::<Vec<_>>(), cfg.ranges[0], cfg.ranges[1], cfg.settle)?;
        let mut f = Vec::with_capacity(grid.len());
        let o = read(&s, &mut f);
        (f, o)
    } else {
        let levels = voltage_levels(records)?;
        let mut planes = Vec::with_capacity(levels.len());
        let mut outside = 0;
        for (v, group) in &levels {
            let s = weave_surface(group, cfg.ranges[0], cfg.ranges[1], cfg.settle)?;
            let mut f = Vec::with_capacity(xs.len() * vs.len());
            outside = outside.max(read(&s, &mut f));
            planes.push((*v, f));
        }
        let us = grid.physical_nodes(2);
        let mut f = vec![0.0; grid.len()];
        let nu = us.len();
        for (s, &u) in us.iter().enumerate() {
            let (lo, hi, w) = bracket(&planes, u);
            for (ij, out) in f.iter_mut().skip(s).step_by(nu).enumerate() {
                *out = (1.0 - w) * planes[lo].1[ij] + w * planes[hi].1[ij];
            }
        }
        (f, outside)
    };
    let series = grid.fit(&grid_forces, terms)?;
    Ok(WovenFit { grid, grid_forces, outside_hull, series })
}

type Levels<'a> = Vec<(f64, Vec<&'a DamperRecord>)>;

/// The records grouped by their (constant) voltage, ascending.
fn voltage_levels(records: &[DamperRecord]) -> Result<Levels<'_>> {
    let mut levels: Levels<'_> = Vec::new();
    for (i, r) in records.iter().enumerate() {
        r.validate()?;
        let Some(&v) = r.voltage.first() else {
            return Err(Error::invalid(format!("records[{i}].len"), 0, "must be >= 1 (samples)"));
        };
        if r.voltage.iter().any(|u| (u - v).abs() > 1e-9) {
            return Err(Error::invalid(
                format!("records[{i}].voltage"),
                v,
                "must be constant over the test (V)",
            ));
        }
        match levels.iter_mut().find(|(u, _)| (u - v).abs() <= 1e-9) {
            Some((_, g)) => g.push(r),
            None => levels.push((v, vec![r])),
        }
    }
    if levels.len() < 2 {
        return Err(Error::invalid(
            "records",
            levels.len(),
            "a 3-D fit needs tests at >= 2 distinct voltages",
        ));
    }
    levels.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(levels)
}

/// Indices of the planes bracketing `u` and the weight of the upper one.
fn bracket(planes: &[(f64, Vec<f64>)], u: f64) -> (usize, usize, f64) {
    let last = planes.len() - 1;
    if u <= planes[0].0 {
        return (0, 0, 0.0);
    }
    if u >= planes[last].0 {
        return (last, last, 0.0);
    }
    let hi = planes.iter().position(|(v, _)| *v >= u).unwrap_or(last);
    let lo = hi.saturating_sub(1);
    let w = (u - planes[lo].0) / (planes[hi].0 - planes[lo].0);
    (lo, hi, w)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn table_4_2_sizes_and_limits() {
        let a = DataSet::amplitudes();
        assert_eq!(a.len(), 50);
        assert!((a[0] - 0.0002).abs() < 1e-15 && (a[49] - 0.01).abs() < 1e-15);
        let f = DataSet::frequencies();
        assert!((f[0] - 0.2).abs() < 1e-15 && (f[49] - 10.0).abs() < 1e-12);
        assert_eq!(DataSet::Set3.tests().len(), 500);
        assert_eq!(DataSet::Set3.tests()[50].voltage, 1.0);
        let r = DataSet::Set1.ranges();
        assert!((r[1].max - 0.04 * std::f64::consts::PI).abs() < 1e-15);
        assert!(DataSet::Set2 { amplitude: -1.0 }.validate().is_err());
    }

    fn planar_record(voltage: f64, a: f64) -> DamperRecord {
        // A loop x = a sin θ, v = 10 a cos θ with the planar force 1000 x + 50 v + 100 voltage.
        let n = 400;
        let th: Vec<f64> = (0..n).map(|k| k as f64 * std::f64::consts::TAU / n as f64).collect();
        let x: Vec<f64> = th.iter().map(|t| a * t.sin()).collect();
        let v: Vec<f64> = th.iter().map(|t| 10.0 * a * t.cos()).collect();
        let force = x.iter().zip(&v).map(|(x, v)| 1000.0 * x + 50.0 * v + 100.0 * voltage).collect();
        DamperRecord::new(1e-3, 0.0, x, Some(v), vec![voltage; n], force).unwrap()
    }

    #[test]
    fn weaving_a_planar_force_recovers_it() {
        // A force linear in x, v and voltage is reproduced exactly by linear interpolation in
        // (x, v) and in voltage, inside the hull; the corners outside the hull break linearity,
        // so only hull-interior points are compared, to round-off.
        let recs: Vec<DamperRecord> = [1.0, 2.0, 4.0]
            .iter()
            .flat_map(|&u| (1..=10).map(move |i| planar_record(u, 0.001 * f64::from(i))))
            .collect();
        let cfg = WeaveConfig {
            ranges: vec![
                Range { min: -0.01, max: 0.01 },
                Range { min: -0.1, max: 0.1 },
                Range { min: 1.0, max: 4.0 },
            ],
            points: vec![6, 6, 4],
            settle: 0.0,
        };
        let fit = weave_fit(&recs, &cfg, &[6, 6, 4]).unwrap();
        assert!(fit.outside_hull > 0);
        let (xs, vs, us) =
            (fit.grid.physical_nodes(0), fit.grid.physical_nodes(1), fit.grid.physical_nodes(2));
        for (i, x) in xs.iter().enumerate() {
            for (j, v) in vs.iter().enumerate() {
                if (x / 0.01).powi(2) + (v / 0.1).powi(2) > 0.95 {
                    continue;
                }
                for (s, u) in us.iter().enumerate() {
                    let got = fit.grid_forces[(i * 6 + j) * 4 + s];
                    let want = 1000.0 * x + 50.0 * v + 100.0 * u;
                    assert!((got - want).abs() < 1e-9, "{got} vs {want}");
                }
            }
        }
        let mut bad = recs[0].clone();
        bad.voltage[3] = 9.0;
        assert!(weave_fit(&[bad, recs[1].clone()], &cfg, &[6, 6, 4]).is_err());
    }
}
