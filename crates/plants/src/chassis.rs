//! The rigid body with `N` sprung corners and a seat, shared by the half and the full car:
//! small-angle kinematics, the equations of motion, and the static equilibrium.

use mrdamp_core::{BodyMotion, DamperKinematics, Error, Excitation, Observation};

use crate::vehicle_params::SeatMount;

/// The body, its corners and its seat as numbers. Corner `i` sits at `(x[i], y[i])` from the
/// centre of mass (x forward, y left); the body point above it moves by
/// `z + x·θ + y·φ` (small angles).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Chassis<const N: usize> {
    /// Body mass (kg).
    pub m: f64,
    /// Pitch inertia (kg·m²).
    pub i_pitch: f64,
    /// Roll inertia (kg·m²); infinite for a half car (no roll).
    pub i_roll: f64,
    pub x: [f64; N],
    pub y: [f64; N],
    pub k_s: [f64; N],
    pub k_t: [f64; N],
    pub m_w: [f64; N],
    pub seat: Option<SeatMount>,
}

/// The mechanical degrees of freedom at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Dofs<const N: usize> {
    pub body: BodyMotion,
    pub wheel: [f64; N],
    pub wheel_velocity: [f64; N],
    pub seat: f64,
    pub seat_velocity: f64,
}

/// Accelerations of every degree of freedom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Accelerations<const N: usize> {
    pub heave: f64,
    pub pitch: f64,
    pub roll: f64,
    pub wheel: [f64; N],
    pub seat: f64,
}

impl<const N: usize> Chassis<N> {
    /// Body displacement (m) and velocity (m/s) above corner `i`.
    #[inline(always)]
    pub fn corner(&self, b: &BodyMotion, i: usize) -> (f64, f64) {
        (
            b.heave + self.x[i] * b.pitch + self.y[i] * b.roll,
            b.heave_velocity + self.x[i] * b.pitch_rate + self.y[i] * b.roll_rate,
        )
    }

    /// Body displacement and velocity at the seat mount.
    #[inline(always)]
    fn mount(&self, b: &BodyMotion, seat: &SeatMount) -> (f64, f64) {
        (
            b.heave + seat.x * b.pitch + seat.y * b.roll,
            b.heave_velocity + seat.x * b.pitch_rate + seat.y * b.roll_rate,
        )
    }

    #[inline(always)]
    pub fn kinematics(&self, d: &Dofs<N>) -> [DamperKinematics; N] {
        std::array::from_fn(|i| {
            let (z, v) = self.corner(&d.body, i);
            DamperKinematics { x: z - d.wheel[i], xdot: v - d.wheel_velocity[i] }
        })
    }

    /// Seat travel (m): seat relative to its mount.
    pub fn seat_travel(&self, d: &Dofs<N>) -> f64 {
        self.seat.map_or(0.0, |s| d.seat - self.mount(&d.body, &s).0)
    }

    /// Newton–Euler for the body (heave, pitch, roll), each wheel and the seat. The damper
    /// force `forces[i]` (positive resisting extension) pulls body and wheel together.
    #[inline(always)]
    pub fn accelerations(&self, d: &Dofs<N>, road: &[Excitation; N], forces: &[f64; N]) -> Accelerations<N> {
        let (mut f_z, mut m_pitch, mut m_roll) = (0.0, 0.0, 0.0);
        let mut wheel = [0.0; N];
        for i in 0..N {
            let (z, _) = self.corner(&d.body, i);
            // Upward force of the suspension on the body at corner i.
            let up = -self.k_s[i] * (z - d.wheel[i]) - forces[i];
            f_z += up;
            m_pitch += self.x[i] * up;
            m_roll += self.y[i] * up;
            wheel[i] = (-up - self.k_t[i] * (d.wheel[i] - road[i].displacement)) / self.m_w[i];
        }
        let mut seat = 0.0;
        if let Some(s) = &self.seat {
            let (z, v) = self.mount(&d.body, s);
            // Upward force of the seat suspension on the body; its reaction acts on the seat.
            let up = s.k * (d.seat - z) + s.c * (d.seat_velocity - v);
            f_z += up;
            m_pitch += s.x * up;
            m_roll += s.y * up;
            seat = -up / s.m;
        }
        Accelerations {
            heave: f_z / self.m,
            pitch: m_pitch / self.i_pitch,
            roll: if self.i_roll.is_finite() { m_roll / self.i_roll } else { 0.0 },
            wheel,
            seat,
        }
    }

    /// Acceleration (m/s²) of the body above corner `i`.
    #[inline(always)]
    pub fn corner_acceleration(&self, a: &Accelerations<N>, i: usize) -> f64 {
        a.heave + self.x[i] * a.pitch + self.y[i] * a.roll
    }

