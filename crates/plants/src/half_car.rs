//! The half car: heave and pitch of the body, a front and a rear wheel, and a seat.

use mrdamp_core::Error;
use serde::{Deserialize, Serialize};

use crate::car::Car;
use crate::chassis::Chassis;
use crate::vehicle_params::{AxleParams, SeatMount, VehicleParams};

/// The half car (one side of a car: two corners, front `f` and rear `r`, at `x = a` and
/// `x = −b`), with a damper at each corner and an optional seat on the body at `seat.x`.
///
/// States `([z, θ, z_wf, z_wr, z_s], [ż, θ̇, ż_wf, ż_wr, ż_s])` (m, rad, m/s, rad/s);
/// outputs `sws_f`, `sws_r` (m), `dynamic_tyre_load_f`, `dynamic_tyre_load_r` (N, `k_t(z_w −
/// z_r)`), `damper_force_f`, `damper_force_r` (N), `body_acceleration` (m/s², heave at the
/// centre of mass), `pitch_acceleration` (rad/s²), `seat_acceleration` (m/s²),
/// `seat_travel` (m). Without a seat the seat state stays 0.
pub type HalfCar = Car<2, 5>;

/// Half-car parameters: one side of a [`VehicleParams`] (see [`VehicleParams::half_car`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HalfCarParams {
    /// Body mass (kg).
    pub m: f64,
    /// Pitch inertia (kg·m²).
    pub i_pitch: f64,
    /// Centre of mass to front axle (m).
    pub a: f64,
    /// Centre of mass to rear axle (m).
    pub b: f64,
    /// The front corner (`track` is ignored).
    pub front: AxleParams,
    /// The rear corner (`track` is ignored).
    pub rear: AxleParams,
    /// The seat, or none.
    pub seat: Option<SeatMount>,
}

impl VehicleParams {
    /// One side of the car: half the body mass and pitch inertia, one corner per axle, the
    /// whole seat (so the seat weighs twice as much relative to its body as in the full car).
    pub fn half_car(&self) -> HalfCarParams {
        HalfCarParams {
            m: 0.5 * self.m_s,
            i_pitch: 0.5 * self.i_pitch,
            a: self.a,
            b: self.b,
            front: self.front,
            rear: self.rear,
            seat: self.seat,
        }
    }
}

impl HalfCarParams {
    /// The same checks as [`VehicleParams::validate`] (roll inertia and tracks aside).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<(), Error> {
        let full = VehicleParams {
            source: "".into(),
            m_s: self.m,
            i_pitch: self.i_pitch,
            i_roll: 1.0,
            a: self.a,
            b: self.b,
            front: AxleParams { track: 1.0, ..self.front },
            rear: AxleParams { track: 1.0, ..self.rear },
            seat: self.seat.map(|s| SeatMount { y: 0.0, ..s }),
        };
        full.validate()
    }
}

impl HalfCar {
    /// A validated half car.
    ///
    /// # Errors
    /// When `p` is invalid.
    pub fn new(p: &HalfCarParams) -> Result<Self, Error> {
        p.validate()?;
        Ok(Self {
            chassis: Chassis {
                m: p.m,
                i_pitch: p.i_pitch,
                i_roll: f64::INFINITY,
                x: [p.a, -p.b],
                y: [0.0; 2],
                k_s: [p.front.k_s, p.rear.k_s],
                k_t: [p.front.k_t, p.rear.k_t],
                m_w: [p.front.m_w, p.rear.m_w],
                seat: p.seat.map(|s| SeatMount { y: 0.0, ..s }),
            },
            c_s: [p.front.c_s, p.rear.c_s],
            corner_names: &["f", "r"],
            state_names: &[
                "z", "theta", "z_wf", "z_wr", "z_s", "zdot", "thetadot", "zdot_wf", "zdot_wr", "zdot_s",
            ],
            output_names: &[
                "sws_f",
                "sws_r",
                "dynamic_tyre_load_f",
                "dynamic_tyre_load_r",
                "damper_force_f",
                "damper_force_r",
                "body_acceleration",
                "pitch_acceleration",
                "seat_acceleration",
                "seat_travel",
            ],
        })
    }
}
