//! The damper test record and its validation.

use mrdamp_core::{Error, ensure_positive};
use serde::{Deserialize, Serialize};

/// Samples of one damper test on the uniform time base `t_k = t0 + k·dt`.
///
/// Row `k` holds the displacement, velocity and force at `t_k` and the command voltage
/// applied from `t_k` (held over `[t_k, t_{k+1})`, zero-order hold). All channels have the
/// same length (at least 2 samples for a validated record).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DamperRecord {
    /// Sample interval (s).
    pub dt: f64,
    /// Time of the first sample (s).
    pub t0: f64,
    /// Relative displacement `x` (m), positive in extension.
    pub x: Vec<f64>,
    /// Relative velocity `ẋ` (m/s).
    pub xdot: Vec<f64>,
    /// Command voltage (V), held over each interval.
    pub voltage: Vec<f64>,
    /// Measured force (N), positive when it resists extension.
    pub force: Vec<f64>,
    /// Damper surface temperature (°C), when recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub temperature: Option<Vec<f64>>,
    /// How the displacement moves between samples when a model is driven along the record.
    #[serde(default)]
    pub motion: Motion,
}

/// The displacement between two samples, as a prescribed-motion driver reconstructs it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Motion {
    /// Cubic Hermite through `(x_k, ẋ_k)` and `(x_{k+1}, ẋ_{k+1})`: smooth motion, as a
    /// real actuator (or the rig with its actuator lag) produces.
    #[default]
    Hermite,
    /// Linear ramps at `(x_{k+1} − x_k)/dt` (first-order hold), as the virtual rig's head
    /// moves with its actuator lag off ([`DamperRecord::from_ramps`]).
    Linear,
}

impl std::str::FromStr for Motion {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "hermite" => Ok(Self::Hermite),
            "linear" => Ok(Self::Linear),
            other => Err(Error::invalid("motion", other, "must be `hermite` or `linear`")),
        }
    }
}

/// Where a record's velocity comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum VelocitySource {
    /// The record's own velocity column.
    Recorded,
    /// Central differences of the displacement, `(x[k+1] − x[k−1]) / (2·dt)` (one-sided at
    /// the ends): second-order accurate, and it amplifies displacement noise by ≈ 0.71/dt.
    Differentiated,
}

impl std::str::FromStr for VelocitySource {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "recorded" => Ok(Self::Recorded),
            "differentiated" => Ok(Self::Differentiated),
            other => Err(Error::invalid("velocity", other, "must be `recorded` or `differentiated`")),
        }
    }
}

/// Central differences of `x` (m) at interval `dt` (s), in m/s (one-sided first differences
/// at the ends; zeros for fewer than 2 samples).
pub fn differentiate(x: &[f64], dt: f64) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|k| match k {
            _ if n < 2 => 0.0,
            0 => (x[1] - x[0]) / dt,
            k if k == n - 1 => (x[k] - x[k - 1]) / dt,
            k => (x[k + 1] - x[k - 1]) / (2.0 * dt),
        })
        .collect()
}

impl DamperRecord {
    /// A validated record; without `xdot` the velocity is [`differentiate`]d from `x`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `dt` is not finite and > 0, `t0` is not finite, the
    /// lengths differ, there are fewer than 2 samples, or a sample is not finite (the message
    /// names channel and row).
    pub fn new(
        dt: f64,
        t0: f64,
        x: Vec<f64>,
        xdot: Option<Vec<f64>>,
        voltage: Vec<f64>,
        force: Vec<f64>,
    ) -> Result<Self, Error> {
        ensure_positive("dt", dt, "s")?;
        let xdot = xdot.unwrap_or_else(|| differentiate(&x, dt));
        let r = Self { dt, t0, x, xdot, voltage, force, temperature: None, motion: Motion::Hermite };
        r.validate()?;
        Ok(r)
    }

    /// A record whose displacement ramps linearly between samples ([`Motion::Linear`]), with
    /// the velocity of sample `k` the slope of the ramp that ended there (0 at the first
    /// sample, which is at rest): the virtual rig's head motion without actuator lag.
    ///
    /// # Errors
    /// As [`DamperRecord::new`].
    pub fn from_ramps(
        dt: f64,
        t0: f64,
        x: Vec<f64>,
        voltage: Vec<f64>,
        force: Vec<f64>,
    ) -> Result<Self, Error> {
        ensure_positive("dt", dt, "s")?;
        let xdot = (0..x.len()).map(|k| if k == 0 { 0.0 } else { (x[k] - x[k - 1]) / dt }).collect();
        let mut r = Self::new(dt, t0, x, Some(xdot), voltage, force)?;
        r.motion = Motion::Linear;
        Ok(r)
    }

