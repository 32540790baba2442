//! The sample-and-hold closed loop with fixed-step RK4.

use mrdamp_core::{
    Damper, DamperController, DamperKinematics, Error, Excitation, IdealSensors, Observation, Plant,
    PlantDynamics, Road, Sensors, StateVector, SystemController, VoltageCommand,
};

use crate::integrate::{self, Node};
use crate::{Record, SimConfig, Sink};

/// The parts of one closed-loop run: a plant excited by a road, a damper between its masses,
/// the sensors through which the controllers see the plant, a system controller asking for a
/// force and a damper controller commanding the voltage.
///
/// Data flow at each sample: plant → true [`Observation`] → `sensors` → sensed observation →
/// `system` (desired force) → `controller` (voltage, held until the next sample). The record
/// holds the plant's true outputs. The sensors default to [`IdealSensors`] (the truth).
#[derive(Clone, Debug)]
pub struct ClosedLoop<P, D, R, S, C, N = IdealSensors> {
    /// The mechanical system.
    pub plant: P,
    /// The damper model.
    pub damper: D,
    /// The excitation (road under the tyre, or the seat's base motion).
    pub road: R,
    /// The sensor stage between the plant and both controllers ([`IdealSensors`] for none).
    pub sensors: N,
    /// The system controller (desired force).
    pub system: S,
    /// The damper controller (voltage).
    pub controller: C,
}

/// Extra columns the engine records after the plant's outputs.
pub const ENGINE_COLUMNS: [&str; 3] = ["voltage", "desired_force", "fail_safe"];

type Full<P, D, S> = (<P as PlantDynamics>::State, (<D as Damper>::State, <S as SystemController>::State));

impl<P: Plant, D: Damper, R: Road, S: SystemController, C: DamperController, N: Sensors>
    ClosedLoop<P, D, R, S, C, N>
{
    /// Derivative of the full state at time `t` under the excitation `excitation` and the held
    /// voltage `voltage` (V).
    #[inline(always)]
    fn derivative(&self, y: &Full<P, D, S>, excitation: &Excitation, t: f64, voltage: f64) -> Full<P, D, S> {
        let (ps, (ds, cs)) = y;
        let k = self.plant.damper_kinematics(ps, excitation);
        let de = self.damper.evaluate(ds, k, voltage);
        let dp = self.plant.derivative(ps, excitation, de.force);
        let dc = if S::State::LEN > 0 {
            let truth = self.plant.observe(ps, excitation, de.force, t);
            self.system.derivative(cs, &self.sensors.between_samples(&truth))
        } else {
            S::State::zeros()
        };
        (dp, (de.derivative, dc))
    }

    /// One classical RK4 step of length `h` from `t`.
    #[inline(always)]
    fn rk4(&self, y: &Full<P, D, S>, t: f64, h: f64, voltage: f64) -> Full<P, D, S> {
        let e0 = self.road.excitation(t);
        let em = self.road.excitation(t + 0.5 * h);
        let e1 = self.road.excitation(t + h);
        integrate::rk4(y, h, |node, y| match node {
            Node::Start => self.derivative(y, &e0, t, voltage),
            Node::Middle => self.derivative(y, &em, t + 0.5 * h, voltage),
            Node::End => self.derivative(y, &e1, t + h, voltage),
        })
    }

    fn state_name(&self, i: usize) -> String {
        let names =
            self.plant.state_names().iter().chain(self.damper.state_names()).chain(self.system.state_names());
        names.clone().nth(i).map_or_else(|| format!("state[{i}]"), |n| (*n).to_string())
    }

    fn check(&self, y: &Full<P, D, S>, t: f64, limit: f64) -> Result<(), Error> {
        for i in 0..<Full<P, D, S>>::LEN {
            let value = y.get(i);
            if !value.is_finite() || value.abs() > limit {
                return Err(Error::Diverged { time: t, state: self.state_name(i), value });
            }
        }
        Ok(())
    }
}

/// A closed loop between samples, run sample by sample ([`ClosedLoop::start`],
/// [`ClosedLoop::sample`], [`ClosedLoop::advance`]): the full state (plant, damper, system
/// controller) and the held voltage. [`simulate`] is this loop over a fixed duration; an
/// importer stepping the loop itself (an FMU) uses the same three calls.
#[derive(Clone, Debug)]
pub struct RunningLoop<P: PlantDynamics, D: Damper, S: SystemController> {
    y: Full<P, D, S>,
    held_voltage: f64,
    first_sensed: Option<Observation>,
    plant_rate: f64,
}

