//! Driving a damper along a prescribed motion, written once: the rig session, the replay of
//! a model over a test record, synthetic records and the ideal test machine all use it.
//!
//! Over each sample interval `[t_k, t_k + dt]` the motion of the damper's ends is given by a
//! [`PrescribedMotion`] (an analytic trajectory such as [`Sine`], a cubic Hermite through
//! the samples, or linear ramps), the command voltage is held at `voltage[k]` (zero-order
//! hold), and the damper's states are integrated by [`crate::integrate::rk4`] with `m` equal
//! sub-steps whose stages sit at `θ_i = i·h/2`, `h = dt/m`. The force of sample `k` is the
//! model's output at `t_k` with the sample's own kinematics and voltage.

use std::f64::consts::PI;

use mrdamp_core::{Damper, DamperKinematics, Error, Excitation, Road, StateVector};
use mrdamp_records::{DamperRecord, Motion};
use serde::{Deserialize, Serialize};

use crate::integrate::{self, Node, rk4};

/// A motion of the damper's ends known at the samples and between them.
pub trait PrescribedMotion {
    /// The kinematics at sample `k`.
    fn sample(&self, k: usize) -> DamperKinematics;
    /// The kinematics `theta` (s, within `[0, dt]`) into interval `k` (from sample `k`).
    fn between(&self, k: usize, theta: f64) -> DamperKinematics;
}

/// A displacement known as a function of time: `(x (m), ẋ (m/s))` at `t` (s).
pub trait Trajectory {
    /// Displacement (m) and velocity (m/s) at `t` (s).
    fn at(&self, t: f64) -> (f64, f64);
}

impl<F: Fn(f64) -> (f64, f64)> Trajectory for F {
    #[inline]
    fn at(&self, t: f64) -> (f64, f64) {
        self(t)
    }
}

/// A sinusoidal displacement `x = A·sin(2πft)` (m), passing `x = 0` at `t = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sine {
    /// Amplitude `A` (m).
    pub amplitude: f64,
    /// Frequency `f` (Hz).
    pub frequency: f64,
}

impl Sine {
    /// Peak velocity `2π f A` (m/s).
    pub fn peak_velocity(&self) -> f64 {
        2.0 * PI * self.frequency * self.amplitude
    }
}

impl Trajectory for Sine {
    #[inline]
    fn at(&self, t: f64) -> (f64, f64) {
        let w = 2.0 * PI * self.frequency;
        (self.amplitude * (w * t).sin(), self.amplitude * w * (w * t).cos())
    }
}

/// The sine as a road (the base motion of a plant): displacement, velocity, acceleration.
impl Road for Sine {
    #[inline]
    fn excitation(&self, t: f64) -> Excitation {
        let w = 2.0 * PI * self.frequency;
        let (s, c) = (w * t).sin_cos();
        Excitation {
            displacement: self.amplitude * s,
            velocity: self.amplitude * w * c,
            acceleration: -self.amplitude * w * w * s,
        }
    }
    fn name(&self) -> &str {
        "sine"
    }
}

/// A [`Trajectory`] sampled at `t_k = t0 + k·dt` and followed exactly between samples.
#[derive(Clone, Copy, Debug)]
pub struct Analytic<T> {
    /// The trajectory.
    pub trajectory: T,
    /// Time of sample 0 (s).
    pub t0: f64,
    /// Sample interval (s).
    pub dt: f64,
}

impl<T: Trajectory> PrescribedMotion for Analytic<T> {
    #[inline]
    fn sample(&self, k: usize) -> DamperKinematics {
        let (x, xdot) = self.trajectory.at(self.t0 + k as f64 * self.dt);
        DamperKinematics { x, xdot }
    }
    #[inline]
    fn between(&self, k: usize, theta: f64) -> DamperKinematics {
        let (x, xdot) = self.trajectory.at(self.t0 + k as f64 * self.dt + theta);
        DamperKinematics { x, xdot }
    }
}

