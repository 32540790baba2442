//! The desktop traits for the control laws of `mrdamp-embedded-control`: which sensed values
//! of an [`Observation`] each law reads. (Here because of the orphan rule: the traits are
//! this crate's, the laws the no_std crate's, which cannot depend on this one.)

use mrdamp_embedded_control::{
    ContinuousState, Groundhook, Heaviside, Hybrid, InverseModel, InverseRnn, Signum, Skyhook, SlidingMode,
};

use crate::{DamperController, Observation, SystemController, VoltageCommand};

macro_rules! force_sensor_damper_controller {
    ($($t:ty),*) => {$(
        /// Reads the measured damper force `obs.damper_force` (N).
        impl DamperController for $t {
            #[inline]
            fn command(&mut self, desired: f64, obs: &Observation) -> VoltageCommand {
                self.step(desired, obs.damper_force)
            }
            fn v_max(&self) -> f64 {
                self.params().v_max
            }
        }
    )*};
}

force_sensor_damper_controller!(Heaviside, Signum, ContinuousState);

/// Reads the relative displacement `obs.damper.x` (m) only: no force sensor.
impl<M: InverseModel> DamperController for InverseRnn<M> {
    #[inline]
    fn command(&mut self, desired: f64, obs: &Observation) -> VoltageCommand {
        self.step(desired, obs.damper.x)
    }
    fn v_max(&self) -> f64 {
        self.params().v_max
    }
}

macro_rules! stateless_system_controller {
    ($t:ty, |$c:ident, $o:ident| $body:expr) => {
        impl SystemController for $t {
            type State = [f64; 0];
            fn state_names(&self) -> &'static [&'static str] {
                &[]
            }
            fn initial_state(&self, _: &Observation) -> [f64; 0] {
                []
            }
            fn derivative(&self, _: &[f64; 0], _: &Observation) -> [f64; 0] {
                []
            }
            #[inline]
            fn desired_force(&mut self, _: &[f64; 0], obs: &Observation) -> f64 {
                let ($c, $o) = (&*self, obs);
                $body
            }
        }
    };
}

stateless_system_controller!(Skyhook, |c, obs| c.force(obs.upper_velocity, obs.damper.xdot));
stateless_system_controller!(Groundhook, |c, obs| c.force(obs.lower_velocity, obs.damper.xdot));
stateless_system_controller!(Hybrid, |c, obs| c.force(
    obs.upper_velocity,
    obs.lower_velocity,
    obs.damper.xdot
));

/// The reference model's states `[x_ref, ẋ_ref]` are integrated by the engine; the upper mass
/// is `obs.upper_*`, the lower mass (wheel, seat base) `obs.lower_displacement`.
impl SystemController for SlidingMode {
    type State = [f64; 2];
    fn state_names(&self) -> &'static [&'static str] {
        &Self::STATE_NAMES
    }
    fn initial_state(&self, obs: &Observation) -> [f64; 2] {
        Self::initial_reference(obs.upper_displacement, obs.upper_velocity)
    }
    #[inline]
    fn derivative(&self, s: &[f64; 2], obs: &Observation) -> [f64; 2] {
        self.reference_derivative(s, obs.lower_displacement)
    }
    #[inline]
    fn desired_force(&mut self, s: &[f64; 2], obs: &Observation) -> f64 {
        self.force(s, obs.upper_displacement, obs.upper_velocity, obs.lower_displacement)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DamperKinematics;
    use mrdamp_embedded_control::{
        ContinuousStateParams, HybridParams, InverseRnnParams, SkyhookParams, SlidingModeParams,
    };

    /// `v̂ = 0.01·f_d + 100·x`.
    struct Linear;
    impl InverseModel for Linear {
        fn step(&mut self, f: f64, x: f64) -> f64 {
            0.01 * f + 100.0 * x
        }
        fn reset(&mut self) {}
    }

    #[test]
    fn damper_controllers_read_their_sensors() {
        let obs = Observation {
            damper_force: 200.0,
            damper: DamperKinematics { x: 0.005, xdot: 0.1 },
            ..Default::default()
        };
        let mut cs = ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap();
        assert_eq!(cs.command(300.0, &obs), cs.step(300.0, 200.0));
        assert_eq!(DamperController::v_max(&cs), 2.0);
        // The inverse RNN never reads the force sensor: a NaN there changes nothing.
        let mut rnn = InverseRnn::new(Linear, InverseRnnParams::vehicle()).unwrap();
        let blind = Observation { damper_force: f64::NAN, ..obs };
        assert_eq!(rnn.command(100.0, &blind), VoltageCommand { voltage: 1.5, fail_safe: false });
    }

    #[test]
    fn system_controllers_read_their_sensors() {
        let obs = Observation {
            upper_displacement: 0.01,
            upper_velocity: 0.2,
            lower_displacement: 0.002,
            lower_velocity: -0.1,
            damper: DamperKinematics { x: 0.008, xdot: 0.3 },
            ..Default::default()
        };
        let mut sky = Skyhook::new(SkyhookParams { c_sky: 1000.0, clipped: true }).unwrap();
        assert_eq!(sky.desired_force(&[], &obs), 200.0);
        let p = HybridParams { c_sky: 1000.0, c_gnd: 2000.0, alpha: 0.25, clipped: true };
        let mut h = Hybrid::new(p).unwrap();
        assert_eq!(h.desired_force(&[], &obs), Hybrid::new(p).unwrap().force(0.2, -0.1, 0.3));
        let mut smc = SlidingMode::new(SlidingModeParams::table_6_2()).unwrap();
        let s = smc.initial_state(&obs);
        assert_eq!(s, [0.01, 0.2]);
        assert_eq!(smc.desired_force(&s, &obs), smc.force(&s, 0.01, 0.2, 0.002));
        assert_eq!(smc.derivative(&[0.0, 0.0], &obs)[1], 50_000.0 * 0.002 / 200.0);
        assert_eq!(smc.state_names(), &["x_ref", "xdot_ref"]);
    }
}