impl<P: PlantDynamics, D: Damper, S: SystemController> RunningLoop<P, D, S> {
    /// The plant's states.
    pub fn plant_state(&self) -> &P::State {
        &self.y.0
    }
    /// The damper's states.
    pub fn damper_state(&self) -> &D::State {
        &self.y.1.0
    }
    /// The voltage (V) held over the current interval (0 V before the first sample).
    pub fn held_voltage(&self) -> f64 {
        self.held_voltage
    }
}

/// What the loop computes at one sample `t_k`: the true excitation, damper kinematics and
/// force, what the controllers saw, the desired force (N) and the voltage command.
#[derive(Clone, Copy, Debug)]
pub struct LoopSample {
    /// Time `t_k` (s).
    pub time: f64,
    /// The road (or base) excitation at `t_k`.
    pub excitation: Excitation,
    /// The damper's true kinematics at `t_k`.
    pub kinematics: DamperKinematics,
    /// The damper force (N) at `t_k` under the voltage held before it.
    pub force: f64,
    /// The sensed observation the controllers saw.
    pub sensed: Observation,
    /// The system controller's desired force (N).
    pub desired_force: f64,
    /// The damper controller's command (voltage in V, fail-safe flag).
    pub command: VoltageCommand,
}

impl<P, D, R, S, C, N> ClosedLoop<P, D, R, S, C, N>
where
    P: Plant,
    D: Damper,
    R: Road,
    S: SystemController,
    C: DamperController,
    N: Sensors,
{
    /// Checks `cfg` and the stability of its sub-step, and starts the loop at `t = 0` from
    /// static equilibrium with the damper at rest and its coil unpowered.
    ///
    /// # Errors
    /// An invalid or unstable `cfg`; no equilibrium; a non-finite initial state.
    pub fn start(&mut self, cfg: &SimConfig) -> Result<RunningLoop<P, D, S>, Error> {
        cfg.validate()?;
        let plant_rate = self.plant.max_rate(0.0);
        cfg.check_stability(plant_rate.max(self.damper.max_rate(cfg.stability_speed)))?;
        // Static equilibrium with the damper at rest and its coil unpowered.
        let e0 = self.road.excitation(0.0);
        let damper = &self.damper;
        let ps = self.plant.equilibrium(&e0, &|x| damper.static_force(x, 0.0))?;
        let k0 = self.plant.damper_kinematics(&ps, &e0);
        let ds = self.damper.rest_state(k0.x, 0.0);
        let f0 = self.damper.force(&ds, k0, 0.0);
        // The first sample's sensed observation: it gives the system controller's initial state
        // and is what both controllers see at t = 0 (the sensors are sampled once per sample).
        let first_sensed = self.sensors.sample(&self.plant.observe(&ps, &e0, f0, 0.0));
        let cs = self.system.initial_state(&first_sensed);
        let y: Full<P, D, S> = (ps, (ds, cs));
        self.check(&y, 0.0, cfg.divergence_limit)?;
        Ok(RunningLoop { y, held_voltage: 0.0, first_sensed: Some(first_sensed), plant_rate })
    }

    /// The sample at `t` (s): the excitation, the damper's force under the held voltage, the
    /// sensed observation (the sensors advance by one sample, except at the first sample,
    /// seen by [`ClosedLoop::start`]) and both controllers' outputs.
    pub fn sample(&mut self, run: &mut RunningLoop<P, D, S>, t: f64) -> LoopSample {
        let e = self.road.excitation(t);
        let kin: DamperKinematics = self.plant.damper_kinematics(&run.y.0, &e);
        let force = self.damper.force(&run.y.1.0, kin, run.held_voltage);
        let sensed: Observation = match run.first_sensed.take() {
            Some(first) => first,
            None => self.sensors.sample(&self.plant.observe(&run.y.0, &e, force, t)),
        };
        let f_d = self.system.desired_force(&run.y.1.1, &sensed);
        let command = self.controller.command(f_d, &sensed);
        LoopSample { time: t, excitation: e, kinematics: kin, force, sensed, desired_force: f_d, command }
    }

    /// Holds the command of `sample` and integrates the loop from `sample.time` to
    /// `sample.time + cfg.dt` by RK4 in at least `cfg.substeps` sub-steps.
    ///
    /// # Errors
    /// [`Error::Diverged`] on a non-finite state or one beyond `cfg.divergence_limit`.
    pub fn advance(
        &mut self,
        run: &mut RunningLoop<P, D, S>,
        sample: &LoopSample,
        cfg: &SimConfig,
    ) -> Result<(), Error> {
        let (t, dt, kin) = (sample.time, cfg.dt, sample.kinematics);
        run.held_voltage = sample.command.voltage;
        self.damper.on_sample(&mut run.y.1.0, kin, run.held_voltage);
        // `substeps` is a floor: where the damper is locally stiffer than at the nominal
        // `stability_speed` (a rough road, a fast stroke), the sample is cut finer so that RK4
        // stays stable. The choice depends only on the state, so runs stay deterministic.
        let damper_rate = self.damper.max_rate(integrate::loop_speed(kin.xdot));
        let m = integrate::sample_substeps(dt, run.plant_rate, damper_rate, cfg.substeps);
        let hm = dt / m as f64;
        for j in 0..m {
            run.y = self.rk4(&run.y, t + j as f64 * hm, hm, run.held_voltage);
        }
        self.check(&run.y, t + dt, cfg.divergence_limit)
    }
}

