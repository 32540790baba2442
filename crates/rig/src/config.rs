//! Rig settings, their defaults and validation.

use mrdamp_core::{Error, Result, ensure_positive, ensure_range};
use serde::{Deserialize, Serialize};

use crate::TemperatureLaw;

/// Load-cell full scale (N) assumed for the Lord RD-1005-3 on the ESH machine.
///
/// The thesis does not state its load cell. Lord's product bulletin rates the RD-1005-3 at
/// more than 2224 N (500 lbf) at 51 mm/s and 1 A, and the thesis's training record
/// (Fig 5.4) peaks around ±1.5–2 kN; a 2.5 kN range is the smallest round range above both.
/// This is our choice, not a thesis number.
pub const RD_1005_3_FULL_SCALE: f64 = 2500.0;

/// Displacement resolution (m) of the head's LVDT: a 16-bit converter over a ±50 mm range,
/// `0.1 m / 2¹⁶ ≈ 1.53 µm`. The thesis does not state it; this is our choice.
pub const LVDT_RESOLUTION: f64 = 0.1 / 65536.0;

/// The command-voltage range (V) of the damper's current driver (thesis §5.3: 0–5 V).
pub const VOLTAGE_RANGE: (f64, f64) = (0.0, 5.0);

/// The surface temperatures (°C) the rig accepts: the MR fluid's operating range, thesis
/// Table 2.1 (−40 to 150 °C). The temperature law is calibrated on 0–60 °C only.
pub const TEMPERATURE_RANGE: (f64, f64) = (-40.0, 150.0);

/// Settings of the virtual test rig. Defaults (see [`RigConfig::default`]) model the thesis's
/// ESH machine with the Lord RD-1005-3; [`RigConfig::ideal`] switches every imperfection off.
///
/// Missing fields in JSON take their default values.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RigConfig {
    /// Sample interval Δ (s): commands are taken and measurements made every `dt`.
    /// Default 1e-3 s (thesis §5.3.1).
    pub dt: f64,
    /// Classical RK4 sub-steps per sample for the damper's internal states (the integration
    /// step is `dt / substeps`). Default 10, as in `mrdamp_sim`.
    pub substeps: usize,
    /// Load-cell full scale (N). Default [`RD_1005_3_FULL_SCALE`] = 2500 N.
    pub full_scale_force: f64,
    /// Standard deviation of the load cell's additive white Gaussian noise, as a fraction of
    /// `full_scale_force` (dimensionless). Default 0.005 (0.5 %, i.e. σ = 12.5 N).
    pub noise_fraction: f64,
    /// Quantisation step (m) of the measured displacement; 0 disables it. Default
    /// [`LVDT_RESOLUTION`] ≈ 1.53 µm.
    pub displacement_resolution: f64,
    /// Time constant τ (s) of the first-order actuator lag: the head position `x_h` follows
    /// the commanded displacement by `τ·ẋ_h = x_c − x_h`; 0 disables it. Default 5e-3 s.
    pub actuator_tau: f64,
    /// Damper surface temperature (°C). Default 20 °C (the thesis's room temperature).
    pub temperature: f64,
    /// How c0, c1 and α scale with temperature. Default [`TemperatureLaw::default`].
    pub temperature_law: TemperatureLaw,
    /// Seed of the load-cell noise stream (`mrdamp_signal::stream(seed, "rig/load-cell")`).
    /// Default 0.
    pub seed: u64,
    /// Largest head speed (m/s) the actuator follows: a programme that ramps faster,
    /// `|x_c,k+1 − x_c,k| > max_speed·dt`, is rejected by `Rig::run`; online (a session, the
    /// rig in a loop) such a command saturates the actuator at this speed and the sample is
    /// counted (`RigSession::saturated_samples`). It is also the speed at which the
    /// damper's fastest rate is bounded for the RK4 stability check. Default 1 m/s (the
    /// Table 5.1 record stays below 0.25 m/s; raising it may need more sub-steps).
    pub max_speed: f64,
}

impl Default for RigConfig {
    fn default() -> Self {
        Self {
            dt: 1e-3,
            substeps: 10,
            full_scale_force: RD_1005_3_FULL_SCALE,
            noise_fraction: 0.005,
            displacement_resolution: LVDT_RESOLUTION,
            actuator_tau: 5e-3,
            temperature: 20.0,
            temperature_law: TemperatureLaw::default(),
            seed: 0,
            max_speed: 1.0,
        }
    }
}

