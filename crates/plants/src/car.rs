//! The generic car behind [`crate::HalfCar`] and [`crate::FullCar`]: `N` corners, `D`
//! mechanical degrees of freedom laid out as heave, pitch, (roll,) the `N` wheels, the seat.

use mrdamp_core::{
    BodyMotion, DamperKinematics, Error, Excitation, VehicleDynamics, VehicleObservation, VehicleOutputs,
};

use crate::chassis::{Accelerations, Chassis, Dofs, newton};

/// A car with `N` corners and `D` degrees of freedom; its state is the pair
/// `(positions, velocities)`, each `[f64; D]`: `z` (m), `θ` (rad), `φ` (rad, full car only),
/// the wheels (m) in corner order, the seat (m). Use the aliases [`crate::HalfCar`] and
/// [`crate::FullCar`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Car<const N: usize, const D: usize> {
    pub(crate) chassis: Chassis<N>,
    pub(crate) c_s: [f64; N],
    pub(crate) corner_names: &'static [&'static str; N],
    pub(crate) state_names: &'static [&'static str],
    pub(crate) output_names: &'static [&'static str],
}

/// Index of the first wheel in the positions: after heave, pitch and (for the full car) roll.
const fn body_dofs(n: usize, d: usize) -> usize {
    d - n - 1
}

impl<const N: usize, const D: usize> Car<N, D> {
    const BODY: usize = body_dofs(N, D);

    /// Passive damping per corner `c_s` (N·s/m), for the conventional suspension.
    pub fn passive_damping(&self) -> [f64; N] {
        self.c_s
    }
    /// Corner positions `(x, y)` (m) from the centre of mass, x forward, y left.
    pub fn corner_positions(&self) -> [(f64, f64); N] {
        std::array::from_fn(|i| (self.chassis.x[i], self.chassis.y[i]))
    }
    /// Suspension stiffness per corner (N/m).
    pub fn corner_stiffness(&self) -> [f64; N] {
        self.chassis.k_s
    }
    /// Tyre stiffness per corner (N/m).
    pub fn tyre_stiffness(&self) -> [f64; N] {
        self.chassis.k_t
    }
    /// Wheel mass per corner (kg).
    pub fn wheel_mass(&self) -> [f64; N] {
        self.chassis.m_w
    }
    /// The share of the body mass (kg) each corner carries statically: `m·b/(a+b)` split
    /// over the front corners, `m·a/(a+b)` over the rear ones.
    pub fn corner_mass(&self) -> [f64; N] {
        let x = self.chassis.x;
        let (front, rear) =
            (x.iter().cloned().fold(f64::MIN, f64::max), x.iter().cloned().fold(f64::MAX, f64::min));
        let per_axle = (N / 2).max(1) as f64;
        std::array::from_fn(|i| {
            let share = if x[i] > 0.0 { -rear / (front - rear) } else { front / (front - rear) };
            self.chassis.m * share / per_axle
        })
    }
    /// Body mass (kg), pitch and roll inertia (kg·m²; roll infinite for the half car).
    pub fn body_inertia(&self) -> (f64, f64, f64) {
        (self.chassis.m, self.chassis.i_pitch, self.chassis.i_roll)
    }

    #[inline(always)]
    fn dofs(&self, s: &([f64; D], [f64; D])) -> Dofs<N> {
        let (q, v) = s;
        let roll = Self::BODY == 3;
        Dofs {
            body: BodyMotion {
                heave: q[0],
                heave_velocity: v[0],
                pitch: q[1],
                pitch_rate: v[1],
                roll: if roll { q[2] } else { 0.0 },
                roll_rate: if roll { v[2] } else { 0.0 },
            },
            wheel: std::array::from_fn(|i| q[Self::BODY + i]),
            wheel_velocity: std::array::from_fn(|i| v[Self::BODY + i]),
            seat: q[D - 1],
            seat_velocity: v[D - 1],
        }
    }

