//! The one controller stage of a plant's closed loop: what chooses the controllers
//! ([`ControllerSpec`]: the suspension, its target plant, the sliding mode's settings, every
//! other controller's gains, the inverse network and the faults), the one [`ControllerSpec::build`]
//! that makes them for a plant's corners ([`ControllerStage`]), and the run of a plant with
//! them ([`ControllerSpec::run`]): the quarter car, the seat and the half and full car alike.
//! No faults means ideal sensors; with faults the controllers see each corner through the
//! [`FaultStage`].

use mrdamp_bouc_wen::LinearViscous;
use mrdamp_core::{
    ConstantVoltage, Damper, Error, IdealSensors, NoController, ONE_CORNER, Vehicle, WheelRoad,
};
use mrdamp_sim::fault::{Fault, FaultReport, MonitorSettings};
use mrdamp_sim::{ClosedLoop, SimConfig, Sink, simulate_into};
use mrdamp_system_control::{CornerProperties, ModalSkyhook, PerCorner, SlidingModeSettings};

use crate::faulted::{FaultStage, faults_text};
use crate::{
    AnyDamperController, AnySystem, ControllerSettings, NetworkSource, PlantSystem, Scenario, Suspension,
};

/// Which plant a controller serves (the sliding mode's presets differ).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The quarter car: Table 6.2 (at a car's corners: scaled to each corner).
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
    /// Faults of the sensors and the coil supply, at one corner or at every corner (none:
    /// ideal sensors).
    pub faults: Vec<Fault>,
}

/// A car's corners as its controllers take them: each corner's properties, to which the
/// quarter-car presets are scaled (`crate::corner_system`), and the modal skyhook of its body.
#[derive(Clone, Debug)]
pub struct CarPresets<const K: usize> {
    /// Each corner's properties, in the car's corner order.
    pub properties: [CornerProperties; K],
    /// The modal skyhook with its preset gains.
    pub modal: ModalSkyhook<K>,
}

/// A plant's corners: their names and, for a car, its presets.
#[derive(Clone, Debug)]
pub struct Corners<const K: usize> {
    /// The corners' names, in the plant's order ([`ONE_CORNER`] for a one-damper plant).
    pub names: [&'static str; K],
    /// For a car: its presets; `None`: the one corner of a one-damper plant, whose system
    /// controller takes the presets of the spec's [`Target`].
    pub car: Option<CarPresets<K>>,
}

impl Corners<1> {
    /// The one corner of a one-damper plant (quarter car, seat, test rig).
    pub const ONE: Self = Self { names: ONE_CORNER, car: None };
}

/// The controllers a [`ControllerSpec`] builds for a plant's `K` corners, with the sensors
/// they see the plant through.
#[derive(Clone, Debug)]
pub enum ControllerStage<const K: usize> {
    /// The conventional passive suspension: no controller, no sensors.
    Passive,
    /// The controllers on ideal sensors (the truth).
    Ideal {
        /// The system controller (a desired force per corner).
        system: PlantSystem<AnySystem, K>,
        /// Each corner's damper controller (voltage).
        controllers: [AnyDamperController; K],
    },
    /// The controllers behind faulty sensors, each damper controller under the fail-safe
    /// supervisor.
    Faulted(Box<FaultStage<K>>),
}

/// The parts of a plant's closed loop that the controllers do not choose: the plant, its
/// road (or base motion), the MR damper fitted at every corner, each corner's conventional
/// damper of the `passive` suspension, and the corners as the controllers take them.
#[derive(Clone, Debug)]
pub struct Hardware<P, R, D, const K: usize> {
    /// The mechanical system.
    pub plant: P,
    /// The excitation under each wheel.
    pub road: R,
    /// The MR damper at each corner (a model, or the rig in the loop), fitted to every
    /// suspension but `passive`.
    pub mr: [D; K],
    /// Each corner's conventional damper of the `passive` suspension.
    pub passive: [LinearViscous; K],
    /// The corners.
    pub corners: Corners<K>,
}

impl<P, R, D> Hardware<P, R, D, 1> {
    /// The hardware of a one-damper plant (quarter car, seat, test rig) with the conventional
    /// damper `passive`.
    pub fn one_damper(plant: P, road: R, mr: D, passive: LinearViscous) -> Self {
        Self { plant, road, mr: [mr], passive: [passive], corners: Corners::ONE }
    }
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

