//! System- and damper-controller traits, and the trivial controllers of passive suspensions.

use crate::{Observation, StateVector, VoltageCommand};

/// A system controller: reads the sensed observation each sample and asks for a damper force.
///
/// It may carry continuous states (a reference model, eq 6.4) that the engine integrates with
/// the plant; `derivative` is evaluated at every integrator stage, with the sensors' view
/// between samples ([`crate::Sensors::between_samples`]).
pub trait SystemController {
    /// Continuous states of the controller (`[f64; 0]` when it has none).
    type State: StateVector;
    /// Names of the states, in order.
    fn state_names(&self) -> &'static [&'static str];
    /// Initial states, given the first sensed observation (at t = 0).
    fn initial_state(&self, obs: &Observation) -> Self::State;
    /// Derivative of the controller states.
    fn derivative(&self, s: &Self::State, obs: &Observation) -> Self::State;
    /// Desired damper force (N) for this sample, positive resisting extension.
    fn desired_force(&mut self, s: &Self::State, obs: &Observation) -> f64;
}

/// A damper controller: turns a desired force into a command voltage each sample.
pub trait DamperController {
    /// The command voltage for the desired force `desired` (N) and the sensed observation.
    fn command(&mut self, desired: f64, obs: &Observation) -> VoltageCommand;
    /// The largest voltage it ever commands (V).
    fn v_max(&self) -> f64;
}

/// The system controller of passive suspensions: asks for no force.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoController;

impl SystemController for NoController {
    type State = [f64; 0];
    fn state_names(&self) -> &'static [&'static str] {
        &[]
    }
    fn initial_state(&self, _: &Observation) -> Self::State {
        []
    }
    fn derivative(&self, _: &Self::State, _: &Observation) -> Self::State {
        []
    }
    fn desired_force(&mut self, _: &Self::State, _: &Observation) -> f64 {
        0.0
    }
}

/// A damper controller that holds one voltage (V): 0 V is the MR-passive suspension
/// ("current driver turned off", thesis §6.5).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ConstantVoltage(pub f64);

impl DamperController for ConstantVoltage {
    fn command(&mut self, _: f64, _: &Observation) -> VoltageCommand {
        VoltageCommand { voltage: self.0, fail_safe: false }
    }
    fn v_max(&self) -> f64 {
        self.0
    }
}
