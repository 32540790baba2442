//! Band-limited Gaussian noise (the displacement signals of thesis Tables 5.1–5.2 and the
//! HILS road of section 6.5.2).

use crate::rng::standard_normal;
use crate::spectrum::{forward, inverse};
use mrdamp_core::{Error, Result, ensure_non_negative, ensure_positive};
use rand::Rng;

/// `n` samples at interval `dt` (s) of Gaussian noise band-limited to `[f_lo, f_hi]` (Hz),
/// scaled so that `max |x| = peak` (signal unit, e.g. m).
///
/// Recipe: `n` white standard normal samples from `rng`; real FFT; every bin whose frequency
/// `k/(n·dt)` lies outside `[f_lo, f_hi]` is set to zero; inverse FFT; the mean is removed
/// (the DC bin is zeroed); the result is scaled to the peak. Deterministic for a given `rng`
/// state (use [`crate::stream`]). The record is periodic with period `n·dt` (it is one period
/// of a sum of bin-centred sinusoids), so it has no energy at all outside the band beyond
/// round-off.
///
/// # Errors
/// [`Error::InvalidParameter`] when `n < 2`, `dt` is not finite and > 0, `f_lo < 0`,
/// `f_hi < f_lo`, `peak` is not finite and > 0, or the band holds no non-zero bin (it needs
/// some `k ≥ 1` with `f_lo ≤ k/(n·dt) ≤ f_hi`, `k ≤ n/2`).
pub fn band_limited_noise<R: Rng + ?Sized>(
    n: usize,
    dt: f64,
    f_lo: f64,
    f_hi: f64,
    peak: f64,
    rng: &mut R,
) -> Result<Vec<f64>> {
    if n < 2 {
        return Err(Error::invalid("n", n, "must be >= 2 (samples)"));
    }
    ensure_positive("dt", dt, "s")?;
    ensure_non_negative("f_lo", f_lo, "Hz")?;
    if !(f_hi.is_finite() && f_hi >= f_lo) {
        return Err(Error::invalid("f_hi", f_hi, format!("must be finite and >= f_lo = {f_lo} (Hz)")));
    }
    ensure_positive("peak", peak, "signal unit")?;
    let df = 1.0 / (n as f64 * dt);
    let in_band = |k: usize| {
        let f = k as f64 * df;
        f >= f_lo && f <= f_hi
    };
    if !(1..=n / 2).any(in_band) {
        return Err(Error::invalid(
            "f_hi",
            f_hi,
            format!("band [{f_lo}, {f_hi}] Hz holds no bin k/(n dt), k >= 1; bin spacing is {df} Hz"),
        ));
    }
    let white: Vec<f64> = (0..n).map(|_| standard_normal(rng)).collect();
    let mut spec = forward(&white)?;
    for (k, c) in spec.iter_mut().enumerate() {
        if k == 0 || !in_band(k) {
            *c = realfft::num_complex::Complex::new(0.0, 0.0);
        }
    }
    let mut x = inverse(spec, n)?;
    // The DC bin is zero, so the mean is zero up to round-off; remove that too.
    let m = x.iter().sum::<f64>() / n as f64;
    x.iter_mut().for_each(|v| *v -= m);
    let max = crate::max_abs(&x);
    if !(max.is_finite() && max > 0.0) {
        // Only reachable if every in-band bin of the white noise was exactly zero.
        return Err(Error::data("band_limited_noise", format!("filtered noise has max |x| = {max}")));
    }
    let scale = peak / max;
    x.iter_mut().for_each(|v| *v *= scale);
    Ok(x)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::{fft_magnitude, max_abs, mean, stream};
    use proptest::prelude::*;

    #[test]
    fn no_energy_outside_band_and_exact_peak() {
        let (n, dt, f_lo, f_hi) = (8192, 1e-3, 0.5, 3.0);
        let x = band_limited_noise(n, dt, f_lo, f_hi, 0.02, &mut stream(3, "bln-test")).unwrap();
        assert!((max_abs(&x) - 0.02).abs() < 1e-15);
        assert!(mean(&x).abs() < 1e-15);
        let (f, mag) = fft_magnitude(&x, dt).unwrap();
        let energy = |keep: &dyn Fn(f64) -> bool| -> f64 {
            f.iter().zip(&mag).filter(|(fi, _)| keep(**fi)).map(|(_, m)| m * m).sum()
        };
        let inside = energy(&|fi| fi >= f_lo && fi <= f_hi);
        let outside = energy(&|fi| fi < f_lo || fi > f_hi);
        assert!(inside > 0.0);
        // Outside the band only FFT round-off remains: |X_k| ~ 1e-16 relative per bin, so the
        // energy ratio is ~1e-30; 1e-24 still fails for any real leakage (e.g. a window or a
        // filter with a transition band, whose leakage is ≥ 1e-6).
        assert!(outside / inside < 1e-24, "outside/inside = {}", outside / inside);
    }

    #[test]
    fn deterministic_for_a_seed() {
        let a = band_limited_noise(1000, 1e-2, 0.0, 3.0, 1.0, &mut stream(5, "s")).unwrap();
        let b = band_limited_noise(1000, 1e-2, 0.0, 3.0, 1.0, &mut stream(5, "s")).unwrap();
        let c = band_limited_noise(1000, 1e-2, 0.0, 3.0, 1.0, &mut stream(6, "s")).unwrap();
        assert_eq!(a, b);
        assert_ne!(a, c);
    }

    #[test]
    fn rejects_bad_parameters() {
        let mut r = stream(0, "t");
        assert!(band_limited_noise(1, 1e-3, 0.0, 3.0, 1.0, &mut r).is_err());
        assert!(band_limited_noise(100, 0.0, 0.0, 3.0, 1.0, &mut r).is_err());
        assert!(band_limited_noise(100, 1e-3, 2.0, 1.0, 1.0, &mut r).is_err());
        assert!(band_limited_noise(100, 1e-3, 0.0, 3.0, -1.0, &mut r).is_err());
        // 100 samples at 1 ms: bin spacing 10 Hz, so [0, 3] Hz holds only DC.
        let e = band_limited_noise(100, 1e-3, 0.0, 3.0, 1.0, &mut r).unwrap_err();
        assert!(e.to_string().contains("f_hi"), "{e}");
    }

    proptest! {
        #[test]
        fn peak_is_exact_and_output_finite(seed in any::<u64>(), n in 64usize..2048, peak in 1e-3f64..10.0) {
            // dt = 10 ms, band [0, 5] Hz: the bin spacing 100/n Hz ≤ 1.6 Hz always fits a bin.
            let x = band_limited_noise(n, 1e-2, 0.0, 5.0, peak, &mut stream(seed, "p")).unwrap();
            prop_assert_eq!(x.len(), n);
            prop_assert!(x.iter().all(|v| v.is_finite()));
            // Scaling by peak / max is exact to a few ulps.
            prop_assert!((max_abs(&x) - peak).abs() <= 4.0 * f64::EPSILON * peak);
        }
    }
}
