//! A rigid actuator: the damper's relative motion is the excitation itself (a test machine).

use mrdamp_core::{DamperKinematics, Error, Excitation, Observation, Plant};

/// Imposes the excitation as the damper's relative displacement and velocity, as an ideal
/// test machine does. No states; outputs `x` (m), `xdot` (m/s), `force` (N).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Actuator;

impl Plant for Actuator {
    type State = [f64; 0];
    const OUTPUTS: usize = 3;

    fn state_names(&self) -> &'static [&'static str] {
        &[]
    }
    fn output_names(&self) -> &'static [&'static str] {
        &["x", "xdot", "force"]
    }
    #[inline]
    fn damper_kinematics(&self, _: &[f64; 0], e: &Excitation) -> DamperKinematics {
        DamperKinematics { x: e.displacement, xdot: e.velocity }
    }
    #[inline]
    fn derivative(&self, _: &[f64; 0], _: &Excitation, _: f64) -> [f64; 0] {
        []
    }
    fn equilibrium(&self, _: &Excitation, _: &dyn Fn(f64) -> f64) -> Result<[f64; 0], Error> {
        Ok([])
    }
    fn observe(&self, _: &[f64; 0], e: &Excitation, f: f64, time: f64) -> Observation {
        Observation {
            time,
            upper_displacement: e.displacement,
            upper_velocity: e.velocity,
            upper_acceleration: e.acceleration,
            damper: DamperKinematics { x: e.displacement, xdot: e.velocity },
            damper_force: f,
            temperature: f64::NAN,
            ..Observation::default()
        }
    }
    fn outputs(&self, _: &[f64; 0], e: &Excitation, f: f64, out: &mut [f64]) {
        for (o, v) in out.iter_mut().zip([e.displacement, e.velocity, f]) {
            *o = v;
        }
    }
    fn max_rate(&self, _: f64) -> f64 {
        0.0
    }
}
