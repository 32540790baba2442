//! A multilayer perceptron with tanh hidden layers and one linear output (thesis eq 5.3).

use mrdamp_core::Error;
use mrdamp_embedded_control::narx::dense_layer;
use serde::{Deserialize, Serialize};

/// A fully connected network `a⁽ʲ⁾ = tanh(W⁽ʲ⁾ a⁽ʲ⁻¹⁾ + b⁽ʲ⁾)` for the hidden layers and a
/// linear single output `ŷ = W⁽ᴸ⁾ a⁽ᴸ⁻¹⁾ + b⁽ᴸ⁾` (thesis eqs 5.3a,b), in normalised units.
///
/// The weights are one flat vector, layer by layer: for each layer its weight matrix
/// `W` (rows = neurons, row-major, `out × in`) followed by its biases `b` (`out`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mlp {
    /// Layer widths: inputs, the hidden layers, and the output (always 1).
    pub sizes: Vec<usize>,
    /// The flat weight vector, see the type's documentation.
    pub weights: Vec<f64>,
}

/// Scratch space for [`Mlp`] evaluations: one activation vector per layer and one
/// back-propagated sensitivity per layer, allocated once.
#[derive(Clone, Debug)]
pub struct MlpScratch {
    act: Vec<Vec<f64>>,
    delta: Vec<Vec<f64>>,
}

impl Mlp {
    /// Number of weights and biases for the layer widths `sizes`.
    pub fn weight_count(sizes: &[usize]) -> usize {
        sizes.windows(2).map(|w| w[1] * (w[0] + 1)).sum()
    }

    /// A network of widths `sizes` with all weights zero.
    ///
    /// # Errors
    /// When fewer than two layers are given, any width is zero, or the output width is not 1.
    pub fn zeros(sizes: &[usize]) -> Result<Self, Error> {
        Self::check_sizes(sizes)?;
        Ok(Self { sizes: sizes.to_vec(), weights: vec![0.0; Self::weight_count(sizes)] })
    }

    fn check_sizes(sizes: &[usize]) -> Result<(), Error> {
        if sizes.len() < 2 {
            return Err(Error::invalid("layers", sizes.len(), "must be >= 2 (input and output)"));
        }
        if let Some(i) = sizes.iter().position(|&s| s == 0) {
            return Err(Error::invalid(format!("layers[{i}]"), 0, "must be >= 1 (neurons)"));
        }
        if sizes[sizes.len() - 1] != 1 {
            return Err(Error::invalid("layers[output]", sizes[sizes.len() - 1], "must be 1 (one output)"));
        }
        Ok(())
    }

    /// Checks the widths and that the weight vector has the matching length and is finite.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the offending field.
    pub fn validate(&self) -> Result<(), Error> {
        Self::check_sizes(&self.sizes)?;
        let n = Self::weight_count(&self.sizes);
        if self.weights.len() != n {
            return Err(Error::invalid("weights.len", self.weights.len(), format!("must be {n}")));
        }
        if let Some(i) = self.weights.iter().position(|w| !w.is_finite()) {
            return Err(Error::invalid(format!("weights[{i}]"), self.weights[i], "must be finite"));
        }
        Ok(())
    }

    /// Number of inputs.
    pub fn inputs(&self) -> usize {
        self.sizes[0]
    }

    /// Number of weights.
    pub fn len(&self) -> usize {
        self.weights.len()
    }

    /// `true` when the network has no weights (never for a validated network).
    pub fn is_empty(&self) -> bool {
        self.weights.is_empty()
    }

    /// Scratch space sized for this network.
    pub fn scratch(&self) -> MlpScratch {
        MlpScratch {
            act: self.sizes.iter().map(|&s| vec![0.0; s]).collect(),
            delta: self.sizes.iter().map(|&s| vec![0.0; s]).collect(),
        }
    }

    /// The output for the input `p` (length [`Mlp::inputs`]); keeps every layer's
    /// activation in `s` for a following [`Mlp::backward`]. No allocation.
    #[inline]
    pub fn forward(&self, p: &[f64], s: &mut MlpScratch) -> f64 {
        s.act[0].copy_from_slice(p);
        let nl = self.sizes.len() - 1;
        let mut off = 0;
        for l in 1..=nl {
            let (nin, nout) = (self.sizes[l - 1], self.sizes[l]);
            let (prev, rest) = s.act.split_at_mut(l);
            let a_in = &prev[l - 1];
            let a_out = &mut rest[0];
            let w = &self.weights[off..off + nout * nin];
            let b = &self.weights[off + nout * nin..off + nout * (nin + 1)];
            dense_layer(w, b, a_in, a_out, l != nl);
            off += nout * (nin + 1);
        }
        s.act[nl][0]
    }

