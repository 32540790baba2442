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

/// The solution `P` of the continuous Lyapunov equation `A·P + P·Aᵀ + Q = 0` for the
/// `n × n` matrices `a` and `q` (row-major), or `None` when the sizes disagree or the
/// equation is singular (an eigenvalue pair of `A` with `λ_i + λ_j = 0`).
///
/// For a stable `A` and `Q = B·W·Bᵀ` it is the stationary covariance of `ẋ = A·x + B·w`
/// with `w` white of intensity `W`. Solved as the `n² × n²` linear system
/// `(I ⊗ A + A ⊗ I)·vec(P) = −vec(Q)` by LU with full pivoting, sequential: meant for the
/// small systems of a linear vehicle model (`n` up to a few tens). The result is symmetrised.
pub fn lyapunov(a: &[f64], q: &[f64], n: usize) -> Option<Vec<f64>> {
    use faer::linalg::solvers::Solve;
    if n == 0 || a.len() != n * n || q.len() != n * n {
        return None;
    }
    let m = n * n;
    let idx = |i: usize, j: usize| i + n * j;
    let mut k = Mat::<f64>::zeros(m, m);
    for j in 0..n {
        for i in 0..n {
            for l in 0..n {
                // (I ⊗ A): row (i, j), column (l, j) gets A[i, l].
                k[(idx(i, j), idx(l, j))] += a[i * n + l];
                // (A ⊗ I): row (i, j), column (i, l) gets A[j, l].
                k[(idx(i, j), idx(i, l))] += a[j * n + l];
            }
        }
    }
    let mut rhs = Mat::<f64>::from_fn(m, 1, |r, _| -q[(r % n) * n + r / n]);
    let lu = k.full_piv_lu();
    lu.solve_in_place(rhs.as_mut());
    clear_upper_simd_state();
    let p: Vec<f64> = (0..m).map(|r| rhs[(r, 0)]).collect();
    if p.iter().any(|v| !v.is_finite()) {
        return None;
    }
    // P[i, j] is entry idx(i, j); return row-major and symmetric.
    Some((0..m).map(|r| 0.5 * (p[idx(r / n, r % n)] + p[idx(r % n, r / n)])).collect())
}

#[cfg(test)]
mod lyapunov_tests {
    use super::lyapunov;

    /// The scalar OU process `ẋ = −a·x + w`: variance `W/(2a)`.
    #[test]
    fn scalar_and_damped_oscillator() {
        let p = lyapunov(&[-3.0], &[6.0], 1).unwrap();
        assert!((p[0] - 1.0).abs() < 1e-12);
        // ẍ + 2ζω ẋ + ω² x = w (intensity W): var x = W/(4ζω³), var ẋ = W/(4ζω), cov 0.
        let (w, z, wn) = (2.0, 0.1, 5.0);
        let a = [0.0, 1.0, -wn * wn, -2.0 * z * wn];
        let p = lyapunov(&a, &[0.0, 0.0, 0.0, w], 2).unwrap();
        assert!((p[0] - w / (4.0 * z * wn.powi(3))).abs() < 1e-12, "{p:?}");
        assert!((p[3] - w / (4.0 * z * wn)).abs() < 1e-10, "{p:?}");
        assert!(p[1].abs() < 1e-12 && p[2].abs() < 1e-12);
        // A residual check on a non-symmetric 3 × 3.
        let a = [-1.0, 2.0, 0.0, -0.5, -2.0, 1.0, 0.3, 0.0, -4.0];
        let q = [1.0, 0.2, 0.0, 0.2, 2.0, 0.1, 0.0, 0.1, 0.5];
        let p = lyapunov(&a, &q, 3).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let ap: f64 = (0..3).map(|k| a[i * 3 + k] * p[k * 3 + j]).sum();
                let pa: f64 = (0..3).map(|k| p[i * 3 + k] * a[j * 3 + k]).sum();
                assert!((ap + pa + q[i * 3 + j]).abs() < 1e-12);
            }
        }
        assert!(lyapunov(&[0.0], &[1.0], 1).is_none() && lyapunov(&[1.0; 3], &[1.0; 4], 2).is_none());
    }
}
