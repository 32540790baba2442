//! Gauss–Chebyshev quadrature on the grid of eq 4.17: coefficients of eq 4.18 from the
//! force values at the grid points.

use std::f64::consts::PI;

use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

use crate::series::{AXIS_NAMES, strides, validate_shape};
use crate::{ChebyshevSeries, Range};

/// The `Q` Gauss–Chebyshev nodes of eq 4.17, `ξ_i = cos((2i − 1)π/(2Q))`, `i = 1 … Q`, in that
/// order (from just below +1 down to just above −1).
pub fn gauss_chebyshev_nodes(q: usize) -> Vec<f64> {
    (1..=q).map(|i| ((2 * i - 1) as f64 * PI / (2 * q) as f64).cos()).collect()
}

/// The quadrature grid of eq 4.17 in 1–3 variables: `points[d]` nodes (`Q_η, Q_ω, Q_ψ`) in
/// variable `d`, mapped to physical values by the [`Range`] of eq 4.11.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    /// Normalisation limits per variable (displacement m, velocity m/s, voltage V).
    pub ranges: Vec<Range>,
    /// Number of nodes per variable, `Q_d ≥ 1`.
    pub points: Vec<usize>,
}

impl Grid {
    /// A validated grid (1–3 variables, 1 to [`crate::MAX_TERMS`] points each).
    pub fn new(ranges: Vec<Range>, points: Vec<usize>) -> Result<Self> {
        validate_shape(&ranges, &points)?;
        Ok(Self { ranges, points })
    }

    /// Number of grid points, `Π Q_d`.
    pub fn len(&self) -> usize {
        self.points.iter().product()
    }

    /// Always false for a validated grid (kept for clippy's `len_without_is_empty`).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The normalised nodes of variable `d` (eq 4.17); empty when `d` is out of range.
    pub fn nodes(&self, d: usize) -> Vec<f64> {
        self.points.get(d).map_or_else(Vec::new, |&q| gauss_chebyshev_nodes(q))
    }

    /// The nodes of variable `d` in physical units (eq 4.11 inverted).
    pub fn physical_nodes(&self, d: usize) -> Vec<f64> {
        let Some(r) = self.ranges.get(d) else { return Vec::new() };
        self.nodes(d).into_iter().map(|xi| r.denormalise(xi)).collect()
    }

    /// Eq 4.18: the coefficients `C_klz` with `terms[d] ≤ Q_d` terms per variable from the
    /// force values at the grid points, `values` row-major over the node indices `(i, j, s)`
    /// (first variable slowest, nodes in the order of [`Grid::nodes`]):
    ///
    /// `C_klz = 8 / ((1+δ_k0)(1+δ_l0)(1+δ_z0) Q_η Q_ω Q_ψ) · Σ_ijs F(η_i, ω_j, ψ_s)
    ///          cos((2i−1)kπ/(2Q_η)) cos((2j−1)lπ/(2Q_ω)) cos((2s−1)zπ/(2Q_ψ))`
    ///
    /// (in `D` variables the prefactor is `2^D/…`). The sum separates, so it is computed as
    /// one 1-D transform per variable. With `terms = points` the series interpolates the grid
    /// values exactly (discrete orthogonality of `T_k` on the nodes).
    ///
    /// # Errors
    /// When `values.len()` is not `Π Q_d`, a value is not finite, or `terms[d] > Q_d` (higher
    /// orders alias on a `Q`-point grid).
    pub fn fit(&self, values: &[f64], terms: &[usize]) -> Result<ChebyshevSeries> {
        validate_shape(&self.ranges, terms)?;
        if values.len() != self.len() {
            return Err(Error::invalid("values.len", values.len(), format!("must be {} = Π Q", self.len())));
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(Error::invalid(format!("values[{i}]"), values[i], "must be finite (N)"));
        }
        for (d, (&t, &q)) in terms.iter().zip(&self.points).enumerate() {
            if t > q {
                return Err(Error::invalid(
                    format!("terms[{d}] ({})", AXIS_NAMES[d]),
                    t,
                    format!("must be <= the grid's {q} points in that variable"),
                ));
            }
        }
        let mut shape = self.points.clone();
        let mut data = values.to_vec();
        for d in 0..shape.len() {
            data = transform_axis(&data, &shape, d, terms[d]);
            shape[d] = terms[d];
        }
        ChebyshevSeries::new(self.ranges.clone(), terms.to_vec(), data)
    }
}