/// The displacement and velocity at fraction `s ∈ [0, 1]` of an interval of length `dt` on
/// the cubic Hermite through `(x0, v0)` and `(x1, v1)`.
#[inline(always)]
pub fn hermite(x0: f64, v0: f64, x1: f64, v1: f64, dt: f64, s: f64) -> DamperKinematics {
    let s2 = s * s;
    let s3 = s2 * s;
    let x = (2.0 * s3 - 3.0 * s2 + 1.0) * x0
        + (s3 - 2.0 * s2 + s) * dt * v0
        + (-2.0 * s3 + 3.0 * s2) * x1
        + (s3 - s2) * dt * v1;
    let xdot =
        (6.0 * s2 - 6.0 * s) * (x0 - x1) / dt + (3.0 * s2 - 4.0 * s + 1.0) * v0 + (3.0 * s2 - 2.0 * s) * v1;
    DamperKinematics { x, xdot }
}

/// The motion along a record's samples: a cubic Hermite through `(x_k, ẋ_k)` and
/// `(x_{k+1}, ẋ_{k+1})` ([`Motion::Hermite`]) or linear ramps at `(x_{k+1} − x_k)/dt`
/// ([`Motion::Linear`]); at the samples, the record's own `x_k`, `ẋ_k`.
#[derive(Clone, Copy, Debug)]
pub struct Sampled<'a> {
    /// Displacement samples (m).
    pub x: &'a [f64],
    /// Velocity samples (m/s).
    pub xdot: &'a [f64],
    /// Sample interval (s).
    pub dt: f64,
    /// How the displacement moves between samples.
    pub motion: Motion,
}

impl<'a> Sampled<'a> {
    /// The motion along `rec`, as its [`DamperRecord::motion`] says.
    pub fn along(rec: &'a DamperRecord) -> Self {
        Self { x: &rec.x, xdot: &rec.xdot, dt: rec.dt, motion: rec.motion }
    }
}

impl PrescribedMotion for Sampled<'_> {
    #[inline]
    fn sample(&self, k: usize) -> DamperKinematics {
        DamperKinematics { x: self.x[k], xdot: self.xdot[k] }
    }
    #[inline]
    fn between(&self, k: usize, theta: f64) -> DamperKinematics {
        let (x0, x1) = (self.x[k], self.x[k + 1]);
        let s = theta / self.dt;
        match self.motion {
            Motion::Linear => DamperKinematics { x: x0 + s * (x1 - x0), xdot: (x1 - x0) / self.dt },
            Motion::Hermite => hermite(x0, self.xdot[k], x1, self.xdot[k + 1], self.dt, s),
        }
    }
}

/// Advances the damper state `s` over one interval of length `dt` (s) by `substeps` RK4
/// steps with `voltage` (V) held; `at(θ)` gives the kinematics `θ` into the interval (it is
/// evaluated at `θ_i = i·h/2`, `h = dt/substeps`, `i = 0 … 2·substeps`, each once).
#[inline]
pub fn advance<D: Damper + ?Sized>(
    d: &D,
    s: &D::State,
    voltage: f64,
    dt: f64,
    substeps: usize,
    at: impl Fn(f64) -> DamperKinematics,
) -> D::State {
    let m = substeps.max(1);
    let h = dt / m as f64;
    let half = 0.5 * h;
    let mut s = *s;
    let mut start = at(0.0);
    for j in 0..m {
        let middle = at((2 * j + 1) as f64 * half);
        let end = at((2 * j + 2) as f64 * half);
        s = rk4(&s, h, |node, y| {
            let k = match node {
                Node::Start => start,
                Node::Middle => middle,
                Node::End => end,
            };
            d.evaluate(y, k, voltage).derivative
        });
        start = end;
    }
    s
}

/// Checks every state of `s` is finite and within `±limit` (SI).
///
/// # Errors
/// [`Error::Diverged`] at `time` (s), naming the first offending state by the damper's
/// [`Damper::state_names`].
pub fn check_state<D: Damper + ?Sized>(d: &D, s: &D::State, time: f64, limit: f64) -> Result<(), Error> {
    for i in 0..D::State::LEN {
        let value = s.get(i);
        if !(value.is_finite() && value.abs() <= limit) {
            let state = d.state_names().get(i).map_or_else(|| format!("state[{i}]"), |n| (*n).to_string());
            return Err(Error::Diverged { time, state, value });
        }
    }
    Ok(())
}

