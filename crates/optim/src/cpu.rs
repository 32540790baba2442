//! A work-around for a CPU-state problem that faer's x86 kernels leave behind.
//!
//! faer 0.24 multiplies matrices with hand-written AVX/AVX-512 micro-kernels
//! (`private-gemm-x86`) that return without `vzeroupper`. The upper halves of the vector
//! registers are then left "dirty", and every later legacy-SSE instruction on that thread —
//! which is all the scalar `f64` code of a default (`x86-64`) Rust build, and glibc's `exp`
//! wrapper — pays a state-transition penalty. Measured here (Xeon with AVX-512,
//! `cargo bench -p mrdamp-nn --bench lm`): a network forward pass ran 13× slower after the
//! first `JᵀJ` product, and one Levenberg–Marquardt iteration took 0.87 s instead of
//! 0.28 s. Calling [`clear_upper_simd_state`] after each faer product removes the penalty.

/// Clears the upper halves of the AVX registers (`vzeroupper`) on x86-64 CPUs with AVX;
/// does nothing elsewhere. Call it after a faer matrix product or factorisation, before
/// scalar floating-point work on the same thread. It changes no value, only speed.
#[inline]
pub fn clear_upper_simd_state() {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: `vzeroupper` needs AVX, which was just detected at run time; it
            // touches only the upper register halves, which no Rust value lives in across
            // this call (the compiler treats the call as clobbering them).
            #[allow(unsafe_code)]
            unsafe {
                vzeroupper()
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
#[allow(unsafe_code)]
fn vzeroupper() {
    std::arch::x86_64::_mm256_zeroupper();
}

#[cfg(test)]
mod tests {
    #[test]
    fn is_callable_any_number_of_times() {
        let x = std::hint::black_box(1.5f64);
        for _ in 0..3 {
            super::clear_upper_simd_state();
        }
        assert_eq!(x * 2.0, 3.0);
    }
}
