//! Least-squares problems from a residual function, with the Jacobian by finite differences.

use std::sync::Mutex;

use faer::{Mat, MatMut};
use rayon::prelude::*;

use crate::dense;
use crate::lm::LeastSquares;

/// A residual function `θ ↦ r(θ)`; `None` where it cannot be evaluated.
pub trait Residuals: Sync {
    /// The residuals at `theta`.
    fn residuals(&self, theta: &[f64]) -> Option<Vec<f64>>;
}

impl<F: Fn(&[f64]) -> Option<Vec<f64>> + Sync> Residuals for F {
    fn residuals(&self, theta: &[f64]) -> Option<Vec<f64>> {
        self(theta)
    }
}

/// A [`LeastSquares`] problem from residuals, with the Jacobian by forward differences
/// (`h_j = step·max(|θ_j|, 1)`, columns evaluated in parallel). The residuals of the last
/// evaluated point are kept, so the Jacobian at an accepted trial point costs `d` more
/// evaluations, not `d + 1`.
pub struct ForwardDifference<R> {
    residuals: R,
    parameters: usize,
    count: usize,
    step: f64,
    last: Mutex<Option<(Vec<f64>, Vec<f64>)>>,
}

impl<R: Residuals> ForwardDifference<R> {
    /// The problem of `residuals` with `parameters` parameters and `count` residuals,
    /// differentiated with relative step `step`.
    pub fn new(residuals: R, parameters: usize, count: usize, step: f64) -> Self {
        Self { residuals, parameters, count, step, last: Mutex::new(None) }
    }

    fn evaluate(&self, theta: &[f64]) -> Option<Vec<f64>> {
        if let Ok(last) = self.last.lock()
            && let Some((t, r)) = last.as_ref()
            && t.as_slice() == theta
        {
            return Some(r.clone());
        }
        let r = self.residuals.residuals(theta)?;
        if let Ok(mut last) = self.last.lock() {
            *last = Some((theta.to_vec(), r.clone()));
        }
        Some(r)
    }

    /// The forward-difference Jacobian at `theta` (one row per residual), with `r0` the
    /// residuals there; `None` if a perturbed evaluation fails.
    pub fn jacobian(&self, theta: &[f64], r0: &[f64]) -> Option<Mat<f64>> {
        let cols: Option<Vec<Vec<f64>>> = (0..theta.len())
            .into_par_iter()
            .map(|j| {
                let mut t = theta.to_vec();
                let h = self.step * theta[j].abs().max(1.0);
                t[j] += h;
                let r = self.residuals.residuals(&t)?;
                Some(r.iter().zip(r0).map(|(a, b)| (a - b) / h).collect())
            })
            .collect();
        let cols = cols?;
        Some(Mat::from_fn(r0.len(), theta.len(), |i, j| cols[j][i]))
    }
}

fn ssr(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

impl<R: Residuals> LeastSquares for ForwardDifference<R> {
    fn parameter_count(&self) -> usize {
        self.parameters
    }

    fn residual_count(&self) -> usize {
        self.count
    }

    fn cost(&self, theta: &[f64]) -> Option<f64> {
        self.evaluate(theta).map(|r| ssr(&r))
    }

    fn normal_equations(&self, theta: &[f64], jtj: MatMut<'_, f64>, jtr: &mut [f64]) -> Option<f64> {
        let r = self.evaluate(theta)?;
        let j = self.jacobian(theta, &r)?;
        dense::normal_equations(j.as_ref(), &r, jtj, jtr);
        Some(ssr(&r))
    }
}

/// The central-difference Jacobian of `residuals` at `theta` (one row per residual),
/// `h_j = step·max(|θ_j|, 1)`, columns in parallel; `None` if an evaluation fails.
pub fn central_difference_jacobian<R: Residuals>(
    residuals: &R,
    theta: &[f64],
    step: f64,
) -> Option<Mat<f64>> {
    let cols: Option<Vec<Vec<f64>>> = (0..theta.len())
        .into_par_iter()
        .map(|j| {
            let h = step * theta[j].abs().max(1.0);
            let (mut a, mut b) = (theta.to_vec(), theta.to_vec());
            a[j] += h;
            b[j] -= h;
            let (ra, rb) = (residuals.residuals(&a)?, residuals.residuals(&b)?);
            Some(ra.iter().zip(&rb).map(|(p, q)| (p - q) / (2.0 * h)).collect())
        })
        .collect();
    let cols = cols?;
    let n = cols.first().map_or(0, Vec::len);
    Some(Mat::from_fn(n, theta.len(), |i, j| cols[j][i]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn differences_match_the_analytic_jacobian() {
        let resid = |p: &[f64]| Some(vec![p[0] * p[0], p[0] * p[1], p[1].sin()]);
        let theta = [1.5, 0.3];
        let want = [[3.0, 0.0], [0.3, 1.5], [0.0, 0.3f64.cos()]];
        let central = central_difference_jacobian(&resid, &theta, 1e-5).unwrap();
        let fd = ForwardDifference::new(resid, 2, 3, 1e-7);
        let r0 = fd.evaluate(&theta).unwrap();
        let forward = fd.jacobian(&theta, &r0).unwrap();
        for i in 0..3 {
            for j in 0..2 {
                assert!((central[(i, j)] - want[i][j]).abs() < 1e-8, "central ({i},{j})");
                assert!((forward[(i, j)] - want[i][j]).abs() < 1e-6, "forward ({i},{j})");
            }
        }
    }
}
