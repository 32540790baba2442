//! The few functions of `f64` the controllers need beyond `core`: with the `std` feature the
//! standard library's (what the desktop crates have always computed, so their numbers do not
//! move by a bit), without it `libm`'s (a port of musl's; `sqrt` and `fabs` are exact, so
//! they agree bit for bit, `exp` agrees to within 1 ulp — measured in `tests/libm.rs`).

/// `eˣ`.
#[inline]
pub fn exp(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.exp()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::exp(x)
    }
}

/// `√x` (correctly rounded either way).
#[inline]
pub fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// `|x|` (exact either way).
#[inline]
pub fn abs(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.abs()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::fabs(x)
    }
}

/// `tanh z = 1 − 2/(e^{2z} + 1)`: one `exp` (≈ 8 ns here against ≈ 16 ns for `f64::tanh`),
/// exact to a few ulps in absolute terms, saturating to ±1 — the hidden neurons' activation
/// of every NARX network (thesis eq 5.3a), on the desktop and on the ECU.
///
/// `z` is first clamped to ±20, where the formula already rounds to exactly ±1, so the
/// result is bit-for-bit the unclamped one; the clamp keeps `exp` off its overflow and
/// underflow paths, which cost ≈ 15× a normal call (measured: a series-parallel error pass
/// over 21 000 samples took 125 ms with saturated neurons and 10 ms with the clamp).
#[inline]
pub fn tanh(z: f64) -> f64 {
    1.0 - 2.0 / (exp(2.0 * z.clamp(-20.0, 20.0)) + 1.0)
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;

    #[test]
    fn fast_tanh_matches_std() {
        for i in -4000..=4000 {
            let z = i as f64 * 0.01;
            // Absolute error of the exp form: a few ulps of 1 (≈ 4e-16); 1e-15 allows that.
            assert!((tanh(z) - z.tanh()).abs() < 1e-15, "{z}");
        }
        assert_eq!(tanh(1e6), 1.0);
        assert_eq!(tanh(-1e6), -1.0);
    }

    #[test]
    fn clamp_does_not_change_a_bit() {
        // The clamp at ±20 must give exactly the unclamped formula's value everywhere.
        let unclamped = |z: f64| 1.0 - 2.0 / ((2.0 * z).exp() + 1.0);
        for i in -100_000..=100_000 {
            let z = i as f64 * 1e-3 * std::f64::consts::PI;
            assert_eq!(tanh(z).to_bits(), unclamped(z).to_bits(), "{z}");
        }
        for z in [19.999, 20.0, 20.001, 1e3, 1e300, f64::MAX] {
            assert_eq!(tanh(z).to_bits(), unclamped(z).to_bits(), "{z}");
            assert_eq!(tanh(-z).to_bits(), unclamped(-z).to_bits(), "{z}");
        }
    }
}
