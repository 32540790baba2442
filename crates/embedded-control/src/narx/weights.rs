//! The fixed-size weights of a NARX network with two tanh hidden layers, as the ECU keeps
//! them: arrays sized by const generics, validated once, usable as a `static` in flash.

use super::{Feedback, dense_layer};
use crate::{Expected, ParameterError};

/// The layers of a perceptron with `IN` inputs, two tanh hidden layers of `H1` and `H2`
/// neurons and one linear output (thesis eq 5.3), in normalised units: plain data, checked
/// by [`NarxWeights::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NarxLayers<const IN: usize, const H1: usize, const H2: usize> {
    /// First hidden layer's weights, one row of `IN` per neuron (dimensionless).
    pub hidden_1: [[f64; IN]; H1],
    /// First hidden layer's biases.
    pub bias_1: [f64; H1],
    /// Second hidden layer's weights, one row of `H1` per neuron.
    pub hidden_2: [[f64; H1]; H2],
    /// Second hidden layer's biases.
    pub bias_2: [f64; H2],
    /// The output neuron's weights.
    pub output: [f64; H2],
    /// The output neuron's bias.
    pub output_bias: f64,
}

impl<const IN: usize, const H1: usize, const H2: usize> NarxLayers<IN, H1, H2> {
    /// Number of weights and biases: `H1(IN + 1) + H2(H1 + 1) + H2 + 1` (595 for the thesis's
    /// 12-18-18-1 network).
    pub const WEIGHT_COUNT: usize = H1 * (IN + 1) + H2 * (H1 + 1) + H2 + 1;

    /// All zeros.
    pub const fn zeros() -> Self {
        Self {
            hidden_1: [[0.0; IN]; H1],
            bias_1: [0.0; H1],
            hidden_2: [[0.0; H1]; H2],
            bias_2: [0.0; H2],
            output: [0.0; H2],
            output_bias: 0.0,
        }
    }

    /// The layers from one flat slice in `mrdamp-nn`'s layout (`Mlp::weights`): per layer its
    /// row-major weight matrix, then its biases.
    ///
    /// # Errors
    /// [`ParameterError`] naming `weights.len` when the slice does not hold exactly
    /// [`NarxLayers::WEIGHT_COUNT`] values.
    pub fn from_slice(weights: &[f64]) -> Result<Self, ParameterError> {
        if weights.len() != Self::WEIGHT_COUNT {
            let expected =
                Expected::Count { count: Self::WEIGHT_COUNT, what: "weights and biases of the layers" };
            return Err(ParameterError::new("weights.len", weights.len() as f64, expected));
        }
        let mut layers = Self::zeros();
        let mut values = weights.iter().copied();
        let mut fill = |slots: &mut [f64]| slots.iter_mut().zip(values.by_ref()).for_each(|(s, v)| *s = v);
        fill(layers.hidden_1.as_flattened_mut());
        fill(&mut layers.bias_1);
        fill(layers.hidden_2.as_flattened_mut());
        fill(&mut layers.bias_2);
        fill(&mut layers.output);
        fill(core::slice::from_mut(&mut layers.output_bias));
        Ok(layers)
    }
}

/// A validated NARX network of fixed size: its [`NarxLayers`], the z-score normalisation of
/// its three channels (exogenous input 0, displacement, output), its tap layout and its
/// feedback form. `IN = 2·exogenous_taps + output_taps`.
///
/// For the thesis's inverse RNN ([`ThesisNarxWeights`]) it is 595 weights and 6
/// normalisation constants: 4 824 bytes, all of it read-only (flash on an ECU).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NarxWeights<const IN: usize, const H1: usize, const H2: usize> {
    layers: NarxLayers<IN, H1, H2>,
    mean: [f64; 3],
    std: [f64; 3],
    exogenous_taps: usize,
    feedback: Feedback,
}

/// The thesis's network size: 3 + 3 exogenous and 6 output taps (12 inputs), 2 × 18 tanh
/// neurons (§5.5, eq 5.7).
pub type ThesisNarxWeights = NarxWeights<12, 18, 18>;

/// `Err` on the first non-finite value of `values`, naming `field`.
const fn check_finite(field: &'static str, values: &[f64]) -> Result<(), ParameterError> {
    let mut i = 0;
    while i < values.len() {
        if !values[i].is_finite() {
            return Err(ParameterError::new(field, values[i], Expected::Finite));
        }
        i += 1;
    }
    Ok(())
}

