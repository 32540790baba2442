//! The enum-dispatched controllers a suspension builds ([`crate::ControllerSpec`]), for the
//! edge (CLI, scenarios, FMUs). Hot benchmarks use the concrete types.

use mrdamp_core::{
    ConstantVoltage, DamperController, Error, NoController, Observation, SystemController, VoltageCommand,
};
use mrdamp_damper_control::{ContinuousState, Heaviside, InverseRnnController, Signum};
use mrdamp_system_control::{Groundhook, Hybrid, Skyhook, SlidingMode, SlidingModeSettings};

use crate::suspension::{DamperKind, SystemKind};
use crate::{ControllerSettings, NetworkSource, Target};

/// Any system controller (its state padded to the sliding mode's two).
#[derive(Clone, Debug)]
pub enum AnySystem {
    /// None (passive suspensions).
    None,
    /// See [`SlidingMode`].
    Smc(SlidingMode),
    /// See [`Skyhook`].
    Skyhook(Skyhook),
    /// See [`Groundhook`].
    Groundhook(Groundhook),
    /// See [`Hybrid`].
    Hybrid(Hybrid),
}

impl AnySystem {
    /// The controller of a kind for a target: a sliding mode from `smc`, the skyhook,
    /// groundhook and hybrid from `gains` (one setting for the quarter car and the seat).
    ///
    /// # Errors
    /// Settings out of their ranges.
    pub fn new(
        kind: SystemKind,
        target: Target,
        smc: &SlidingModeSettings,
        gains: &ControllerSettings,
    ) -> Result<Self, Error> {
        Ok(match kind {
            SystemKind::Smc => Self::Smc(SlidingMode::new(match target {
                Target::Vehicle => smc.vehicle()?,
                Target::Seat => smc.seat()?,
            })?),
            SystemKind::Skyhook => Self::Skyhook(Skyhook::new(gains.skyhook)?),
            SystemKind::Groundhook => Self::Groundhook(Groundhook::new(gains.groundhook)?),
            SystemKind::Hybrid => Self::Hybrid(Hybrid::new(gains.hybrid)?),
        })
    }
}

impl SystemController for AnySystem {
    type State = [f64; 2];
    fn state_names(&self) -> &'static [&'static str] {
        match self {
            Self::Smc(c) => c.state_names(),
            _ => &["unused_0", "unused_1"],
        }
    }
    fn initial_state(&self, obs: &Observation) -> [f64; 2] {
        match self {
            Self::Smc(c) => c.initial_state(obs),
            _ => [0.0; 2],
        }
    }
    #[inline]
    fn derivative(&self, s: &[f64; 2], obs: &Observation) -> [f64; 2] {
        match self {
            Self::Smc(c) => c.derivative(s, obs),
            _ => [0.0; 2],
        }
    }
    #[inline]
    fn desired_force(&mut self, s: &[f64; 2], obs: &Observation) -> f64 {
        match self {
            Self::None => NoController.desired_force(&[], obs),
            Self::Smc(c) => c.desired_force(s, obs),
            Self::Skyhook(c) => c.desired_force(&[], obs),
            Self::Groundhook(c) => c.desired_force(&[], obs),
            Self::Hybrid(c) => c.desired_force(&[], obs),
        }
    }
}

/// Any damper controller.
#[derive(Clone, Debug)]
pub enum AnyDamperController {
    /// A constant voltage (MR passive at 0 V).
    Constant(ConstantVoltage),
    /// See [`ContinuousState`].
    Cs(ContinuousState),
    /// See [`Heaviside`].
    Hsf(Heaviside),
    /// See [`Signum`].
    Sfm(Signum),
    /// See [`InverseRnnController`].
    InverseRnn(Box<InverseRnnController>),
}

impl AnyDamperController {
    /// The controller of a kind with its settings from `settings`; the inverse RNN is loaded
    /// from `network`, which it needs (the others ignore it).
    ///
    /// # Errors
    /// Settings out of their ranges; a missing or unreadable network.
    pub fn new(
        kind: DamperKind,
        settings: &ControllerSettings,
        network: Option<&NetworkSource>,
    ) -> Result<Self, Error> {
        Ok(match kind {
            DamperKind::Cs => Self::Cs(ContinuousState::new(settings.cs)?),
            DamperKind::Hsf => Self::Hsf(Heaviside::new(settings.hsf)?),
            DamperKind::Sfm => Self::Sfm(Signum::new(settings.sfm)?),
            DamperKind::InverseRnn => {
                let network = network.ok_or_else(|| {
                    Error::invalid(
                        "network",
                        "none",
                        "an inverse network file for the inverse-rnn damper controller",
                    )
                })?;
                let net = network.load().map_err(|e| match e {
                    Error::Data { source_name, message } => Error::data(
                        source_name,
                        format!("{message} (the inverse network; `cargo xtask train-networks` makes it)"),
                    ),
                    other => other,
                })?;
                Self::InverseRnn(Box::new(net.into_controller(settings.inverse_rnn)?))
            }
        })
    }
}

impl DamperController for AnyDamperController {
    #[inline]
    fn command(&mut self, desired: f64, obs: &Observation) -> VoltageCommand {
        match self {
            Self::Constant(c) => c.command(desired, obs),
            Self::Cs(c) => c.command(desired, obs),
            Self::Hsf(c) => c.command(desired, obs),
            Self::Sfm(c) => c.command(desired, obs),
            Self::InverseRnn(c) => c.command(desired, obs),
        }
    }
    fn v_max(&self) -> f64 {
        match self {
            Self::Constant(c) => c.v_max(),
            Self::Cs(c) => c.v_max(),
            Self::Hsf(c) => c.v_max(),
            Self::Sfm(c) => c.v_max(),
            Self::InverseRnn(c) => c.v_max(),
        }
    }
}