/// The 1-D discrete Chebyshev transform along `axis`: `Q` node values become `n` coefficients
/// `c_k = 2/(Q(1+δ_k0)) Σ_i f_i cos((2i−1)kπ/(2Q))`.
fn transform_axis(data: &[f64], shape: &[usize], axis: usize, n: usize) -> Vec<f64> {
    let q = shape[axis];
    // m[k][i] = 2/(Q(1+δ_k0)) cos((2i−1)kπ/(2Q)), i = 1 … Q (stored 0-based).
    let m: Vec<f64> = (0..n)
        .flat_map(|k| {
            let scale = if k == 0 { 1.0 } else { 2.0 } / q as f64;
            (1..=q).map(move |i| scale * ((2 * i - 1) as f64 * k as f64 * PI / (2 * q) as f64).cos())
        })
        .collect();
    let st = strides(shape);
    let outer: usize = shape[..axis].iter().product();
    let inner = st[axis];
    let mut out = vec![0.0; outer * n * inner];
    for o in 0..outer {
        for k in 0..n {
            let mk = &m[k * q..(k + 1) * q];
            let dst = &mut out[(o * n + k) * inner..(o * n + k + 1) * inner];
            for (i, &w) in mk.iter().enumerate() {
                let src = &data[(o * q + i) * inner..(o * q + i + 1) * inner];
                for (d, s) in dst.iter_mut().zip(src) {
                    *d += w * s;
                }
            }
        }
    }
    out
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn nodes_follow_eq_4_17() {
        let n = gauss_chebyshev_nodes(4);
        assert!((n[0] - (PI / 8.0).cos()).abs() < 1e-15);
        assert!((n[3] - (7.0 * PI / 8.0).cos()).abs() < 1e-15);
        assert!(n.windows(2).all(|w| w[0] > w[1]));
    }

    #[test]
    fn full_terms_interpolate_the_grid_values() {
        // With terms = Q in each variable the series passes through every grid value.
        let g = Grid::new(
            vec![
                Range { min: -0.01, max: 0.01 },
                Range { min: -0.2, max: 0.3 },
                Range { min: 0.5, max: 5.0 },
            ],
            vec![5, 4, 3],
        )
        .unwrap();
        let vals: Vec<f64> = (0..g.len()).map(|i| ((i * 7919) % 101) as f64 - 50.0).collect();
        let s = g.fit(&vals, &[5, 4, 3]).unwrap();
        let (x, v, u) = (g.physical_nodes(0), g.physical_nodes(1), g.physical_nodes(2));
        for i in 0..5 {
            for j in 0..4 {
                for k in 0..3 {
                    let want = vals[(i * 4 + j) * 3 + k];
                    let got = s.eval(&[x[i], v[j], u[k]]);
                    // Round-off of a 60-point transform of values ≤ 50: ≈ 1e-13.
                    assert!((got - want).abs() < 1e-11, "{got} vs {want}");
                }
            }
        }
    }

    #[test]
    fn rejects_bad_shapes() {
        let g = Grid::new(vec![Range { min: 0.0, max: 1.0 }], vec![3]).unwrap();
        assert!(g.fit(&[1.0, 2.0], &[3]).is_err());
        assert!(g.fit(&[1.0, 2.0, f64::NAN], &[3]).is_err());
        let e = g.fit(&[1.0, 2.0, 3.0], &[4]).unwrap_err();
        assert!(e.to_string().contains("terms[0]"), "{e}");
    }
}
