//! A rigid actuator: the damper's relative motion is the excitation itself (a test machine).

use mrdamp_core::{DamperKinematics, Error, Excitation, Observation, PlantDynamics, PlantOutputs};

/// Imposes the excitation as the damper's relative displacement and velocity, as an ideal
/// test machine does. No states; outputs `x` (m), `xdot` (m/s), `force` (N).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Actuator;

impl PlantDynamics for Actuator {
    type State = [f64; 0];

    fn state_names(&self) -> &'static [&'static str] {
        &[]
    }
    #[inline]
    fn damper_kinematics(&self, _: &[f64; 0], excitation: &Excitation) -> DamperKinematics {
        DamperKinematics { x: excitation.displacement, xdot: excitation.velocity }
    }
    #[inline]
    fn derivative(&self, _: &[f64; 0], _: &Excitation, _: f64) -> [f64; 0] {
        []
    }
    fn equilibrium(&self, _: &Excitation, _: &dyn Fn(f64) -> f64) -> Result<[f64; 0], Error> {
        Ok([])
    }
    fn max_rate(&self, _: f64) -> f64 {
        0.0
    }
}

impl PlantOutputs for Actuator {
    const OUTPUTS: usize = 3;

    fn output_names(&self) -> &'static [&'static str] {
        &["x", "xdot", "force"]
    }
    fn outputs(&self, _: &[f64; 0], excitation: &Excitation, force: f64, out: &mut [f64]) {
        for (o, value) in out.iter_mut().zip([excitation.displacement, excitation.velocity, force]) {
            *o = value;
        }
    }
    fn observe(&self, _: &[f64; 0], excitation: &Excitation, force: f64, time: f64) -> Observation {
        Observation {
            time,
            upper_displacement: excitation.displacement,
            upper_velocity: excitation.velocity,
            upper_acceleration: excitation.acceleration,
            damper: DamperKinematics { x: excitation.displacement, xdot: excitation.velocity },
            damper_force: force,
            temperature: f64::NAN,
            ..Observation::default()
        }
    }
}
