//! The one closed-loop engine: sample-and-hold control of a plant with `K` dampers (one per
//! corner) integrated by fixed-step RK4. A one-damper plant (quarter car, seat, test rig) is a
//! vehicle with one corner (`mrdamp_core::ONE_CORNER`); the half and full car have two and four.

use mrdamp_core::{
    Damper, DamperController, DamperKinematics, Error, Excitation, Sensors, StateVector, Vehicle,
    VehicleController, VehicleObservation, VoltageCommand, WheelRoad,
};

use crate::integrate::{self, Node};
use crate::{Record, SimConfig, Sink};

/// The parts of one closed-loop run: a plant with `K` corners excited by the road under each
/// of its wheels, a damper at every corner, the sensors through which the controllers see each
/// corner, one system controller asking for a force per corner (per corner or modal) and a
/// damper controller at every corner commanding its damper's voltage.
///
/// Data flow at each sample: plant → true [`VehicleObservation`] → each corner's sensors →
/// sensed observation → `system` (a desired force per corner) → each corner's controller
/// (voltage, held until the next sample). The body's modal motion reaches the system
/// controller as the plant computes it (it is not a sensor of the fault grammar). The record
/// holds the plant's true outputs.
///
/// A one-damper plant is written with one-element arrays:
/// `ClosedLoop { plant, dampers: [damper], road, sensors: [IdealSensors], system, controllers: [controller] }`.
#[derive(Clone, Debug)]
pub struct ClosedLoop<P, D, R, S, C, N, const K: usize> {
    /// The mechanical system.
    pub plant: P,
    /// The damper at each corner, in the plant's corner order.
    pub dampers: [D; K],
    /// The excitation under each wheel (the road, or a seat's base motion).
    pub road: R,
    /// The sensor stage between each corner and the controllers (`IdealSensors` for none).
    pub sensors: [N; K],
    /// The system controller (a desired force per corner).
    pub system: S,
    /// The damper controller at each corner (voltage).
    pub controllers: [C; K],
}

/// The columns the engine records after the plant's outputs, per corner (suffixed `_CORNER`
/// on a plant with several corners), then `fail_safe` (1 when any corner's controller fell
/// back to 0 V).
pub const CORNER_COLUMNS: [&str; 2] = ["voltage", "desired_force"];

/// `name` at the corner `corner`: `name_corner`, or `name` for the one corner of a
/// one-damper plant.
pub fn corner_column(name: &str, corner: &str) -> String {
    if corner.is_empty() { name.to_string() } else { format!("{name}_{corner}") }
}

type Full<P, D, S, const K: usize> = (
    <P as mrdamp_core::VehicleDynamics<K>>::State,
    ([<D as Damper>::State; K], <S as VehicleController<K>>::State),
);

/// A closed loop between samples, run sample by sample ([`ClosedLoop::start`],
/// [`ClosedLoop::sample`], [`ClosedLoop::advance`]): the full state (plant, dampers, system
/// controller) and the held voltages. [`simulate`] is this loop over a fixed duration; an
/// importer stepping the loop itself (an FMU) uses the same three calls.
#[derive(Clone, Debug)]
pub struct RunningLoop<P: Vehicle<K>, D: Damper, S: VehicleController<K>, const K: usize> {
    y: Full<P, D, S, K>,
    held_voltage: [f64; K],
    first_sensed: Option<VehicleObservation<K>>,
    plant_rate: f64,
}

impl<P: Vehicle<K>, D: Damper, S: VehicleController<K>, const K: usize> RunningLoop<P, D, S, K> {
    /// The plant's states.
    pub fn plant_state(&self) -> &P::State {
        &self.y.0
    }
}

/// What the loop computes at one sample `t_k`: the true excitation, damper kinematics and
/// forces, what the controllers saw, the desired forces (N) and the commands, per corner.
#[derive(Clone, Copy, Debug)]
pub struct LoopSample<const K: usize> {
    /// Time `t_k` (s).
    pub time: f64,
    /// The excitation under each wheel at `t_k`.
    pub excitation: [Excitation; K],
    /// Each damper's true kinematics at `t_k`.
    pub kinematics: [DamperKinematics; K],
    /// Each damper's force (N) at `t_k` under the voltage held before it.
    pub force: [f64; K],
    /// The sensed observation the controllers saw.
    pub sensed: VehicleObservation<K>,
    /// The system controller's desired force at each corner (N).
    pub desired_force: [f64; K],
    /// Each corner's damper controller command (voltage in V, fail-safe flag).
    pub command: [VoltageCommand; K],
}

