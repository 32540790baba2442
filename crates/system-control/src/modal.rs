//! Modal (heave, pitch, roll) skyhook for a vehicle with a damper at every corner.

use mrdamp_core::{Error, VehicleController, VehicleObservation, ensure_finite, ensure_non_negative};
use serde::{Deserialize, Serialize};

use crate::hooks::PRESET_ZETA;

/// Modal skyhook gains.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalSkyhookParams {
    /// Heave sky damping `c_z` (N·s/m), ≥ 0.
    pub c_heave: f64,
    /// Pitch sky damping `c_θ` (N·m·s/rad), ≥ 0.
    pub c_pitch: f64,
    /// Roll sky damping `c_φ` (N·m·s/rad), ≥ 0.
    pub c_roll: f64,
    /// Semi-active gating per corner: a corner's force is 0 when its damper would have to
    /// push (`f·ẋ_rel < 0`).
    pub clipped: bool,
}

impl ModalSkyhookParams {
    /// Damping ratio 0.7 of each rigid-body mode on the suspension springs alone, were the
    /// sky forces ideal: `c_z = 2ζ√(Σk_i·m)`, `c_θ = 2ζ√(Σk_i x_i²·I_θ)`,
    /// `c_φ = 2ζ√(Σk_i y_i²·I_φ)` (an infinite `i_roll` gives `c_φ = 0`); clipped. The
    /// quarter-car presets' rule carried to the modes; not from a source.
    pub fn preset(m: f64, i_pitch: f64, i_roll: f64, corners: &[(f64, f64)], k_s: &[f64]) -> Self {
        let sum = |f: &dyn Fn(f64, f64) -> f64| {
            corners.iter().zip(k_s).map(|(&(x, y), k)| k * f(x, y)).sum::<f64>()
        };
        let gain = |stiffness: f64, inertia: f64| {
            if inertia.is_finite() { 2.0 * PRESET_ZETA * (stiffness * inertia).sqrt() } else { 0.0 }
        };
        Self {
            c_heave: gain(sum(&|_, _| 1.0), m),
            c_pitch: gain(sum(&|x, _| x * x), i_pitch),
            c_roll: gain(sum(&|_, y| y * y), i_roll),
            clipped: true,
        }
    }
    /// Checks every gain finite and ≥ 0.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<(), Error> {
        ensure_non_negative("c_heave", self.c_heave, "N·s/m")?;
        ensure_non_negative("c_pitch", self.c_pitch, "N·m·s/rad")?;
        ensure_non_negative("c_roll", self.c_roll, "N·m·s/rad")
    }
}

/// Modal skyhook: the body's modal sky forces `w = (c_z·ż, c_θ·θ̇, c_φ·φ̇)` (what sky dampers
/// on heave, pitch and roll would resist with) are distributed over the `N` corners by the
/// minimum-norm solution of `G·f = w`, `f = Gᵀ(GGᵀ)⁻¹w`, where the columns of `G` are
/// `(1, x_i, y_i)`: the force and moments on the body of a unit damper force at corner `i`
/// (the damper acts on the body as `−f`, so `f = +G⁺w` opposes the motion, as in
/// [`crate::Skyhook`]). With every `y_i = 0` (a half car) the roll row is left out. Each
/// corner's force is then gated when `clipped`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModalSkyhook<const N: usize> {
    p: ModalSkyhookParams,
    /// `G⁺`: corner force per unit modal force, `[corner][heave, pitch, roll]`.
    distribution: [[f64; 3]; N],
}

impl<const N: usize> ModalSkyhook<N> {
    /// A controller for corners at `corners` (`(x, y)` in m from the centre of mass, x forward,
    /// y left).
    ///
    /// # Errors
    /// Invalid gains, non-finite positions, or corners that cannot carry heave and pitch
    /// (fewer than two distinct `x`).
    pub fn new(p: ModalSkyhookParams, corners: [(f64, f64); N]) -> Result<Self, Error> {
        p.validate()?;
        for (x, y) in corners {
            ensure_finite("corner x", x)?;
            ensure_finite("corner y", y)?;
        }
        let has_roll = corners.iter().any(|c| c.1 != 0.0);
        let column = |(x, y): (f64, f64)| [1.0, x, if has_roll { y } else { 0.0 }];
        let mut ggt = [[0.0; 3]; 3];
        for c in corners {
            let g = column(c);
            for r in 0..3 {
                for s in 0..3 {
                    ggt[r][s] += g[r] * g[s];
                }
            }
        }
        if !has_roll {
            ggt[2][2] = 1.0;
        }
        let inv = invert3(ggt).ok_or_else(|| {
            Error::invalid("corners", format!("{corners:?}"), "at least two distinct x positions")
        })?;
        let distribution = corners.map(|c| {
            let g = column(c);
            std::array::from_fn(|j| (0..3).map(|k| g[k] * inv[k][j]).sum())
        });
        Ok(Self { p, distribution })
    }
    /// Its gains.
    pub fn params(&self) -> &ModalSkyhookParams {
        &self.p
    }
}

