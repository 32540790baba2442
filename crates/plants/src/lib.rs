#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod car;
mod chassis;
mod full_car;
mod half_car;
mod quarter_car;
mod seat;
mod vehicle_params;

pub use car::Car;
pub use full_car::FullCar;
pub use half_car::{HalfCar, HalfCarParams};
pub use quarter_car::{QuarterCar, QuarterCarParams};
pub use seat::{Seat, SeatParams};
pub use vehicle_params::{AxleParams, SeatMount, VehicleParams};

use mrdamp_core::Error;

/// Solves `g(x) = 0` by Newton's method with a central-difference slope, from `x = 0`.
/// Used for static equilibria, where `g` is smooth and nearly linear.
pub(crate) fn solve_scalar(g: impl Fn(f64) -> f64, what: &str) -> Result<f64, Error> {
    let mut x = 0.0_f64;
    for _ in 0..60 {
        let gx = g(x);
        if gx.abs() < 1e-9 {
            return Ok(x);
        }
        let h = 1e-7_f64.max(1e-7 * x.abs());
        let slope = (g(x + h) - g(x - h)) / (2.0 * h);
        if !slope.is_finite() || slope == 0.0 {
            break;
        }
        x -= gx / slope;
    }
    Err(Error::invalid(
        what,
        "static equilibrium",
        "no equilibrium found: the static force must be finite and the net stiffness positive",
    ))
}
