//! The sensor stage between a plant and its controllers.

use crate::Observation;

/// The sensors between a plant and its controllers: they turn the plant's true
/// [`Observation`] into what the system controller and the damper controller see.
///
/// Data flow in the closed loop, once per controller sample:
/// plant → true observation → [`Sensors::sample`] → sensed observation → system controller
/// (desired force) and damper controller (voltage). The engine records the plant's true
/// outputs, never the sensed ones.
///
/// Contract, so that faulty sensors (noise, delay, dropout, a stuck value) fit as later
/// implementations:
/// - [`Sensors::sample`] is called exactly once per controller sample, in time order, starting
///   with the sample at t = 0 (whose sensed observation also gives the system controller's
///   initial state). A sensor with memory (a delay line, the last good value, a seeded random
///   generator) keeps it in `self` and advances it there, so a run is deterministic given how
///   the sensors were built (their seed included) and simulating twice from fresh sensors
///   gives the same record.
/// - A controller's continuous states (a reference model) are integrated with the plant
///   between samples; at each integrator stage they see [`Sensors::between_samples`] of the
///   true observation at that stage. It takes `&self`: it reads the state left by the last
///   `sample` (a held noise value, a stuck reading) and never advances it.
pub trait Sensors {
    /// What the controllers see at this sample, given the plant's true observation `truth`;
    /// advances the sensors' state by one sample.
    fn sample(&mut self, truth: &Observation) -> Observation;

    /// What a controller's continuous states see at an integrator stage between samples,
    /// given the true observation `truth` there; must not change the sensors' state.
    fn between_samples(&self, truth: &Observation) -> Observation;
}

/// Ideal sensors: the controllers see the plant's true observation, exactly. The default
/// sensor stage; it costs nothing (both methods are an inlined copy).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct IdealSensors;

impl Sensors for IdealSensors {
    #[inline(always)]
    fn sample(&mut self, truth: &Observation) -> Observation {
        *truth
    }
    #[inline(always)]
    fn between_samples(&self, truth: &Observation) -> Observation {
        *truth
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DamperKinematics;

    #[test]
    fn ideal_sensors_report_the_truth_exactly() {
        let truth = Observation {
            time: 0.25,
            upper_displacement: 1e-3,
            upper_velocity: -0.2,
            upper_acceleration: 3.5,
            lower_displacement: -2e-3,
            lower_velocity: 0.1,
            damper: DamperKinematics { x: 3e-3, xdot: -0.3 },
            damper_force: 120.5,
            temperature: f64::NAN,
        };
        let mut s = IdealSensors;
        for seen in [s.sample(&truth), s.between_samples(&truth)] {
            assert_eq!(seen.time.to_bits(), truth.time.to_bits());
            assert_eq!(seen.damper_force.to_bits(), truth.damper_force.to_bits());
            assert_eq!(seen.damper, truth.damper);
            assert!(seen.temperature.is_nan());
            assert_eq!(Observation { temperature: 0.0, ..seen }, Observation { temperature: 0.0, ..truth });
        }
    }
}
