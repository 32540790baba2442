//! The normalisation of eq 4.11: a physical interval mapped onto [−1, 1].

use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// A closed interval `[min, max]` of one physical variable (displacement in m, velocity in
/// m/s, voltage in V), the normalisation limits of eq 4.11.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Range {
    /// Lower normalisation limit (unit of the variable).
    pub min: f64,
    /// Upper normalisation limit (unit of the variable).
    pub max: f64,
}

impl Range {
    /// A validated interval: both ends finite and `min < max`. `field` names the variable in
    /// the error.
    pub fn new(field: &str, min: f64, max: f64) -> Result<Self> {
        let r = Self { min, max };
        r.validate(field)?;
        Ok(r)
    }

    /// The symmetric interval `[−half, half]`.
    pub fn symmetric(field: &str, half: f64) -> Result<Self> {
        Self::new(field, -half, half)
    }

    /// Checks that both ends are finite and `min < max`.
    pub fn validate(&self, field: &str) -> Result<()> {
        if !(self.min.is_finite() && self.max.is_finite() && self.min < self.max) {
            return Err(Error::invalid(
                format!("{field}.max"),
                self.max,
                format!("must be finite and > {field}.min = {} (same unit)", self.min),
            ));
        }
        Ok(())
    }

    /// Eq 4.11: `ξ = (2x − max − min)/(max − min)`, so `min ↦ −1` and `max ↦ 1`. Values
    /// outside the interval map outside [−1, 1] (the polynomial form of eq 4.12 extrapolates).
    #[inline(always)]
    pub fn normalise(&self, x: f64) -> f64 {
        (2.0 * x - self.max - self.min) / (self.max - self.min)
    }

    /// The inverse of [`Range::normalise`]: `x = (max + min)/2 + ξ·(max − min)/2`.
    #[inline]
    pub fn denormalise(&self, xi: f64) -> f64 {
        0.5 * (self.max + self.min) + 0.5 * (self.max - self.min) * xi
    }

    /// True when `min ≤ x ≤ max`.
    pub fn contains(&self, x: f64) -> bool {
        x >= self.min && x <= self.max
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn eq_4_11_maps_ends_and_centre() {
        let r = Range::new("x", -0.01, 0.03).unwrap();
        assert_eq!(r.normalise(-0.01), -1.0);
        assert_eq!(r.normalise(0.03), 1.0);
        assert!(r.normalise(0.01).abs() < 1e-15);
        assert!((r.denormalise(r.normalise(0.0123)) - 0.0123).abs() < 1e-17);
    }

    #[test]
    fn rejects_empty_and_non_finite() {
        assert!(Range::new("x", 1.0, 1.0).is_err());
        assert!(Range::new("x", 0.0, f64::NAN).is_err());
        let e = Range::new("velocity", 2.0, 1.0).unwrap_err();
        assert!(e.to_string().starts_with("velocity.max = 1"), "{e}");
    }
}
