//! The single bump of thesis eq 6.22.

use mrdamp_core::{Excitation, Result, Road, ensure_non_negative, ensure_positive};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Parameters of the bump of eq 6.22.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BumpParams {
    /// `a` (m): half the bump height (the road rises to `2a`). Thesis: 0.035 m.
    pub amplitude: f64,
    /// `d` (m): length of the bump along the road. Thesis: 0.8 m.
    pub width: f64,
    /// `V` (m/s): vehicle speed. Thesis: `V₀` = 0.856 m/s, also 2V₀ and 4V₀ (Table 6.5).
    pub speed: f64,
    /// `t₀` (s): time at which the tyre reaches the bump. Thesis: 0.5 s.
    pub start: f64,
}

impl BumpParams {
    /// The thesis speed `V₀` (m/s) of section 6.5.1.
    pub const THESIS_SPEED: f64 = 0.856;

    /// The thesis bump (a = 0.035 m, d = 0.8 m, t₀ = 0.5 s) driven over at `speed` (m/s).
    pub fn thesis(speed: f64) -> Self {
        Self { amplitude: 0.035, width: 0.8, speed, start: 0.5 }
    }

    /// Checks every field: `amplitude ≥ 0` (m), `width > 0` (m), `speed` within (0, [`crate::MAX_SPEED`]] (m/s),
    /// `start ≥ 0` (s), all finite.
    ///
    /// # Errors
    /// [`mrdamp_core::Error::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<()> {
        ensure_non_negative("amplitude", self.amplitude, "m")?;
        ensure_positive("width", self.width, "m")?;
        crate::ensure_speed("speed", self.speed)?;
        ensure_non_negative("start", self.start, "s")
    }

    /// `ω_r = 2πV/d` (rad/s): 6.72 rad/s (1.07 Hz) at the thesis speed.
    pub fn omega(&self) -> f64 {
        2.0 * PI * self.speed / self.width
    }

    /// Time the tyre spends on the bump, `d/V` (s).
    pub fn duration(&self) -> f64 {
        self.width / self.speed
    }
}

/// The bump of eq 6.22: `x_r = a (1 − cos(ω_r (t − t₀)))` for `t₀ ≤ t ≤ t₀ + d/V`, else 0,
/// with its analytic velocity `a ω_r sin(ω_r (t − t₀))` (m/s) and acceleration
/// `a ω_r² cos(ω_r (t − t₀))` (m/s²) on the bump and 0 off it.
///
/// Displacement and velocity are continuous; the acceleration jumps by `a ω_r²` at both
/// ends, as eq 6.22 implies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bump {
    params: BumpParams,
    omega: f64,
    end: f64,
}

impl Bump {
    /// A bump with validated `params`.
    ///
    /// # Errors
    /// As [`BumpParams::validate`].
    pub fn new(params: BumpParams) -> Result<Self> {
        params.validate()?;
        Ok(Self { params, omega: params.omega(), end: params.start + params.duration() })
    }

    /// The thesis bump at `speed` (m/s), see [`BumpParams::thesis`].
    ///
    /// # Errors
    /// When `speed` is not finite and > 0.
    pub fn thesis(speed: f64) -> Result<Self> {
        Self::new(BumpParams::thesis(speed))
    }

    /// The parameters.
    pub fn params(&self) -> &BumpParams {
        &self.params
    }

    /// Time (s) at which the tyre leaves the bump, `t₀ + d/V`.
    pub fn end_time(&self) -> f64 {
        self.end
    }
}

impl Road for Bump {
    fn excitation(&self, t: f64) -> Excitation {
        if !(t >= self.params.start && t <= self.end) {
            return Excitation::default();
        }
        let (a, w) = (self.params.amplitude, self.omega);
        let (s, c) = (w * (t - self.params.start)).sin_cos();
        Excitation { displacement: a * (1.0 - c), velocity: a * w * s, acceleration: a * w * w * c }
    }

    fn name(&self) -> &str {
        "bump"
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn thesis_values() {
        let b = Bump::thesis(BumpParams::THESIS_SPEED).unwrap();
        // ω_r = 2π·0.856/0.8 = 6.7230 rad/s, quoted as 6.72 rad/s in section 6.5.1.
        assert!((b.params().omega() - 6.72).abs() < 5e-3);
        let mid = b.params().start + b.params().duration() / 2.0;
        assert!((b.excitation(mid).displacement - 0.07).abs() < 1e-15);
        assert_eq!(b.excitation(0.49), Excitation::default());
        assert_eq!(b.excitation(b.end_time() + 1e-9), Excitation::default());
        assert_eq!(b.excitation(0.5).displacement, 0.0);
        assert_eq!(b.name(), "bump");
    }

    #[test]
    fn derivatives_match_finite_differences() {
        // Central differences with h = 1e-6 s: truncation error ~ h²·|x'''| ≈ 1e-12·10 and
        // round-off ~ 1e-16/h ≈ 1e-10, so 1e-7 is a safe bound that a wrong factor ω misses.
        let b = Bump::thesis(2.0 * BumpParams::THESIS_SPEED).unwrap();
        let h = 1e-6;
        for i in 1..50 {
            let t = 0.5 + b.params().duration() * i as f64 / 50.0;
            let (m, p, e) = (b.excitation(t - h), b.excitation(t + h), b.excitation(t));
            assert!(((p.displacement - m.displacement) / (2.0 * h) - e.velocity).abs() < 1e-7);
            assert!(((p.velocity - m.velocity) / (2.0 * h) - e.acceleration).abs() < 1e-6);
        }
    }

    #[test]
    fn validation_names_the_field() {
        let e = Bump::thesis(0.0).unwrap_err();
        assert_eq!(e.to_string(), "speed = 0: 0 m/s is outside the physical range [0.01, 100] m/s");
        let bad = BumpParams { width: f64::NAN, ..BumpParams::thesis(1.0) };
        assert!(Bump::new(bad).unwrap_err().to_string().starts_with("width = NaN"));
        let bad = BumpParams { amplitude: -0.01, ..BumpParams::thesis(1.0) };
        assert!(Bump::new(bad).unwrap_err().to_string().starts_with("amplitude"));
    }

    proptest! {
        #[test]
        fn displacement_within_zero_and_2a(
            a in 0.0f64..0.2, d in 0.05f64..5.0, v in 0.1f64..40.0, t0 in 0.0f64..2.0, t in -1.0f64..10.0,
        ) {
            let b = Bump::new(BumpParams { amplitude: a, width: d, speed: v, start: t0 }).unwrap();
            let e = b.excitation(t);
            prop_assert!(e.displacement >= 0.0 && e.displacement <= 2.0 * a);
            // |velocity| ≤ a ω and |acceleration| ≤ a ω² (1e-12 relative covers round-off).
            let w = 2.0 * PI * v / d;
            prop_assert!(e.velocity.abs() <= a * w * (1.0 + 1e-12));
            prop_assert!(e.acceleration.abs() <= a * w * w * (1.0 + 1e-12));
        }
    }
}
