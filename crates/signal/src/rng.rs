//! Seeded, named, reproducible random streams.
//!
//! Every random number in mrdamp comes from [`stream`]: one experiment seed (`u64`) and a
//! stream name (`"random-road"`, `"load-cell-noise"`, …) give a ChaCha8 generator whose
//! output depends on nothing else (not the platform, the thread, or the order in which other
//! streams were drawn).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// FNV-1a offset basis (64-bit).
const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
/// FNV-1a prime (64-bit).
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

/// 64-bit FNV-1a hash of the UTF-8 bytes of `name` ([`Fnv1a64`]). Platform-independent and
/// fixed: it is part of the reproducibility contract of [`stream`].
pub fn fnv1a_64(name: &str) -> u64 {
    Fnv1a64::new().update(name.as_bytes()).value()
}

/// The 64-bit FNV-1a hash, fed bytes in pieces (a file read in chunks): start from
/// `0xcbf29ce484222325`, and for each byte `h = (h ^ byte) · 0x100000001b3 (mod 2⁶⁴)`. The
/// same bytes give the same value however they are split. Fast change detection and stream
/// ids, not a cryptographic hash.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fnv1a64(u64);

impl Fnv1a64 {
    /// The hash of no bytes (the offset basis).
    pub const fn new() -> Self {
        Self(FNV_OFFSET)
    }

    /// The hash of the bytes so far followed by `bytes`.
    #[must_use]
    pub fn update(self, bytes: &[u8]) -> Self {
        Self(bytes.iter().fold(self.0, |h, &b| (h ^ u64::from(b)).wrapping_mul(FNV_PRIME)))
    }

    /// The hash of the bytes fed so far.
    pub const fn value(self) -> u64 {
        self.0
    }
}

impl Default for Fnv1a64 {
    fn default() -> Self {
        Self::new()
    }
}

/// The random stream `name` of the experiment seed `seed`.
///
/// The generator is `ChaCha8Rng::seed_from_u64(seed)` (key expanded from the seed by
/// rand_core's PCG32 routine, which rand_core treats as a value-stable contract) with its
/// 64-bit stream id (nonce) set to [`fnv1a_64`]`(name)`. Streams of one seed with different
/// names are therefore independent ChaCha streams under the same key, and the same
/// `(seed, name)` always gives the same numbers.
pub fn stream(seed: u64, name: &str) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(fnv1a_64(name));
    rng
}

/// One standard normal sample (mean 0, variance 1, dimensionless) from `rng`, by rand_distr's
/// `StandardNormal` (ziggurat; with default features off it uses `libm`, so the values are
/// the same on every platform).
pub fn standard_normal<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    StandardNormal.sample(rng)
}

/// One sample uniform on `[0, 1)` (dimensionless) from `rng`: the top 53 bits of one
/// `u64` draw times 2⁻⁵³, the same on every platform.
pub fn uniform<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_reference_values() {
        // Published FNV-1a 64 test vectors (Fowler–Noll–Vo reference): "" and "a", "foobar".
        assert_eq!(fnv1a_64(""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a_64("a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a_64("foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn fnv1a_in_pieces_is_the_hash_of_the_whole() {
        let pieces = Fnv1a64::new().update(b"foo").update(b"").update(b"bar");
        assert_eq!(pieces.value(), fnv1a_64("foobar"));
        assert_eq!(Fnv1a64::default().value(), fnv1a_64(""));
    }

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let draw = |seed, name| {
            let mut r = stream(seed, name);
            (0..8).map(|_| r.next_u64()).collect::<Vec<_>>()
        };
        assert_eq!(draw(1, "road"), draw(1, "road"));
        assert_ne!(draw(1, "road"), draw(2, "road"));
        assert_ne!(draw(1, "road"), draw(1, "noise"));
        assert_eq!(stream(1, "road").get_stream(), fnv1a_64("road"));
    }

    #[test]
    fn uniform_moments_and_range() {
        // N = 100 000: the standard error of the mean of U(0,1) is sqrt(1/12/N) ≈ 0.0009, of
        // the variance ≈ 0.0003; tolerances ≈ 5 standard errors.
        let mut r = stream(3, "uniform-test");
        let xs: Vec<f64> = (0..100_000).map(|_| uniform(&mut r)).collect();
        assert!(xs.iter().all(|x| (0.0..1.0).contains(x)));
        let m = xs.iter().sum::<f64>() / xs.len() as f64;
        let v = xs.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / xs.len() as f64;
        assert!((m - 0.5).abs() < 0.0045, "mean {m}");
        assert!((v - 1.0 / 12.0).abs() < 0.0015, "variance {v}");
    }

    #[test]
    fn standard_normal_moments() {
        // N = 200 000 samples: the standard error of the mean is 1/sqrt(N) ≈ 0.0022 and of
        // the variance sqrt(2/N) ≈ 0.0032; the tolerances 0.012 / 0.016 are ≈ 5 standard
        // errors, so a wrong scale (e.g. variance 2) or offset fails for certain.
        let mut r = stream(42, "normal-test");
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| standard_normal(&mut r)).collect();
        let m = xs.iter().sum::<f64>() / n as f64;
        let v = xs.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / n as f64;
        assert!(m.abs() < 0.012, "mean {m}");
        assert!((v - 1.0).abs() < 0.016, "variance {v}");
    }
}
