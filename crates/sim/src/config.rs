//! Engine settings and their validation.

use mrdamp_core::{Error, ensure_positive};
use serde::{Deserialize, Serialize};

use crate::integrate;

/// The range of the controller sample interval `dt` (s): 1 µs (a fast ECU; below it a run of
/// any useful length exceeds the 10⁷ samples) to 0.1 s.
pub const DT_RANGE: (f64, f64) = (1e-6, 0.1);

/// Settings of one simulation run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimConfig {
    /// Controller sample interval Δ (s), within [`DT_RANGE`].
    pub dt: f64,
    /// RK4 sub-steps per sample (the integration step is `dt / substeps`); a floor: the engine
    /// cuts a sample finer where the damper's local stiffness needs it for stability.
    pub substeps: usize,
    /// Simulated duration (s); samples are taken at `0, dt, …, round(duration/dt)·dt`.
    pub duration: f64,
    /// Any state beyond this magnitude (SI units) counts as divergence.
    pub divergence_limit: f64,
    /// The relative damper speed (m/s) assumed when bounding the damper's fastest rate for
    /// the stability check.
    pub stability_speed: f64,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self { dt: 1e-3, substeps: 10, duration: 5.0, divergence_limit: 1e4, stability_speed: 1.0 }
    }
}

impl SimConfig {
    /// The integration step `dt / substeps` (s).
    pub fn step(&self) -> f64 {
        self.dt / self.substeps as f64
    }

    /// Number of samples after the initial one.
    pub fn samples(&self) -> usize {
        (self.duration / self.dt).round() as usize
    }

    /// Checks the settings on their own: `dt` within [`DT_RANGE`] (s), `duration` ≥ `dt` and at most
    /// 10⁷ samples, 1 ≤ `substeps` ≤ 10 000.
    pub fn validate(&self) -> Result<(), Error> {
        let (lo, hi) = DT_RANGE;
        if !(self.dt.is_finite() && (lo..=hi).contains(&self.dt)) {
            return Err(Error::invalid("dt", self.dt, format!("must be within [{lo:e}, {hi}] (s)")));
        }
        ensure_positive("duration", self.duration, "s")?;
        if self.duration < self.dt || self.duration / self.dt > 1e7 {
            return Err(Error::invalid(
                "duration",
                self.duration,
                format!("must be within [dt, 1e7·dt] = [{}, {}] (s)", self.dt, 1e7 * self.dt),
            ));
        }
        if !(1..=10_000).contains(&self.substeps) {
            return Err(Error::invalid("substeps", self.substeps, "must be within [1, 10000]"));
        }
        ensure_positive("divergence_limit", self.divergence_limit, "SI")?;
        ensure_positive("stability_speed", self.stability_speed, "m/s")?;
        mrdamp_core::PhysicalRange::VELOCITY.of("stability_speed", self.stability_speed)
    }

    /// Checks that the sub-step is stable for a system whose fastest rate is `rate` (s⁻¹):
    /// `(dt/substeps)·rate ≤` [`integrate::RK4_STABILITY`]. The error names `substeps` and
    /// the smallest valid value, and the stroke speed the damper's rate was taken at.
    pub fn check_stability(&self, rate: f64) -> Result<(), Error> {
        integrate::check_stability(self.dt, self.substeps, rate).map_err(|e| match e {
            Error::InvalidParameter { field, value, expected } => Error::InvalidParameter {
                field,
                value,
                expected: format!(
                    "{expected} (the rate is the plant's, or the damper's at stability_speed = {} m/s)",
                    self.stability_speed
                ),
            },
            other => other,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_values_named() {
        assert!(SimConfig::default().validate().is_ok());
        let e = SimConfig { dt: 0.0, ..Default::default() }.validate().unwrap_err();
        assert!(e.to_string().starts_with("dt = 0"));
        let e = SimConfig { substeps: 0, ..Default::default() }.validate().unwrap_err();
        assert!(e.to_string().starts_with("substeps = 0"));
        let e = SimConfig { substeps: 1, ..Default::default() }.check_stability(20_000.0).unwrap_err();
        assert!(e.to_string().contains("substeps >= 8"), "{e}");
    }
}
