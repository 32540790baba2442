#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]
//! How far `libm` (the maths of a build without `std`) is from std's `f64` methods (the
//! default `std` feature, the desktop's numbers) on the arguments the controllers use.

/// Distance in units of the last place between two finite doubles of the same sign.
fn ulps(a: f64, b: f64) -> u64 {
    (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
}

#[test]
fn sqrt_and_fabs_agree_bit_for_bit() {
    for i in 0..200_000 {
        let x = (i as f64 * 0.37).exp2().fract() * 1e6 + i as f64;
        assert_eq!(libm::sqrt(x).to_bits(), x.sqrt().to_bits(), "{x}");
        assert_eq!(libm::fabs(-x).to_bits(), x.abs().to_bits(), "{x}");
    }
}

#[test]
fn exp_agrees_within_one_ulp_on_the_tanh_range() {
    // The networks' tanh calls exp(2z) with 2z clamped to [−40, 40].
    let n = 400_001;
    let mut differ = 0;
    let mut tanh_worst: f64 = 0.0;
    for i in 0..n {
        let x = -40.0 + 80.0 * i as f64 / (n - 1) as f64;
        let d = ulps(libm::exp(x), x.exp());
        assert!(d <= 1, "exp({x}): {d} ulps");
        differ += usize::from(d > 0);
        let z = x / 2.0;
        let via_libm = 1.0 - 2.0 / (libm::exp(2.0 * z) + 1.0);
        tanh_worst = tanh_worst.max((via_libm - mrdamp_embedded_control::maths::tanh(z)).abs());
    }
    println!("libm::exp differs from std's exp by 1 ulp at {differ} of {n} points in [-40, 40]");
    println!("largest |tanh_libm - tanh_std| = {tanh_worst:e}");
    assert!(tanh_worst <= 4.0 * f64::EPSILON, "{tanh_worst}");
}
