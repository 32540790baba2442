//! Levenberg–Marquardt for small parameter vectors (d ≲ 20), with dense Cholesky.
//!
//! Minimises `½‖r(θ)‖²`: at each iteration the Jacobian `J` is formed by forward differences
//! (columns in parallel), and `(JᵀJ + λ·diag(JᵀJ)) δ = −Jᵀr` is solved (Marquardt's
//! scaling makes the step invariant to the units of θ). A step that lowers the cost is taken
//! and λ shrinks ×0.3; otherwise λ grows ×10. Stops when the relative cost decrease of an
//! accepted step is below `ftol`, the scaled step is below `xtol`, or λ exceeds 10¹⁶.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Settings of the local stage.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LmConfig {
    /// Most iterations (Jacobian evaluations).
    pub max_iterations: usize,
    /// Initial damping λ.
    pub lambda0: f64,
    /// Relative cost decrease below which an accepted step ends the fit.
    pub ftol: f64,
    /// Step size (max |δ_i|, in θ units) below which the fit ends.
    pub xtol: f64,
    /// Forward-difference step in θ units.
    pub diff_step: f64,
}

impl Default for LmConfig {
    fn default() -> Self {
        Self { max_iterations: 60, lambda0: 1e-2, ftol: 1e-10, xtol: 1e-9, diff_step: 1e-6 }
    }
}

/// The optimum.
#[derive(Clone, Debug)]
pub struct LmResult {
    /// Parameters θ at the optimum.
    pub theta: Vec<f64>,
    /// `‖r‖²` there.
    pub ssr: f64,
    /// Iterations made.
    pub iterations: usize,
    /// Residual evaluations made.
    pub evaluations: usize,
}

/// In-place Cholesky `A = LLᵀ` of the symmetric positive-definite `d×d` row-major `a`
/// (lower triangle holds L); `false` if `a` is not positive definite.
pub fn cholesky(a: &mut [f64], d: usize) -> bool {
    for j in 0..d {
        let mut s = a[j * d + j];
        for k in 0..j {
            s -= a[j * d + k] * a[j * d + k];
        }
        if !(s > 0.0 && s.is_finite()) {
            return false;
        }
        let l = s.sqrt();
        a[j * d + j] = l;
        for i in j + 1..d {
            let mut s = a[i * d + j];
            for k in 0..j {
                s -= a[i * d + k] * a[j * d + k];
            }
            a[i * d + j] = s / l;
        }
    }
    true
}

/// Solves `LLᵀx = b` with the factor from [`cholesky`].
pub fn cholesky_solve(l: &[f64], d: usize, b: &[f64]) -> Vec<f64> {
    let mut y = b.to_vec();
    for i in 0..d {
        for k in 0..i {
            y[i] -= l[i * d + k] * y[k];
        }
        y[i] /= l[i * d + i];
    }
    for i in (0..d).rev() {
        for k in i + 1..d {
            y[i] -= l[k * d + i] * y[k];
        }
        y[i] /= l[i * d + i];
    }
    y
}

/// `(JᵀJ, Jᵀr)` for the Jacobian given by columns.
pub fn normal_equations(cols: &[Vec<f64>], r: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let d = cols.len();
    let mut a = vec![0.0; d * d];
    for i in 0..d {
        for j in 0..=i {
            let s: f64 = cols[i].iter().zip(&cols[j]).map(|(p, q)| p * q).sum();
            a[i * d + j] = s;
            a[j * d + i] = s;
        }
    }
    let g = cols.iter().map(|c| c.iter().zip(r).map(|(p, q)| p * q).sum()).collect();
    (a, g)
}

/// `(JᵀJ)⁻¹` (row-major), or `None` when `JᵀJ` is not positive definite.
pub fn inverse_normal(cols: &[Vec<f64>]) -> Option<Vec<f64>> {
    let d = cols.len();
    let (mut a, _) = normal_equations(cols, &vec![0.0; cols.first().map_or(0, Vec::len)]);
    // Equilibrate: factor D⁻¹AD⁻¹ with D = sqrt(diag A) for accuracy, then undo.
    let s: Vec<f64> = (0..d).map(|i| a[i * d + i].sqrt()).collect();
    if s.iter().any(|v| !(*v > 0.0 && v.is_finite())) {
        return None;
    }
    for i in 0..d {
        for j in 0..d {
            a[i * d + j] /= s[i] * s[j];
        }
    }
    // The equilibrated matrix has a unit diagonal: a pivot below 1e-12 means a condition
    // number beyond ~1e12, i.e. numerically singular (an unidentifiable direction).
    if !cholesky(&mut a, d) || (0..d).any(|i| a[i * d + i] * a[i * d + i] < 1e-12) {
        return None;
    }
    let mut inv = vec![0.0; d * d];
    for j in 0..d {
        let mut e = vec![0.0; d];
        e[j] = 1.0;
        let col = cholesky_solve(&a, d, &e);
        for i in 0..d {
            inv[i * d + j] = col[i] / (s[i] * s[j]);
        }
    }
    Some(inv)
}

