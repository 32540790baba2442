//! Why a solver stopped, and what it reports after each iteration.

use serde::{Deserialize, Serialize};

/// Why a solver stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TerminationReason {
    /// The iteration (or generation) cap was reached.
    IterationCap,
    /// The cost at the current point is not finite.
    NonFiniteCost,
    /// The problem could not be evaluated at the current point (e.g. a replay diverged).
    EvaluationFailed,
    /// The gradient norm per residual fell below `LmConfig::min_gradient`.
    SmallGradient,
    /// The relative cost decrease of an accepted step fell below `LmConfig::ftol`.
    SmallCostDecrease,
    /// The largest step component fell below `LmConfig::xtol`.
    SmallStep,
    /// No step lowered the cost before the damping exceeded `LmConfig::damping_max`.
    DampingLimit,
    /// The validation cost did not improve for more than `LmConfig::max_fail` iterations
    /// (early stopping).
    EarlyStop,
}

impl TerminationReason {
    /// The kebab-case name, as serialised.
    pub fn name(self) -> &'static str {
        match self {
            Self::IterationCap => "iteration-cap",
            Self::NonFiniteCost => "non-finite-cost",
            Self::EvaluationFailed => "evaluation-failed",
            Self::SmallGradient => "small-gradient",
            Self::SmallCostDecrease => "small-cost-decrease",
            Self::SmallStep => "small-step",
            Self::DampingLimit => "damping-limit",
            Self::EarlyStop => "early-stop",
        }
    }
}

impl std::fmt::Display for TerminationReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What a Levenberg–Marquardt iteration did, passed to the observer after it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IterationReport {
    /// Iteration number, from 1.
    pub iteration: usize,
    /// The iteration cap.
    pub max_iterations: usize,
    /// Damping of the accepted step (or of the last one tried, if none was accepted).
    pub damping: f64,
    /// Cost `‖r‖²` at the point after the iteration.
    pub cost: f64,
    /// Validation cost there, for problems that have one.
    pub validation_cost: Option<f64>,
    /// Whether a step was accepted.
    pub accepted: bool,
    /// Cost evaluations (normal-equation formations count as one) so far.
    pub evaluations: usize,
    /// Wall time of the iteration (s).
    pub seconds: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn serialises_kebab_case_and_displays_the_same_name() {
        for r in [TerminationReason::IterationCap, TerminationReason::EarlyStop, TerminationReason::SmallStep]
        {
            let json = serde_json::to_string(&r).unwrap();
            assert_eq!(json, format!("\"{}\"", r.name()));
            assert_eq!(serde_json::from_str::<TerminationReason>(&json).unwrap(), r);
            assert_eq!(r.to_string(), r.name());
        }
        assert!(serde_json::from_str::<TerminationReason>("\"iteration cap\"").is_err());
    }
}
