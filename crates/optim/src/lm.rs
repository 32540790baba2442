//! Levenberg–Marquardt on faer.
//!
//! Minimises the cost `‖r(θ)‖²` of a [`LeastSquares`] problem. Each iteration has the
//! problem form `JᵀJ` (lower triangle) and `Jᵀr` at θ, then tries
//! `(JᵀJ + μ·D) δ = −Jᵀr` by Cholesky (faer, sequential, so deterministic) with `D = I`
//! ([`Damping::Identity`], MATLAB's `trainlm`) or `D = diag JᵀJ` ([`Damping::Marquardt`],
//! invariant to the units of θ), multiplying μ by `damping_increase` until the cost falls
//! and by `damping_decrease` after a success. It stops with a [`TerminationReason`]: the
//! iteration cap, μ above `damping_max`, a small gradient, cost decrease or step, a failed
//! or non-finite evaluation, or — for problems with a validation cost — more than
//! `max_fail` successive iterations without a new best validation cost (early stopping;
//! the best-validation point is returned).

use std::time::Instant;

use faer::{Mat, MatMut};
use serde::{Deserialize, Serialize};

use crate::dense::Cholesky;
use crate::report::{IterationReport, TerminationReason};

/// A least-squares problem: the cost `‖r(θ)‖²` and the normal equations of its residuals.
pub trait LeastSquares {
    /// Number of parameters (the length of θ).
    fn parameter_count(&self) -> usize;
    /// Number of residuals (the gradient test divides `‖Jᵀr‖` by it).
    fn residual_count(&self) -> usize;
    /// `‖r(θ)‖²`, or `None` where the problem cannot be evaluated (an infinitely bad point).
    fn cost(&self, theta: &[f64]) -> Option<f64>;
    /// Writes the lower triangle of `JᵀJ` (with `J = ∂r/∂θ`) into `jtj` (`d × d`, any
    /// previous contents overwritten) and `Jᵀr` into `jtr`; returns `‖r(θ)‖²`, or `None`
    /// where the problem cannot be evaluated.
    fn normal_equations(&self, theta: &[f64], jtj: MatMut<'_, f64>, jtr: &mut [f64]) -> Option<f64>;
    /// The cost of θ on held-out data, for early stopping; `None` (the default) for a
    /// problem without one.
    fn validation_cost(&self, theta: &[f64]) -> Option<f64> {
        let _ = theta;
        None
    }
}

/// How the damping enters the normal equations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Damping {
    /// `JᵀJ + μI` (MATLAB's `trainlm`).
    Identity,
    /// `JᵀJ + μ·diag(JᵀJ)` (Marquardt: invariant to the units of θ), each diagonal entry
    /// floored at 10⁻¹² of the largest.
    Marquardt,
}

/// Levenberg–Marquardt settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LmConfig {
    /// Iteration cap (normal-equation formations).
    pub max_iterations: usize,
    /// How the damping enters.
    pub damping: Damping,
    /// Initial damping μ.
    pub damping_initial: f64,
    /// Factor on μ after a failed step (> 1).
    pub damping_increase: f64,
    /// Factor on μ after a successful step (< 1).
    pub damping_decrease: f64,
    /// Smallest μ after a decrease.
    pub damping_min: f64,
    /// Stop when μ exceeds this without an accepted step.
    pub damping_max: f64,
    /// Stop when `‖Jᵀr‖ / residual_count` falls below this (0: never).
    pub min_gradient: f64,
    /// Stop when an accepted step lowers the cost by a relative amount below this (0: never).
    pub ftol: f64,
    /// Stop when an accepted step's largest component `max |δ_i|` (θ units) is below this
    /// (0: never).
    pub xtol: f64,
    /// Stop after this many successive iterations without a new best validation cost
    /// (problems with a validation cost only).
    pub max_fail: usize,
}

impl LmConfig {
    /// MATLAB `trainlm`'s defaults: 100 iterations, `μ = 10⁻³·I`, ×10 / ×0.1, stop at
    /// `μ > 10¹⁰`, gradient below 10⁻¹⁰, 6 validation failures; no cost or step tests.
    pub fn trainlm() -> Self {
        Self {
            max_iterations: 100,
            damping: Damping::Identity,
            damping_initial: 1e-3,
            damping_increase: 10.0,
            damping_decrease: 0.1,
            damping_min: 1e-20,
            damping_max: 1e10,
            min_gradient: 1e-10,
            ftol: 0.0,
            xtol: 0.0,
            max_fail: 6,
        }
    }