impl RigConfig {
    /// The default rig with noise, quantisation and actuator lag switched off: the measured
    /// force is the model's force and the head follows the command exactly (linear between
    /// samples). For noise-free identification tests.
    pub fn ideal() -> Self {
        Self { noise_fraction: 0.0, displacement_resolution: 0.0, actuator_tau: 0.0, ..Self::default() }
    }

    /// This configuration at another surface temperature (°C).
    pub fn at_temperature(self, celsius: f64) -> Self {
        Self { temperature: celsius, ..self }
    }

    /// This configuration with another seed.
    pub fn with_seed(self, seed: u64) -> Self {
        Self { seed, ..self }
    }

    /// The load-cell noise standard deviation (N): `noise_fraction · full_scale_force`.
    pub fn noise_std(&self) -> f64 {
        self.noise_fraction * self.full_scale_force
    }

    /// The RK4 integration step `dt / substeps` (s).
    pub fn step(&self) -> f64 {
        self.dt / self.substeps as f64
    }

    /// Checks every field: `dt` within (0, 0.1] s, `substeps` within [1, 10000],
    /// `full_scale_force` > 0 N, `noise_fraction` within [0, 0.1], `displacement_resolution`
    /// within [0, 0.01] m, `actuator_tau` within [0, 1] s, `temperature` within
    /// [`TEMPERATURE_RANGE`], the temperature law, `max_speed` > 0 m/s.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending field, its value and the range.
    pub fn validate(&self) -> Result<()> {
        ensure_positive("dt", self.dt, "s")?;
        ensure_range("dt", self.dt, 0.0, 0.1, "s")?;
        if !(1..=10_000).contains(&self.substeps) {
            return Err(Error::invalid("substeps", self.substeps, "must be within [1, 10000]"));
        }
        ensure_positive("full_scale_force", self.full_scale_force, "N")?;
        ensure_range("noise_fraction", self.noise_fraction, 0.0, 0.1, "fraction of full scale")?;
        ensure_range("displacement_resolution", self.displacement_resolution, 0.0, 0.01, "m")?;
        ensure_range("actuator_tau", self.actuator_tau, 0.0, 1.0, "s")?;
        ensure_range("temperature", self.temperature, TEMPERATURE_RANGE.0, TEMPERATURE_RANGE.1, "°C")?;
        self.temperature_law.validate()?;
        ensure_positive("max_speed", self.max_speed, "m/s")
    }

    /// Checks that the RK4 sub-step is stable for a damper whose fastest linear rate is
    /// `rate` (s⁻¹): `(dt/substeps)·rate ≤` [`mrdamp_sim::integrate::RK4_STABILITY`] (the
    /// real-axis limit of RK4 is ≈ 2.785).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `substeps` and the smallest stable value.
    pub fn check_stability(&self, rate: f64) -> Result<()> {
        mrdamp_sim::integrate::check_stability(self.dt, self.substeps, rate)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn defaults_and_ideal_are_valid() {
        let d = RigConfig::default();
        d.validate().unwrap();
        assert!((d.noise_std() - 12.5).abs() < 1e-12);
        let i = RigConfig::ideal();
        i.validate().unwrap();
        assert_eq!((i.noise_std(), i.displacement_resolution, i.actuator_tau), (0.0, 0.0, 0.0));
    }

    #[test]
    fn bad_fields_are_named() {
        let e = RigConfig { dt: -1.0, ..Default::default() }.validate().unwrap_err();
        assert!(e.to_string().starts_with("dt = -1"), "{e}");
        let e = RigConfig { temperature: 200.0, ..Default::default() }.validate().unwrap_err();
        assert!(e.to_string().starts_with("temperature = 200"), "{e}");
        let e = RigConfig { substeps: 0, ..Default::default() }.validate().unwrap_err();
        assert!(e.to_string().starts_with("substeps = 0"), "{e}");
        let e = RigConfig { substeps: 2, ..Default::default() }.check_stability(22_000.0).unwrap_err();
        assert!(e.to_string().contains("substeps >= 9"), "{e}");
    }

    #[test]
    fn json_fills_defaults_and_rejects_unknown_fields() {
        let c: RigConfig = serde_json::from_str(r#"{"temperature": 40.0}"#).unwrap();
        assert_eq!(c, RigConfig::default().at_temperature(40.0));
        assert!(serde_json::from_str::<RigConfig>(r#"{"temprature": 40.0}"#).is_err());
    }
}
