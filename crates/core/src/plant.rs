//! The plant trait and the observation a controller sees.

use crate::{DamperKinematics, Error, StateVector};

/// A prescribed motion at one instant: displacement (m), velocity (m/s), acceleration (m/s²).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Excitation {
    /// Displacement (m).
    pub displacement: f64,
    /// Velocity (m/s).
    pub velocity: f64,
    /// Acceleration (m/s²).
    pub acceleration: f64,
}

/// What the sensors of a suspension report at one sample: the damper sits between an upper
/// mass (vehicle body, seat) and a lower one (wheel, seat base).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Observation {
    /// Time (s).
    pub time: f64,
    /// Upper-mass displacement (m), measured from the position at which, with the lower mass
    /// at rest, the suspension spring carries no force. At static equilibrium it is therefore
    /// not zero but the offset at which the spring balances the damper's preload (≈ +1.2 mm
    /// for the quarter car with the Table 4.1 damper's 20.6 N).
    pub upper_displacement: f64,
    /// Upper-mass velocity (m/s).
    pub upper_velocity: f64,
    /// Upper-mass acceleration (m/s²).
    pub upper_acceleration: f64,
    /// Lower-mass (wheel or seat base) displacement (m).
    pub lower_displacement: f64,
    /// Lower-mass velocity (m/s).
    pub lower_velocity: f64,
    /// Damper relative displacement (m) and velocity (m/s).
    pub damper: DamperKinematics,
    /// Measured damper force (N), positive resisting extension.
    pub damper_force: f64,
    /// Damper surface temperature (°C), when a sensor exists; `NaN` otherwise.
    pub temperature: f64,
}

/// The dynamics of a mechanical system with one damper between an upper and a lower mass,
/// excited by a prescribed motion (the road, or a seat's base): what the engine integrates.
///
/// Every method is called with the plant's state by reference and returns by value, so the
/// engine's hot loop stays monomorphised and allocation-free.
pub trait PlantDynamics {
    /// The mechanical continuous states.
    type State: StateVector;

    /// Names of the states, in order.
    fn state_names(&self) -> &'static [&'static str];

    /// The damper's relative displacement (m) and velocity (m/s) in the state `state` under the
    /// excitation `excitation`.
    fn damper_kinematics(&self, state: &Self::State, excitation: &Excitation) -> DamperKinematics;

    /// State derivative under the excitation `excitation` with the damper force `force` (N).
    fn derivative(&self, state: &Self::State, excitation: &Excitation, force: f64) -> Self::State;

    /// Static equilibrium under the excitation `excitation` (at rest) with a damper whose static
    /// force at relative displacement `x` (m) is `static_force(x)` (N).
    fn equilibrium(
        &self,
        excitation: &Excitation,
        static_force: &dyn Fn(f64) -> f64,
    ) -> Result<Self::State, Error>;

    /// A bound on the plant's fastest natural rate (rad/s) with a linear damper of
    /// coefficient `damping` (N·s/m), for choosing a stable sub-step.
    fn max_rate(&self, damping: f64) -> f64;
}

/// What a plant reports: the recorded output signals, and the true [`Observation`] that the
/// sensor stage (`Sensors`) turns into what the controllers see.
pub trait PlantOutputs: PlantDynamics {
    /// Number of reported output signals.
    const OUTPUTS: usize;

    /// Names of the reported output signals (`OUTPUTS` of them), in order.
    fn output_names(&self) -> &'static [&'static str];

    /// The reported signals, `OUTPUTS` of them, written into `out`, for the state `state`, the
    /// excitation `excitation` and the damper force `force` (N).
    fn outputs(&self, state: &Self::State, excitation: &Excitation, force: f64, out: &mut [f64]);

    /// The true observation at time `time` (s): every signal exactly as the plant has it, the
    /// damper force `force` (N) included. Sensor models act on it afterwards.
    fn observe(&self, state: &Self::State, excitation: &Excitation, force: f64, time: f64) -> Observation;
}

/// A complete plant: its dynamics and its outputs. Implemented for every type that has both;
/// write bounds as `P: Plant`, implement [`PlantDynamics`] and [`PlantOutputs`].
pub trait Plant: PlantDynamics + PlantOutputs {}

impl<T: PlantDynamics + PlantOutputs> Plant for T {}
