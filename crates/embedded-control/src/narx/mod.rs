//! NARX network inference (thesis eqs 5.3–5.7): the kernels every NARX evaluation in mrdamp
//! runs — the training crate `mrdamp-nn` calls them on its heap-sized networks — and the
//! fixed-size inverse network of the ECU ([`NarxWeights`], [`InverseNarx`]), whose weights
//! are arrays sized by const generics so that they can sit in flash as a `static`.
//!
//! The regressor of a network with `n` exogenous taps and `m` output taps is, normalised,
//! `[e0_k … e0_{k−n+1}, x_k … x_{k−n+1}, y_k … y_{k−m+1}]` (eqs 5.4, 5.6, 5.7).

mod inverse;
mod weights;

pub use inverse::{InverseNarx, ThesisInverseNarx};
pub use weights::{NarxLayers, NarxWeights, ThesisNarxWeights};

use crate::maths::tanh;

/// Where the fed-back output taps come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(rename_all = "kebab-case"))]
pub enum Feedback {
    /// FNN (series-parallel, eqs 5.1a/5.2a): the taps hold the *true* (measured) output.
    SeriesParallel,
    /// RNN (parallel, eqs 5.1b/5.2b): the taps hold the network's own past outputs.
    Parallel,
}

/// `Σ aᵢbᵢ` over the shorter of the two slices, in four interleaved partial sums (element
/// `i` into sum `i mod 4`, then `(s₀ + s₁) + (s₂ + s₃)`, then the tail), which lets the
/// compiler pipeline the multiply-adds. The order of the additions is part of the contract:
/// every network in mrdamp sums in this order, so the desktop and the ECU agree bit for bit.
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let n4 = n / 4 * 4;
    for (ca, cb) in a[..n4].chunks_exact(4).zip(b[..n4].chunks_exact(4)) {
        for k in 0..4 {
            acc[k] += ca[k] * cb[k];
        }
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (x, y) in a[n4..].iter().zip(&b[n4..]) {
        s += x * y;
    }
    s
}

/// One fully connected layer (eq 5.3): `output[i] = act(biases[i] + weights_i · input)` with
/// `weights` row-major (`output.len()` rows of `input.len()`), `act = tanh` for a hidden
/// layer and the identity for the linear output layer. Rows beyond the shortest of
/// `weights`, `biases` and `output` are not written.
#[inline]
pub fn dense_layer(weights: &[f64], biases: &[f64], input: &[f64], output: &mut [f64], hidden: bool) {
    let Some(width) = core::num::NonZeroUsize::new(input.len()) else {
        return;
    };
    for ((out, row), bias) in output.iter_mut().zip(weights.chunks_exact(width.get())).zip(biases) {
        let z = bias + dot(row, input);
        *out = if hidden { tanh(z) } else { z };
    }
}

/// `(s − mean)/std`: a signal in its unit to the network's normalised units (z-score of the
/// training set).
#[inline]
pub fn to_normalised(s: f64, mean: f64, std: f64) -> f64 {
    (s - mean) / std
}

/// `s'·std + mean`: back from normalised units.
#[inline]
pub fn from_normalised(s: f64, mean: f64, std: f64) -> f64 {
    s * std + mean
}

/// Shifts `taps` one place towards the old end and puts `v` at the front (newest).
#[inline]
pub fn shift_in(taps: &mut [f64], v: f64) {
    if taps.is_empty() {
        return;
    }
    taps.copy_within(..taps.len() - 1, 1);
    taps[0] = v;
}

/// The sample `(e0, x)` (normalised) into the exogenous taps of `regressor`, `exogenous_taps`
/// per input.
#[inline]
pub fn push_exogenous(regressor: &mut [f64], exogenous_taps: usize, e0: f64, x: f64) {
    let (first, rest) = regressor.split_at_mut(exogenous_taps.min(regressor.len()));
    shift_in(first, e0);
    let n = exogenous_taps.min(rest.len());
    shift_in(&mut rest[..n], x);
}

/// The output `y` (normalised) into the output taps of `regressor`.
#[inline]
pub fn push_output(regressor: &mut [f64], exogenous_taps: usize, y: f64) {
    let start = (2 * exogenous_taps).min(regressor.len());
    shift_in(&mut regressor[start..], y);
}

/// Replaces the newest output tap by `y` (normalised): the series-parallel feed of an FNN.
#[inline]
pub fn set_newest_output(regressor: &mut [f64], exogenous_taps: usize, y: f64) {
    if let Some(slot) = regressor.get_mut(2 * exogenous_taps) {
        *slot = y;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_sums_in_four_lanes_then_the_tail() {
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let b = [1.0, 1.0, 1.0, 1.0, 2.0, 0.5];
        assert_eq!(dot(&a, &b), 23.0);
        assert_eq!(dot(&a[..2], &b), 3.0);
        // The lane order: 1e16 + 1 − 1e16 in one lane is 0, in separate lanes 1.
        assert_eq!(dot(&[1e16, 1.0, -1e16, 0.0], &[1.0; 4]), 0.0);
        assert_eq!(dot(&[1e16, 0.0, 0.0, 0.0, 1.0], &[1.0; 5]), 1e16 + 1.0);
    }

    #[test]
    fn taps_shift_and_layers_evaluate() {
        let mut p = [0.0; 7];
        push_exogenous(&mut p, 2, 1.0, 2.0);
        push_exogenous(&mut p, 2, 3.0, 4.0);
        push_output(&mut p, 2, 5.0);
        assert_eq!(p, [3.0, 1.0, 4.0, 2.0, 5.0, 0.0, 0.0]);
        set_newest_output(&mut p, 2, 6.0);
        assert_eq!(p[4], 6.0);
        set_newest_output(&mut p, 9, 6.0);
        let mut out = [0.0; 2];
        dense_layer(&[1.0, 0.0, 0.0, 1.0], &[0.5, -0.5], &[1.0, 2.0], &mut out, false);
        assert_eq!(out, [1.5, 1.5]);
        dense_layer(&[1.0, 0.0, 0.0, 1.0], &[0.0, 0.0], &[0.0, 100.0], &mut out, true);
        assert_eq!(out, [0.0, 1.0]);
        assert_eq!(from_normalised(to_normalised(3.0, 1.0, 4.0), 1.0, 4.0), 3.0);
    }
}
