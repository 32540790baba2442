//! The online rig: one sample at a time, for controllers and hardware-in-the-loop studies.

#[cfg(doc)]
use mrdamp_core::Error;
use mrdamp_core::{DamperKinematics, Result, ensure_finite, ensure_range};
use mrdamp_signal::{ChaCha8Rng, standard_normal, stream};
use mrdamp_sim::prescribed::{advance, check_state};
use serde::{Deserialize, Serialize};

use crate::config::VOLTAGE_RANGE;
use crate::head::HeadSegment;
use crate::{RigConfig, ThermalDamper};

/// The random-stream name of the load-cell noise.
pub const LOAD_CELL_STREAM: &str = "rig/load-cell";

/// Any damper state beyond this magnitude (SI units) counts as divergence.
const DIVERGENCE_LIMIT: f64 = 1e6;

/// What the rig measures (and, for diagnostics, what truly happens) at one sample.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RigSample {
    /// Sample index `k` (0 at the start).
    pub index: u64,
    /// Time `t_k = k·dt` (s).
    pub time: f64,
    /// The commanded displacement the head was sent towards (m).
    pub x_command: f64,
    /// Measured (LVDT, quantised) head displacement (m).
    pub x: f64,
    /// True head displacement (m).
    pub x_true: f64,
    /// True head velocity (m/s); with no actuator lag, the slope of the interval that ended
    /// at this sample.
    pub velocity: f64,
    /// The voltage (V) held over the interval that ended at this sample (at `k = 0`, the
    /// voltage the coil had settled at).
    pub voltage: f64,
    /// Measured (load-cell) force (N), positive resisting extension.
    pub force: f64,
    /// The damper model's true force (N).
    pub true_force: f64,
    /// Surface temperature (°C).
    pub temperature: f64,
}

/// The virtual test rig stepped one sample at a time.
///
/// Each [`RigSession::step`]`(x_command, voltage)` runs one sample interval `dt`: the
/// command ramps linearly from the previous command to `x_command`, the head follows it
/// through the first-order lag (τ = `actuator_tau`), `voltage` is held, the damper's states
/// are integrated by RK4 with `substeps` sub-steps, and the sample at the end of the interval
/// is returned: the head position through the LVDT (quantised), the force through the load
/// cell (true force + white Gaussian noise of σ = `noise_fraction · full_scale_force`, from
/// the stream `rig/load-cell` of the config's seed, one draw per sample even when σ = 0).
/// With the ideal config the head reaches `x_command` exactly at the end of the interval.
#[derive(Clone, Debug)]
pub struct RigSession<D: ThermalDamper> {
    config: RigConfig,
    base: D,
    damper: D,
    state: D::State,
    rng: ChaCha8Rng,
    command: f64,
    head: f64,
    last: RigSample,
    /// `exp(−θ/τ)` at the half sub-steps `θ = i·h/2`, `i = 0 … 2·substeps` (0 when τ = 0).
    decay: Vec<f64>,
    /// Samples at which the command was limited to `max_speed`.
    saturated: u64,
}

impl<D: ThermalDamper> RigSession<D> {
    /// A session with the head at rest at `x0` (m) and the coil settled at `v0` (V); `base`
    /// is the damper at the temperature law's reference temperature, put at the config's
    /// temperature by [`ThermalDamper::at_temperature`].
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for an invalid config, `x0` not finite, `v0` outside
    /// [0, 5] V, a damper the law cannot scale, or sub-steps too coarse for its fastest rate
    /// at `max_speed`.
    pub fn new(config: RigConfig, base: D, x0: f64, v0: f64) -> Result<Self> {
        config.validate()?;
        ensure_finite("x0", x0)?;
        ensure_range("v0", v0, VOLTAGE_RANGE.0, VOLTAGE_RANGE.1, "V")?;
        let damper = base.at_temperature(&config.temperature_law, config.temperature)?;
        config.check_stability(damper.max_rate(config.max_speed))?;
        let state = damper.rest_state(x0, v0);
        let mut s = Self {
            config,
            base,
            damper,
            state,
            rng: stream(config.seed, LOAD_CELL_STREAM),
            command: x0,
            head: x0,
            last: RigSample::default(),
            decay: decay_table(&config),
            saturated: 0,
        };
        let true_force = s.damper.force(&s.state, DamperKinematics { x: x0, xdot: 0.0 }, v0);
        s.last = s.measure(0, x0, x0, 0.0, v0, true_force);
        Ok(s)
    }

