//! The fail-safe around the controllers: [`FailSafe`] (the damper controller's supervisor,
//! passive 0 V on a detected sensor fault), [`SystemGuard`] (keeps a system controller's
//! reference model finite through non-finite readings) and [`PowerCut`] (the power-loss fault).

use mrdamp_core::{DamperController, Observation, StateVector, SystemController, VoltageCommand};
use serde::Serialize;

use super::monitor::{Check, MonitorSettings, SensorMonitor};
use super::spec::{Fault, FaultKind, FaultTarget};

/// The passive fail-safe command: 0 V, flagged.
const PASSIVE: VoltageCommand = VoltageCommand { voltage: 0.0, fail_safe: true };

/// When and how a fault was found.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Detection {
    /// The sample's time (s).
    pub time: f64,
    /// The check that found it.
    pub check: Check,
}

/// What a [`FailSafe`] found during a run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SupervisorLog {
    /// The first detection on each sensor, in the order of [`super::Sensor::ALL`].
    pub first: [Option<Detection>; 8],
    /// The first sample at which the wrapped controller itself answered with its fail-safe
    /// (a non-finite desired force or reading) (s).
    pub controller_fail_safe: Option<f64>,
    /// The first sample commanded passive (0 V, flagged) by the supervisor (s).
    pub fallback_at: Option<f64>,
}

/// The damper controller's fail-safe supervisor, the thesis's fail-safe argument (§2.2: the
/// MR damper "can fail-safe to passive damping mode"; §2.4.1: "if any fault happened in the
/// system, the MR damper still works as a passive damper … depending on the off-state"):
/// every sample it validates the sensed observation ([`SensorMonitor`]) and, from the very
/// sample on which a check fails (or the wrapped controller answers with its own fail-safe),
/// commands 0 V with the fail-safe flag. The fallback is latched for the rest of the run: a
/// sensor once found faulty is not trusted again without a reset.
///
/// Whatever the wrapped controller returns, the command is within `[0, V_max]`: a non-finite
/// voltage becomes the fail-safe.
#[derive(Clone, Debug)]
pub struct FailSafe<C> {
    inner: C,
    monitor: SensorMonitor,
    log: SupervisorLog,
}

impl<C: DamperController> FailSafe<C> {
    /// `inner` supervised with the monitor settings `settings`.
    pub fn new(inner: C, settings: MonitorSettings) -> Self {
        Self { inner, monitor: SensorMonitor::new(settings), log: SupervisorLog::default() }
    }

    /// What it found so far.
    pub fn log(&self) -> &SupervisorLog {
        &self.log
    }

    /// The wrapped controller.
    pub fn inner(&self) -> &C {
        &self.inner
    }
}

impl<C: DamperController> DamperController for FailSafe<C> {
    fn command(&mut self, desired: f64, obs: &Observation) -> VoltageCommand {
        let mut found = false;
        let first = &mut self.log.first;
        self.monitor.check(obs, |sensor, check| {
            found = true;
            first[sensor.index()].get_or_insert(Detection { time: obs.time, check });
        });
        // The wrapped controller runs every sample, so that its memory stays in time order.
        let cmd = self.inner.command(desired, obs);
        if cmd.fail_safe {
            self.log.controller_fail_safe.get_or_insert(obs.time);
            found = true;
        }
        if found || self.log.fallback_at.is_some() {
            self.log.fallback_at.get_or_insert(obs.time);
            return PASSIVE;
        }
        let v_max = self.inner.v_max();
        if cmd.voltage.is_finite() {
            VoltageCommand { voltage: cmd.voltage.clamp(0.0, v_max), fail_safe: false }
        } else {
            self.log.controller_fail_safe.get_or_insert(obs.time);
            self.log.fallback_at.get_or_insert(obs.time);
            PASSIVE
        }
    }

    fn v_max(&self) -> f64 {
        self.inner.v_max()
    }
}

/// A system controller whose continuous states stay finite through non-finite readings: where
/// the wrapped derivative (or initial state) is not finite, the reference model is held
/// (derivative zero; initial state zero). Finite inputs pass through unchanged, bit for bit.
#[derive(Clone, Debug)]
pub struct SystemGuard<S>(pub S);

fn finite<T: StateVector>(s: &T) -> bool {
    (0..T::LEN).all(|i| s.get(i).is_finite())
}

impl<S: SystemController> SystemController for SystemGuard<S> {
    type State = S::State;
    fn state_names(&self) -> &'static [&'static str] {
        self.0.state_names()
    }
    fn initial_state(&self, obs: &Observation) -> S::State {
        let s = self.0.initial_state(obs);
        if finite(&s) { s } else { S::State::zeros() }
    }
    #[inline]
    fn derivative(&self, s: &S::State, obs: &Observation) -> S::State {
        let d = self.0.derivative(s, obs);
        if finite(&d) { d } else { S::State::zeros() }
    }
    #[inline]
    fn desired_force(&mut self, s: &S::State, obs: &Observation) -> f64 {
        self.0.desired_force(s, obs)
    }
}

