//! Chebyshev polynomials of the first kind by the three-term recurrence (Appendix A) and the
//! Clenshaw sum. Neither uses `cos(n·acos ξ)` (eq 4.9), so both are defined, and
//! extrapolate smoothly, for |ξ| > 1 (the reason the thesis prefers eq 4.12).

/// Writes `T_0(ξ), …, T_{n−1}(ξ)` into `out` (`n = out.len()`) by Appendix A:
/// `T_0 = 1`, `T_1 = ξ`, `T_{n+1} = 2ξ·T_n − T_{n−1}`.
#[inline(always)]
pub fn basis(xi: f64, out: &mut [f64]) {
    let n = out.len();
    if n == 0 {
        return;
    }
    out[0] = 1.0;
    if n == 1 {
        return;
    }
    out[1] = xi;
    let two_xi = 2.0 * xi;
    for k in 2..n {
        out[k] = two_xi * out[k - 1] - out[k - 2];
    }
}

/// `T_n(ξ)` alone, by the recurrence.
pub fn chebyshev_t(n: usize, xi: f64) -> f64 {
    match n {
        0 => 1.0,
        1 => xi,
        _ => {
            let (mut a, mut b) = (1.0, xi);
            for _ in 1..n {
                let c = 2.0 * xi * b - a;
                a = b;
                b = c;
            }
            b
        }
    }
}

/// `Σ_k c_k·T_k(ξ)` by Clenshaw's recurrence: `b_k = c_k + 2ξ·b_{k+1} − b_{k+2}`
/// (`b_{n} = b_{n+1} = 0`), and the sum is `c_0 + ξ·b_1 − b_2`. Zero for empty `c`.
#[inline]
pub fn clenshaw(c: &[f64], xi: f64) -> f64 {
    let Some((&c0, rest)) = c.split_first() else {
        return 0.0;
    };
    let two_xi = 2.0 * xi;
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in rest.iter().rev() {
        let b0 = ck + two_xi * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    c0 + xi * b1 - b2
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn appendix_a_polynomials() {
        // Appendix A: T2 = 2x² − 1, T3 = 4x³ − 3x, T4 = 8x⁴ − 8x² + 1, evaluated at points
        // inside and outside [−1, 1]; the recurrence is exact to a few ulps for |x| ≤ 1.5.
        for &x in &[-1.3, -1.0, -0.4, 0.0, 0.25, 0.9, 1.0, 1.5] {
            let mut t = [0.0; 5];
            basis(x, &mut t);
            let want =
                [1.0, x, 2.0 * x * x - 1.0, 4.0 * x * x * x - 3.0 * x, 8.0 * x.powi(4) - 8.0 * x * x + 1.0];
            for k in 0..5 {
                assert!((t[k] - want[k]).abs() < 1e-13, "T{k}({x}) = {} vs {}", t[k], want[k]);
                assert!((chebyshev_t(k, x) - want[k]).abs() < 1e-13);
            }
        }
    }

    #[test]
    fn matches_eq_4_9_inside_the_interval() {
        // Inside [−1, 1] the recurrence equals cos(n·acos ξ) (eq 4.9) to round-off: the
        // recurrence is stable there, errors grow at most linearly in n (≈ n·ε).
        for n in 0..40 {
            for i in 0..=50 {
                let x = -1.0 + 2.0 * i as f64 / 50.0;
                let want = (n as f64 * x.acos()).cos();
                assert!((chebyshev_t(n, x) - want).abs() < 1e-12, "T{n}({x})");
            }
        }
    }

    #[test]
    fn clenshaw_equals_basis_sum() {
        let c = [0.3, -1.2, 0.7, 0.05, -0.4, 2.0];
        for &x in &[-1.2, -0.7, 0.1, 0.99, 1.1] {
            let mut t = [0.0; 6];
            basis(x, &mut t);
            let direct: f64 = c.iter().zip(&t).map(|(a, b)| a * b).sum();
            assert!((clenshaw(&c, x) - direct).abs() < 1e-12);
        }
        assert_eq!(clenshaw(&[], 0.3), 0.0);
        assert_eq!(clenshaw(&[2.5], 0.3), 2.5);
    }
}
