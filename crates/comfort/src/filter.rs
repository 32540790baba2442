//! The weightings as digital filters: each s-domain factor of Annex A by the bilinear
//! transform, prewarped at its own frequency, in a cascade of biquads.
//!
//! **Why the bilinear transform.** It maps the stable analogue filter to a stable digital one
//! of the same order, with no aliasing, and with prewarping each factor's characteristic
//! frequency (`f₁`, `f₂`, `f₄`, `f₆`) lands exactly where it should. Its only error is the
//! frequency warping `f_a = tan(π f T)/(π T)` away from those frequencies, which grows as
//! `(π f T)²/3`: at the sampling interval mrdamp uses (`T` = 1 ms) that is 2 % at 80 Hz and
//! below 0.04 % under 10 Hz. On `|W|` it acts through the factors still sloping at high
//! frequency (the 12.5 Hz or 2 Hz transition, read at a 2 % higher frequency at 80 Hz, and the
//! 100 Hz band limit): measured by the tests, ≤ 1.4 % (0.12 dB) up to 80 Hz and ≤ 0.3 % up to
//! 31.5 Hz for Wk and Wd against the analogue function, 0.02 % for Wf; a quarter of that at
//! 0.5 ms. An exact (matrix-exponential) discretisation would need an assumption about the
//! input between samples, whose own response (linear interpolation: −2 % at 80 Hz) is no
//! smaller.

use std::f64::consts::PI;

use mrdamp_core::{Error, Result};

use crate::Weighting;
use crate::weighting::Section;

/// The largest `f·T` of a section frequency `f` (Hz) allowed at the sample interval `T`
/// (s): a quarter of the sampling rate, so that the weighting's upper band limit lies well
/// below the Nyquist frequency.
const MAX_F_DT: f64 = 0.25;

/// A digital biquad `(b₀ + b₁z⁻¹ + b₂z⁻²) / (1 + a₁z⁻¹ + a₂z⁻²)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// The bilinear transform of `section` at the sample interval `dt` (s), prewarped.
    fn bilinear(section: &Section, dt: f64) -> Self {
        let k = section.warp / (0.5 * section.warp * dt).tan();
        let map = |c: [f64; 3]| {
            let (c2, c1, c0) = (c[0] * k * k, c[1] * k, c[2]);
            [c2 + c1 + c0, 2.0 * (c0 - c2), c2 - c1 + c0]
        };
        let (b, a) = (map(section.num), map(section.den));
        Self { b: [b[0] / a[0], b[1] / a[0], b[2] / a[0]], a: [a[1] / a[0], a[2] / a[0]] }
    }

    /// `|H(e^{jθ})|` at `θ = ωT` (rad).
    fn magnitude(&self, theta: f64) -> f64 {
        let at = |c0: f64, c1: f64, c2: f64| {
            let re = c0 + c1 * theta.cos() + c2 * (2.0 * theta).cos();
            let im = -(c1 * theta.sin() + c2 * (2.0 * theta).sin());
            re.hypot(im)
        };
        at(self.b[0], self.b[1], self.b[2]) / at(1.0, self.a[0], self.a[1])
    }
}

/// A weighting as a digital filter at a fixed sample interval, started from rest.
#[derive(Clone, Debug, PartialEq)]
pub struct WeightingFilter {
    weighting: Weighting,
    dt: f64,
    stages: Vec<Biquad>,
}

impl WeightingFilter {
    /// The filter of `weighting` at the sample interval `dt` (s).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] (field `dt`) unless `dt` is finite, > 0 and at most
    /// `0.25 / f_max` (s), `f_max` the weighting's highest section frequency (100 Hz for Wk
    /// and Wd, so `dt ≤ 2.5 ms`; 0.63 Hz for Wf).
    pub fn new(weighting: Weighting, dt: f64) -> Result<Self> {
        let params = weighting.params();
        let limit = MAX_F_DT / params.highest_frequency();
        if !(dt.is_finite() && dt > 0.0 && dt <= limit) {
            return Err(Error::invalid(
                "dt",
                dt,
                format!(
                    "must be within (0, {limit}] s for {weighting} (a sampling rate of at least {} Hz)",
                    1.0 / limit
                ),
            ));
        }
        let stages = params.sections().iter().map(|s| Biquad::bilinear(s, dt)).collect();
        Ok(Self { weighting, dt, stages })
    }

    /// The weighting.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// The sample interval (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// `|H(e^{j2πf·dt})|` (dimensionless) of the digital filter at `f` (Hz).
    pub fn magnitude(&self, f: f64) -> f64 {
        let theta = 2.0 * PI * f * self.dt;
        self.stages.iter().map(|s| s.magnitude(theta)).product()
    }

    /// The weighted signal (the input's unit, e.g. m/s²): `signal` sampled at `dt` through
    /// the cascade (transposed direct form II), every state zero before the first sample;
    /// sample by sample through [`WeightingFilter::start`], so that both give the same bytes.
    pub fn apply(&self, signal: &[f64]) -> Vec<f64> {
        let mut running = self.start();
        signal.iter().map(|&x| running.push(x)).collect()
    }

    /// The filter at rest, to be fed one sample at a time ([`RunningFilter::push`]): the
    /// weighting of a signal as it is produced, in constant memory.
    pub fn start(&self) -> RunningFilter {
        RunningFilter { stages: self.stages.iter().map(|&b| (b, [0.0; 2])).collect() }
    }
}

/// A [`WeightingFilter`] run online: each biquad with its two states (transposed direct
/// form II).
#[derive(Clone, Debug, PartialEq)]
pub struct RunningFilter {
    stages: Vec<(Biquad, [f64; 2])>,
}

impl RunningFilter {
    /// The weighted value (the input's unit) of the next input sample `x`.
    #[inline]
    pub fn push(&mut self, x: f64) -> f64 {
        let mut v = x;
        for (stage, s) in &mut self.stages {
            let out = stage.b[0] * v + s[0];
            s[0] = stage.b[1] * v - stage.a[0] * out + s[1];
            s[1] = stage.b[2] * v - stage.a[1] * out;
            v = out;
        }
        v
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn online_filter_gives_the_cascade_bit_for_bit() {
        // The cascade as it stood before the online form: each stage over the whole signal in
        // turn. Sample by sample through every stage is the same arithmetic in another order
        // of the loops, so the bits must agree.
        let x: Vec<f64> =
            (0..5000).map(|k| (0.013 * k as f64).sin() + 0.3 * (0.41 * k as f64).cos()).collect();
        for weighting in Weighting::ALL {
            let dt = if weighting == Weighting::Wf { 0.05 } else { 1e-3 };
            let f = WeightingFilter::new(weighting, dt).unwrap();
            let mut reference = x.clone();
            for stage in &f.stages {
                let (mut s1, mut s2) = (0.0, 0.0);
                for v in &mut reference {
                    let input = *v;
                    let out = stage.b[0] * input + s1;
                    s1 = stage.b[1] * input - stage.a[0] * out + s2;
                    s2 = stage.b[2] * input - stage.a[1] * out;
                    *v = out;
                }
            }
            let online = f.apply(&x);
            assert!(online.iter().zip(&reference).all(|(a, b)| a.to_bits() == b.to_bits()), "{weighting}");
        }
    }
}
