//! The sample-and-hold closed loop of a vehicle with a damper at every corner: the
//! multi-corner form of [`crate::simulate`], with the same RK4 and sub-step rule.

use mrdamp_core::{
    Damper, DamperController, DamperKinematics, Error, Excitation, StateVector, Vehicle, VehicleController,
    VehicleDynamics, VehicleObservation, WheelRoad,
};

use crate::integrate::{self, Node};
use crate::{Record, SimConfig, Sink};

/// The parts of one vehicle run: a vehicle with `N` corners on a road (one input per wheel),
/// a damper at every corner, one system controller for the whole vehicle (per corner or
/// modal) and a damper controller at every corner. The controllers see the true observation
/// (ideal sensors).
#[derive(Clone, Debug)]
pub struct VehicleLoop<P, D, R, S, C, const N: usize> {
    /// The vehicle.
    pub plant: P,
    /// The damper at each corner, in the vehicle's corner order.
    pub dampers: [D; N],
    /// The road under each wheel.
    pub road: R,
    /// The system controller (desired force per corner).
    pub system: S,
    /// The damper controller at each corner (voltage).
    pub controllers: [C; N],
}

type Full<P, D, S, const N: usize> =
    (<P as VehicleDynamics<N>>::State, ([<D as Damper>::State; N], <S as VehicleController<N>>::State));

impl<P, D, R, S, C, const N: usize> VehicleLoop<P, D, R, S, C, N>
where
    P: Vehicle<N>,
    D: Damper,
    R: WheelRoad<N>,
    S: VehicleController<N>,
    C: DamperController,
{
    #[inline(always)]
    fn forces(&self, ds: &[D::State; N], kin: &[DamperKinematics; N], voltage: &[f64; N]) -> [f64; N] {
        std::array::from_fn(|i| self.dampers[i].force(&ds[i], kin[i], voltage[i]))
    }

    #[inline(always)]
    fn derivative(
        &self,
        y: &Full<P, D, S, N>,
        road: &[Excitation; N],
        t: f64,
        voltage: &[f64; N],
    ) -> Full<P, D, S, N> {
        let (ps, (ds, cs)) = y;
        let kin = self.plant.damper_kinematics(ps, road);
        let mut forces = [0.0; N];
        let mut dd = [D::State::zeros(); N];
        for i in 0..N {
            let e = self.dampers[i].evaluate(&ds[i], kin[i], voltage[i]);
            forces[i] = e.force;
            dd[i] = e.derivative;
        }
        let dp = self.plant.derivative(ps, road, &forces);
        let dc = if S::State::LEN > 0 {
            self.system.derivative(cs, &self.plant.observe(ps, road, &forces, t))
        } else {
            S::State::zeros()
        };
        (dp, (dd, dc))
    }

    /// One RK4 sub-step from `t` to `t_end` (s) with the road `e0` at `t` already evaluated;
    /// returns the new state and the road at `t_end`, which is the next sub-step's `e0` (the
    /// road under four wheels is a third of the cost of a sub-step, so it is not evaluated
    /// twice at the same time).
    #[inline(always)]
    fn rk4(
        &self,
        y: &Full<P, D, S, N>,
        (t, t_end): (f64, f64),
        e0: &[Excitation; N],
        voltage: &[f64; N],
    ) -> (Full<P, D, S, N>, [Excitation; N]) {
        let h = t_end - t;
        let t_mid = t + 0.5 * h;
        let em = self.road.excitations(t_mid);
        let e1 = self.road.excitations(t_end);
        let next = integrate::rk4(y, h, |node, y| match node {
            Node::Start => self.derivative(y, e0, t, voltage),
            Node::Middle => self.derivative(y, &em, t_mid, voltage),
            Node::End => self.derivative(y, &e1, t_end, voltage),
        });
        (next, e1)
    }

    fn state_name(&self, i: usize) -> String {
        let plant = self.plant.state_names();
        if i < plant.len() {
            return plant[i].to_string();
        }
        let per_damper = D::State::LEN;
        let j = i - P::State::LEN;
        if j < N * per_damper {
            let name = self.dampers[0].state_names().get(j % per_damper).copied().unwrap_or("state");
            let corner = self.plant.corner_names()[j / per_damper];
            return format!("{name}_{corner}");
        }
        let k = j - N * per_damper;
        self.system.state_names().get(k).map_or_else(|| format!("controller[{k}]"), |n| (*n).to_string())
    }

    fn check(&self, y: &Full<P, D, S, N>, t: f64, limit: f64) -> Result<(), Error> {
        for i in 0..<Full<P, D, S, N>>::LEN {
            let value = y.get(i);
            if !value.is_finite() || value.abs() > limit {
                return Err(Error::Diverged { time: t, state: self.state_name(i), value });
            }
        }
        Ok(())
    }
}

/// Runs the vehicle loop over `cfg.duration` and returns every signal at every sample
/// ([`simulate_vehicle_into`] into a [`Record`]).
///
/// # Errors
/// Those of [`simulate_vehicle_into`].
pub fn simulate_vehicle<P, D, R, S, C, const N: usize>(
    lp: &mut VehicleLoop<P, D, R, S, C, N>,
    cfg: &SimConfig,
) -> Result<Record, Error>
where
    P: Vehicle<N>,
    D: Damper,
    R: WheelRoad<N>,
    S: VehicleController<N>,
    C: DamperController,
{
    let mut rec = Record::default();
    simulate_vehicle_into(lp, cfg, &mut rec)?;
    Ok(rec)
}

