//! The full car: heave, pitch and roll of the body, four wheels, and a seat.

use mrdamp_core::Error;

use crate::car::Car;
use crate::chassis::Chassis;
use crate::vehicle_params::VehicleParams;

/// The full car: corners `fl`, `fr`, `rl`, `rr` at `(a, ±t_f/2)` and `(−b, ±t_r/2)` (x
/// forward, y left), a damper at each, and an optional seat on the body at `(seat.x, seat.y)`.
///
/// States `([z, θ, φ, z_wfl, z_wfr, z_wrl, z_wrr, z_s], [velocities])` (m, rad; m/s, rad/s);
/// outputs `sws_*` (m), `dynamic_tyre_load_*` (N), `damper_force_*` (N) per corner,
/// `body_acceleration` (m/s², heave at the centre of mass), `pitch_acceleration`,
/// `roll_acceleration` (rad/s²), `seat_acceleration` (m/s²), `seat_travel` (m).
pub type FullCar = Car<4, 8>;

impl FullCar {
    /// A validated full car.
    ///
    /// # Errors
    /// When `p` is invalid ([`VehicleParams::validate`]).
    pub fn new(p: &VehicleParams) -> Result<Self, Error> {
        p.validate()?;
        let (f, r) = (&p.front, &p.rear);
        Ok(Self {
            chassis: Chassis {
                m: p.m_s,
                i_pitch: p.i_pitch,
                i_roll: p.i_roll,
                x: [p.a, p.a, -p.b, -p.b],
                y: [0.5 * f.track, -0.5 * f.track, 0.5 * r.track, -0.5 * r.track],
                k_s: [f.k_s, f.k_s, r.k_s, r.k_s],
                k_t: [f.k_t, f.k_t, r.k_t, r.k_t],
                m_w: [f.m_w, f.m_w, r.m_w, r.m_w],
                seat: p.seat,
            },
            c_s: [f.c_s, f.c_s, r.c_s, r.c_s],
            corner_names: &["fl", "fr", "rl", "rr"],
            state_names: &[
                "z", "theta", "phi", "z_wfl", "z_wfr", "z_wrl", "z_wrr", "z_s", "zdot", "thetadot", "phidot",
                "zdot_wfl", "zdot_wfr", "zdot_wrl", "zdot_wrr", "zdot_s",
            ],
            output_names: &[
                "sws_fl",
                "sws_fr",
                "sws_rl",
                "sws_rr",
                "dynamic_tyre_load_fl",
                "dynamic_tyre_load_fr",
                "dynamic_tyre_load_rl",
                "dynamic_tyre_load_rr",
                "damper_force_fl",
                "damper_force_fr",
                "damper_force_rl",
                "damper_force_rr",
                "body_acceleration",
                "pitch_acceleration",
                "roll_acceleration",
                "seat_acceleration",
                "seat_travel",
            ],
        })
    }
}