    /// This record with the surface temperature channel (°C) set.
    ///
    /// # Errors
    /// As [`DamperRecord::validate`] (length and finiteness of `temperature`).
    pub fn with_temperature(mut self, temperature: Vec<f64>) -> Result<Self, Error> {
        self.temperature = Some(temperature);
        self.validate()?;
        Ok(self)
    }

    /// This record with another [`Motion`] between samples.
    pub fn with_motion(mut self, motion: Motion) -> Self {
        self.motion = motion;
        self
    }

    /// Checks `dt > 0`, a finite `t0`, equal lengths (≥ 2) and that every sample is finite.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the channel (`voltage.len`, `force[12]`, …).
    pub fn validate(&self) -> Result<(), Error> {
        ensure_positive("dt", self.dt, "s")?;
        mrdamp_core::ensure_finite("t0", self.t0)?;
        let n = self.x.len();
        if n < 2 {
            return Err(Error::invalid("samples", n, "must be >= 2"));
        }
        let temperature = self.temperature.as_deref();
        let channels = [
            ("xdot", Some(&self.xdot[..])),
            ("voltage", Some(&self.voltage[..])),
            ("force", Some(&self.force[..])),
            ("temperature", temperature),
        ];
        for (name, col) in channels {
            if let Some(col) = col
                && col.len() != n
            {
                return Err(Error::invalid(
                    format!("{name}.len"),
                    col.len(),
                    format!("must equal x.len = {n}"),
                ));
            }
        }
        for (name, col) in [("x", Some(&self.x[..]))].into_iter().chain(channels) {
            if let Some(col) = col
                && let Some(k) = col.iter().position(|v| !v.is_finite())
            {
                return Err(Error::invalid(format!("{name}[{k}]"), col[k], "must be finite"));
            }
        }
        Ok(())
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// `true` when the record holds no sample (never, for a validated record).
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Duration `(len − 1)·dt` (s).
    pub fn duration(&self) -> f64 {
        (self.len().saturating_sub(1)) as f64 * self.dt
    }

    /// The time of sample `k`, `t0 + k·dt` (s).
    pub fn time(&self, k: usize) -> f64 {
        self.t0 + k as f64 * self.dt
    }

    /// The time of every sample (s).
    pub fn times(&self) -> Vec<f64> {
        (0..self.len()).map(|k| self.time(k)).collect()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn differentiation_is_exact_for_quadratics_inside() {
        let dt = 0.01;
        let x: Vec<f64> = (0..10).map(|k| (k as f64 * dt).powi(2)).collect();
        let v = differentiate(&x, dt);
        for (k, vk) in v.iter().enumerate().take(9).skip(1) {
            assert!((vk - 2.0 * k as f64 * dt).abs() < 1e-12);
        }
        assert_eq!(differentiate(&[1.0], dt), [0.0]);
    }

    #[test]
    fn validation_names_channel_and_row() {
        assert!(DamperRecord::new(0.0, 0.0, vec![0.0; 4], None, vec![0.0; 4], vec![0.0; 4]).is_err());
        let e = DamperRecord::new(1e-3, 0.0, vec![0.0; 4], None, vec![0.0; 3], vec![0.0; 4]).unwrap_err();
        assert!(e.to_string().starts_with("voltage.len = 3"), "{e}");
        let e = DamperRecord::new(1e-3, 0.0, vec![0.0, f64::NAN, 0.0], None, vec![0.0; 3], vec![0.0; 3])
            .unwrap_err();
        assert!(e.to_string().starts_with("x[1] = NaN"), "{e}");
        let e = DamperRecord::new(1e-3, 0.0, vec![0.0], None, vec![0.0], vec![0.0]).unwrap_err();
        assert!(e.to_string().starts_with("samples = 1"), "{e}");
        let r = DamperRecord::new(1e-3, 0.0, vec![0.0; 3], None, vec![0.0; 3], vec![0.0; 3]).unwrap();
        let e = r.clone().with_temperature(vec![20.0, f64::INFINITY, 20.0]).unwrap_err();
        assert!(e.to_string().starts_with("temperature[1] = inf"), "{e}");
        assert!(r.with_temperature(vec![20.0; 2]).is_err());
    }

    #[test]
    fn ramps_and_enums_parse() {
        let r = DamperRecord::from_ramps(0.5, 1.0, vec![0.0, 1.0, 3.0], vec![1.0; 3], vec![0.0; 3]).unwrap();
        assert_eq!((r.xdot.clone(), r.motion), (vec![0.0, 2.0, 4.0], Motion::Linear));
        assert_eq!((r.time(2), r.duration(), r.times()), (2.0, 1.0, vec![1.0, 1.5, 2.0]));
        assert_eq!("linear".parse::<Motion>().unwrap(), Motion::Linear);
        assert!("cubic".parse::<Motion>().is_err());
        assert_eq!("recorded".parse::<VelocitySource>().unwrap(), VelocitySource::Recorded);
    }
}
