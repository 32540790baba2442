//! The system controller of a plant with corners: one controller per corner, or a car's
//! modal skyhook, behind one type.

use mrdamp_core::{StateVector, SystemController, VehicleController, VehicleObservation};
use mrdamp_sim::fault::SystemGuard;
use mrdamp_system_control::{ModalSkyhook, PerCorner};

/// The system controller of a plant with `K` corners: a controller of one kind at each
/// corner (`S` at every corner; the one corner of a one-damper plant), or the modal skyhook of
/// a car's body. The state is the per-corner one in both (the modal skyhook has none of its
/// own: its part stays zero).
#[derive(Clone, Debug)]
pub enum PlantSystem<S, const K: usize> {
    /// One controller per corner.
    PerCorner(PerCorner<S, K>),
    /// The modal skyhook of a car.
    Modal(ModalSkyhook<K>),
}

impl<S, const K: usize> PlantSystem<S, K> {
    /// The same controllers, each corner's kept finite through non-finite readings
    /// ([`SystemGuard`]; the modal skyhook has no state to guard).
    pub fn guarded(self) -> PlantSystem<SystemGuard<S>, K> {
        match self {
            Self::PerCorner(p) => {
                PlantSystem::PerCorner(PerCorner::new(p.into_controllers().map(SystemGuard)))
            }
            Self::Modal(m) => PlantSystem::Modal(m),
        }
    }
}

impl<S> PlantSystem<S, 1> {
    /// The one corner's controller of a one-damper plant (`None` for the modal skyhook, which
    /// only a car has).
    pub fn into_corner(self) -> Option<S> {
        match self {
            Self::PerCorner(p) => {
                let [one] = p.into_controllers();
                Some(one)
            }
            Self::Modal(_) => None,
        }
    }
}

impl<S: SystemController, const K: usize> VehicleController<K> for PlantSystem<S, K> {
    type State = [S::State; K];
    fn state_names(&self) -> &'static [&'static str] {
        match self {
            Self::PerCorner(p) => p.state_names(),
            Self::Modal(_) => &[],
        }
    }
    fn initial_state(&self, obs: &VehicleObservation<K>) -> Self::State {
        match self {
            Self::PerCorner(p) => p.initial_state(obs),
            Self::Modal(_) => StateVector::zeros(),
        }
    }
    #[inline]
    fn derivative(&self, s: &Self::State, obs: &VehicleObservation<K>) -> Self::State {
        match self {
            Self::PerCorner(p) => p.derivative(s, obs),
            Self::Modal(_) => StateVector::zeros(),
        }
    }
    #[inline]
    fn desired_forces(&mut self, s: &Self::State, obs: &VehicleObservation<K>) -> [f64; K] {
        match self {
            Self::PerCorner(p) => p.desired_forces(s, obs),
            Self::Modal(m) => m.desired_forces(&[], obs),
        }
    }
}
