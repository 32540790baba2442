//! Fixed-size continuous state vectors.

use std::fmt::Debug;

/// A fixed-size vector of continuous states, integrated by the simulation engine.
///
/// Implemented for `[f64; N]` and for pairs `(A, B)` of state vectors, so that a plant, its
/// damper and a controller's reference model compose into one state without allocation.
pub trait StateVector: Copy + Debug + Send + Sync + 'static {
    /// Number of scalar states.
    const LEN: usize;
    /// The zero vector.
    fn zeros() -> Self;
    /// `self + a·x`, element by element.
    fn add_scaled(&self, a: f64, x: &Self) -> Self;
    /// The `i`-th scalar state (`i < LEN`); `NaN` when out of range.
    fn get(&self, i: usize) -> f64;
    /// `self` with every subnormal component (|x| < 2.2·10⁻³⁰⁸, not zero) replaced by a zero of
    /// the same sign. A state decaying towards rest reaches subnormal numbers, on which each
    /// floating-point operation is about a hundred times slower; flushing them keeps the
    /// cost of a step independent of how long the run has lasted. Normal numbers are untouched.
    fn flush_subnormal(&self) -> Self;
}

/// `x`, or a zero of its sign when `x` is subnormal.
#[inline(always)]
pub fn flush_subnormal(x: f64) -> f64 {
    if x.is_subnormal() { 0.0_f64.copysign(x) } else { x }
}

impl<const N: usize> StateVector for [f64; N] {
    const LEN: usize = N;
    #[inline]
    fn zeros() -> Self {
        [0.0; N]
    }
    #[inline]
    fn add_scaled(&self, a: f64, x: &Self) -> Self {
        let mut out = *self;
        for (o, xi) in out.iter_mut().zip(x.iter()) {
            *o += a * xi;
        }
        out
    }
    #[inline]
    fn get(&self, i: usize) -> f64 {
        self.as_slice().get(i).copied().unwrap_or(f64::NAN)
    }
    #[inline]
    fn flush_subnormal(&self) -> Self {
        self.map(flush_subnormal)
    }
}

impl<A: StateVector, B: StateVector> StateVector for (A, B) {
    const LEN: usize = A::LEN + B::LEN;
    #[inline]
    fn zeros() -> Self {
        (A::zeros(), B::zeros())
    }
    #[inline]
    fn add_scaled(&self, a: f64, x: &Self) -> Self {
        (self.0.add_scaled(a, &x.0), self.1.add_scaled(a, &x.1))
    }
    #[inline]
    fn get(&self, i: usize) -> f64 {
        if i < A::LEN { self.0.get(i) } else { self.1.get(i - A::LEN) }
    }
    #[inline]
    fn flush_subnormal(&self) -> Self {
        (self.0.flush_subnormal(), self.1.flush_subnormal())
    }
}

/// An array of state vectors — one per corner of a vehicle (its dampers, its controllers'
/// reference models) — is a state vector, laid out corner after corner.
impl<S: StateVector, const N: usize> StateVector for [S; N] {
    const LEN: usize = N * S::LEN;
    #[inline]
    fn zeros() -> Self {
        [S::zeros(); N]
    }
    #[inline]
    fn add_scaled(&self, a: f64, x: &Self) -> Self {
        let mut out = *self;
        for (o, xi) in out.iter_mut().zip(x.iter()) {
            *o = o.add_scaled(a, xi);
        }
        out
    }
    #[inline]
    fn get(&self, i: usize) -> f64 {
        if S::LEN == 0 {
            return f64::NAN;
        }
        self.as_slice().get(i / S::LEN).map_or(f64::NAN, |s| s.get(i % S::LEN))
    }
    #[inline]
    fn flush_subnormal(&self) -> Self {
        self.map(|s| s.flush_subnormal())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pair_indexing_and_axpy() {
        let a: ([f64; 2], [f64; 1]) = ([1.0, 2.0], [3.0]);
        let b = a.add_scaled(2.0, &a);
        assert_eq!(<([f64; 2], [f64; 1]) as StateVector>::LEN, 3);
        assert_eq!((b.get(0), b.get(1), b.get(2)), (3.0, 6.0, 9.0));
        assert!(b.get(3).is_nan());
    }

    #[test]
    fn subnormal_components_are_flushed_and_normal_ones_kept() {
        let tiny = f64::MIN_POSITIVE / 4.0;
        assert!(tiny.is_subnormal());
        let a: ([f64; 2], [f64; 2]) = ([tiny, -tiny], [f64::MIN_POSITIVE, -1.5]);
        let f = a.flush_subnormal();
        assert_eq!(f.0, [0.0, 0.0]);
        assert!(f.0[1].is_sign_negative());
        assert_eq!(f.1, [f64::MIN_POSITIVE, -1.5]);
    }

    #[test]
    fn arrays_of_states_are_laid_out_corner_after_corner() {
        let a: [[f64; 2]; 3] = [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]];
        let b = a.add_scaled(-1.0, &a);
        assert_eq!(<[[f64; 2]; 3] as StateVector>::LEN, 6);
        assert_eq!((a.get(0), a.get(3), a.get(5)), (1.0, 4.0, 6.0));
        assert!(a.get(6).is_nan() && b.get(4) == 0.0);
        let empty: [[f64; 0]; 4] = StateVector::zeros();
        assert_eq!(<[[f64; 0]; 4] as StateVector>::LEN, 0);
        assert!(empty.get(0).is_nan());
    }
}