    /// Marquardt-scaled settings for small parameter vectors: 60 iterations, `μ = 10⁻²`,
    /// ×10 / ×0.3 (floored at 10⁻¹²), stop at `μ > 10¹⁶`, a relative cost decrease below
    /// 10⁻¹⁰ or a step below 10⁻⁹.
    pub fn marquardt() -> Self {
        Self {
            max_iterations: 60,
            damping: Damping::Marquardt,
            damping_initial: 1e-2,
            damping_increase: 10.0,
            damping_decrease: 0.3,
            damping_min: 1e-12,
            damping_max: 1e16,
            min_gradient: 0.0,
            ftol: 1e-10,
            xtol: 1e-9,
            max_fail: usize::MAX,
        }
    }
}

impl Default for LmConfig {
    fn default() -> Self {
        Self::trainlm()
    }
}

/// The outcome of [`minimise`].
#[derive(Clone, Debug, PartialEq)]
pub struct LmResult {
    /// Parameters θ returned (the best-validation point for a problem with a validation cost).
    pub theta: Vec<f64>,
    /// `‖r(θ)‖²` there.
    pub cost: f64,
    /// The validation cost there, for problems that have one.
    pub validation_cost: Option<f64>,
    /// Iterations made.
    pub iterations: usize,
    /// Cost evaluations made (normal-equation formations count as one).
    pub evaluations: usize,
    /// Why it stopped.
    pub reason: TerminationReason,
}