impl<const IN: usize, const H1: usize, const H2: usize> NarxWeights<IN, H1, H2> {
    /// A validated network, in a `const` context too (a `static` of an ECU's firmware):
    /// `mean` and `std` are the normalisation of the channels in their units (N or V for
    /// the exogenous input 0, m for the displacement, V or N for the output), `exogenous_taps`
    /// the taps per exogenous input (the remaining `IN − 2·exogenous_taps` are output taps).
    ///
    /// # Errors
    /// [`ParameterError`] naming the field: a non-finite weight or mean, a standard deviation
    /// not finite and > 0, or `exogenous_taps` not within `[1, (IN − 1)/2]`.
    pub const fn new(
        layers: NarxLayers<IN, H1, H2>,
        mean: [f64; 3],
        std: [f64; 3],
        exogenous_taps: usize,
        feedback: Feedback,
    ) -> Result<Self, ParameterError> {
        if exogenous_taps == 0 || 2 * exogenous_taps >= IN {
            let hi = if IN > 2 { ((IN - 1) / 2) as f64 } else { 0.0 };
            return Err(ParameterError::new(
                "exogenous_taps",
                exogenous_taps as f64,
                Expected::Within { lo: 1.0, hi, unit: None },
            ));
        }
        if let Err(e) = check_finite("weights", layers.hidden_1.as_flattened()) {
            return Err(e);
        }
        if let Err(e) = check_finite("weights", &layers.bias_1) {
            return Err(e);
        }
        if let Err(e) = check_finite("weights", layers.hidden_2.as_flattened()) {
            return Err(e);
        }
        if let Err(e) = check_finite("weights", &layers.bias_2) {
            return Err(e);
        }
        if let Err(e) = check_finite("weights", &layers.output) {
            return Err(e);
        }
        if let Err(e) = check_finite("weights", &[layers.output_bias]) {
            return Err(e);
        }
        if let Err(e) = check_finite("normalisation.mean", &mean) {
            return Err(e);
        }
        let mut c = 0;
        while c < 3 {
            if !(std[c].is_finite() && std[c] > 0.0) {
                let expected = Expected::Positive { unit: "channel unit" };
                return Err(ParameterError::new("normalisation.std", std[c], expected));
            }
            c += 1;
        }
        Ok(Self { layers, mean, std, exogenous_taps, feedback })
    }

    /// A validated network from one flat weight slice in `mrdamp-nn`'s layout
    /// ([`NarxLayers::from_slice`]) and the rest as [`NarxWeights::new`].
    ///
    /// # Errors
    /// As [`NarxLayers::from_slice`] and [`NarxWeights::new`].
    pub fn from_slices(
        weights: &[f64],
        mean: [f64; 3],
        std: [f64; 3],
        exogenous_taps: usize,
        feedback: Feedback,
    ) -> Result<Self, ParameterError> {
        Self::new(NarxLayers::from_slice(weights)?, mean, std, exogenous_taps, feedback)
    }

    /// The layers.
    pub const fn layers(&self) -> &NarxLayers<IN, H1, H2> {
        &self.layers
    }
    /// The channels' means (their units).
    pub const fn mean(&self) -> [f64; 3] {
        self.mean
    }
    /// The channels' standard deviations (their units).
    pub const fn std(&self) -> [f64; 3] {
        self.std
    }
    /// Taps per exogenous input.
    pub const fn exogenous_taps(&self) -> usize {
        self.exogenous_taps
    }
    /// The feedback form.
    pub const fn feedback(&self) -> Feedback {
        self.feedback
    }

    /// The network's output (normalised) for the regressor `p` (normalised), eq 5.3.
    #[inline]
    pub fn forward(&self, p: &[f64; IN]) -> f64 {
        let l = &self.layers;
        let mut a1 = [0.0; H1];
        dense_layer(l.hidden_1.as_flattened(), &l.bias_1, p, &mut a1, true);
        let mut a2 = [0.0; H2];
        dense_layer(l.hidden_2.as_flattened(), &l.bias_2, &a1, &mut a2, true);
        let mut y = [0.0];
        dense_layer(&l.output, &[l.output_bias], &a2, &mut y, false);
        y[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::string::ToString;

    #[test]
    fn slices_are_checked_not_trusted() {
        type Small = NarxWeights<4, 2, 2>;
        let n = NarxLayers::<4, 2, 2>::WEIGHT_COUNT;
        assert_eq!(n, 2 * 5 + 2 * 3 + 3);
        assert_eq!(NarxLayers::<12, 18, 18>::WEIGHT_COUNT, 595);
        let w: std::vec::Vec<f64> = (0..n).map(|i| i as f64).collect();
        let ok = Small::from_slices(&w, [0.0; 3], [1.0; 3], 1, Feedback::Parallel).unwrap();
        assert_eq!(ok.layers().hidden_1[1], [4.0, 5.0, 6.0, 7.0]);
        assert_eq!(ok.layers().bias_1, [8.0, 9.0]);
        assert_eq!(ok.layers().output_bias, (n - 1) as f64);
        let e = Small::from_slices(&w[1..], [0.0; 3], [1.0; 3], 1, Feedback::Parallel).unwrap_err();
        assert_eq!(e.to_string(), "weights.len = 18: must be 19 (weights and biases of the layers)");
        let e = Small::from_slices(&w, [0.0; 3], [1.0; 3], 2, Feedback::Parallel).unwrap_err();
        assert!(e.to_string().starts_with("exogenous_taps = 2: must be within [1, 1]"), "{e}");
        let e = Small::from_slices(&w, [0.0; 3], [1.0, 0.0, 1.0], 1, Feedback::Parallel).unwrap_err();
        assert!(e.to_string().starts_with("normalisation.std = 0"), "{e}");
        let mut bad = w.clone();
        bad[7] = f64::NAN;
        let e = Small::from_slices(&bad, [0.0; 3], [1.0; 3], 1, Feedback::Parallel).unwrap_err();
        assert!(e.to_string().starts_with("weights = NaN"), "{e}");
    }

    /// A `static` built at compile time, as firmware would hold it.
    static ZERO_NET: ThesisNarxWeights =
        match NarxWeights::new(NarxLayers::zeros(), [0.0; 3], [1.0; 3], 3, Feedback::Parallel) {
            Ok(w) => w,
            Err(_) => panic!("the zero network is valid"),
        };

    #[test]
    fn a_const_network_in_a_static() {
        assert_eq!(ZERO_NET.forward(&[1.0; 12]), 0.0);
        assert_eq!(ZERO_NET.exogenous_taps(), 3);
    }
}