/// The inverse of a 3×3 matrix by cofactors; `None` when (nearly) singular.
fn invert3(a: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let cof = |r: usize, c: usize| {
        let (r1, r2, c1, c2) = ((r + 1) % 3, (r + 2) % 3, (c + 1) % 3, (c + 2) % 3);
        a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1]
    };
    let det = a[0][0] * cof(0, 0) + a[0][1] * cof(0, 1) + a[0][2] * cof(0, 2);
    let scale = a.iter().flatten().map(|v| v.abs()).fold(0.0, f64::max).powi(3);
    if !det.is_finite() || det.abs() <= 1e-12 * scale {
        return None;
    }
    Some(std::array::from_fn(|i| std::array::from_fn(|j| cof(j, i) / det)))
}

impl<const N: usize> VehicleController<N> for ModalSkyhook<N> {
    type State = [f64; 0];
    fn state_names(&self) -> &'static [&'static str] {
        &[]
    }
    fn initial_state(&self, _: &VehicleObservation<N>) -> [f64; 0] {
        []
    }
    fn derivative(&self, _: &[f64; 0], _: &VehicleObservation<N>) -> [f64; 0] {
        []
    }
    #[inline]
    fn desired_forces(&mut self, _: &[f64; 0], obs: &VehicleObservation<N>) -> [f64; N] {
        let b = &obs.body;
        let w =
            [self.p.c_heave * b.heave_velocity, self.p.c_pitch * b.pitch_rate, self.p.c_roll * b.roll_rate];
        std::array::from_fn(|i| {
            let d = &self.distribution[i];
            let f = d[0] * w[0] + d[1] * w[1] + d[2] * w[2];
            if self.p.clipped && f * obs.corners[i].damper.xdot < 0.0 { 0.0 } else { f }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mrdamp_core::{BodyMotion, DamperKinematics, Observation};

    fn obs<const N: usize>(body: BodyMotion, xdot: f64) -> VehicleObservation<N> {
        let corner = Observation { damper: DamperKinematics { x: 0.0, xdot }, ..Default::default() };
        VehicleObservation { time: 0.0, corners: [corner; N], body }
    }

    #[test]
    fn distributed_forces_reproduce_the_modal_forces() {
        let corners = [(1.0, 0.75), (1.0, -0.75), (-1.6, 0.7), (-1.6, -0.7)];
        let p = ModalSkyhookParams { c_heave: 3000.0, c_pitch: 4000.0, c_roll: 1500.0, clipped: false };
        let mut c = ModalSkyhook::new(p, corners).unwrap();
        let body = BodyMotion { heave_velocity: 0.1, pitch_rate: -0.2, roll_rate: 0.3, ..Default::default() };
        let f = c.desired_forces(&[], &obs(body, 1.0));
        let heave: f64 = f.iter().sum();
        let pitch: f64 = f.iter().zip(corners).map(|(f, c)| f * c.0).sum();
        let roll: f64 = f.iter().zip(corners).map(|(f, c)| f * c.1).sum();
        assert!((heave - 300.0).abs() < 1e-9 && (pitch + 800.0).abs() < 1e-9 && (roll - 450.0).abs() < 1e-9);
        // Clipped: a corner that would need an active push gives 0.
        let mut clipped = ModalSkyhook::new(ModalSkyhookParams { clipped: true, ..p }, corners).unwrap();
        let f =
            clipped.desired_forces(&[], &obs(BodyMotion { heave_velocity: 0.1, ..Default::default() }, -1.0));
        assert_eq!(f, [0.0; 4]);
        // A half car: heave and pitch only.
        let mut half = ModalSkyhook::new(p, [(1.2, 0.0), (-1.5, 0.0)]).unwrap();
        let f = half.desired_forces(&[], &obs(BodyMotion { heave_velocity: 0.1, ..Default::default() }, 1.0));
        assert!((f[0] + f[1] - 300.0).abs() < 1e-9 && (1.2 * f[0] - 1.5 * f[1]).abs() < 1e-9, "{f:?}");
        assert!(ModalSkyhook::new(p, [(1.0, 0.0), (1.0, 0.0)]).is_err());
        let preset = ModalSkyhookParams::preset(
            1460.0,
            2460.0,
            f64::INFINITY,
            &[(1.0, 0.0), (-1.8, 0.0)],
            &[2e4, 2e4],
        );
        assert!((preset.c_heave - 1.4 * (4e4_f64 * 1460.0).sqrt()).abs() < 1e-9 && preset.c_roll == 0.0);
    }
}
