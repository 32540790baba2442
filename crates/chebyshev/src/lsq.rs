//! Least-squares Chebyshev fits to scattered data (no grid): the route for measured records
//! such as the Dyke 1996 white-noise test, whose points do not sit on quadrature nodes.

use faer::Mat;
use faer::linalg::solvers::SolveLstsq;
use mrdamp_core::{Error, Result};

use crate::basis::basis;
use crate::series::validate_shape;
use crate::{ChebyshevSeries, Range};

/// The coefficients minimising `Σ_p (F̂(x_p) − F_p)²` over the series with `terms[d]` terms per
/// variable, by a Householder QR of the `N × Π terms` design matrix (faer; in blocks of rows
/// for a long record, so that memory stays bounded: [`BLOCK_BYTES`]), whose entries are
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
    let design_row = |p: usize, row: &mut [f64]| {
        for d in 0..dim {
            basis(ranges[d].normalise(points[p * dim + d]), &mut t[d]);
        }
        tensor_row(&t, row);
    };
    let coeffs = solve_in_blocks(m, values, block_rows(m), design_row);
    mrdamp_optim::cpu::clear_upper_simd_state();
    ChebyshevSeries::new(ranges, terms, coeffs)
        .map_err(|e| Error::data("least-squares fit", format!("the solution is not usable: {e}")))
}

/// The bytes of design matrix factored at once (64 MiB): a record of any length is fitted in
/// blocks of rows, so the memory does not grow with the number of points.
const BLOCK_BYTES: usize = 64 << 20;

/// Rows per block for `m` coefficients: [`BLOCK_BYTES`] of an `m + 1`-column block, and at
/// least `2(m + 1)` rows.
fn block_rows(m: usize) -> usize {
    (BLOCK_BYTES / (8 * (m + 1))).max(2 * (m + 1))
}

/// The least-squares solution of `A x ≈ values` (`A` has `m` columns, row `p` written by
/// `design_row(p, row)`), by Householder QR in blocks of `block` rows: each block but the
/// last is factored with the right-hand side as an extra column, `[A_k | b_k] = Q [R c; 0 ρ]`,
/// and its `(m + 1) × (m + 1)` triangle is carried on top of the next block — the stacked
/// system has the same least-squares objective (`‖A_k x − b_k‖² = ‖R x − c‖² + ρ²` plus the
/// part orthogonal to `Q`'s range, which no `x` changes). The last block (the only one when
/// `values.len() ≤ block`, as for the shipped Dyke record) is solved by faer's
/// `solve_lstsq`, exactly as a single factorisation of the whole matrix.
fn solve_in_blocks(
    m: usize,
    values: &[f64],
    block: usize,
    mut design_row: impl FnMut(usize, &mut [f64]),
) -> Vec<f64> {
    let n = values.len();
    let mut row = vec![0.0; m];
    let mut carried: Option<Mat<f64>> = None;
    let mut start = 0;
    loop {
        let end = if n - start <= block { n } else { start + block };
        let top = carried.as_ref().map_or(0, Mat::nrows);
        let last = end == n;
        // The block's rows under the carried triangle; the right-hand side in column `m` of
        // an intermediate block, in its own matrix for the last.
        let mut a = Mat::<f64>::zeros(top + end - start, if last { m } else { m + 1 });
        let mut b = Mat::<f64>::zeros(if last { top + end - start } else { 0 }, 1);
        if let Some(r) = &carried {
            for i in 0..top {
                for j in i..m {
                    a[(i, j)] = r[(i, j)];
                }
                if last {
                    b[(i, 0)] = r[(i, m)];
                } else {
                    a[(i, m)] = r[(i, m)];
                }
            }
        }
        for (i, (p, value)) in (start..end).zip(&values[start..end]).enumerate() {
            let i = top + i;
            design_row(p, &mut row);
            for (j, r) in row.iter().enumerate() {
                a[(i, j)] = *r;
            }
            if last {
                b[(i, 0)] = *value;
            } else {
                a[(i, m)] = *value;
            }
        }
        if last {
            let x = a.qr().solve_lstsq(&b);
            return (0..m).map(|j| x[(j, 0)]).collect();
        }
        let qr = a.qr();
        let r = qr.thin_R();
        carried = Some(Mat::from_fn(m + 1, m + 1, |i, j| if j >= i { r[(i, j)] } else { 0.0 }));
        start = end;
    }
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
    fn blocks_give_the_single_factorisation_up_to_round_off() {
        // 500 noisy points of a 4 × 3 series, solved at once and in blocks of 40 rows (13
        // blocks): the same least-squares problem, so the same coefficients up to the round-off
        // of a well-conditioned QR (observed ≈ 1e-15; 1e-11 leaves room, and a stacking error
        // — a dropped block or a lost right-hand side — moves them by ≈ 1e-2).
        let (m, n) = (12, 500);
        let mut state = 12345u64;
        let mut noise = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let rows: Vec<Vec<f64>> = (0..n).map(|_| (0..m).map(|_| noise()).collect()).collect();
        let values: Vec<f64> = rows.iter().map(|r| r.iter().sum::<f64>() + 0.1 * noise()).collect();
        let fill = |p: usize, row: &mut [f64]| row.copy_from_slice(&rows[p]);
        let whole = solve_in_blocks(m, &values, n, fill);
        let blocked = solve_in_blocks(m, &values, 40, fill);
        for (a, b) in whole.iter().zip(&blocked) {
            assert!((a - b).abs() < 1e-11, "{a} vs {b}");
        }
        let dropped = solve_in_blocks(m, &values[..460], 40, fill);
        assert!(whole.iter().zip(&dropped).any(|(a, b)| (a - b).abs() > 1e-6));
    }

    #[test]
    fn rejects_too_few_points() {
        let r = vec![Range { min: 0.0, max: 1.0 }];
        let e = fit_least_squares(r, vec![5], &[0.1, 0.2], &[1.0, 2.0]).unwrap_err();
        assert!(e.to_string().starts_with("values.len = 2"), "{e}");
    }
}
