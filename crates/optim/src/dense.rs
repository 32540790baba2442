//! Dense linear algebra on faer for the solvers: `JᵀJ` products, Cholesky solves and the
//! inverse of `JᵀJ` for covariances. Every faer call is followed by
//! [`crate::cpu::clear_upper_simd_state`].

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt;
use faer::linalg::matmul::triangular::{BlockStructure, matmul};
use faer::{Accum, Mat, MatMut, MatRef, Par};

use crate::cpu::clear_upper_simd_state;

/// `dst += jt·jtᵀ` on the lower triangle (including the diagonal) of `dst`, sequential
/// (deterministic). `jt` is the transposed Jacobian block, one column per residual.
pub fn syrk_lower(dst: MatMut<'_, f64>, jt: MatRef<'_, f64>) {
    matmul(
        dst,
        BlockStructure::TriangularLower,
        Accum::Add,
        jt,
        BlockStructure::Rectangular,
        jt.transpose(),
        BlockStructure::Rectangular,
        1.0,
        Par::Seq,
    );
    clear_upper_simd_state();
}

/// Scratch space for sequential (deterministic) Cholesky factorisations and solves of one
/// dimension, allocated once.
pub struct Cholesky {
    buf: MemBuffer,
}

impl Cholesky {
    /// Scratch for `dim × dim` systems with one right-hand side.
    pub fn new(dim: usize) -> Self {
        let req = llt::factor::cholesky_in_place_scratch::<f64>(dim, Par::Seq, Default::default())
            .or(llt::solve::solve_in_place_scratch::<f64>(dim, dim.max(1), Par::Seq));
        Self { buf: MemBuffer::new(req) }
    }

    /// Factors the symmetric positive-definite `a` (its lower triangle is read) in place into
    /// `L` (lower triangle); `false` if `a` is not numerically positive definite.
    pub fn factor(&mut self, a: MatMut<'_, f64>) -> bool {
        let ok = llt::factor::cholesky_in_place(
            a,
            Default::default(),
            Par::Seq,
            MemStack::new(&mut self.buf),
            Default::default(),
        )
        .is_ok();
        clear_upper_simd_state();
        ok
    }

    /// Solves `LLᵀx = b` in place (`rhs` holds `b`, then `x`) with the factor from
    /// [`Cholesky::factor`].
    pub fn solve(&mut self, l: MatRef<'_, f64>, rhs: MatMut<'_, f64>) {
        llt::solve::solve_in_place(l, rhs, Par::Seq, MemStack::new(&mut self.buf));
        clear_upper_simd_state();
    }
}

/// The lower triangle of `JᵀJ` and `Jᵀr` for the Jacobian `j` (one row per residual),
/// written into `jtj` (overwritten) and `jtr`.
pub fn normal_equations(j: MatRef<'_, f64>, r: &[f64], mut jtj: MatMut<'_, f64>, jtr: &mut [f64]) {
    jtj.fill(0.0);
    syrk_lower(jtj.as_mut(), j.transpose());
    for (c, g) in jtr.iter_mut().enumerate() {
        *g = j.col(c).iter().zip(r).map(|(a, b)| a * b).sum();
    }
}

/// `(JᵀJ)⁻¹` for the Jacobian `j` (one row per residual), or `None` when `JᵀJ` is not
/// positive definite or its condition number exceeds ≈ 10¹² (an unidentifiable direction).
///
/// `JᵀJ` is equilibrated first (`D⁻¹ JᵀJ D⁻¹`, `D = sqrt(diag JᵀJ)`, so the factored matrix
/// has a unit diagonal) for accuracy; a Cholesky pivot `L_ii² < 10⁻¹²` then means singular.
pub fn inverse_normal(j: MatRef<'_, f64>) -> Option<Mat<f64>> {
    let d = j.ncols();
    let mut a = Mat::<f64>::zeros(d, d);
    syrk_lower(a.as_mut(), j.transpose());
    let s: Vec<f64> = (0..d).map(|i| a[(i, i)].sqrt()).collect();
    if s.iter().any(|v| !(*v > 0.0 && v.is_finite())) {
        return None;
    }
    for c in 0..d {
        for r in c..d {
            a[(r, c)] /= s[r] * s[c];
        }
    }
    let mut chol = Cholesky::new(d);
    if !chol.factor(a.as_mut()) || (0..d).any(|i| a[(i, i)] * a[(i, i)] < 1e-12) {
        return None;
    }
    let mut inv = Mat::<f64>::identity(d, d);
    chol.solve(a.as_ref(), inv.as_mut());
    Some(Mat::from_fn(d, d, |r, c| inv[(r, c)] / (s[r] * s[c])))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverts_normal_equations_and_detects_singularity() {
        // J = [[1, 0], [0, 2], [1, 1]]: JᵀJ = [[2, 1], [1, 5]], inverse = [[5, −1], [−1, 2]] / 9.
        let j = Mat::from_fn(3, 2, |r, c| [[1.0, 0.0], [0.0, 2.0], [1.0, 1.0]][r][c]);
        let inv = inverse_normal(j.as_ref()).unwrap();
        let want = [[5.0 / 9.0, -1.0 / 9.0], [-1.0 / 9.0, 2.0 / 9.0]];
        for r in 0..2 {
            for c in 0..2 {
                assert!((inv[(r, c)] - want[r][c]).abs() < 1e-14, "({r},{c}) {}", inv[(r, c)]);
            }
        }
        let singular = Mat::from_fn(2, 2, |r, _| [1.0, 2.0][r]);
        assert!(inverse_normal(singular.as_ref()).is_none());
        let mut jtj = Mat::<f64>::zeros(2, 2);
        let mut jtr = vec![0.0; 2];
        normal_equations(j.as_ref(), &[1.0, 1.0, 1.0], jtj.as_mut(), &mut jtr);
        assert_eq!((jtj[(0, 0)], jtj[(1, 0)], jtj[(1, 1)]), (2.0, 1.0, 5.0));
        assert_eq!(jtr, vec![2.0, 3.0]);
    }
}
