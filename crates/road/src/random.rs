//! The random road of thesis eq 6.23, generated exactly in discrete time.

use crate::uniform::{UniformSeries, interval_count};
use mrdamp_core::{Excitation, Result, Road, ensure_non_negative, ensure_positive};
use mrdamp_signal::{standard_normal, stream};
use serde::{Deserialize, Serialize};

/// Parameters of the random road of eq 6.23, read (SPEC §6) as `ẋ_r + ρV·x_r = w` with `w`
/// white noise of intensity `2σ²ρV` (m²/s), so that the stationary variance of `x_r` is `σ²`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomRoadConfig {
    /// `ρ` (1/m): road irregularity parameter. Thesis: 0.45 m⁻¹.
    pub rho: f64,
    /// `σ²` (m²): variance of the road irregularity. Thesis: 300 mm² = 300e-6 m².
    pub sigma2: f64,
    /// `V` (m/s): vehicle speed. Thesis: 20 m/s.
    pub speed: f64,
    /// Length of the generated record (s); past it the last value is held.
    pub duration: f64,
    /// Experiment seed; the noise is drawn from `mrdamp_signal::stream(seed, "random-road")`.
    pub seed: u64,
}

impl RandomRoadConfig {
    /// The thesis road (ρ = 0.45 1/m, σ² = 300e-6 m², V = 20 m/s) for `duration` (s).
    pub fn thesis(seed: u64, duration: f64) -> Self {
        Self { rho: 0.45, sigma2: 300e-6, speed: 20.0, duration, seed }
    }

    /// Checks `rho > 0` (1/m), `sigma2 ≥ 0` (m²), `speed` within (0, [`crate::MAX_SPEED`]] (m/s), `duration > 0` (s).
    ///
    /// # Errors
    /// [`mrdamp_core::Error::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<()> {
        ensure_positive("rho", self.rho, "1/m")?;
        ensure_non_negative("sigma2", self.sigma2, "m^2")?;
        crate::ensure_speed("speed", self.speed)?;
        ensure_positive("duration", self.duration, "s")
    }

    /// The AR(1) coefficient `φ = e^{−ρV·dt}` (dimensionless) at the sample interval `dt` (s).
    pub fn phi(&self, dt: f64) -> f64 {
        (-self.rho * self.speed * dt).exp()
    }
}

/// The random road of eq 6.23 sampled at `dt`, linearly interpolated between samples.
///
/// The Ornstein–Uhlenbeck process is discretised exactly: `x_{k+1} = φ x_k + σ √(1 − φ²) ξ_k`
/// with `φ = e^{−ρV·dt}` and `ξ_k` standard normal from `stream(seed, "random-road")`, so the
/// samples have the continuous process's autocorrelation `σ² φ^{|j|}` at every `dt`.
///
/// **Start:** `x_0 = 0`, not a draw from the stationary distribution, so that the vehicle
/// starts at rest on a level road (its static equilibrium); the variance reaches `σ²(1 − φ^{2k})`
/// after `k` samples, i.e. within 1 % of `σ²` after `2.3/(ρV)` s (0.26 s at the thesis
/// values).
///
/// Between samples the displacement is linear, the velocity (m/s) is the segment slope and
/// the acceleration is 0. The process is not differentiable, so that velocity grows like
/// `σ√(2ρV/dt)` as `dt` shrinks; use the displacement as the tyre input. Before `t = 0` the
/// road is 0, after the record its last value is held.
#[derive(Clone, Debug, PartialEq)]
pub struct RandomRoad {
    config: RandomRoadConfig,
    series: UniformSeries,
}

impl RandomRoad {
    /// The random-stream name.
    pub const STREAM: &'static str = "random-road";

    /// Generates the road of `config` at the sample interval `dt` (s).
    ///
    /// # Errors
    /// When `config` is invalid, `dt` is not finite and > 0, or the record would exceed
    /// [`crate::MAX_SAMPLES`] samples.
    pub fn new(config: RandomRoadConfig, dt: f64) -> Result<Self> {
        config.validate()?;
        let n = interval_count(config.duration, dt)?;
        let phi = config.phi(dt);
        let gain = (config.sigma2 * (1.0 - phi * phi)).sqrt();
        let mut rng = stream(config.seed, Self::STREAM);
        let mut x = Vec::with_capacity(n + 1);
        let mut xk = 0.0;
        x.push(xk);
        for _ in 0..n {
            xk = phi * xk + gain * standard_normal(&mut rng);
            x.push(xk);
        }
        Ok(Self { config, series: UniformSeries::new(dt, x) })
    }