impl<const K: usize> LoopSample<K> {
    /// True when any corner's controller commanded its fail-safe.
    pub fn fail_safe(&self) -> bool {
        self.command.iter().any(|c| c.fail_safe)
    }
}

impl<P, D, R, S, C, N, const K: usize> ClosedLoop<P, D, R, S, C, N, K>
where
    P: Vehicle<K>,
    D: Damper,
    R: WheelRoad<K>,
    S: VehicleController<K>,
    C: DamperController,
    N: Sensors,
{
    /// What the sensors report of `truth`, advancing them by one sample.
    #[inline(always)]
    fn sense(&mut self, truth: &VehicleObservation<K>) -> VehicleObservation<K> {
        let mut seen = *truth;
        for (corner, sensors) in seen.corners.iter_mut().zip(&mut self.sensors) {
            *corner = sensors.sample(corner);
        }
        seen
    }

    /// Derivative of the full state at time `t` under the excitations `road` and the held
    /// voltages `voltage` (V).
    #[inline(always)]
    fn derivative(
        &self,
        y: &Full<P, D, S, K>,
        road: &[Excitation; K],
        t: f64,
        voltage: &[f64; K],
    ) -> Full<P, D, S, K> {
        let (ps, (ds, cs)) = y;
        let kin = self.plant.damper_kinematics(ps, road);
        let mut forces = [0.0; K];
        let mut dd = [D::State::zeros(); K];
        for i in 0..K {
            let e = self.dampers[i].evaluate(&ds[i], kin[i], voltage[i]);
            forces[i] = e.force;
            dd[i] = e.derivative;
        }
        let dp = self.plant.derivative(ps, road, &forces);
        let dc = if S::State::LEN > 0 {
            let mut seen = self.plant.observe(ps, road, &forces, t);
            for (corner, sensors) in seen.corners.iter_mut().zip(&self.sensors) {
                *corner = sensors.between_samples(corner);
            }
            self.system.derivative(cs, &seen)
        } else {
            S::State::zeros()
        };
        (dp, (dd, dc))
    }

    /// One RK4 sub-step of length `h` from `t`, with the road `e0` at `t` already evaluated;
    /// returns the new state and the road at `t + h` (the road under several wheels is a large
    /// part of a sub-step's cost, so the engine evaluates it once per time).
    #[inline(always)]
    fn rk4(
        &self,
        y: &Full<P, D, S, K>,
        (t, h): (f64, f64),
        e0: &[Excitation; K],
        voltage: &[f64; K],
    ) -> (Full<P, D, S, K>, [Excitation; K]) {
        let em = self.road.excitations(t + 0.5 * h);
        let e1 = self.road.excitations(t + h);
        let next = integrate::rk4(y, h, |node, y| match node {
            Node::Start => self.derivative(y, e0, t, voltage),
            Node::Middle => self.derivative(y, &em, t + 0.5 * h, voltage),
            Node::End => self.derivative(y, &e1, t + h, voltage),
        });
        (next, e1)
    }

    fn forces(&self, ds: &[D::State; K], kin: &[DamperKinematics; K], voltage: &[f64; K]) -> [f64; K] {
        std::array::from_fn(|i| self.dampers[i].force(&ds[i], kin[i], voltage[i]))
    }

    fn state_name(&self, i: usize) -> String {
        let plant = self.plant.state_names();
        if i < plant.len() {
            return plant[i].to_string();
        }
        let per_damper = D::State::LEN;
        let j = i - P::State::LEN;
        if j < K * per_damper {
            let name = self.dampers[0].state_names().get(j % per_damper).copied().unwrap_or("state");
            return corner_column(name, self.plant.corner_names()[j / per_damper]);
        }
        let k = j - K * per_damper;
        self.system.state_names().get(k).map_or_else(|| format!("controller[{k}]"), |n| (*n).to_string())
    }

    fn check(&self, y: &Full<P, D, S, K>, t: f64, limit: f64) -> Result<(), Error> {
        for i in 0..<Full<P, D, S, K>>::LEN {
            let value = y.get(i);
            if !value.is_finite() || value.abs() > limit {
                return Err(Error::Diverged { time: t, state: self.state_name(i), value });
            }
        }
        Ok(())
    }

    /// Checks `cfg` and the stability of its sub-step, and starts the loop at `t = 0` from
    /// static equilibrium with every damper at rest and its coil unpowered.
    ///
    /// # Errors
    /// An invalid or unstable `cfg`; no equilibrium; a non-finite initial state.
    pub fn start(&mut self, cfg: &SimConfig) -> Result<RunningLoop<P, D, S, K>, Error> {
        cfg.validate()?;
        let plant_rate = self.plant.max_rate(0.0);
        let damper_rate = self.dampers.iter().map(|d| d.max_rate(cfg.stability_speed)).fold(0.0, f64::max);
        cfg.check_stability(plant_rate.max(damper_rate))?;
        let e0 = self.road.excitations(0.0);
        let dampers = &self.dampers;
        let ps = self.plant.equilibrium(&e0, &|i, x| dampers[i].static_force(x, 0.0))?;
        let k0 = self.plant.damper_kinematics(&ps, &e0);
        let ds: [D::State; K] = std::array::from_fn(|i| self.dampers[i].rest_state(k0[i].x, 0.0));
        let f0 = self.forces(&ds, &k0, &[0.0; K]);
        // The first sample's sensed observation: it gives the system controller's initial state
        // and is what the controllers see at t = 0 (the sensors are sampled once per sample).
        let truth = self.plant.observe(&ps, &e0, &f0, 0.0);
        let first_sensed = self.sense(&truth);
        let cs = self.system.initial_state(&first_sensed);
        let y: Full<P, D, S, K> = (ps, (ds, cs));
        self.check(&y, 0.0, cfg.divergence_limit)?;
        Ok(RunningLoop { y, held_voltage: [0.0; K], first_sensed: Some(first_sensed), plant_rate })
    }

    /// The sample at `t` (s): the excitations, the dampers' forces under the held voltages,
    /// the sensed observation (the sensors advance by one sample, except at the first sample,
    /// seen by [`ClosedLoop::start`]) and the controllers' outputs.
    pub fn sample(&mut self, run: &mut RunningLoop<P, D, S, K>, t: f64) -> LoopSample<K> {
        let e = self.road.excitations(t);
        let kin = self.plant.damper_kinematics(&run.y.0, &e);
        let force = self.forces(&run.y.1.0, &kin, &run.held_voltage);
        let sensed = match run.first_sensed.take() {
            Some(first) => first,
            None => {
                let truth = self.plant.observe(&run.y.0, &e, &force, t);
                self.sense(&truth)
            }
        };
        let desired_force = self.system.desired_forces(&run.y.1.1, &sensed);
        let command =
            std::array::from_fn(|i| self.controllers[i].command(desired_force[i], &sensed.corners[i]));
        LoopSample { time: t, excitation: e, kinematics: kin, force, sensed, desired_force, command }
    }

    /// Holds the commands of `sample` and integrates the loop from `sample.time` to
    /// `sample.time + cfg.dt` by RK4 in at least `cfg.substeps` sub-steps.
    ///
    /// # Errors
    /// [`Error::Diverged`] on a non-finite state or one beyond `cfg.divergence_limit`.
    pub fn advance(
        &mut self,
        run: &mut RunningLoop<P, D, S, K>,
        sample: &LoopSample<K>,
        cfg: &SimConfig,
    ) -> Result<(), Error> {
        let (t, dt) = (sample.time, cfg.dt);
        run.held_voltage = sample.command.map(|c| c.voltage);
        // `substeps` is a floor: where a damper is locally stiffer than at the nominal
        // `stability_speed` (a rough road, a fast stroke), the sample is cut finer so that RK4
        // stays stable. The choice depends only on the state, so runs stay deterministic.
        let mut fastest = 0.0_f64;
        for i in 0..K {
            let kin = sample.kinematics[i];
            self.dampers[i].on_sample(&mut run.y.1.0[i], kin, run.held_voltage[i]);
            fastest = fastest.max(self.dampers[i].max_rate(integrate::loop_speed(kin.xdot)));
        }
        let m = integrate::sample_substeps(dt, run.plant_rate, fastest, cfg.substeps);
        let hm = dt / m as f64;
        // Sub-step `j` starts at `t + j·hm`; the road at the previous sub-step's end is reused
        // where that end is the same time, bit for bit.
        let (mut end, mut road) = (t, sample.excitation);
        for j in 0..m {
            let start = t + j as f64 * hm;
            if start.to_bits() != end.to_bits() {
                road = self.road.excitations(start);
            }
            (run.y, road) = self.rk4(&run.y, (start, hm), &road, &run.held_voltage);
            end = start + hm;
        }
        self.check(&run.y, t + dt, cfg.divergence_limit)
    }
}

