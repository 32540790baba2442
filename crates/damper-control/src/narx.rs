//! The `nn` crate's NARX network as an [`InverseModel`].

use std::path::Path;

use mrdamp_core::Error;
use mrdamp_nn::{Direction, Feedback, Narx, NarxState};

use crate::{InverseModel, InverseRnn, InverseRnnParams};

/// The inverse-RNN damper controller of the thesis: an [`InverseRnn`] around a NARX network.
pub type InverseRnnController = InverseRnn<NarxInverse>;

/// A trained inverse NARX network (`F, x → v`, eq 5.7 / 6.13) with its run state.
///
/// Each [`InverseModel::step`] is one [`Narx::step`] with `[f_desired, x]`: the inputs enter
/// the tapped delay lines and the network's prediction `v̂_{k+1}` is returned and commanded at
/// once, for the coming hold interval. (In the thesis's indexing, eq 6.14a, `v̂_{k+1}` is the
/// voltage at the sample after the one whose `f_d`, `x` it read; commanding it immediately
/// saves the one-sample latency a literal reading would add, against a damper that lags the
/// voltage by the 5.3 ms coil filter anyway.) A parallel (RNN) network runs on its own
/// output; a series-parallel (FNN) one is fed the applied voltage.
#[derive(Clone, Debug)]
pub struct NarxInverse {
    net: Narx,
    state: NarxState,
}

impl NarxInverse {
    /// Wraps a validated inverse network.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when the network is invalid or not an inverse model.
    pub fn new(net: Narx) -> Result<Self, Error> {
        net.validate()?;
        if net.spec.direction != Direction::Inverse {
            return Err(Error::invalid(
                "network.spec.direction",
                "direct",
                "must be inverse (F, x -> v) for a damper controller",
            ));
        }
        let state = net.state();
        Ok(Self { net, state })
    }
    /// Reads a network file (JSON, see `mrdamp_nn::Narx::load`).
    ///
    /// # Errors
    /// [`Error::Data`] when the file cannot be read or parsed, or as [`NarxInverse::new`].
    pub fn load(path: &Path) -> Result<Self, Error> {
        Self::new(Narx::load(path)?)
    }
    /// A network from its JSON text (see `mrdamp_nn::Narx::from_json`); `source_name` names
    /// it in errors (a file's path, or the name of a network shipped inside a program).
    ///
    /// # Errors
    /// [`Error::Data`] when the text cannot be parsed, or as [`NarxInverse::new`].
    pub fn from_json(source_name: &str, json: &str) -> Result<Self, Error> {
        Self::new(Narx::from_json(source_name, json)?)
    }
    /// The network.
    pub fn network(&self) -> &Narx {
        &self.net
    }
    /// The inverse-RNN damper controller with this network and `p`.
    ///
    /// # Errors
    /// When `p` is invalid.
    pub fn into_controller(self, p: InverseRnnParams) -> Result<InverseRnnController, Error> {
        InverseRnn::new(self, p)
    }
}

impl InverseModel for NarxInverse {
    #[inline]
    fn step(&mut self, f_desired: f64, x: f64) -> f64 {
        self.net.step(&mut self.state, [f_desired, x])
    }
    fn reset(&mut self) {
        self.state.reset();
    }
    #[inline]
    fn applied(&mut self, voltage: f64) {
        if self.net.spec.feedback == Feedback::SeriesParallel {
            self.net.observe(&mut self.state, voltage);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mrdamp_core::DamperController;
    use mrdamp_nn::{NarxSpec, NetworkKind, Normalisation};

    fn net(kind: NetworkKind) -> Narx {
        let norm = Normalisation { mean: [0.0, 0.0, 1.0], std: [500.0, 0.01, 1.0] };
        let mut n = Narx::zeros(NarxSpec::thesis(kind), norm).unwrap();
        // Output bias 3 (normalised) → v̂ = 3·1 + 1 = 4 V before any input.
        let last = n.mlp.weights.len() - 1;
        n.mlp.weights[last] = 3.0;
        n
    }

    #[test]
    fn wraps_an_inverse_network_and_clamps() {
        let mut c = NarxInverse::new(net(NetworkKind::InverseRnn))
            .unwrap()
            .into_controller(InverseRnnParams::vehicle())
            .unwrap();
        let obs = mrdamp_core::Observation { damper_force: f64::NAN, ..Default::default() };
        let cmd = c.command(100.0, &obs);
        assert_eq!(cmd.voltage, 2.0);
        assert!(!cmd.fail_safe);
        // The taps hold the normalised inputs: f_d' = 0.2.
        assert!((c.model().state.regressor()[0] - 0.2).abs() < 1e-12);
    }

    #[test]
    fn rejects_a_direct_network() {
        let e = NarxInverse::new(net(NetworkKind::DirectRnn)).unwrap_err();
        assert!(e.to_string().starts_with("network.spec.direction = direct"), "{e}");
    }

    #[test]
    fn series_parallel_is_fed_the_applied_voltage() {
        let mut m = NarxInverse::new(net(NetworkKind::InverseFnn)).unwrap();
        m.step(0.0, 0.0);
        m.applied(2.0);
        // Output taps start at index 6 (3 + 3 exogenous taps); v' = (2 − 1)/1.
        assert_eq!(m.state.regressor()[6], 1.0);
    }
}
