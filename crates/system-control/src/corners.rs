//! One system controller applied at every corner of a vehicle.

use mrdamp_core::{SystemController, VehicleController, VehicleObservation};

/// A system controller of one type at each of `N` corners: corner `i`'s controller sees
/// corner `i`'s observation (the body's motion above that corner as the upper mass, the
/// corner's wheel as the lower one) and commands corner `i`'s damper. Each keeps its own
/// state (a sliding mode's reference model runs per corner).
#[derive(Clone, Debug, PartialEq)]
pub struct PerCorner<S, const N: usize> {
    controllers: [S; N],
}

impl<S, const N: usize> PerCorner<S, N> {
    /// The controllers, in the vehicle's corner order.
    pub fn new(controllers: [S; N]) -> Self {
        Self { controllers }
    }
    /// The controller at each corner.
    pub fn controllers(&self) -> &[S; N] {
        &self.controllers
    }
    /// The controllers, taken out.
    pub fn into_controllers(self) -> [S; N] {
        self.controllers
    }
}

impl<S: SystemController, const N: usize> VehicleController<N> for PerCorner<S, N> {
    type State = [S::State; N];
    /// The one controller's state names on a plant with one corner; none (numbered by the
    /// engine) on several.
    fn state_names(&self) -> &'static [&'static str] {
        if N == 1 { self.controllers[0].state_names() } else { &[] }
    }
    fn initial_state(&self, obs: &VehicleObservation<N>) -> Self::State {
        std::array::from_fn(|i| self.controllers[i].initial_state(&obs.corners[i]))
    }
    #[inline]
    fn derivative(&self, s: &Self::State, obs: &VehicleObservation<N>) -> Self::State {
        std::array::from_fn(|i| self.controllers[i].derivative(&s[i], &obs.corners[i]))
    }
    #[inline]
    fn desired_forces(&mut self, s: &Self::State, obs: &VehicleObservation<N>) -> [f64; N] {
        std::array::from_fn(|i| self.controllers[i].desired_force(&s[i], &obs.corners[i]))
    }
}
