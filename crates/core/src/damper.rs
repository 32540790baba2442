//! The damper-model trait.

use crate::StateVector;

/// The mechanical input of a damper: relative displacement and velocity of its two ends.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DamperKinematics {
    /// Relative displacement `x` (m), positive in extension.
    pub x: f64,
    /// Relative velocity `ẋ` (m/s).
    pub xdot: f64,
}

/// A damper's force and the derivative of its internal states at one instant.
#[derive(Clone, Copy, Debug)]
pub struct DamperEval<S> {
    /// Force (N), positive when it resists extension (it acts to pull the ends together).
    pub force: f64,
    /// Time derivative of the internal states.
    pub derivative: S,
}

/// A damper model: relative displacement `x` (m), velocity `ẋ` (m/s) and command voltage
/// (V) in, force (N) out, with internal continuous states.
///
/// Discrete-time models (neural networks, a sampled test rig) update themselves in
/// [`Damper::on_sample`], called once per controller sample, and hold their force between
/// samples.
pub trait Damper {
    /// The internal continuous states.
    type State: StateVector;

    /// Names of the internal states, in order, for reports and divergence errors.
    fn state_names(&self) -> &'static [&'static str];

    /// The internal states at rest (ẋ = 0) at displacement `x` (m) with the command voltage
    /// `voltage` (V) applied long enough for every filter to settle.
    fn rest_state(&self, x: f64, voltage: f64) -> Self::State;

    /// Force and state derivative for the states `s`, the kinematics `k` and the command
    /// voltage (V).
    fn evaluate(&self, s: &Self::State, k: DamperKinematics, voltage: f64) -> DamperEval<Self::State>;

    /// Force (N) alone; see [`Damper::evaluate`].
    fn force(&self, s: &Self::State, k: DamperKinematics, voltage: f64) -> f64 {
        self.evaluate(s, k, voltage).force
    }

    /// Static force (N) at rest at displacement `x` (m) and voltage (V): the preload.
    fn static_force(&self, x: f64, voltage: f64) -> f64 {
        self.force(&self.rest_state(x, voltage), DamperKinematics { x, xdot: 0.0 }, voltage)
    }

    /// A bound on the damper's fastest linear rate (s⁻¹) at velocities up to `max_speed`
    /// (m/s), used to choose a stable integration sub-step. Zero when the damper has no states.
    fn max_rate(&self, max_speed: f64) -> f64 {
        let _ = max_speed;
        0.0
    }

    /// Called once per controller sample with the sampled kinematics and the held voltage;
    /// discrete-time models update here. The default does nothing.
    fn on_sample(&mut self, s: &mut Self::State, k: DamperKinematics, voltage: f64) {
        let _ = (s, k, voltage);
    }
}

impl<D: Damper + ?Sized> Damper for Box<D> {
    type State = D::State;
    fn state_names(&self) -> &'static [&'static str] {
        (**self).state_names()
    }
    fn rest_state(&self, x: f64, voltage: f64) -> Self::State {
        (**self).rest_state(x, voltage)
    }
    fn evaluate(&self, s: &Self::State, k: DamperKinematics, voltage: f64) -> DamperEval<Self::State> {
        (**self).evaluate(s, k, voltage)
    }
    fn max_rate(&self, max_speed: f64) -> f64 {
        (**self).max_rate(max_speed)
    }
    fn on_sample(&mut self, s: &mut Self::State, k: DamperKinematics, voltage: f64) {
        (**self).on_sample(s, k, voltage)
    }
}
