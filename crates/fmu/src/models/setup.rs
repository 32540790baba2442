//! What the controller and the quarter-car FMU build alike at the end of initialisation: the
//! sample interval and sub-steps, the controllers the structural parameters choose, and the
//! `faults` parameter through the fault stage of `mrdamp simulate --fault`
//! ([`mrdamp_scenario::FaultStage`]: the same sensor stage, supervisor and power cut).

use std::path::Path;

use mrdamp_core::{DamperController, Error, IdealSensors, Observation, VoltageCommand};
use mrdamp_scenario::{AnyDamperController, AnySystem, ControllerStage, Corners, FaultStage, Supervised};
use mrdamp_sim::SimConfig;
use mrdamp_sim::fault::{Fault, FaultySensors, MonitorSettings, SystemGuard};

use super::{choice, vr_of};
use crate::io::Io;
use crate::variables::{ModelInfo, Variable};

/// The `faults` parameter.
pub fn faults_variable() -> Variable {
    Variable::string(
        "faults",
        "faults in the sensor stage and the coil supply, ';'-separated, each \
         TARGET:KIND[=VALUE]@START[-END] as mrdamp simulate --fault (e.g. sws:stuck@0.5;power:loss@0.3); \
         empty: none. With faults the damper controller runs under the fail-safe supervisor",
        "",
    )
}

/// The damper controller of an FMU: as built when no fault is given (the plain loop of
/// `mrdamp simulate`), supervised when faults are ([`Supervised`], as `mrdamp simulate --fault`).
#[derive(Clone, Debug)]
pub enum Commander {
    /// No faults: the controller itself.
    Plain(AnyDamperController),
    /// With faults: the fail-safe supervisor inside the power cut.
    Supervised(Box<Supervised>),
}

impl DamperController for Commander {
    #[inline]
    fn command(&mut self, desired: f64, obs: &Observation) -> VoltageCommand {
        match self {
            Self::Plain(c) => c.command(desired, obs),
            Self::Supervised(c) => c.command(desired, obs),
        }
    }
    fn v_max(&self) -> f64 {
        match self {
            Self::Plain(c) => c.v_max(),
            Self::Supervised(c) => c.v_max(),
        }
    }
}

/// The common set-up of the controller and quarter-car FMUs.
#[derive(Clone, Debug)]
pub struct Setup {
    /// The sample interval `dt` and the RK4 sub-steps (duration one sample).
    pub cfg: SimConfig,
    /// What the controllers see: the truth with the sensor faults (none: the truth itself).
    pub sensors: FaultySensors,
    /// The system controller, kept finite through non-finite readings (bit for bit the
    /// controller on finite ones).
    pub system: SystemGuard<AnySystem>,
    /// The damper controller.
    pub controller: Commander,
}

/// Reads `dt`, `substeps`, `system`, `damper_controller` and `faults` of `info` from `io` and
/// builds the controllers (the inverse network from `resources`).
///
/// # Errors
/// A parameter out of its range or a fault text that does not parse (named), a missing resource.
pub fn setup(io: &Io, info: &ModelInfo, resources: Option<&Path>) -> Result<Setup, Error> {
    let dt = io.get(vr_of(info, "dt"));
    let substeps = io.get(vr_of(info, "substeps"));
    if !(1.0..=10_000.0).contains(&substeps) {
        return Err(Error::invalid("substeps", substeps, "must be within [1, 10000]"));
    }
    let cfg = SimConfig { dt, substeps: substeps as usize, duration: dt, ..SimConfig::default() };
    cfg.validate()?;
    let faults = Fault::parse_list(&io.text(vr_of(info, "faults"))).map_err(|e| match e {
        Error::InvalidParameter { value, expected, .. } => Error::invalid("faults", value, expected),
        other => other,
    })?;
    let suspension = choice::suspension(io, vr_of(info, "system"), vr_of(info, "damper_controller"))?;
    let (sensors, system, controller) =
        match choice::spec(suspension, faults, resources, dt)?.build(dt, &Corners::ONE)? {
            ControllerStage::Ideal { system, controllers: [controller] } => {
                let ranges = MonitorSettings::default().ranges;
                let ideal = FaultySensors::new(IdealSensors, &[], "", &ranges, dt, 0)?;
                (ideal, system.guarded(), Commander::Plain(controller))
            }
            ControllerStage::Faulted(stage) => {
                let FaultStage { sensors: [sensors], system, controllers: [controller] } = *stage;
                (sensors, system, Commander::Supervised(Box::new(controller)))
            }
            ControllerStage::Passive => {
                return Err(Error::invalid("system", "passive", "a controlled suspension"));
            }
        };
    let system = system
        .into_corner()
        .ok_or_else(|| Error::invalid("system", "modal-skyhook", "a system controller of one damper"))?;
    Ok(Setup { cfg, sensors, system, controller })
}