    /// The system controller of the suspension at `corners`, and the damper controller of
    /// every corner (the passive suspensions: none, and 0 V).
    ///
    /// # Errors
    /// Invalid settings; a missing or unreadable inverse network; `modal-skyhook+…` on a
    /// one-damper plant.
    pub fn controllers<const K: usize>(
        &self,
        corners: &Corners<K>,
    ) -> Result<(PlantSystem<AnySystem, K>, AnyDamperController), Error> {
        let per_corner = |kind| -> Result<PlantSystem<AnySystem, K>, Error> {
            let systems: [Result<AnySystem, Error>; K] = match &corners.car {
                None => std::array::from_fn(|_| {
                    AnySystem::new(kind, self.target, &self.sliding_mode, &self.gains)
                }),
                Some(car) => car.properties.map(|c| crate::corner_system(kind, &c)),
            };
            let mut built = Vec::with_capacity(K);
            for s in systems {
                built.push(s?);
            }
            let systems: [AnySystem; K] =
                built.try_into().map_err(|_| Error::invalid("corners", K, "one controller per corner"))?;
            Ok(PlantSystem::PerCorner(PerCorner::new(systems)))
        };
        Ok(match self.suspension {
            Suspension::Passive | Suspension::MrPassive => (
                PlantSystem::PerCorner(PerCorner::new(std::array::from_fn(|_| AnySystem::None))),
                AnyDamperController::Constant(ConstantVoltage(0.0)),
            ),
            Suspension::Controlled(kind, damper) => {
                (per_corner(kind)?, AnyDamperController::new(damper, &self.gains, self.network.as_ref())?)
            }
            s @ Suspension::ModalSkyhook(damper) => match &corners.car {
                None => return Err(crate::vehicle::only_for_vehicles(s)),
                Some(car) => (
                    PlantSystem::Modal(car.modal),
                    AnyDamperController::new(damper, &self.gains, self.network.as_ref())?,
                ),
            },
        })
    }

    /// The controller stage at `corners` at the sample interval `dt` (s): ideal sensors
    /// without faults, the [`FaultStage`] (default monitor settings) with them.
    ///
    /// # Errors
    /// As [`ControllerSpec::controllers`]; faults on the passive suspension (it has no
    /// sensors); a fault at a corner the plant does not have.
    pub fn build<const K: usize>(&self, dt: f64, corners: &Corners<K>) -> Result<ControllerStage<K>, Error> {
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
        for f in &self.faults {
            if let Some(c) = f.corner.filter(|c| !corners.names.contains(c)) {
                let expected = if corners.names[..] == ONE_CORNER[..] {
                    format!(
                        "corner `{c}`: a plant with one damper has no corners (write the fault without `_{c}`)"
                    )
                } else {
                    format!("corner `{c}` is not one of this plant's: {}", corners.names.join(", "))
                };
                return Err(Error::invalid("fault", f, expected));
            }
        }
        let (system, controller) = self.controllers(corners)?;
        let controllers = std::array::from_fn(|_| controller.clone());
        if self.faults.is_empty() {
            return Ok(ControllerStage::Ideal { system, controllers });
        }
        let monitor = MonitorSettings::default();
        let stage = FaultStage::new(system, controllers, &self.faults, &corners.names, &monitor, dt)?;
        Ok(ControllerStage::Faulted(Box::new(stage)))
    }

    /// Runs `hardware` with these controllers over `sim`, every sample into `sink`; with
    /// faults, returns each fault's detection and fallback times.
    ///
    /// # Errors
    /// As [`ControllerSpec::build`] and [`mrdamp_sim::simulate_into`], and the sink's own.
    pub fn run<P, R, D, S, const K: usize>(
        &self,
        hardware: Hardware<P, R, D, K>,
        sim: &SimConfig,
        sink: &mut S,
    ) -> Result<Option<FaultReport>, Error>
    where
        P: Vehicle<K>,
        R: WheelRoad<K>,
        D: Damper,
        S: Sink + ?Sized,
    {
        let Hardware { plant, road, mr: dampers, passive, corners } = hardware;
        let sensors = [IdealSensors; K];
        match self.build(sim.dt, &corners)? {
            ControllerStage::Passive => {
                let system = PerCorner::new([NoController; K]);
                let controllers = [ConstantVoltage(0.0); K];
                let mut lp = ClosedLoop { plant, dampers: passive, road, sensors, system, controllers };
                simulate_into(&mut lp, sim, sink).map(|()| None)
            }
            ControllerStage::Ideal { system, controllers } => {
                let mut lp = ClosedLoop { plant, dampers, road, sensors, system, controllers };
                simulate_into(&mut lp, sim, sink).map(|()| None)
            }
            ControllerStage::Faulted(stage) => {
                let FaultStage { sensors, system, controllers } = *stage;
                let mut lp = ClosedLoop { plant, dampers, road, sensors, system, controllers };
                simulate_into(&mut lp, sim, sink)?;
                Ok(Some(FaultStage::report(&lp.controllers, &corners.names, &self.faults)))
            }
        }
    }
}