/// Runs the vehicle loop over `cfg.duration` and pushes every signal at every sample into
/// `sink` as the run goes (`t` first): the
/// vehicle's outputs, then per corner `voltage_*` (V) and `desired_force_*` (N), then
/// `fail_safe` (1 when any corner's controller fell back to 0 V), then the vehicle's states.
///
/// Each sample: the true observation → the system controller's desired forces → each
/// corner's damper controller (its own corner observation) → voltages held over the sample;
/// discrete-time dampers update in `on_sample`; the sample is integrated by RK4 in at least
/// `cfg.substeps` sub-steps, cut finer by the stability rule where the stiffest damper needs
/// it. Starts from static equilibrium with every coil unpowered.
///
/// # Errors
/// Invalid settings, no static equilibrium, [`Error::Diverged`], or the sink's own error.
pub fn simulate_vehicle_into<P, D, R, S, C, K, const N: usize>(
    lp: &mut VehicleLoop<P, D, R, S, C, N>,
    cfg: &SimConfig,
    sink: &mut K,
) -> Result<(), Error>
where
    P: Vehicle<N>,
    D: Damper,
    R: WheelRoad<N>,
    S: VehicleController<N>,
    C: DamperController,
    K: Sink + ?Sized,
{
    cfg.validate()?;
    let plant_rate = lp.plant.max_rate(0.0);
    let damper_rate = |speed: f64| lp.dampers.iter().map(|d| d.max_rate(speed)).fold(0.0, f64::max);
    cfg.check_stability(plant_rate.max(damper_rate(cfg.stability_speed)))?;
    let n = cfg.samples();
    let dt = cfg.dt;

    let e0 = lp.road.excitations(0.0);
    let dampers = &lp.dampers;
    let ps = lp.plant.equilibrium(&e0, &|i, x| dampers[i].static_force(x, 0.0))?;
    let k0 = lp.plant.damper_kinematics(&ps, &e0);
    let ds: [D::State; N] = std::array::from_fn(|i| lp.dampers[i].rest_state(k0[i].x, 0.0));
    let zero = [0.0; N];
    let f0 = lp.forces(&ds, &k0, &zero);
    let first: VehicleObservation<N> = lp.plant.observe(&ps, &e0, &f0, 0.0);
    let cs = lp.system.initial_state(&first);
    let mut y: Full<P, D, S, N> = (ps, (ds, cs));
    lp.check(&y, 0.0, cfg.divergence_limit)?;

    let corners = lp.plant.corner_names();
    let mut names: Vec<String> =
        std::iter::once("t").chain(lp.plant.output_names().iter().copied()).map(str::to_string).collect();
    names.extend(corners.iter().map(|c| format!("voltage_{c}")));
    names.extend(corners.iter().map(|c| format!("desired_force_{c}")));
    names.push("fail_safe".to_string());
    names.extend(lp.plant.state_names().iter().map(|s| (*s).to_string()));
    sink.begin(dt, &names, n + 1)?;
    let width = 1 + P::OUTPUTS + 2 * N + 1 + P::State::LEN;
    let mut row = vec![0.0; width];

    let mut held = [0.0; N];
    for k in 0..=n {
        let t = k as f64 * dt;
        let e = lp.road.excitations(t);
        let kin = lp.plant.damper_kinematics(&y.0, &e);
        let forces = lp.forces(&y.1.0, &kin, &held);
        let obs = if k == 0 { first } else { lp.plant.observe(&y.0, &e, &forces, t) };
        let desired = lp.system.desired_forces(&y.1.1, &obs);
        let mut fail_safe = false;
        let mut voltage = [0.0; N];
        for i in 0..N {
            let cmd = lp.controllers[i].command(desired[i], &obs.corners[i]);
            voltage[i] = cmd.voltage;
            fail_safe |= cmd.fail_safe;
        }

        row[0] = t;
        lp.plant.outputs(&y.0, &e, &forces, &mut row[1..=P::OUTPUTS]);
        let base = 1 + P::OUTPUTS;
        row[base..base + N].copy_from_slice(&voltage);
        row[base + N..base + 2 * N].copy_from_slice(&desired);
        row[base + 2 * N] = f64::from(u8::from(fail_safe));
        for i in 0..P::State::LEN {
            row[base + 2 * N + 1 + i] = y.0.get(i);
        }
        sink.push(&row)?;
        if k == n {
            break;
        }

        held = voltage;
        let mut fastest = 0.0_f64;
        for i in 0..N {
            lp.dampers[i].on_sample(&mut y.1.0[i], kin[i], held[i]);
            fastest = fastest.max(lp.dampers[i].max_rate(integrate::loop_speed(kin[i].xdot)));
        }
        let m = integrate::sample_substeps(dt, plant_rate, fastest, cfg.substeps);
        let hm = dt / m as f64;
        let mut road = e;
        for j in 0..m {
            let span = (t + j as f64 * hm, t + (j + 1) as f64 * hm);
            (y, road) = lp.rk4(&y, span, &road, &held);
        }
        lp.check(&y, t + dt, cfg.divergence_limit)?;
    }
    Ok(())
}
