//! The rig as the damper of a closed-loop simulation (hardware in the loop, thesis §6.5).

use mrdamp_core::{Damper, DamperEval, DamperKinematics, Error, Result};

use crate::config::VOLTAGE_RANGE;
use crate::{RigConfig, RigSample, RigSession, ThermalDamper};

/// The rig as a [`Damper`] for `mrdamp_sim::simulate`: the simulation sends the damper's
/// relative displacement and the command voltage to the rig each sample, and uses the load
/// cell's reading as the damper force, as the thesis's HILS does (§6.5, Fig 6.6).
///
/// Timing, per controller sample `t_k` of the simulation:
/// 1. [`Damper::on_sample`] receives the plant's `x_k` and the held voltage `v_k`; the rig
///    runs one sample interval towards `x_k` with `v_k` held (so the head lags the plant by
///    one sample plus the actuator lag, as a real servo-hydraulic rig does);
/// 2. the load-cell reading at the end of that interval is the damper force held over
///    `[t_k, t_{k+1}]` and reported at `t_{k+1}`.
///
/// Before the first sample (while the engine finds the static equilibrium) the force is the
/// damper model's static force at the given displacement, without noise; the rig session
/// starts at the first sample, at rest at `x_0` with the coil unpowered (as `mrdamp_sim`
/// starts every damper).
///
/// A voltage outside [0, 5] V is clamped to it and a non-finite one replaced by 0 V (the
/// current driver's fail-safe); [`RigDamper::adjusted_commands`] counts them. If the rig
/// fails (a diverging damper, a non-finite displacement) the force becomes NaN, so that the
/// simulation stops with `Error::Diverged`, and [`RigDamper::fault`] holds the cause.
#[derive(Clone, Debug)]
pub struct RigDamper<D: ThermalDamper> {
    config: RigConfig,
    base: D,
    warm: D,
    session: Option<RigSession<D>>,
    held: f64,
    fault: Option<Error>,
    adjusted: u64,
    log: Option<Vec<RigSample>>,
}

impl<D: ThermalDamper> RigDamper<D> {
    /// The adapter for `base` (at the temperature law's reference temperature) on a rig with
    /// `config`.
    ///
    /// # Errors
    /// As [`RigSession::new`].
    pub fn new(config: RigConfig, base: D) -> Result<Self> {
        let warm = base.at_temperature(&config.temperature_law, config.temperature)?;
        RigSession::new(config, base.clone(), 0.0, 0.0)?;
        Ok(Self { config, base, warm, session: None, held: f64::NAN, fault: None, adjusted: 0, log: None })
    }

    /// The adapter keeping every rig sample (measured and true signals) for inspection with
    /// [`RigDamper::samples`]; `capacity` samples are reserved up front.
    pub fn logging(mut self, capacity: usize) -> Self {
        self.log = Some(Vec::with_capacity(capacity));
        self
    }

    /// Every rig sample since the start, when logging (see [`RigDamper::logging`]); empty
    /// otherwise.
    pub fn samples(&self) -> &[RigSample] {
        self.log.as_deref().unwrap_or(&[])
    }

    /// The latest rig sample, once the simulation has started.
    pub fn last_sample(&self) -> Option<&RigSample> {
        self.session.as_ref().map(RigSession::last)
    }

    /// Why the rig stopped, if it did.
    pub fn fault(&self) -> Option<&Error> {
        self.fault.as_ref()
    }

    /// How many command voltages were clamped to [0, 5] V or replaced by 0 V.
    pub fn adjusted_commands(&self) -> u64 {
        self.adjusted
    }

    /// How many samples the actuator spent at its speed limit (see
    /// [`RigSession::saturated_samples`]); 0 before the first sample.
    pub fn saturated_samples(&self) -> u64 {
        self.session.as_ref().map_or(0, RigSession::saturated_samples)
    }

    /// The rig session, once started (e.g. to change its temperature mid-run).
    pub fn session_mut(&mut self) -> Option<&mut RigSession<D>> {
        self.session.as_mut()
    }

    fn advance(&mut self, x: f64, v: f64) -> Result<f64> {
        let session = match self.session.as_mut() {
            Some(s) => s,
            None => {
                let s = RigSession::new(self.config, self.base.clone(), x, 0.0)?;
                if let Some(log) = self.log.as_mut() {
                    log.push(*s.last());
                }
                self.session.insert(s)
            }
        };
        let sample = session.step(x, v)?;
        if let Some(log) = self.log.as_mut() {
            log.push(sample);
        }
        Ok(sample.force)
    }
}

impl<D: ThermalDamper> Damper for RigDamper<D> {
    type State = [f64; 0];

    fn state_names(&self) -> &'static [&'static str] {
        &[]
    }

    fn rest_state(&self, _: f64, _: f64) -> [f64; 0] {
        []
    }

    fn evaluate(&self, _: &[f64; 0], k: DamperKinematics, v: f64) -> DamperEval<[f64; 0]> {
        let force = if self.session.is_some() || self.fault.is_some() {
            self.held
        } else {
            self.static_force(k.x, v)
        };
        DamperEval { force, derivative: [] }
    }

    fn static_force(&self, x: f64, v: f64) -> f64 {
        self.warm.static_force(x, v)
    }

    fn on_sample(&mut self, _: &mut [f64; 0], k: DamperKinematics, v: f64) {
        if self.fault.is_some() {
            return;
        }
        let v_ok = if v.is_finite() { v.clamp(VOLTAGE_RANGE.0, VOLTAGE_RANGE.1) } else { 0.0 };
        if v_ok != v {
            self.adjusted += 1;
        }
        match self.advance(k.x, v_ok) {
            Ok(f) => self.held = f,
            Err(e) => {
                self.held = f64::NAN;
                self.fault = Some(e);
            }
        }
    }
}