/// Runs the closed loop over `cfg.duration` and returns every signal at every sample
/// ([`simulate_into`] into a [`Record`]).
///
/// # Errors
/// Those of [`simulate_into`].
pub fn simulate<P, D, R, S, C, N, const K: usize>(
    lp: &mut ClosedLoop<P, D, R, S, C, N, K>,
    cfg: &SimConfig,
) -> Result<Record, Error>
where
    P: Vehicle<K>,
    D: Damper,
    R: WheelRoad<K>,
    S: VehicleController<K>,
    C: DamperController,
    N: Sensors,
{
    let mut rec = Record::default();
    simulate_into(lp, cfg, &mut rec)?;
    Ok(rec)
}

/// Runs the closed loop over `cfg.duration` and pushes every signal at every sample into
/// `sink` as the run goes (`t` first): the plant's outputs, then per corner `voltage` (V) and
/// `desired_force` (N) ([`CORNER_COLUMNS`], [`corner_column`]), then `fail_safe` (0 or 1),
/// then the plant's states by name. The controllers see the plant through `lp.sensors`,
/// sampled once per sample; the record holds the plant's true signals, and a long run needs
/// no memory for it.
///
/// # Errors
/// Those of [`ClosedLoop::start`] and [`ClosedLoop::advance`], and the sink's own.
pub fn simulate_into<P, D, R, S, C, N, K2, const K: usize>(
    lp: &mut ClosedLoop<P, D, R, S, C, N, K>,
    cfg: &SimConfig,
    sink: &mut K2,
) -> Result<(), Error>
where
    P: Vehicle<K>,
    D: Damper,
    R: WheelRoad<K>,
    S: VehicleController<K>,
    C: DamperController,
    N: Sensors,
    K2: Sink + ?Sized,
{
    let mut run = lp.start(cfg)?;
    let n = cfg.samples();
    let dt = cfg.dt;

    let corners = lp.plant.corner_names();
    let mut names: Vec<String> =
        std::iter::once("t").chain(lp.plant.output_names().iter().copied()).map(str::to_string).collect();
    for column in CORNER_COLUMNS {
        names.extend(corners.iter().map(|c| corner_column(column, c)));
    }
    names.push("fail_safe".to_string());
    names.extend(lp.plant.state_names().iter().map(|s| (*s).to_string()));
    sink.begin(dt, &names, n + 1)?;
    let outputs = <P as mrdamp_core::VehicleOutputs<K>>::OUTPUTS;
    let width = 1 + outputs + 2 * K + 1 + P::State::LEN;
    let mut row = vec![0.0; width];

    for k in 0..=n {
        let t = k as f64 * dt;
        let s = lp.sample(&mut run, t);
        row[0] = t;
        lp.plant.outputs(&run.y.0, &s.excitation, &s.force, &mut row[1..=outputs]);
        let base = 1 + outputs;
        for i in 0..K {
            row[base + i] = s.command[i].voltage;
            row[base + K + i] = s.desired_force[i];
        }
        row[base + 2 * K] = f64::from(u8::from(s.fail_safe()));
        for i in 0..P::State::LEN {
            row[base + 2 * K + 1 + i] = run.y.0.get(i);
        }
        sink.push(&row)?;
        if k == n {
            break;
        }
        lp.advance(&mut run, &s, cfg)?;
    }
    Ok(())
}