    /// Back-propagation after [`Mlp::forward`]: writes `∂ŷ/∂w` into `grad_w` (length
    /// [`Mlp::len`]) and `∂ŷ/∂p` into `grad_p` (length [`Mlp::inputs`]).
    #[inline]
    pub fn backward(&self, s: &mut MlpScratch, grad_w: &mut [f64], grad_p: &mut [f64]) {
        let nl = self.sizes.len() - 1;
        s.delta[nl][0] = 1.0;
        let mut end = self.weights.len();
        for l in (1..=nl).rev() {
            let (nin, nout) = (self.sizes[l - 1], self.sizes[l]);
            let off = end - nout * (nin + 1);
            let w = &self.weights[off..off + nout * nin];
            let (dprev, drest) = s.delta.split_at_mut(l);
            let d_out = &drest[0];
            let a_in = &s.act[l - 1];
            let (gw, gb) = grad_w[off..end].split_at_mut(nout * nin);
            for i in 0..nout {
                let di = d_out[i];
                gb[i] = di;
                for (g, a) in gw[i * nin..(i + 1) * nin].iter_mut().zip(a_in) {
                    *g = di * a;
                }
            }
            let d_in = &mut dprev[l - 1];
            d_in.iter_mut().for_each(|d| *d = 0.0);
            for i in 0..nout {
                let di = d_out[i];
                for (d, wij) in d_in.iter_mut().zip(&w[i * nin..(i + 1) * nin]) {
                    *d += wij * di;
                }
            }
            if l > 1 {
                // tanh' = 1 − a².
                for (d, a) in d_in.iter_mut().zip(a_in) {
                    *d *= 1.0 - a * a;
                }
            }
            end = off;
        }
        grad_p.copy_from_slice(&s.delta[0]);
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    fn net() -> Mlp {
        let sizes = [3, 4, 5, 1];
        let n = Mlp::weight_count(&sizes);
        let weights = (0..n).map(|i| ((i as f64) * 0.7).sin() * 0.8).collect();
        Mlp { sizes: sizes.to_vec(), weights }
    }

    #[test]
    fn weight_count_matches_thesis_rnn() {
        // 12 inputs (3 + 3 + 6 taps), 2 × 18 tanh, 1 linear: 12·18+18 + 18·18+18 + 18+1 = 595.
        assert_eq!(Mlp::weight_count(&[12, 18, 18, 1]), 595);
        assert!(Mlp::zeros(&[3, 0, 1]).is_err());
        assert!(Mlp::zeros(&[3, 2]).is_err());
    }

    #[test]
    fn gradients_match_finite_differences() {
        let m = net();
        let p = [0.3, -0.7, 1.1];
        let mut s = m.scratch();
        let y = m.forward(&p, &mut s);
        let mut gw = vec![0.0; m.len()];
        let mut gp = vec![0.0; 3];
        m.backward(&mut s, &mut gw, &mut gp);
        // Central differences with h = 1e-6 have truncation error ~h² ≈ 1e-12 and round-off
        // ~1e-16/h ≈ 1e-10; 1e-7 leaves margin and still catches any wrong index or sign.
        let h = 1e-6;
        for i in 0..m.len() {
            let mut mp = m.clone();
            mp.weights[i] += h;
            let mut mm = m.clone();
            mm.weights[i] -= h;
            let fd = (mp.forward(&p, &mut s) - mm.forward(&p, &mut s)) / (2.0 * h);
            assert!((fd - gw[i]).abs() < 1e-7, "w[{i}]: {fd} vs {}", gw[i]);
        }
        for j in 0..3 {
            let (mut pp, mut pm) = (p, p);
            pp[j] += h;
            pm[j] -= h;
            let fd = (m.forward(&pp, &mut s) - m.forward(&pm, &mut s)) / (2.0 * h);
            assert!((fd - gp[j]).abs() < 1e-7, "p[{j}]: {fd} vs {}", gp[j]);
        }
        assert!(y.is_finite());
    }
}