/// Settings of [`drive`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveSettings {
    /// Time of sample 0 (s), for error messages.
    pub t0: f64,
    /// Sample interval (s).
    pub dt: f64,
    /// RK4 sub-steps per sample (≥ 1).
    pub substeps: usize,
    /// Any state beyond this magnitude (SI) counts as divergence.
    pub divergence_limit: f64,
}

/// The outcome of [`drive`]: the force at every sample and the state at the last one.
#[derive(Clone, Debug, PartialEq)]
pub struct Driven<S> {
    /// Force (N) at every sample.
    pub force: Vec<f64>,
    /// The damper's states at the last sample.
    pub state: S,
}

/// Drives damper `d` from the state `s0` along `motion` with `voltage[k]` (V) held over
/// interval `k`, and returns the force at every sample (`voltage.len()` samples).
///
/// # Errors
/// [`Error::InvalidParameter`] when `dt` is not positive, `substeps` is 0 or `voltage` is
/// empty; [`Error::Diverged`] when the force or a state becomes non-finite or a state
/// exceeds the divergence limit (naming it and the time).
pub fn drive<D: Damper + ?Sized, M: PrescribedMotion + ?Sized>(
    d: &D,
    motion: &M,
    voltage: &[f64],
    settings: DriveSettings,
    s0: D::State,
) -> Result<Driven<D::State>, Error> {
    if settings.substeps == 0 {
        return Err(Error::invalid("substeps", 0, "must be >= 1"));
    }
    drive_with(d, motion, voltage, settings, s0, |_| settings.substeps)
}

/// [`drive`] with `substeps_of(k)` RK4 sub-steps over interval `k` (each ≥ 1, checked by
/// the caller); `settings.substeps` is not used.
fn drive_with<D: Damper + ?Sized, M: PrescribedMotion + ?Sized>(
    d: &D,
    motion: &M,
    voltage: &[f64],
    settings: DriveSettings,
    s0: D::State,
    substeps_of: impl Fn(usize) -> usize,
) -> Result<Driven<D::State>, Error> {
    if voltage.is_empty() {
        return Err(Error::invalid("voltage.len", 0, "must be >= 1 (samples)"));
    }
    let mut force = Vec::with_capacity(voltage.len());
    let state = drive_loop(
        d,
        motion,
        voltage.len(),
        |k| voltage[k],
        settings,
        s0,
        substeps_of,
        |_, f| {
            force.push(f);
            Ok(())
        },
    )?;
    Ok(Driven { force, state })
}

/// [`drive`] over `n` samples with the voltage `voltage_of(k)` (V) held over interval `k`,
/// handing each sample's force (N) to `each(k, force)` as it is computed instead of keeping
/// them: the memory does not grow with `n`. Returns the state at the last sample.
///
/// # Errors
/// As [`drive`] (`n` = 0 is refused like an empty `voltage`), and the first error of `each`.
pub fn drive_streamed<D: Damper + ?Sized, M: PrescribedMotion + ?Sized>(
    d: &D,
    motion: &M,
    n: usize,
    voltage_of: impl Fn(usize) -> f64,
    settings: DriveSettings,
    s0: D::State,
    each: impl FnMut(usize, f64) -> Result<(), Error>,
) -> Result<D::State, Error> {
    if settings.substeps == 0 {
        return Err(Error::invalid("substeps", 0, "must be >= 1"));
    }
    if n == 0 {
        return Err(Error::invalid("voltage.len", 0, "must be >= 1 (samples)"));
    }
    drive_loop(d, motion, n, voltage_of, settings, s0, |_| settings.substeps, each)
}

