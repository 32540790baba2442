//! `mrdamp-controller.fmu`: a semi-active controller, the system controller (desired force)
//! and the damper controller (voltage) chosen by structural parameters, as in
//! `mrdamp simulate --suspension SYSTEM+DAMPER` on the quarter car (Table 6.2 presets, the
//! shipped inverse network in the FMU's `resources/`).
//!
//! The voltage is a direct function of the inputs at a communication point: setting the
//! sensor inputs and reading `voltage` previews the command without advancing anything;
//! `fmi3DoStep` from `t` commits the command at `t` (a recurrent network's history, a sensor
//! sample) and integrates the system controller's reference model to `t + step`.
//!
//! The `faults` parameter puts the sensor inputs through the fault stage of `mrdamp simulate
//! --fault` (faulty sensors, the fail-safe supervisor, the power cut): what a controller on an
//! ECU would see and do with those faults.

use std::path::Path;
use std::rc::Rc;

use mrdamp_core::{
    DamperController, DamperKinematics, Error, Observation, Sensors, StateVector, SystemController,
    VoltageCommand,
};
use mrdamp_scenario::{AnySystem, DamperKind, SystemKind};
use mrdamp_sim::SimConfig;
use mrdamp_sim::fault::{FaultySensors, SystemGuard};
use mrdamp_sim::integrate::{Node, rk4};

use super::setup::{Commander, Setup, faults_variable, setup};
use super::{FmuModel, choice, vr_of};
use crate::io::Io;
use crate::variables::{Causality, Kind, ModelInfo, Variability, Variable};

/// The sensor inputs: name, unit, the [`Observation`] field it fills.
const INPUTS: [(&str, &str, &str); 8] = [
    ("x_b", "m", "body displacement (m)"),
    ("xdot_b", "m/s", "body velocity (m/s)"),
    ("xddot_b", "m/s2", "body acceleration (m/s2)"),
    ("x_w", "m", "wheel displacement (m)"),
    ("xdot_w", "m/s", "wheel velocity (m/s)"),
    ("x", "m", "damper displacement (m), x_b - x_w"),
    ("xdot", "m/s", "damper velocity (m/s)"),
    ("force", "N", "measured damper force (N)"),
];

/// The controllers of the FMU and the system controller's continuous state.
#[derive(Clone, Debug)]
pub struct ControllerFmu {
    sensors: FaultySensors,
    system: SystemGuard<AnySystem>,
    controller: Commander,
    state: [f64; 2],
    substeps: usize,
    first_input: usize,
    first_output: usize,
    /// The inputs' generation and the state's step count of the outputs shown.
    shown: Option<(u64, u64)>,
    steps: u64,
    time: f64,
}

impl ControllerFmu {
    fn observation(&self, io: &Io, time: f64) -> Observation {
        let v = |i: usize| io.get(self.first_input + i);
        Observation {
            time,
            upper_displacement: v(0),
            upper_velocity: v(1),
            upper_acceleration: v(2),
            lower_displacement: v(3),
            lower_velocity: v(4),
            damper: DamperKinematics { x: v(5), xdot: v(6) },
            damper_force: v(7),
            temperature: f64::NAN,
        }
    }

    fn write(&self, io: &Io, desired: f64, command: VoltageCommand) {
        io.output(self.first_output, command.voltage);
        io.output(self.first_output + 1, desired);
        io.output(self.first_output + 2, f64::from(u8::from(command.fail_safe)));
    }

    /// The system controller's state (for the sliding mode, its reference model).
    pub fn state(&self) -> [f64; 2] {
        self.state
    }
}

