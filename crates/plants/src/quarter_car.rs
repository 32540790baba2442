//! The two-degree-of-freedom quarter car of thesis eqs 6.1–6.3.

use mrdamp_core::{
    DamperKinematics, Error, Excitation, Observation, PhysicalRange, PlantDynamics, PlantOutputs,
    ensure_positive,
};
use serde::{Deserialize, Serialize};

use crate::solve_scalar;

/// Quarter-car parameters (Table 6.1, without the damper: `c_s` belongs to the damper model).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct QuarterCarParams {
    /// Body (sprung) mass `m_b` (kg).
    pub m_b: f64,
    /// Wheel (unsprung) mass `m_w` (kg).
    pub m_w: f64,
    /// Suspension stiffness `k_s` (N/m).
    pub k_s: f64,
    /// Tyre stiffness `k_t` (N/m).
    pub k_t: f64,
}

impl QuarterCarParams {
    /// Table 6.1: m_b 240 kg, m_w 36 kg, k_s 16 kN/m, k_t 160 kN/m.
    pub const fn table_6_1() -> Self {
        Self { m_b: 240.0, m_w: 36.0, k_s: 16_000.0, k_t: 160_000.0 }
    }
    /// Every parameter finite and positive.
    pub fn validate(&self) -> Result<(), Error> {
        PhysicalRange::MASS.of("m_b", self.m_b)?;
        PhysicalRange::MASS.of("m_w", self.m_w)?;
        for (name, k) in [("k_s", self.k_s), ("k_t", self.k_t)] {
            ensure_positive(name, k, "N/m")?;
            PhysicalRange::STIFFNESS.of(name, k)?;
        }
        Ok(())
    }
}

/// The quarter car; states `[x_b (m), ẋ_b (m/s), x_w (m), ẋ_w (m/s)]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuarterCar {
    p: QuarterCarParams,
}

impl QuarterCar {
    /// A validated plant.
    pub fn new(p: QuarterCarParams) -> Result<Self, Error> {
        p.validate()?;
        Ok(Self { p })
    }
    /// Its parameters.
    pub fn params(&self) -> &QuarterCarParams {
        &self.p
    }
    #[inline]
    fn accelerations(&self, s: &[f64; 4], excitation: &Excitation, force: f64) -> (f64, f64) {
        let p = &self.p;
        let spring = p.k_s * (s[0] - s[2]);
        let tyre = p.k_t * (s[2] - excitation.displacement);
        ((-spring - force) / p.m_b, (spring - tyre + force) / p.m_w)
    }
}

impl PlantDynamics for QuarterCar {
    type State = [f64; 4];

    fn state_names(&self) -> &'static [&'static str] {
        &["x_b", "xdot_b", "x_w", "xdot_w"]
    }
    #[inline]
    fn damper_kinematics(&self, s: &[f64; 4], _: &Excitation) -> DamperKinematics {
        DamperKinematics { x: s[0] - s[2], xdot: s[1] - s[3] }
    }
    #[inline]
    fn derivative(&self, s: &[f64; 4], excitation: &Excitation, force: f64) -> [f64; 4] {
        let (ab, aw) = self.accelerations(s, excitation, force);
        [s[1], ab, s[3], aw]
    }
    fn equilibrium(
        &self,
        excitation: &Excitation,
        static_force: &dyn Fn(f64) -> f64,
    ) -> Result<[f64; 4], Error> {
        // Body: k_s·x + f(x) = 0; wheel: k_t·(x_w − x_r) = k_s·x + f(x) = 0.
        let x = solve_scalar(|x| self.p.k_s * x + static_force(x), "quarter car")?;
        let x_w = excitation.displacement;
        Ok([x_w + x, 0.0, x_w, 0.0])
    }
    fn max_rate(&self, damping: f64) -> f64 {
        let p = &self.p;
        ((p.k_s + p.k_t) / p.m_w).sqrt() + (p.k_s / p.m_b).sqrt() + damping * (1.0 / p.m_b + 1.0 / p.m_w)
    }
}

impl PlantOutputs for QuarterCar {
    const OUTPUTS: usize = 5;

    fn output_names(&self) -> &'static [&'static str] {
        &["sws", "body_acceleration", "dynamic_tyre_load", "body_displacement", "damper_force"]
    }
    #[inline]
    fn outputs(&self, s: &[f64; 4], excitation: &Excitation, force: f64, out: &mut [f64]) {
        let (ab, _) = self.accelerations(s, excitation, force);
        let values = [s[0] - s[2], ab, self.p.k_t * (s[2] - excitation.displacement), s[0], force];
        for (o, value) in out.iter_mut().zip(values) {
            *o = value;
        }
    }
    fn observe(&self, s: &[f64; 4], excitation: &Excitation, force: f64, time: f64) -> Observation {
        let (ab, _) = self.accelerations(s, excitation, force);
        Observation {
            time,
            upper_displacement: s[0],
            upper_velocity: s[1],
            upper_acceleration: ab,
            lower_displacement: s[2],
            lower_velocity: s[3],
            damper: self.damper_kinematics(s, excitation),
            damper_force: force,
            temperature: f64::NAN,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equilibrium_balances_a_preload() {
        let q = QuarterCar { p: QuarterCarParams::table_6_1() };
        let pre = -840.0 * 0.0245;
        let s = q.equilibrium(&Excitation::default(), &|x| 840.0 * x + pre).unwrap_or([f64::NAN; 4]);
        let d = q.derivative(&s, &Excitation::default(), 840.0 * (s[0] - s[2]) + pre);
        assert!(d.iter().all(|v| v.abs() < 1e-9), "{d:?}");
        // x = k1·x0/(k_s + k1) = 20.58/16840 m
        assert!((s[0] - 20.58 / 16_840.0).abs() < 1e-12);
    }

    #[test]
    fn invalid_mass_is_named() {
        let e = QuarterCar::new(QuarterCarParams { m_b: -1.0, ..QuarterCarParams::table_6_1() }).unwrap_err();
        assert!(e.to_string().starts_with("m_b = -1"));
    }
}