    /// Seat mount acceleration (m/s²) is not needed; the seat's own acceleration is `a.seat`.
    pub fn observe(
        &self,
        d: &Dofs<N>,
        a: &Accelerations<N>,
        forces: &[f64; N],
        time: f64,
    ) -> mrdamp_core::VehicleObservation<N> {
        let kin = self.kinematics(d);
        mrdamp_core::VehicleObservation {
            time,
            corners: std::array::from_fn(|i| {
                let (z, v) = self.corner(&d.body, i);
                Observation {
                    time,
                    upper_displacement: z,
                    upper_velocity: v,
                    upper_acceleration: self.corner_acceleration(a, i),
                    lower_displacement: d.wheel[i],
                    lower_velocity: d.wheel_velocity[i],
                    damper: kin[i],
                    damper_force: forces[i],
                    temperature: f64::NAN,
                }
            }),
            body: d.body,
        }
    }

    /// A bound on the fastest natural rate (rad/s) with a linear damper `damping` (N·s/m) at
    /// every corner: wheel hop plus body and seat rates plus the damping rates.
    pub fn max_rate(&self, damping: f64) -> f64 {
        let roll = if self.i_roll.is_finite() { 1.0 / self.i_roll } else { 0.0 };
        let mut rate = 0.0_f64;
        let mut body_stiffness = 0.0;
        for i in 0..N {
            let body_flex = 1.0 / self.m + self.x[i].powi(2) / self.i_pitch + self.y[i].powi(2) * roll;
            body_stiffness += self.k_s[i] * body_flex;
            let hop = ((self.k_s[i] + self.k_t[i]) / self.m_w[i]).sqrt();
            rate = rate.max(hop + damping * (1.0 / self.m_w[i] + body_flex));
        }
        let seat = self.seat.map_or(0.0, |s| {
            let flex = 1.0 / s.m + 1.0 / self.m + s.x.powi(2) / self.i_pitch + s.y.powi(2) * roll;
            (s.k * flex).sqrt() + s.c * flex
        });
        rate + body_stiffness.sqrt() + seat
    }
}

/// Solves `a·x = b` by Gaussian elimination with partial pivoting; `None` when singular.
pub(crate) fn solve<const D: usize>(mut a: [[f64; D]; D], mut b: [f64; D]) -> Option<[f64; D]> {
    for col in 0..D {
        let pivot = (col..D).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() < 1e-300 || !a[pivot][col].is_finite() {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let pivot_row = a[col];
        for row in col + 1..D {
            let factor = a[row][col] / pivot_row[col];
            for (x, p) in a[row].iter_mut().zip(pivot_row).skip(col) {
                *x -= factor * p;
            }
            b[row] -= factor * b[col];
        }
    }
    let mut x = [0.0; D];
    for row in (0..D).rev() {
        let tail: f64 = (row + 1..D).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - tail) / a[row][row];
    }
    Some(x)
}

/// Newton's method with a central-difference Jacobian for `g(q) = 0` from `q0`: static
/// equilibria, where `g` (the generalised static forces) is smooth and nearly linear.
pub(crate) fn newton<const D: usize>(
    g: impl Fn(&[f64; D]) -> [f64; D],
    q0: [f64; D],
    what: &str,
) -> Result<[f64; D], Error> {
    let mut q = q0;
    for _ in 0..60 {
        let r = g(&q);
        if r.iter().all(|v| v.abs() < 1e-9) {
            return Ok(q);
        }
        let mut jac = [[0.0; D]; D];
        for j in 0..D {
            let h = 1e-7_f64.max(1e-7 * q[j].abs());
            let (mut qp, mut qm) = (q, q);
            qp[j] += h;
            qm[j] -= h;
            let (rp, rm) = (g(&qp), g(&qm));
            for i in 0..D {
                jac[i][j] = (rp[i] - rm[i]) / (2.0 * h);
            }
        }
        let Some(step) = solve(jac, r) else { break };
        for (qi, s) in q.iter_mut().zip(step) {
            *qi -= s;
        }
    }
    Err(Error::invalid(
        what,
        "static equilibrium",
        "no equilibrium found: the static forces must be finite and the net stiffness positive",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaussian_elimination_solves_and_detects_singularity() {
        let a = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 4.0]];
        let x = [1.0, -2.0, 0.5];
        let b: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| a[i][j] * x[j]).sum());
        let got = solve(a, b).unwrap();
        assert!(got.iter().zip(x).all(|(g, e)| (g - e).abs() < 1e-12), "{got:?}");
        assert!(solve([[1.0, 2.0], [2.0, 4.0]], [1.0, 1.0]).is_none());
    }
}