/// The one loop of [`drive`] and [`drive_streamed`]: `n ≥ 1` samples.
#[allow(clippy::too_many_arguments)]
fn drive_loop<D: Damper + ?Sized, M: PrescribedMotion + ?Sized>(
    d: &D,
    motion: &M,
    n: usize,
    voltage_of: impl Fn(usize) -> f64,
    settings: DriveSettings,
    s0: D::State,
    substeps_of: impl Fn(usize) -> usize,
    mut each: impl FnMut(usize, f64) -> Result<(), Error>,
) -> Result<D::State, Error> {
    let DriveSettings { t0, dt, divergence_limit, .. } = settings;
    mrdamp_core::ensure_positive("dt", dt, "s")?;
    let mut s = s0;
    for k in 0..n {
        let u = voltage_of(k);
        let f = d.force(&s, motion.sample(k), u);
        if !f.is_finite() {
            return Err(Error::Diverged { time: t0 + k as f64 * dt, state: "force".into(), value: f });
        }
        each(k, f)?;
        if k + 1 == n {
            break;
        }
        s = advance(d, &s, u, dt, substeps_of(k), |theta| motion.between(k, theta));
        check_state(d, &s, t0 + (k + 1) as f64 * dt, divergence_limit)?;
    }
    Ok(s)
}

/// [`drive`] along a record's own samples ([`Sampled::along`]) and voltage.
///
/// # Errors
/// As [`drive`].
pub fn drive_record<D: Damper + ?Sized>(
    d: &D,
    rec: &DamperRecord,
    substeps: usize,
    divergence_limit: f64,
    s0: D::State,
) -> Result<Driven<D::State>, Error> {
    let settings = DriveSettings { t0: rec.t0, dt: rec.dt, substeps, divergence_limit };
    drive(d, &Sampled::along(rec), &rec.voltage, settings, s0)
}

/// The RK4 sub-steps of each interval `k` (from sample `k` to `k + 1`) of a record from the
/// damper's rate bound at the interval's own speed: `h·λ ≤ h_lambda` with
/// `λ = d.max_rate(1.2·v_k)` by the one rule [`integrate::substeps`], within `[min, max]`,
/// where `v_k` is the largest speed of the interval's ends, `max(|ẋ_k|, |ẋ_{k+1}|)`
/// ([`Motion::Hermite`]), or its ramp speed `|x_{k+1} − x_k|/dt` ([`Motion::Linear`]).
/// Most intervals of a random record move far slower than its peak, so this is much cheaper
/// than one count from the peak speed at the same accuracy target; it depends on the record
/// and the damper only, so replays stay deterministic. `rec.len() − 1` counts (none for a
/// single sample).
pub fn record_substeps<D: Damper + ?Sized>(
    d: &D,
    rec: &DamperRecord,
    h_lambda: f64,
    min: usize,
    max: usize,
) -> Vec<usize> {
    (1..rec.len())
        .map(|k| {
            let speed = match rec.motion {
                Motion::Hermite => rec.xdot[k - 1].abs().max(rec.xdot[k].abs()),
                Motion::Linear => (rec.x[k] - rec.x[k - 1]).abs() / rec.dt,
            };
            integrate::substeps(rec.dt, d.max_rate(integrate::replay_speed(speed)), h_lambda, min, max)
        })
        .collect()
}

