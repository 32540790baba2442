//! The one controller stage of a plant's closed loop: what chooses the controllers
//! ([`ControllerSpec`]: the suspension, its target plant, the sliding mode's settings, every
//! other controller's gains, the inverse network and the faults), the one [`ControllerSpec::build`]
//! that makes them ([`ControllerStage`]), and the run of a plant with them
//! ([`ControllerSpec::run`]). No faults means ideal sensors; with faults the controllers see
//! the plant through the [`FaultStage`].

use mrdamp_bouc_wen::LinearViscous;
use mrdamp_core::{ConstantVoltage, Damper, Error, IdealSensors, NoController, Plant, Road};
use mrdamp_sim::fault::{Fault, FaultReport, MonitorSettings};
use mrdamp_sim::{ClosedLoop, SimConfig, Sink, simulate_into};
use mrdamp_system_control::SlidingModeSettings;

use crate::faulted::{FaultStage, faults_text};
use crate::{AnyDamperController, AnySystem, ControllerSettings, NetworkSource, Scenario, Suspension};

/// Which plant a controller serves (the sliding mode's presets differ).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The quarter car: Table 6.2.
    Vehicle,
    /// The seat: the values chosen in `mrdamp-system-control` (the thesis prints none).
    Seat,
}

/// Everything that chooses and sets a plant's controllers.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerSpec {
    /// The suspension: which system and damper controllers (none for `passive` and
    /// `mr-passive`).
    pub suspension: Suspension,
    /// The plant the controllers serve.
    pub target: Target,
    /// The sliding mode's settings (Table 6.2 by default).
    pub sliding_mode: SlidingModeSettings,
    /// Every other controller's gains and settings (each preset by default).
    pub gains: ControllerSettings,
    /// The inverse network, needed by `…+inverse-rnn` suspensions only.
    pub network: Option<NetworkSource>,
    /// Faults of the sensors and the coil supply (none: ideal sensors).
    pub faults: Vec<Fault>,
}

/// The controllers a [`ControllerSpec`] builds, with the sensors they see the plant through.
#[derive(Clone, Debug)]
pub enum ControllerStage {
    /// The conventional passive suspension: no controller, no sensors.
    Passive,
    /// The controllers on ideal sensors (the truth).
    Ideal {
        /// The system controller (desired force).
        system: AnySystem,
        /// The damper controller (voltage).
        controller: AnyDamperController,
    },
    /// The controllers behind faulty sensors, the damper controller under the fail-safe
    /// supervisor.
    Faulted(Box<FaultStage>),
}

/// The parts of a plant's closed loop that the controllers do not choose: the plant, its
/// road (or base motion), the MR damper, and the conventional damper of the `passive`
/// suspension.
#[derive(Clone, Copy, Debug)]
pub struct Hardware<P, R, D> {
    /// The mechanical system.
    pub plant: P,
    /// The excitation.
    pub road: R,
    /// The MR damper (a model, or the rig in the loop), fitted to every suspension but `passive`.
    pub mr: D,
    /// The conventional damper of the `passive` suspension.
    pub passive: LinearViscous,
}

impl ControllerSpec {
    /// The controllers of `suspension` for `target` with every preset, no network and no
    /// faults.
    pub fn new(suspension: Suspension, target: Target) -> Self {
        Self {
            suspension,
            target,
            sliding_mode: SlidingModeSettings::table_6_2(),
            gains: ControllerSettings::default(),
            network: None,
            faults: Vec::new(),
        }
    }

    /// The controllers of a scenario's own plant (its suspension, settings, network and faults).
    pub fn of(scenario: &Scenario, target: Target) -> Self {
        Self {
            suspension: scenario.suspension,
            target,
            sliding_mode: scenario.sliding_mode,
            gains: scenario.controllers,
            network: scenario.network.clone(),
            faults: scenario.faults.clone(),
        }
    }

    /// The same controllers with the inverse network `network`.
    #[must_use]
    pub fn with_network(self, network: impl Into<NetworkSource>) -> Self {
        Self { network: Some(network.into()), ..self }
    }

    /// The system and damper controllers of the suspension, without the sensor stage (the
    /// passive suspensions: none, and 0 V).
    ///
    /// # Errors
    /// Invalid settings; a missing or unreadable inverse network; `modal-skyhook+…`, which
    /// exists only on the half and full car.
    pub fn controllers(&self) -> Result<(AnySystem, AnyDamperController), Error> {
        Ok(match self.suspension {
            Suspension::Passive | Suspension::MrPassive => {
                (AnySystem::None, AnyDamperController::Constant(ConstantVoltage(0.0)))
            }
            Suspension::Controlled(kind, damper) => (
                AnySystem::new(kind, self.target, &self.sliding_mode, &self.gains)?,
                AnyDamperController::new(damper, &self.gains, self.network.as_ref())?,
            ),
            s @ Suspension::ModalSkyhook(_) => return Err(crate::vehicle::only_for_vehicles(s)),
        })
    }

    /// The controller stage at the sample interval `dt` (s): ideal sensors without faults,
    /// the [`FaultStage`] (default monitor settings) with them.
    ///
    /// # Errors
    /// As [`ControllerSpec::controllers`]; faults on the passive suspension (it has no sensors).
    pub fn build(&self, dt: f64) -> Result<ControllerStage, Error> {
        if self.suspension == Suspension::Passive {
            if !self.faults.is_empty() {
                return Err(Error::invalid(
                    "fault",
                    faults_text(&self.faults),
                    "apply only to a suspension with an MR damper (not passive: it has no sensors)",
                ));
            }
            return Ok(ControllerStage::Passive);
        }
        let (system, controller) = self.controllers()?;
        if self.faults.is_empty() {
            return Ok(ControllerStage::Ideal { system, controller });
        }
        let stage = FaultStage::new(system, controller, &self.faults, &MonitorSettings::default(), dt)?;
        Ok(ControllerStage::Faulted(Box::new(stage)))
    }

    /// Runs `hardware` with these controllers over `sim`, every sample into `sink`; with
    /// faults, returns each fault's detection and fallback times.
    ///
    /// # Errors
    /// As [`ControllerSpec::build`] and [`mrdamp_sim::simulate_into`], and the sink's own.
    pub fn run<P, R, D, K>(
        &self,
        hardware: Hardware<P, R, D>,
        sim: &SimConfig,
        sink: &mut K,
    ) -> Result<Option<FaultReport>, Error>
    where
        P: Plant + Copy,
        R: Road,
        D: Damper,
        K: Sink + ?Sized,
    {
        let Hardware { plant, road, mr, passive } = hardware;
        match self.build(sim.dt)? {
            ControllerStage::Passive => {
                let (system, controller) = (NoController, ConstantVoltage(0.0));
                let mut lp =
                    ClosedLoop { plant, damper: passive, road, sensors: IdealSensors, system, controller };
                simulate_into(&mut lp, sim, sink).map(|()| None)
            }
            ControllerStage::Ideal { system, controller } => {
                let mut lp =
                    ClosedLoop { plant, damper: mr, road, sensors: IdealSensors, system, controller };
                simulate_into(&mut lp, sim, sink).map(|()| None)
            }
            ControllerStage::Faulted(stage) => {
                let FaultStage { sensors, system, controller } = *stage;
                let mut lp = ClosedLoop { plant, damper: mr, road, sensors, system, controller };
                simulate_into(&mut lp, sim, sink)?;
                Ok(Some(FaultStage::report(&lp.controller, &self.faults)))
            }
        }
    }
}
