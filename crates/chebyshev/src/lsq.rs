//! Least-squares Chebyshev fits to scattered data (no grid): the route for measured records
//! such as the Dyke 1996 white-noise test, whose points do not sit on quadrature nodes.

use faer::Mat;
use faer::linalg::solvers::SolveLstsq;
use mrdamp_core::{Error, Result};

use crate::basis::basis;
use crate::series::validate_shape;
use crate::{ChebyshevSeries, Range};

/// The coefficients minimising `Σ_p (F̂(x_p) − F_p)²` over the series with `terms[d]` terms per
/// variable, by a Householder QR of the `N × Π terms` design matrix (faer), whose entries are
/// the products `T_k(η_p)·T_l(ω_p)·T_z(ψ_p)` (eq 4.8) with the variables normalised by
/// `ranges` (eq 4.11).
///
/// `points` is row-major `N × D` (D = `ranges.len()`; displacement m, velocity m/s, voltage
/// V), `values` the `N` forces (N). Points outside `ranges` are allowed (their `|ξ| > 1`).
///
/// # Errors
/// When the shapes disagree, a value is not finite, or there are fewer points than
/// coefficients.
pub fn fit_least_squares(
    ranges: Vec<Range>,
    terms: Vec<usize>,
    points: &[f64],
    values: &[f64],
) -> Result<ChebyshevSeries> {
    validate_shape(&ranges, &terms)?;
    let dim = ranges.len();
    let m: usize = terms.iter().product();
    if points.len() != values.len() * dim {
        return Err(Error::invalid(
            "points.len",
            points.len(),
            format!("must be values.len · dim = {} · {dim}", values.len()),
        ));
    }
    let n = values.len();
    if n < m {
        return Err(Error::invalid("values.len", n, format!("must be >= {m}, the number of coefficients")));
    }
    if let Some(i) = points.iter().position(|v| !v.is_finite()) {
        return Err(Error::invalid(format!("points[{i}]"), points[i], "must be finite"));
    }
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        return Err(Error::invalid(format!("values[{i}]"), values[i], "must be finite (N)"));
    }
    let mut t: Vec<Vec<f64>> = terms.iter().map(|&k| vec![0.0; k]).collect();
    let mut row = vec![0.0; m];
    let mut a = Mat::<f64>::zeros(n, m);
    for p in 0..n {
        for d in 0..dim {
            basis(ranges[d].normalise(points[p * dim + d]), &mut t[d]);
        }
        tensor_row(&t, &mut row);
        for (j, r) in row.iter().enumerate() {
            a[(p, j)] = *r;
        }
    }
    let b = Mat::<f64>::from_fn(n, 1, |i, _| values[i]);
    let x = a.qr().solve_lstsq(&b);
    mrdamp_optim::cpu::clear_upper_simd_state();
    let coeffs: Vec<f64> = (0..m).map(|j| x[(j, 0)]).collect();
    ChebyshevSeries::new(ranges, terms, coeffs)
        .map_err(|e| Error::data("least-squares fit", format!("the solution is not usable: {e}")))
}

/// The row-major outer product of the basis vectors `t[0] ⊗ t[1] ⊗ …` into `out`.
fn tensor_row(t: &[Vec<f64>], out: &mut [f64]) {
    out[0] = 1.0;
    let mut len = 1;
    for td in t {
        let n = td.len();
        // Expand in place from the back: out[i·n + j] = out[i]·td[j].
        for i in (0..len).rev() {
            let base = out[i];
            for j in (0..n).rev() {
                out[i * n + j] = base * td[j];
            }
        }
        len *= n;
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn tensor_row_is_row_major() {
        let t = vec![vec![1.0, 2.0], vec![1.0, 3.0, 5.0]];
        let mut out = vec![0.0; 6];
        tensor_row(&t, &mut out);
        assert_eq!(out, vec![1.0, 3.0, 5.0, 2.0, 6.0, 10.0]);
    }

    #[test]
    fn recovers_a_series_from_scattered_samples() {
        // Exact data from a known 3 × 2 series at 40 pseudo-random points: the least-squares
        // solution is the series itself, to the round-off of a well-conditioned QR (≈ 1e-14).
        let ranges = vec![Range { min: -0.01, max: 0.01 }, Range { min: -0.1, max: 0.1 }];
        let truth =
            ChebyshevSeries::new(ranges.clone(), vec![3, 2], vec![5.0, -1.0, 2.0, 0.5, -3.0, 1.5]).unwrap();
        let mut pts = Vec::new();
        let mut vals = Vec::new();
        for i in 0..40u32 {
            let a = f64::from((i * 37) % 41) / 40.0 * 2.0 - 1.0;
            let b = f64::from((i * 23) % 43) / 42.0 * 2.0 - 1.0;
            let p = [0.01 * a, 0.1 * b];
            pts.extend_from_slice(&p);
            vals.push(truth.eval(&p));
        }
        let fit = fit_least_squares(ranges, vec![3, 2], &pts, &vals).unwrap();
        for (a, b) in fit.coefficients().iter().zip(truth.coefficients()) {
            assert!((a - b).abs() < 1e-10, "{a} vs {b}");
        }
    }

    #[test]
    fn rejects_too_few_points() {
        let r = vec![Range { min: 0.0, max: 1.0 }];
        let e = fit_least_squares(r, vec![5], &[0.1, 0.2], &[1.0, 2.0]).unwrap_err();
        assert!(e.to_string().starts_with("values.len = 2"), "{e}");
    }
}