/// The power-loss fault: within each `power:loss` window the coil gets 0 V whatever the
/// wrapped controller asks, and the drive's supply monitor flags it (fail-safe set) from the
/// first sample of the window. Outside the windows it passes the command through.
#[derive(Clone, Debug)]
pub struct PowerCut<C> {
    inner: C,
    windows: Vec<Fault>,
    lost_at: Vec<Option<f64>>,
}

impl<C: DamperController> PowerCut<C> {
    /// `inner` at the corner named `corner` (`""` for a one-damper plant) with the
    /// `power:loss` faults of `faults` that act there (the others are ignored).
    pub fn new(inner: C, faults: &[Fault], corner: &str) -> Self {
        let windows: Vec<Fault> = faults
            .iter()
            .filter(|f| f.target == FaultTarget::Power && f.kind == FaultKind::Loss && f.at(corner))
            .copied()
            .collect();
        let lost_at = vec![None; windows.len()];
        Self { inner, windows, lost_at }
    }

    /// The power-loss faults and the first sample each was in force (s).
    pub fn losses(&self) -> impl Iterator<Item = (&Fault, Option<f64>)> {
        self.windows.iter().zip(self.lost_at.iter().copied())
    }

    /// The wrapped controller.
    pub fn inner(&self) -> &C {
        &self.inner
    }
}

impl<C: DamperController> DamperController for PowerCut<C> {
    fn command(&mut self, desired: f64, obs: &Observation) -> VoltageCommand {
        let cmd = self.inner.command(desired, obs);
        let mut lost = false;
        for (w, at) in self.windows.iter().zip(self.lost_at.iter_mut()) {
            if w.active(obs.time) {
                lost = true;
                at.get_or_insert(obs.time);
            }
        }
        if lost { PASSIVE } else { cmd }
    }

    fn v_max(&self) -> f64 {
        self.inner.v_max()
    }
}

#[cfg(test)]
mod tests {
    use mrdamp_core::ConstantVoltage;

    use super::super::spec::Sensor;
    use super::*;

    fn obs(k: usize) -> Observation {
        let t = k as f64 * 1e-3;
        let mut o = Observation { time: t, ..Default::default() };
        for s in Sensor::ALL {
            s.write(&mut o, 0.01 * (t * 9.0 + s.index() as f64).sin());
        }
        o
    }

    #[test]
    fn falls_back_on_the_sample_of_detection_and_stays() {
        let mut c = FailSafe::new(ConstantVoltage(1.5), MonitorSettings::default());
        for k in 0..50 {
            let mut o = obs(k);
            if k == 20 {
                o.damper_force = f64::INFINITY;
            }
            let cmd = c.command(0.0, &o);
            assert_eq!(cmd, if k < 20 { VoltageCommand { voltage: 1.5, fail_safe: false } } else { PASSIVE });
        }
        let log = c.log();
        assert_eq!(log.fallback_at, Some(20.0 * 1e-3));
        assert_eq!(log.first[Sensor::Force.index()].map(|d| d.check), Some(Check::NonFinite));
        assert!(log.first[Sensor::Sws.index()].is_none());
    }

    #[test]
    fn clamps_and_catches_a_non_finite_voltage() {
        struct Wild(f64);
        impl DamperController for Wild {
            fn command(&mut self, _: f64, _: &Observation) -> VoltageCommand {
                VoltageCommand { voltage: self.0, fail_safe: false }
            }
            fn v_max(&self) -> f64 {
                2.0
            }
        }
        let mut c = FailSafe::new(Wild(7.0), MonitorSettings::default());
        assert_eq!(c.command(0.0, &obs(0)).voltage, 2.0);
        let mut c = FailSafe::new(Wild(f64::NAN), MonitorSettings::default());
        assert_eq!(c.command(0.0, &obs(0)), PASSIVE);
        assert_eq!(c.log().controller_fail_safe, Some(0.0));
    }

    #[test]
    fn power_cut_forces_zero_in_its_window() {
        let faults: Vec<Fault> = vec!["power:loss@0.01-0.02".parse().unwrap()];
        let mut c = PowerCut::new(ConstantVoltage(1.0), &faults, "");
        let volts: Vec<f64> = (0..30).map(|k| c.command(0.0, &obs(k)).voltage).collect();
        assert!(volts[..10].iter().chain(&volts[20..]).all(|v| *v == 1.0));
        assert!(volts[10..20].iter().all(|v| *v == 0.0));
        assert_eq!(c.losses().next().unwrap().1, Some(10.0 * 1e-3));
    }
}
