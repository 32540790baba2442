//! A plant with one damper is a vehicle with one corner: the one-damper traits
//! ([`PlantDynamics`], [`PlantOutputs`], [`Road`], [`SystemController`]) give their
//! multi-corner counterparts with `N = 1`, so that one closed-loop engine runs the quarter
//! car, the seat, a test rig and the half and full car alike.
//!
//! The single corner has the empty name, so its per-corner signals keep their plain names
//! (`voltage`, not `voltage_`), and its body motion is zero (a one-damper plant has no rigid
//! body above several corners; its upper mass is the corner observation's). Every method is a
//! move of the same values, so a one-damper plant run through the multi-corner engine gives
//! the same numbers bit for bit.

use crate::{
    BodyMotion, DamperKinematics, Error, Excitation, PlantDynamics, PlantOutputs, Road, SystemController,
    VehicleController, VehicleDynamics, VehicleObservation, VehicleOutputs, WheelRoad,
};

/// The name of the one corner of a one-damper plant.
pub const ONE_CORNER: [&str; 1] = [""];

impl<P: PlantDynamics> VehicleDynamics<1> for P {
    type State = P::State;
    #[inline(always)]
    fn state_names(&self) -> &'static [&'static str] {
        PlantDynamics::state_names(self)
    }
    #[inline(always)]
    fn corner_names(&self) -> &'static [&'static str; 1] {
        &ONE_CORNER
    }
    #[inline(always)]
    fn damper_kinematics(&self, state: &Self::State, road: &[Excitation; 1]) -> [DamperKinematics; 1] {
        [PlantDynamics::damper_kinematics(self, state, &road[0])]
    }
    #[inline(always)]
    fn derivative(&self, state: &Self::State, road: &[Excitation; 1], forces: &[f64; 1]) -> Self::State {
        PlantDynamics::derivative(self, state, &road[0], forces[0])
    }
    fn equilibrium(
        &self,
        road: &[Excitation; 1],
        static_force: &dyn Fn(usize, f64) -> f64,
    ) -> Result<Self::State, Error> {
        PlantDynamics::equilibrium(self, &road[0], &|x| static_force(0, x))
    }
    #[inline(always)]
    fn max_rate(&self, damping: f64) -> f64 {
        PlantDynamics::max_rate(self, damping)
    }
}

impl<P: PlantOutputs> VehicleOutputs<1> for P {
    const OUTPUTS: usize = <P as PlantOutputs>::OUTPUTS;
    #[inline(always)]
    fn output_names(&self) -> &'static [&'static str] {
        PlantOutputs::output_names(self)
    }
    #[inline(always)]
    fn outputs(&self, state: &Self::State, road: &[Excitation; 1], forces: &[f64; 1], out: &mut [f64]) {
        PlantOutputs::outputs(self, state, &road[0], forces[0], out);
    }
    #[inline(always)]
    fn observe(
        &self,
        state: &Self::State,
        road: &[Excitation; 1],
        forces: &[f64; 1],
        time: f64,
    ) -> VehicleObservation<1> {
        let corner = PlantOutputs::observe(self, state, &road[0], forces[0], time);
        VehicleObservation { time, corners: [corner], body: BodyMotion::default() }
    }
}

impl<R: Road> WheelRoad<1> for R {
    #[inline(always)]
    fn excitations(&self, t: f64) -> [Excitation; 1] {
        [self.excitation(t)]
    }
    fn name(&self) -> &str {
        Road::name(self)
    }
}

impl<S: SystemController> VehicleController<1> for S {
    type State = S::State;
    fn state_names(&self) -> &'static [&'static str] {
        SystemController::state_names(self)
    }
    fn initial_state(&self, obs: &VehicleObservation<1>) -> Self::State {
        SystemController::initial_state(self, &obs.corners[0])
    }
    #[inline(always)]
    fn derivative(&self, s: &Self::State, obs: &VehicleObservation<1>) -> Self::State {
        SystemController::derivative(self, s, &obs.corners[0])
    }
    #[inline(always)]
    fn desired_forces(&mut self, s: &Self::State, obs: &VehicleObservation<1>) -> [f64; 1] {
        [SystemController::desired_force(self, s, &obs.corners[0])]
    }
}