impl FmuModel for ControllerFmu {
    fn info() -> ModelInfo {
        let mut variables = vec![Variable::float("time", "s", Causality::Independent, "simulation time (s)")];
        for (name, unit, what) in INPUTS {
            variables.push(Variable::float(name, unit, Causality::Input, what).start(0.0).intermediate());
        }
        variables.extend(choice::variables((SystemKind::Smc, DamperKind::InverseRnn)));
        let defaults = SimConfig::default();
        variables.push(
            Variable::float(
                "dt",
                "s",
                Causality::Parameter,
                "controller sample interval (s), the inverse network's",
            )
            .variability(Variability::Fixed)
            .start(defaults.dt),
        );
        variables.push(
            Variable::float(
                "substeps",
                "",
                Causality::Parameter,
                "RK4 steps of the reference model per step",
            )
            .kind(Kind::Int64)
            .variability(Variability::Fixed)
            .start(defaults.substeps as f64),
        );
        variables.push(faults_variable());
        variables.push(Variable::float(
            "voltage",
            "V",
            Causality::Output,
            "command voltage (V), within [0, V_max]",
        ));
        variables.push(Variable::float("desired_force", "N", Causality::Output, "desired damper force (N)"));
        variables.push(
            Variable::float(
                "fail_safe",
                "",
                Causality::Output,
                "true when the damper controller commanded passive (0 V): its own fail-safe on a bad \
                 value, or with faults the supervisor's (latched from the sample of detection) or a power loss",
            )
            .kind(Kind::Boolean)
            .variability(Variability::Discrete),
        );
        ModelInfo {
            name: "mrdamp-controller",
            identifier: "mrdamp_controller",
            description:
                "Semi-active MR damper controller: a system controller (sliding mode with a skyhook \
                          reference, skyhook, groundhook, hybrid) and a damper controller (HSF, SFM, CS, \
                          inverse RNN) chosen by structural parameters; sensor signals in, voltage out"
                    .to_string(),
            variables,
            enums: choice::enum_types(),
            default_experiment: (5.0, 1e-3),
        }
    }

    fn initialize(io: &Rc<Io>, resources: Option<&Path>) -> Result<Self, Error> {
        let info = Self::info();
        let Setup { cfg, sensors, system, controller } = setup(io, &info, resources)?;
        let mut m = Self {
            sensors,
            system,
            controller,
            state: [0.0; 2],
            substeps: cfg.substeps,
            first_input: vr_of(&info, INPUTS[0].0),
            first_output: vr_of(&info, "voltage"),
            shown: None,
            steps: 0,
            time: 0.0,
        };
        // The reference model starts from what the first sample will sense (the stage itself
        // is sampled at the first step, as the engine samples it once per sample).
        m.state = m.system.initial_state(&m.sensors.clone().sample(&m.observation(io, 0.0)));
        m.update_outputs(io);
        Ok(m)
    }

    fn do_step(&mut self, io: &Io, time: f64, step: f64) -> Result<(), Error> {
        mrdamp_core::ensure_positive("communicationStepSize", step, "s")?;
        let obs = self.sensors.sample(&self.observation(io, time));
        let desired = self.system.desired_force(&self.state, &obs);
        let command = self.controller.command(desired, &obs);
        self.write(io, desired, command);
        if <AnySystem as SystemController>::State::LEN > 0 {
            let h = step / self.substeps as f64;
            for j in 0..self.substeps {
                let t = time + j as f64 * h;
                let at = |theta: f64| {
                    io.intermediate(t + theta);
                    self.sensors.between_samples(&self.observation(io, t + theta))
                };
                let (start, middle, end) = (at(0.0), at(0.5 * h), at(h));
                self.state = rk4(&self.state, h, |node, y| {
                    let o = match node {
                        Node::Start => &start,
                        Node::Middle => &middle,
                        Node::End => &end,
                    };
                    self.system.derivative(y, o)
                });
            }
        }
        self.steps += 1;
        self.time = time + step;
        self.shown = None;
        Ok(())
    }

    fn update_outputs(&mut self, io: &Io) {
        let key = (io.generation(), self.steps);
        if self.shown == Some(key) {
            return;
        }
        // A preview: the command the inputs now set would give, from copies of the sensor
        // stage and the controllers.
        let obs = self.sensors.clone().sample(&self.observation(io, self.time));
        let mut system = self.system.clone();
        let mut controller = self.controller.clone();
        let desired = system.desired_force(&self.state, &obs);
        let command = controller.command(desired, &obs);
        self.write(io, desired, command);
        self.shown = Some(key);
    }
}