    fn measure(
        &mut self,
        index: u64,
        x_command: f64,
        x_true: f64,
        velocity: f64,
        voltage: f64,
        f: f64,
    ) -> RigSample {
        let noise = standard_normal(&mut self.rng) * self.config.noise_std();
        let q = self.config.displacement_resolution;
        let x = if q > 0.0 { (x_true / q).round() * q } else { x_true };
        RigSample {
            index,
            time: index as f64 * self.config.dt,
            x_command,
            x,
            x_true,
            velocity,
            voltage,
            force: f + noise,
            true_force: f,
            temperature: self.config.temperature,
        }
    }

    /// Runs one sample interval towards `x_command` (m) with `voltage` (V) held, and returns
    /// the sample at its end.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `x_command` is not finite or `voltage` is outside
    /// [0, 5] V (the session is unchanged); a command that ramps faster than `max_speed` is
    /// not an error: the head is sent towards it at `max_speed` and
    /// [`RigSession::saturated_samples`] counts the sample;
    /// [`Error::Diverged`] when a damper state becomes non-finite or exceeds 10⁶ (the
    /// session should then be dropped).
    pub fn step(&mut self, x_command: f64, voltage: f64) -> Result<RigSample> {
        ensure_finite("x_command", x_command)?;
        ensure_range("voltage", voltage, VOLTAGE_RANGE.0, VOLTAGE_RANGE.1, "V")?;
        let dt = self.config.dt;
        // The actuator saturates at its speed limit: a command further than `max_speed·dt`
        // from the previous one is approached at `max_speed` (the head falls behind and
        // catches up later), and the sample is counted.
        let reach = self.config.max_speed * dt;
        let requested = x_command;
        let x_command = if (requested - self.command).abs() > reach * (1.0 + 1e-12) {
            self.saturated += 1;
            self.command + reach.copysign(requested - self.command)
        } else {
            requested
        };
        let seg =
            HeadSegment::new(self.command, x_command, self.head - self.command, dt, self.config.actuator_tau);
        let (x_start, v_start) = seg.at(0.0);
        self.damper.on_sample(&mut self.state, DamperKinematics { x: x_start, xdot: v_start }, voltage);
        // The stage times θ_i = i·h/2 are the same in every interval: look the head's decay
        // exp(−θ/τ) up in the table by the stage index.
        let half = 0.5 * self.config.step();
        let decay = &self.decay;
        self.state = advance(&self.damper, &self.state, voltage, dt, self.config.substeps, |theta| {
            let i = (theta / half).round() as usize;
            let (x, xdot) = seg.at_with_decay(theta, decay.get(i).copied().unwrap_or(0.0));
            DamperKinematics { x, xdot }
        });
        let index = self.last.index + 1;
        let time = index as f64 * dt;
        self.check(time)?;
        let (x, xdot) = seg.at(dt);
        let f = self.damper.force(&self.state, DamperKinematics { x, xdot }, voltage);
        self.command = x_command;
        self.head = x;
        self.last = self.measure(index, x_command, x, xdot, voltage, f);
        Ok(self.last)
    }

    fn check(&self, time: f64) -> Result<()> {
        check_state(&self.damper, &self.state, time, DIVERGENCE_LIMIT)
    }

    /// Puts the damper at another surface temperature (°C) from the next sample on; its
    /// internal states carry over.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a temperature outside the rig's range or a damper
    /// the sub-steps cannot integrate stably at it (the session is unchanged).
    pub fn set_temperature(&mut self, celsius: f64) -> Result<()> {
        let config = self.config.at_temperature(celsius);
        config.validate()?;
        let damper = self.base.at_temperature(&config.temperature_law, celsius)?;
        config.check_stability(damper.max_rate(config.max_speed))?;
        self.config = config;
        self.damper = damper;
        self.decay = decay_table(&self.config);
        Ok(())
    }

    /// How many samples the actuator spent at its speed limit (`max_speed`): their command
    /// was further than `max_speed·dt` from the previous one (see [`RigSession::step`]).
    pub fn saturated_samples(&self) -> u64 {
        self.saturated
    }
    /// The latest sample (the initial one before any step).
    pub fn last(&self) -> &RigSample {
        &self.last
    }
    /// The settings (with the current temperature).
    pub fn config(&self) -> &RigConfig {
        &self.config
    }
    /// The damper at the current temperature.
    pub fn damper(&self) -> &D {
        &self.damper
    }
    /// The damper's internal states.
    pub fn state(&self) -> &D::State {
        &self.state
    }
}

/// `exp(−θ/τ)` at `θ = i·h/2`, `i = 0 … 2·substeps`, `h = dt/substeps` (zeros when τ = 0).
fn decay_table(c: &RigConfig) -> Vec<f64> {
    let half = 0.5 * c.step();
    (0..=2 * c.substeps)
        .map(|i| if c.actuator_tau > 0.0 { (-(i as f64 * half) / c.actuator_tau).exp() } else { 0.0 })
        .collect()
}