/// [`drive_record`] with `schedule[k]` RK4 sub-steps over interval `k` (from
/// [`record_substeps`], say).
///
/// # Errors
/// [`Error::InvalidParameter`] when `schedule` has fewer than `rec.len() − 1` entries or a
/// zero; otherwise as [`drive`].
pub fn drive_record_scheduled<D: Damper + ?Sized>(
    d: &D,
    rec: &DamperRecord,
    schedule: &[usize],
    divergence_limit: f64,
    s0: D::State,
) -> Result<Driven<D::State>, Error> {
    let intervals = rec.len().saturating_sub(1);
    if schedule.len() < intervals {
        return Err(Error::invalid(
            "schedule.len",
            schedule.len(),
            format!("must be >= {intervals} (one per sample interval)"),
        ));
    }
    if schedule[..intervals].contains(&0) {
        return Err(Error::invalid("schedule", 0, "every entry must be >= 1 (sub-steps)"));
    }
    let settings = DriveSettings { t0: rec.t0, dt: rec.dt, substeps: 1, divergence_limit };
    drive_with(d, &Sampled::along(rec), &rec.voltage, settings, s0, |k| schedule[k])
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use mrdamp_core::DamperEval;

    /// A first-order lag `ż = (x − z)/τ` with force `k·z`: exact solutions to compare with.
    struct Lag;
    impl Damper for Lag {
        type State = [f64; 1];
        fn state_names(&self) -> &'static [&'static str] {
            &["z"]
        }
        fn rest_state(&self, x: f64, _voltage: f64) -> [f64; 1] {
            [x]
        }
        fn evaluate(&self, s: &[f64; 1], k: DamperKinematics, voltage: f64) -> DamperEval<[f64; 1]> {
            DamperEval { force: voltage * s[0], derivative: [(k.x - s[0]) / 0.01] }
        }
    }

    #[test]
    fn hermite_is_exact_for_cubics() {
        let f = |t: f64| 1.0 + 2.0 * t - 3.0 * t * t + 0.5 * t * t * t;
        let fd = |t: f64| 2.0 - 6.0 * t + 1.5 * t * t;
        let (t0, dt) = (0.3, 0.2);
        for s in [0.0, 0.25, 0.5, 0.9, 1.0] {
            let k = hermite(f(t0), fd(t0), f(t0 + dt), fd(t0 + dt), dt, s);
            assert!((k.x - f(t0 + s * dt)).abs() < 1e-12 && (k.xdot - fd(t0 + s * dt)).abs() < 1e-12);
        }
    }

    #[test]
    fn a_lag_under_a_ramp_matches_the_exact_solution() {
        // x = t from rest at z = 0: z(t) = t − τ(1 − e^{−t/τ}).
        let dt = 1e-3;
        let n = 51;
        let motion = Analytic { trajectory: |t: f64| (t, 1.0), t0: 0.0, dt };
        let settings = DriveSettings { t0: 0.0, dt, substeps: 4, divergence_limit: 1e6 };
        let out = drive(&Lag, &motion, &vec![2.0; n], settings, [0.0]).unwrap();
        let t = (n - 1) as f64 * dt;
        let exact = t - 0.01 * (1.0 - (-t / 0.01).exp());
        assert!((out.state[0] - exact).abs() < 1e-10, "{} vs {exact}", out.state[0]);
        assert!((out.force[n - 1] - 2.0 * exact).abs() < 2e-10);
        // The same motion as linear ramps through the samples gives the same answer.
        let x: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let rec = DamperRecord::from_ramps(dt, 0.0, x, vec![2.0; n], vec![0.0; n]).unwrap();
        let r = drive_record(&Lag, &rec, 4, 1e6, [0.0]).unwrap();
        assert!((r.state[0] - out.state[0]).abs() < 1e-12);
    }

    /// [`Lag`] whose rate bound grows with speed, to exercise [`record_substeps`].
    struct FastLag;
    impl Damper for FastLag {
        type State = [f64; 1];
        fn state_names(&self) -> &'static [&'static str] {
            &["z"]
        }
        fn rest_state(&self, x: f64, voltage: f64) -> [f64; 1] {
            Lag.rest_state(x, voltage)
        }
        fn evaluate(&self, s: &[f64; 1], k: DamperKinematics, voltage: f64) -> DamperEval<[f64; 1]> {
            Lag.evaluate(s, k, voltage)
        }
        fn max_rate(&self, max_speed: f64) -> f64 {
            100.0 + 1e5 * max_speed
        }
    }

    #[test]
    fn a_schedule_follows_the_local_speed_and_a_uniform_one_matches_drive() {
        let dt = 1e-3;
        let n = 200;
        let x: Vec<f64> = (0..n).map(|k| 0.01 * (2.0 * PI * 2.0 * k as f64 * dt).sin()).collect();
        let rec = DamperRecord::new(dt, 0.0, x, None, vec![1.5; n], vec![0.0; n]).unwrap();
        let schedule = record_substeps(&FastLag, &rec, 0.5, 2, 50);
        assert_eq!(schedule.len(), n - 1);
        // At t = 0 the sine is at its peak speed 2π·2·0.01 ≈ 0.126 m/s:
        // ⌈1e-3·(100 + 1e5·1.2·0.126)/0.5⌉ = 31 (a little less from sampled velocities);
        // at t = 0.125 s it is at rest: the floor 2.
        assert!((28..=31).contains(&schedule[0]), "{}", schedule[0]);
        assert_eq!(schedule[125], 2);
        assert!(schedule.iter().all(|&m| (2..=31).contains(&m)));
        let uniform = drive_record_scheduled(&Lag, &rec, &vec![4; n - 1], 1e6, [0.0]).unwrap();
        assert_eq!(uniform, drive_record(&Lag, &rec, 4, 1e6, [0.0]).unwrap());
        // The local schedule is as accurate as the fixed count from the peak speed.
        let local = drive_record_scheduled(&Lag, &rec, &schedule, 1e6, [0.0]).unwrap();
        let peak = drive_record(&Lag, &rec, 31, 1e6, [0.0]).unwrap();
        assert!(local.force.iter().zip(&peak.force).all(|(a, b)| (a - b).abs() < 1e-9));
        assert!(drive_record_scheduled(&Lag, &rec, &schedule[1..], 1e6, [0.0]).is_err());
        assert!(drive_record_scheduled(&Lag, &rec, &vec![0; n - 1], 1e6, [0.0]).is_err());
    }

    #[test]
    fn streamed_forces_are_drives_and_a_sink_error_stops_the_run() {
        let dt = 1e-3;
        let n = 300;
        let motion =
            Analytic { trajectory: |t: f64| (0.01 * (20.0 * t).sin(), 0.2 * (20.0 * t).cos()), t0: 0.0, dt };
        let settings = DriveSettings { t0: 0.0, dt, substeps: 3, divergence_limit: 1e6 };
        let voltage: Vec<f64> = (0..n).map(|k| 1.0 + (k % 7) as f64 * 0.1).collect();
        let whole = drive(&Lag, &motion, &voltage, settings, [0.0]).unwrap();
        let mut streamed = Vec::new();
        let state = drive_streamed(
            &Lag,
            &motion,
            n,
            |k| voltage[k],
            settings,
            [0.0],
            |k, f| {
                assert_eq!(k, streamed.len());
                streamed.push(f);
                Ok(())
            },
        )
        .unwrap();
        assert_eq!((streamed, state), (whole.force, whole.state));
        let mut seen = 0;
        let stop = drive_streamed(
            &Lag,
            &motion,
            n,
            |_| 1.0,
            settings,
            [0.0],
            |k, _| {
                seen += 1;
                if k == 9 { Err(Error::data("sink", "full")) } else { Ok(()) }
            },
        );
        assert!(matches!(stop, Err(Error::Data { .. })) && seen == 10);
        assert!(drive_streamed(&Lag, &motion, 0, |_| 1.0, settings, [0.0], |_, _| Ok(())).is_err());
    }

    #[test]
    fn divergence_names_the_state_and_time() {
        let motion = Analytic { trajectory: |t: f64| (1e9 * t, 1e9), t0: 1.0, dt: 1e-3 };
        let settings = DriveSettings { t0: 1.0, dt: 1e-3, substeps: 1, divergence_limit: 1e3 };
        let e = drive(&Lag, &motion, &[1.0; 10], settings, [0.0]).unwrap_err();
        match e {
            Error::Diverged { time, state, .. } => assert_eq!((time, state.as_str()), (1.001, "z")),
            other => panic!("{other}"),
        }
        assert!(drive(&Lag, &motion, &[], settings, [0.0]).is_err());
        assert!(drive(&Lag, &motion, &[1.0], DriveSettings { substeps: 0, ..settings }, [0.0]).is_err());
    }

    #[test]
    fn sine_as_trajectory_and_road_agree() {
        let s = Sine { amplitude: 0.007, frequency: 2.0 };
        let (x, v) = s.at(0.125);
        assert!((x - 0.007).abs() < 1e-15 && v.abs() < 1e-15);
        let e = s.excitation(0.03);
        let (x, v) = s.at(0.03);
        assert!((e.displacement - x).abs() < 1e-15 && (e.velocity - v).abs() < 1e-12);
        assert!((s.peak_velocity() - 2.0 * PI * 2.0 * 0.007).abs() < 1e-15);
    }
}