/// Minimises the cost of `problem` from `theta0`, calling `observer` after each iteration.
/// `None` when the problem cannot be evaluated at `theta0`.
pub fn minimise<P: LeastSquares + ?Sized>(
    problem: &P,
    theta0: &[f64],
    cfg: &LmConfig,
    observer: &mut dyn FnMut(&IterationReport),
) -> Option<LmResult> {
    let d = problem.parameter_count();
    let n_res = problem.residual_count().max(1) as f64;
    let mut theta = theta0.to_vec();
    let mut jtj = Mat::<f64>::zeros(d, d);
    let mut a = Mat::<f64>::zeros(d, d);
    let mut g = vec![0.0; d];
    let mut rhs = Mat::<f64>::zeros(d, 1);
    let mut chol = Cholesky::new(d);
    let mut trial = theta.clone();
    let mut damping = cfg.damping_initial;
    let mut best = theta.clone();
    let mut best_val = problem.validation_cost(&theta);
    let has_validation = best_val.is_some();
    let mut fails = 0;
    let mut iterations = 0;
    let mut evaluations = 0;
    let mut reason = TerminationReason::IterationCap;
    // The cost at `theta`, once known.
    let mut cost_now: Option<f64> = None;
    for it in 1..=cfg.max_iterations {
        let t0 = Instant::now();
        evaluations += 1;
        let Some(cost) = problem.normal_equations(&theta, jtj.as_mut(), &mut g) else {
            if it == 1 {
                return None;
            }
            reason = TerminationReason::EvaluationFailed;
            break;
        };
        if !cost.is_finite() {
            reason = TerminationReason::NonFiniteCost;
            break;
        }
        cost_now = Some(cost);
        let gnorm = g.iter().map(|v| v * v).sum::<f64>().sqrt() / n_res;
        if gnorm < cfg.min_gradient {
            reason = TerminationReason::SmallGradient;
            break;
        }
        iterations = it;
        let dmax = (0..d).map(|i| jtj[(i, i)]).fold(0.0f64, f64::max);
        let mut accepted = false;
        let mut new_cost = cost;
        let mut step_max = f64::INFINITY;
        while damping <= cfg.damping_max {
            a.copy_from(&jtj);
            for i in 0..d {
                a[(i, i)] += match cfg.damping {
                    Damping::Identity => damping,
                    Damping::Marquardt => damping * jtj[(i, i)].max(1e-12 * dmax).max(1e-300),
                };
                rhs[(i, 0)] = -g[i];
            }
            if chol.factor(a.as_mut()) {
                chol.solve(a.as_ref(), rhs.as_mut());
                for i in 0..d {
                    trial[i] = theta[i] + rhs[(i, 0)];
                }
                evaluations += 1;
                if let Some(c) = problem.cost(&trial)
                    && c.is_finite()
                    && c < cost
                {
                    std::mem::swap(&mut theta, &mut trial);
                    step_max = (0..d).map(|i| rhs[(i, 0)].abs()).fold(0.0, f64::max);
                    new_cost = c;
                    accepted = true;
                    break;
                }
            }
            damping *= cfg.damping_increase;
        }
        cost_now = Some(new_cost);
        let validation = problem.validation_cost(&theta);
        observer(&IterationReport {
            iteration: it,
            max_iterations: cfg.max_iterations,
            damping,
            cost: new_cost,
            validation_cost: validation,
            accepted,
            evaluations,
            seconds: t0.elapsed().as_secs_f64(),
        });
        if !accepted {
            reason = TerminationReason::DampingLimit;
            break;
        }
        damping = (damping * cfg.damping_decrease).max(cfg.damping_min);
        if (cost - new_cost) < cfg.ftol * cost.max(1e-300) {
            reason = TerminationReason::SmallCostDecrease;
            break;
        }
        if step_max < cfg.xtol {
            reason = TerminationReason::SmallStep;
            break;
        }
        match (validation, best_val) {
            (Some(v), Some(b)) if !(v < b || b.is_nan()) => {
                fails += 1;
                if fails > cfg.max_fail {
                    reason = TerminationReason::EarlyStop;
                    break;
                }
            }
            _ => {
                best_val = validation;
                best.clone_from(&theta);
                fails = 0;
            }
        }
    }
    // Keep the best-validation point (the current one without validation).
    if has_validation && best != theta {
        theta = best;
        cost_now = None;
    }
    let cost = match cost_now {
        Some(c) => c,
        None => {
            evaluations += 1;
            problem.cost(&theta)?
        }
    };
    let validation_cost = problem.validation_cost(&theta);
    Some(LmResult { theta, cost, validation_cost, iterations, evaluations, reason })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::difference::ForwardDifference;

    #[test]
    fn fits_an_exponential_from_far_away() {
        // y = 3·exp(−0.7 t) sampled exactly: LM from (1, 0.1) recovers (3, 0.7).
        let t: Vec<f64> = (0..50).map(|k| k as f64 * 0.1).collect();
        let y: Vec<f64> = t.iter().map(|t| 3.0 * (-0.7 * t).exp()).collect();
        let resid = |p: &[f64]| Some(t.iter().zip(&y).map(|(t, y)| p[0] * (-p[1] * t).exp() - y).collect());
        let problem = ForwardDifference::new(resid, 2, 50, 1e-6);
        let mut seen = 0;
        let r = minimise(&problem, &[1.0, 0.1], &LmConfig::marquardt(), &mut |rep| {
            assert_eq!(rep.iteration, seen + 1);
            seen = rep.iteration;
        })
        .unwrap();
        assert!((r.theta[0] - 3.0).abs() < 1e-7 && (r.theta[1] - 0.7).abs() < 1e-7, "{:?}", r.theta);
        assert_eq!(seen, r.iterations);
        assert_ne!(r.reason, TerminationReason::IterationCap);
        let capped = LmConfig { max_iterations: 2, ..LmConfig::marquardt() };
        let r = minimise(&problem, &[1.0, 0.1], &capped, &mut |_| {}).unwrap();
        assert_eq!((r.iterations, r.reason), (2, TerminationReason::IterationCap));
        // The identity damping converges too.
        let r = minimise(&problem, &[1.0, 0.1], &LmConfig::trainlm(), &mut |_| {}).unwrap();
        assert!((r.theta[0] - 3.0).abs() < 1e-6, "{:?} {:?}", r.theta, r.reason);
    }

    #[test]
    fn a_failing_start_is_none() {
        let problem = ForwardDifference::new(|_: &[f64]| None, 1, 1, 1e-6);
        assert!(minimise(&problem, &[0.0], &LmConfig::marquardt(), &mut |_| {}).is_none());
    }
}