    /// The configuration.
    pub fn config(&self) -> &RandomRoadConfig {
        &self.config
    }

    /// The samples `x_k` (m) at `t_k = k·dt`.
    pub fn samples(&self) -> &[f64] {
        self.series.samples()
    }

    /// The sample interval (s).
    pub fn dt(&self) -> f64 {
        self.series.dt()
    }
}

impl Road for RandomRoad {
    #[inline]
    fn excitation(&self, t: f64) -> Excitation {
        self.series.eval(t)
    }

    fn name(&self) -> &str {
        "random"
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn stationary_variance_and_lag_one_autocorrelation() {
        // dt = 10 ms, 10 000 s: N = 1e6 samples, φ = e^{−0.09} = 0.9139. For an AR(1) record
        // the sample variance has relative standard error sqrt(2(1+φ²)/((1−φ²)N)) = 0.0047,
        // so the 3 % tolerance is > 6 standard errors; the printed eq 6.23 (variance V²σ²)
        // or a missing √ in the gain would be off by orders of magnitude. The lag-1
        // estimate has standard error ≈ sqrt((1−φ²)/N) = 4e-4; 3e-3 is 7 of them, and still
        // separates φ from φ² (0.835) or from a dt slip.
        let dt = 0.01;
        let road = RandomRoad::new(RandomRoadConfig::thesis(2024, 10_000.0), dt).unwrap();
        let x = &road.samples()[100..]; // drop the first 1 s (9 time constants) of start-up
        let n = x.len() as f64;
        let m = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / n;
        assert!((var / 300e-6 - 1.0).abs() < 0.03, "variance {var}");
        let c1 = x.windows(2).map(|w| (w[0] - m) * (w[1] - m)).sum::<f64>() / (n - 1.0);
        let phi = road.config().phi(dt);
        assert!((c1 / var - phi).abs() < 3e-3, "lag-1 {} vs φ {phi}", c1 / var);
    }

    #[test]
    fn starts_at_rest_and_interpolates() {
        let road = RandomRoad::new(RandomRoadConfig::thesis(1, 1.0), 1e-3).unwrap();
        assert_eq!(road.samples().len(), 1001);
        assert_eq!(road.excitation(0.0).displacement, 0.0);
        assert_eq!(road.excitation(-0.1), Excitation::default());
        let x = road.samples();
        let e = road.excitation(0.0105);
        assert!((e.displacement - 0.5 * (x[10] + x[11])).abs() < 1e-15);
        assert!((e.velocity - (x[11] - x[10]) / 1e-3).abs() < 1e-9);
        assert_eq!(road.excitation(5.0).displacement, x[1000]);
    }

    #[test]
    fn validation() {
        let mut c = RandomRoadConfig::thesis(1, 1.0);
        c.rho = 0.0;
        assert!(RandomRoad::new(c, 1e-3).unwrap_err().to_string().starts_with("rho = 0"));
        let c = RandomRoadConfig::thesis(1, 1.0);
        assert!(RandomRoad::new(c, -1e-3).unwrap_err().to_string().starts_with("dt"));
        let json = r#"{"rho":0.45,"sigma2":3e-4,"speed":20,"duration":1,"seed":1,"typo":0}"#;
        assert!(serde_json::from_str::<RandomRoadConfig>(json).is_err());
    }

    proptest! {
        #[test]
        fn deterministic_per_seed_and_distinct_across_seeds(seed in any::<u64>(), other in any::<u64>()) {
            prop_assume!(seed != other);
            let make = |s| RandomRoad::new(RandomRoadConfig::thesis(s, 0.5), 1e-3).unwrap();
            let (a, b, c) = (make(seed), make(seed), make(other));
            prop_assert_eq!(a.samples(), b.samples());
            prop_assert_ne!(a.samples(), c.samples());
        }
    }
}
