//! Vehicles with a damper at every corner: the multi-corner counterparts of
//! [`crate::PlantDynamics`], [`crate::PlantOutputs`], [`crate::Road`] and
//! [`crate::SystemController`], for a closed loop with `N` dampers.

use crate::{DamperKinematics, Error, Excitation, Observation, StateVector};

/// The rigid body's motion in its modal coordinates, at its centre of mass: heave `z` (m,
/// up), pitch `θ` (rad, front up) and roll `φ` (rad, left side up), and their rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyMotion {
    /// Heave `z` (m), positive up.
    pub heave: f64,
    /// Heave velocity `ż` (m/s).
    pub heave_velocity: f64,
    /// Pitch `θ` (rad), positive when the front rises.
    pub pitch: f64,
    /// Pitch rate `θ̇` (rad/s).
    pub pitch_rate: f64,
    /// Roll `φ` (rad), positive when the left side rises; 0 for a half car.
    pub roll: f64,
    /// Roll rate `φ̇` (rad/s).
    pub roll_rate: f64,
}

/// What the sensors of a vehicle with `N` corners report at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VehicleObservation<const N: usize> {
    /// Time (s).
    pub time: f64,
    /// Each corner as a quarter car sees it: the upper mass is the body at the corner's
    /// damper mount (its displacement, velocity and acceleration there), the lower mass the
    /// corner's wheel; the damper's kinematics and force.
    pub corners: [Observation; N],
    /// The body's modal motion.
    pub body: BodyMotion,
}

/// The dynamics of a vehicle with `N` dampers, one per corner, each between the body and
/// a wheel, excited by one road input per wheel: what the multi-corner engine integrates.
pub trait VehicleDynamics<const N: usize> {
    /// The mechanical continuous states.
    type State: StateVector;

    /// Names of the states, in order.
    fn state_names(&self) -> &'static [&'static str];

    /// Short names of the corners, in order (`fl`, `fr`, `rl`, `rr`; `f`, `r`), used as
    /// suffixes of per-corner signals.
    fn corner_names(&self) -> &'static [&'static str; N];

    /// Each damper's relative displacement (m) and velocity (m/s).
    fn damper_kinematics(&self, state: &Self::State, road: &[Excitation; N]) -> [DamperKinematics; N];

    /// State derivative under the road inputs `road` with the damper forces `forces` (N,
    /// each positive resisting its damper's extension).
    fn derivative(&self, state: &Self::State, road: &[Excitation; N], forces: &[f64; N]) -> Self::State;

    /// Static equilibrium on the road `road` (at rest), the damper at corner `i` having the
    /// static force `static_force(i, x)` (N) at relative displacement `x` (m).
    fn equilibrium(
        &self,
        road: &[Excitation; N],
        static_force: &dyn Fn(usize, f64) -> f64,
    ) -> Result<Self::State, Error>;

    /// A bound on the fastest natural rate (rad/s) with a linear damper of coefficient
    /// `damping` (N·s/m) at every corner, for choosing a stable sub-step.
    fn max_rate(&self, damping: f64) -> f64;
}

/// What a vehicle reports: recorded signals and the true [`VehicleObservation`].
pub trait VehicleOutputs<const N: usize>: VehicleDynamics<N> {
    /// Number of reported output signals.
    const OUTPUTS: usize;

    /// Names of the reported output signals (`OUTPUTS` of them), in order.
    fn output_names(&self) -> &'static [&'static str];

    /// The reported signals, `OUTPUTS` of them, written into `out`.
    fn outputs(&self, state: &Self::State, road: &[Excitation; N], forces: &[f64; N], out: &mut [f64]);

    /// The true observation at time `time` (s).
    fn observe(
        &self,
        state: &Self::State,
        road: &[Excitation; N],
        forces: &[f64; N],
        time: f64,
    ) -> VehicleObservation<N>;
}

/// A complete vehicle: dynamics and outputs (blanket impl).
pub trait Vehicle<const N: usize>: VehicleDynamics<N> + VehicleOutputs<N> {}

impl<const N: usize, T: VehicleDynamics<N> + VehicleOutputs<N>> Vehicle<N> for T {}

/// The road under each of `N` wheels, in the vehicle's corner order: displacement (m),
/// velocity (m/s) and acceleration (m/s²) at time `t` (s).
pub trait WheelRoad<const N: usize> {
    /// The excitation under every wheel at time `t` (s).
    fn excitations(&self, t: f64) -> [Excitation; N];
    /// A short name for reports.
    fn name(&self) -> &str;
}

/// A vehicle's system controller: reads the sensed vehicle observation each sample and asks
/// for one damper force per corner (N, positive resisting extension). It may carry
/// continuous states integrated with the vehicle, as [`crate::SystemController`] does.
pub trait VehicleController<const N: usize> {
    /// Continuous states (`[f64; 0]` when none).
    type State: StateVector;
    /// Names of the states, in order (empty when the engine should number them).
    fn state_names(&self) -> &'static [&'static str];
    /// Initial states, given the first observation (at t = 0).
    fn initial_state(&self, obs: &VehicleObservation<N>) -> Self::State;
    /// Derivative of the states.
    fn derivative(&self, s: &Self::State, obs: &VehicleObservation<N>) -> Self::State;
    /// Desired damper forces (N) for this sample, one per corner.
    fn desired_forces(&mut self, s: &Self::State, obs: &VehicleObservation<N>) -> [f64; N];
}