    #[inline(always)]
    fn pack(a: &Accelerations<N>) -> [f64; D] {
        let mut out = [0.0; D];
        out[0] = a.heave;
        out[1] = a.pitch;
        if Self::BODY == 3 {
            out[2] = a.roll;
        }
        out[Self::BODY..Self::BODY + N].copy_from_slice(&a.wheel);
        out[D - 1] = a.seat;
        out
    }

    #[inline(always)]
    fn accelerations(
        &self,
        s: &([f64; D], [f64; D]),
        road: &[Excitation; N],
        forces: &[f64; N],
    ) -> Accelerations<N> {
        self.chassis.accelerations(&self.dofs(s), road, forces)
    }
}

impl<const N: usize, const D: usize> VehicleDynamics<N> for Car<N, D> {
    type State = ([f64; D], [f64; D]);

    fn state_names(&self) -> &'static [&'static str] {
        self.state_names
    }
    fn corner_names(&self) -> &'static [&'static str; N] {
        self.corner_names
    }
    #[inline]
    fn damper_kinematics(&self, s: &Self::State, _: &[Excitation; N]) -> [DamperKinematics; N] {
        self.chassis.kinematics(&self.dofs(s))
    }
    #[inline]
    fn derivative(&self, s: &Self::State, road: &[Excitation; N], forces: &[f64; N]) -> Self::State {
        let mut v = s.1;
        if self.chassis.seat.is_none() {
            v[D - 1] = 0.0;
        }
        (v, Self::pack(&self.accelerations(s, road, forces)))
    }
    fn equilibrium(
        &self,
        road: &[Excitation; N],
        static_force: &dyn Fn(usize, f64) -> f64,
    ) -> Result<Self::State, Error> {
        let mut q0 = [0.0; D];
        for i in 0..N {
            q0[Self::BODY + i] = road[i].displacement;
        }
        let residual = |q: &[f64; D]| {
            let s = (*q, [0.0; D]);
            let kin = self.chassis.kinematics(&self.dofs(&s));
            let forces: [f64; N] = std::array::from_fn(|i| static_force(i, kin[i].x));
            let mut r = Self::pack(&self.accelerations(&s, road, &forces));
            if self.chassis.seat.is_none() {
                r[D - 1] = q[D - 1];
            }
            r
        };
        Ok((newton(residual, q0, "vehicle")?, [0.0; D]))
    }
    fn max_rate(&self, damping: f64) -> f64 {
        self.chassis.max_rate(damping)
    }
}

impl<const N: usize, const D: usize> VehicleOutputs<N> for Car<N, D> {
    /// `sws_*`, `dynamic_tyre_load_*`, `damper_force_*` per corner, then the body's heave,
    /// pitch (and roll) accelerations, the seat's acceleration and travel.
    const OUTPUTS: usize = 2 * N + D + 1;

    fn output_names(&self) -> &'static [&'static str] {
        self.output_names
    }
    #[inline]
    fn outputs(&self, s: &Self::State, road: &[Excitation; N], forces: &[f64; N], out: &mut [f64]) {
        let d = self.dofs(s);
        let a = self.chassis.accelerations(&d, road, forces);
        let kin = self.chassis.kinematics(&d);
        let mut k = 0;
        let mut put = |value: f64| {
            if let Some(o) = out.get_mut(k) {
                *o = value;
            }
            k += 1;
        };
        for corner in &kin {
            put(corner.x);
        }
        for ((k_t, wheel), r) in self.chassis.k_t.iter().zip(d.wheel).zip(road) {
            put(k_t * (wheel - r.displacement));
        }
        for f in forces {
            put(*f);
        }
        put(a.heave);
        put(a.pitch);
        if Self::BODY == 3 {
            put(a.roll);
        }
        put(a.seat);
        put(self.chassis.seat_travel(&d));
    }
    fn observe(
        &self,
        s: &Self::State,
        road: &[Excitation; N],
        forces: &[f64; N],
        time: f64,
    ) -> VehicleObservation<N> {
        let d = self.dofs(s);
        let a = self.chassis.accelerations(&d, road, forces);
        self.chassis.observe(&d, &a, forces, time)
    }
}
