//! The fixed-size inverse NARX network as the inverse-RNN controller's model.

use super::{
    Feedback, NarxWeights, from_normalised, push_exogenous, push_output, set_newest_output, to_normalised,
};
use crate::InverseModel;

/// A running inverse NARX network (`F, x → v`, eqs 5.7 and 6.13): borrowed read-only
/// [`NarxWeights`] (flash) and its tapped delay lines (RAM, `IN` values).
///
/// Each [`InverseModel::step`] normalises the desired force (N) and the displacement (m),
/// shifts them into the exogenous taps, evaluates the network and shifts its output into
/// the output taps (parallel form, RNN); a series-parallel (FNN) network is told the applied
/// voltage instead ([`InverseModel::applied`]). This is, operation for operation, what
/// `mrdamp_nn::Narx::step` computes on the desktop, so both give the same voltages bit for
/// bit (tested in `mrdamp-damper-control`).
#[derive(Clone, Debug)]
pub struct InverseNarx<'w, const IN: usize, const H1: usize, const H2: usize> {
    weights: &'w NarxWeights<IN, H1, H2>,
    regressor: [f64; IN],
}

/// The thesis-size inverse network (12 inputs, 2 × 18 tanh).
pub type ThesisInverseNarx<'w> = InverseNarx<'w, 12, 18, 18>;

impl<'w, const IN: usize, const H1: usize, const H2: usize> InverseNarx<'w, IN, H1, H2> {
    /// The network `weights` with zero initial conditions (every tap at its training mean).
    pub const fn new(weights: &'w NarxWeights<IN, H1, H2>) -> Self {
        Self { weights, regressor: [0.0; IN] }
    }
    /// Its weights.
    pub const fn weights(&self) -> &'w NarxWeights<IN, H1, H2> {
        self.weights
    }
    /// The current regressor (normalised units).
    pub const fn regressor(&self) -> &[f64; IN] {
        &self.regressor
    }
}

impl<const IN: usize, const H1: usize, const H2: usize> InverseModel for InverseNarx<'_, IN, H1, H2> {
    #[inline]
    fn step(&mut self, f_desired: f64, x: f64) -> f64 {
        let w = self.weights;
        let (mean, std) = (w.mean(), w.std());
        let taps = w.exogenous_taps();
        let f_norm = to_normalised(f_desired, mean[0], std[0]);
        let x_norm = to_normalised(x, mean[1], std[1]);
        push_exogenous(&mut self.regressor, taps, f_norm, x_norm);
        let y = w.forward(&self.regressor);
        push_output(&mut self.regressor, taps, y);
        from_normalised(y, mean[2], std[2])
    }
    fn reset(&mut self) {
        self.regressor = [0.0; IN];
    }
    #[inline]
    fn applied(&mut self, voltage: f64) {
        let w = self.weights;
        if w.feedback() == Feedback::SeriesParallel {
            let y = to_normalised(voltage, w.mean()[2], w.std()[2]);
            set_newest_output(&mut self.regressor, w.exogenous_taps(), y);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::narx::NarxLayers;
    use crate::{InverseRnn, InverseRnnParams};

    fn net(feedback: Feedback) -> NarxWeights<4, 2, 2> {
        let mut l = NarxLayers::zeros();
        // Output bias 3 (normalised) → v̂ = 3·1 + 1 = 4 V before any input.
        l.output_bias = 3.0;
        l.hidden_1[0][0] = 1.0;
        NarxWeights::new(l, [0.0, 0.0, 1.0], [500.0, 0.01, 1.0], 1, feedback).unwrap()
    }

    #[test]
    fn runs_on_its_output_and_clamps() {
        let w = net(Feedback::Parallel);
        let mut c = InverseRnn::new(InverseNarx::new(&w), InverseRnnParams::vehicle()).unwrap();
        let cmd = c.step(100.0, 0.0);
        assert_eq!(cmd.voltage, 2.0);
        assert!(!cmd.fail_safe);
        // Taps: f_d' = 0.2, x' = 0, then the raw (unclamped, normalised) output 3.
        assert_eq!(c.model().regressor(), &[0.2, 0.0, 3.0, 0.0]);
        c.reset();
        assert_eq!(c.model().regressor(), &[0.0; 4]);
    }

    #[test]
    fn series_parallel_is_fed_the_applied_voltage() {
        let w = net(Feedback::SeriesParallel);
        let mut c = InverseRnn::new(InverseNarx::new(&w), InverseRnnParams::vehicle()).unwrap();
        c.step(0.0, 0.0);
        // Applied 2 V: v' = (2 − 1)/1.
        assert_eq!(c.model().regressor()[2], 1.0);
    }
}