fn ssr(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

/// Forward-difference Jacobian columns of `resid` at `theta` (with `r0 = resid(theta)`);
/// `None` if a perturbed evaluation fails.
pub fn jacobian<R>(resid: &R, theta: &[f64], r0: &[f64], step: f64) -> Option<Vec<Vec<f64>>>
where
    R: Fn(&[f64]) -> Option<Vec<f64>> + Sync,
{
    (0..theta.len())
        .into_par_iter()
        .map(|j| {
            let mut t = theta.to_vec();
            let h = step * theta[j].abs().max(1.0);
            t[j] += h;
            let r = resid(&t)?;
            Some(r.iter().zip(r0).map(|(a, b)| (a - b) / h).collect())
        })
        .collect()
}

/// Minimises `‖resid(θ)‖²` from `theta0`; `resid` returns `None` where the model fails
/// (e.g. diverges), which counts as an infinitely bad step. `None` if `theta0` fails.
pub fn minimise<R>(resid: R, theta0: &[f64], cfg: &LmConfig) -> Option<LmResult>
where
    R: Fn(&[f64]) -> Option<Vec<f64>> + Sync,
{
    let d = theta0.len();
    let mut theta = theta0.to_vec();
    let mut r = resid(&theta)?;
    let mut cost = ssr(&r);
    let mut lambda = cfg.lambda0;
    let mut evaluations = 1;
    let mut iterations = 0;
    'outer: while iterations < cfg.max_iterations {
        iterations += 1;
        let Some(cols) = jacobian(&resid, &theta, &r, cfg.diff_step) else { break };
        evaluations += d;
        let (a, g) = normal_equations(&cols, &r);
        let dmax = (0..d).map(|i| a[i * d + i]).fold(0.0f64, f64::max);
        loop {
            let mut m = a.clone();
            for i in 0..d {
                m[i * d + i] += lambda * a[i * d + i].max(1e-12 * dmax).max(1e-300);
            }
            if !cholesky(&mut m, d) {
                lambda *= 10.0;
                if lambda > 1e16 {
                    break 'outer;
                }
                continue;
            }
            let step: Vec<f64> = cholesky_solve(&m, d, &g).into_iter().map(|v| -v).collect();
            let trial: Vec<f64> = theta.iter().zip(&step).map(|(t, s)| t + s).collect();
            evaluations += 1;
            let tr = resid(&trial);
            let tc = tr.as_deref().map_or(f64::INFINITY, ssr);
            if tc < cost {
                let rel = (cost - tc) / cost.max(1e-300);
                let smax = step.iter().fold(0.0f64, |m, s| m.max(s.abs()));
                theta = trial;
                if let Some(tr) = tr {
                    r = tr;
                }
                cost = tc;
                lambda = (lambda * 0.3).max(1e-12);
                if rel < cfg.ftol || smax < cfg.xtol {
                    break 'outer;
                }
                break;
            }
            lambda *= 10.0;
            if lambda > 1e16 {
                break 'outer;
            }
        }
    }
    Some(LmResult { theta, ssr: cost, iterations, evaluations })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fits_an_exponential_and_inverts_normal_equations() {
        // y = 3·exp(−0.7 t) sampled exactly: LM from far away recovers (3, 0.7).
        let t: Vec<f64> = (0..50).map(|k| k as f64 * 0.1).collect();
        let y: Vec<f64> = t.iter().map(|t| 3.0 * (-0.7 * t).exp()).collect();
        let resid = |p: &[f64]| Some(t.iter().zip(&y).map(|(t, y)| p[0] * (-p[1] * t).exp() - y).collect());
        let r = minimise(resid, &[1.0, 0.1], &LmConfig::default()).unwrap();
        assert!((r.theta[0] - 3.0).abs() < 1e-7 && (r.theta[1] - 0.7).abs() < 1e-7, "{:?}", r.theta);
        let cols = vec![vec![1.0, 0.0, 1.0], vec![0.0, 2.0, 1.0]];
        let inv = inverse_normal(&cols).unwrap();
        // JᵀJ = [[2, 1], [1, 5]], inverse = [[5, −1], [−1, 2]] / 9.
        let want = [5.0 / 9.0, -1.0 / 9.0, -1.0 / 9.0, 2.0 / 9.0];
        assert!(inv.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-14));
        assert!(inverse_normal(&[vec![1.0, 1.0], vec![2.0, 2.0]]).is_none());
    }
}
