#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod bingham;
mod bouc_wen;
mod modified;
mod param_file;
mod viscous;

pub use bingham::{Bingham, BinghamParams};
pub use bouc_wen::{BoucWen, BoucWenParams};
pub use modified::{ModifiedBoucWen, ModifiedBoucWenParams};
pub use param_file::{MODEL_NAMES, ParametricDamper, ParametricModel};
pub use viscous::LinearViscous;

/// `|z|^(n-1)·z` and `|z|^n`, with a fast path for the integer exponents used in practice.
#[inline]
pub(crate) fn hysteresis_powers(z: f64, n: f64, n_int: Option<i32>) -> (f64, f64) {
    let a = z.abs();
    let an = match n_int {
        Some(1) => a,
        Some(2) => a * a,
        Some(k) => a.powi(k),
        None => a.powf(n),
    };
    // |z|^(n-1)·z = sign(z)·|z|^n (both vanish at z = 0 since n ≥ 1).
    (an.copysign(z), an)
}

/// `Some(k)` when `n` is the integer `k` (1 ≤ k ≤ 8).
pub(crate) fn integer_exponent(n: f64) -> Option<i32> {
    let r = n.round();
    if (n - r).abs() < 1e-12 && (1.0..=8.0).contains(&r) { Some(r as i32) } else { None }
}

/// The voltage range (V) over which the derived presets linearise and `max_rate` bounds.
pub const VOLTAGE_RANGE: (f64, f64) = (0.0, 5.0);
