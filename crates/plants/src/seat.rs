//! The base-excited single-degree-of-freedom seat of thesis eqs 7.1–7.2.

use mrdamp_core::{
    DamperKinematics, Error, Excitation, Observation, PhysicalRange, PlantDynamics, PlantOutputs,
    ensure_positive,
};
use serde::{Deserialize, Serialize};

use crate::solve_scalar;

/// Seat parameters (section 7.2, without the damper).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatParams {
    /// Seat-plus-driver mass `m_s` (kg).
    pub m_s: f64,
    /// Seat suspension stiffness `k_s` (N/m).
    pub k_s: f64,
}

impl SeatParams {
    /// Section 7.2: m_s 86.4 kg, k_s 7004 N/m (the passive c_s = 830 N·s/m is the damper's).
    pub const fn section_7_2() -> Self {
        Self { m_s: 86.4, k_s: 7004.0 }
    }
    /// Every parameter finite and positive.
    pub fn validate(&self) -> Result<(), Error> {
        PhysicalRange::MASS.of("m_s", self.m_s)?;
        ensure_positive("k_s", self.k_s, "N/m")?;
        PhysicalRange::STIFFNESS.of("k_s", self.k_s)
    }
}

/// The seat; states `[x_s (m), ẋ_s (m/s)]`; the excitation is the base (vehicle body) motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seat {
    p: SeatParams,
}

impl Seat {
    /// A validated plant.
    pub fn new(p: SeatParams) -> Result<Self, Error> {
        p.validate()?;
        Ok(Self { p })
    }
    /// Its parameters.
    pub fn params(&self) -> &SeatParams {
        &self.p
    }
    #[inline]
    fn acceleration(&self, s: &[f64; 2], excitation: &Excitation, force: f64) -> f64 {
        (-self.p.k_s * (s[0] - excitation.displacement) - force) / self.p.m_s
    }
}

impl PlantDynamics for Seat {
    type State = [f64; 2];

    fn state_names(&self) -> &'static [&'static str] {
        &["x_s", "xdot_s"]
    }
    #[inline]
    fn damper_kinematics(&self, s: &[f64; 2], excitation: &Excitation) -> DamperKinematics {
        DamperKinematics { x: s[0] - excitation.displacement, xdot: s[1] - excitation.velocity }
    }
    #[inline]
    fn derivative(&self, s: &[f64; 2], excitation: &Excitation, force: f64) -> [f64; 2] {
        [s[1], self.acceleration(s, excitation, force)]
    }
    fn equilibrium(
        &self,
        excitation: &Excitation,
        static_force: &dyn Fn(f64) -> f64,
    ) -> Result<[f64; 2], Error> {
        let x = solve_scalar(|x| self.p.k_s * x + static_force(x), "seat")?;
        Ok([excitation.displacement + x, excitation.velocity])
    }
    fn max_rate(&self, damping: f64) -> f64 {
        (self.p.k_s / self.p.m_s).sqrt() + damping / self.p.m_s
    }
}

impl PlantOutputs for Seat {
    const OUTPUTS: usize = 3;

    fn output_names(&self) -> &'static [&'static str] {
        &["seat_travel", "seat_acceleration", "seat_displacement"]
    }
    #[inline]
    fn outputs(&self, s: &[f64; 2], excitation: &Excitation, force: f64, out: &mut [f64]) {
        let values = [s[0] - excitation.displacement, self.acceleration(s, excitation, force), s[0]];
        for (o, value) in out.iter_mut().zip(values) {
            *o = value;
        }
    }
    fn observe(&self, s: &[f64; 2], excitation: &Excitation, force: f64, time: f64) -> Observation {
        Observation {
            time,
            upper_displacement: s[0],
            upper_velocity: s[1],
            upper_acceleration: self.acceleration(s, excitation, force),
            lower_displacement: excitation.displacement,
            lower_velocity: excitation.velocity,
            damper: self.damper_kinematics(s, excitation),
            damper_force: force,
            temperature: f64::NAN,
        }
    }
}