/// Runs the closed loop over `cfg.duration` and returns every signal at every sample:
/// the plant's outputs, then `voltage` (V), `desired_force` (N) and `fail_safe` (0 or 1),
/// then the plant's states by name. The controllers see the plant through `lp.sensors`, sampled
/// once per sample; the record holds the plant's true signals. [`simulate_into`] into a
/// [`Record`].
pub fn simulate<P, D, R, S, C, N>(
    lp: &mut ClosedLoop<P, D, R, S, C, N>,
    cfg: &SimConfig,
) -> Result<Record, Error>
where
    P: Plant,
    D: Damper,
    R: Road,
    S: SystemController,
    C: DamperController,
    N: Sensors,
{
    let mut rec = Record::default();
    simulate_into(lp, cfg, &mut rec)?;
    Ok(rec)
}

/// [`simulate`] with every sample pushed into `sink` as the run goes (the columns of
/// [`simulate`]'s record, `t` first), so that a long run needs no memory for its record.
///
/// # Errors
/// Those of [`ClosedLoop::start`] and [`ClosedLoop::advance`], and the sink's own.
pub fn simulate_into<P, D, R, S, C, N, K>(
    lp: &mut ClosedLoop<P, D, R, S, C, N>,
    cfg: &SimConfig,
    sink: &mut K,
) -> Result<(), Error>
where
    P: Plant,
    D: Damper,
    R: Road,
    S: SystemController,
    C: DamperController,
    N: Sensors,
    K: Sink + ?Sized,
{
    let mut run = lp.start(cfg)?;
    let n = cfg.samples();
    let dt = cfg.dt;

    let plant_states = lp.plant.state_names();
    let names: Vec<String> = std::iter::once("t")
        .chain(lp.plant.output_names().iter().copied())
        .chain(ENGINE_COLUMNS)
        .chain(plant_states.iter().copied())
        .map(str::to_string)
        .collect();
    sink.begin(dt, &names, n + 1)?;
    let width = 1 + P::OUTPUTS + ENGINE_COLUMNS.len() + P::State::LEN;
    let mut row = vec![0.0; width];

    for k in 0..=n {
        let t = k as f64 * dt;
        let s = lp.sample(&mut run, t);
        row[0] = t;
        lp.plant.outputs(&run.y.0, &s.excitation, s.force, &mut row[1..=P::OUTPUTS]);
        let base = 1 + P::OUTPUTS;
        row[base] = s.command.voltage;
        row[base + 1] = s.desired_force;
        row[base + 2] = f64::from(u8::from(s.command.fail_safe));
        for i in 0..P::State::LEN {
            row[base + 3 + i] = run.y.0.get(i);
        }
        sink.push(&row)?;
        if k == n {
            break;
        }
        lp.advance(&mut run, &s, cfg)?;
    }
    Ok(())
}
