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
        Some(k) => power_by_squaring(a, k.unsigned_abs()),
        None => a.powf(n),
    };
    // |z|^(n-1)·z = sign(z)·|z|^n (both vanish at z = 0 since n ≥ 1).
    (an.copysign(z), an)
}

/// `a^k` by repeated squaring: the algorithm of `f64::powi` (compiler-builtins' `__powidf2`),
/// bit for bit, written out so that the optimiser cannot fold the `n = 1, 2` fast paths above
/// into a call of `powi` (a library call per damper evaluation in the closed loop's RK4 stage).
#[inline]
fn power_by_squaring(mut a: f64, mut k: u32) -> f64 {
    let mut product = 1.0;
    loop {
        if k & 1 != 0 {
            product *= a;
        }
        k >>= 1;
        if k == 0 {
            return product;
        }
        a *= a;
    }
}

/// `Some(k)` when `n` is the integer `k` (1 ≤ k ≤ 8).
pub(crate) fn integer_exponent(n: f64) -> Option<i32> {
    let r = n.round();
    if (n - r).abs() < 1e-12 && (1.0..=8.0).contains(&r) { Some(r as i32) } else { None }
}

/// The voltage range (V) over which the derived presets linearise and `max_rate` bounds.
pub const VOLTAGE_RANGE: (f64, f64) = (0.0, 5.0);

#[cfg(test)]
mod power_tests {
    #[test]
    fn power_by_squaring_is_powi_bit_for_bit() {
        for a in [0.0, 1e-300, 0.3, 0.999_999, 1.0, 1.7, 123.456, 1e40] {
            for k in 1..=8 {
                assert_eq!(super::power_by_squaring(a, k).to_bits(), a.powi(k as i32).to_bits(), "{a}^{k}");
            }
        }
    }
}
