//! NARX network structure (thesis eqs 5.4, 5.6, 5.7), normalisation and the free-run step.

use std::fmt;
use std::str::FromStr;

use mrdamp_core::Error;
use serde::{Deserialize, Serialize};

pub use mrdamp_embedded_control::Feedback;
use mrdamp_embedded_control::narx::{
    from_normalised, push_exogenous, push_output, set_newest_output, to_normalised,
};

use crate::mlp::{Mlp, MlpScratch};

/// What the network maps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Direction {
    /// Direct model: voltage `v` (V) and displacement `x` (m) in, force `F` (N) out.
    Direct,
    /// Inverse model: force `F` (N) and displacement `x` (m) in, voltage `v` (V) out.
    Inverse,
}

/// The four network kinds of thesis chapter 5, by their CLI names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum NetworkKind {
    /// Direct FNN (v, x → F), fed the measured force (Fig 5.6, eq 5.4).
    DirectFnn,
    /// Direct RNN (v, x → F), fed its own output (Fig 5.11, eq 5.6).
    DirectRnn,
    /// Inverse FNN (F, x → v), fed the applied voltage (section 5.4.2, eq 5.4 with F and v swapped).
    InverseFnn,
    /// Inverse RNN (F, x → v), fed its own output (Fig 5.13, eq 5.7).
    InverseRnn,
}

impl NetworkKind {
    /// All kinds, in the order of the thesis.
    pub const ALL: [NetworkKind; 4] = [Self::DirectFnn, Self::InverseFnn, Self::DirectRnn, Self::InverseRnn];

    /// The CLI name (`direct-fnn`, …).
    pub fn name(self) -> &'static str {
        match self {
            Self::DirectFnn => "direct-fnn",
            Self::DirectRnn => "direct-rnn",
            Self::InverseFnn => "inverse-fnn",
            Self::InverseRnn => "inverse-rnn",
        }
    }

    /// Its direction.
    pub fn direction(self) -> Direction {
        match self {
            Self::DirectFnn | Self::DirectRnn => Direction::Direct,
            Self::InverseFnn | Self::InverseRnn => Direction::Inverse,
        }
    }

    /// Its feedback form.
    pub fn feedback(self) -> Feedback {
        match self {
            Self::DirectFnn | Self::InverseFnn => Feedback::SeriesParallel,
            Self::DirectRnn | Self::InverseRnn => Feedback::Parallel,
        }
    }
}

impl fmt::Display for NetworkKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for NetworkKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        Self::ALL.into_iter().find(|k| k.name() == s).ok_or_else(|| {
            Error::invalid("model", s, "must be direct-fnn, direct-rnn, inverse-fnn or inverse-rnn")
        })
    }
}

/// The structure of a NARX network.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NarxSpec {
    /// Direct or inverse.
    pub direction: Direction,
    /// FNN (series-parallel) or RNN (parallel).
    pub feedback: Feedback,
    /// Taps of each exogenous input: the current sample and `exogenous_taps − 1` delayed ones
    /// (3 in eqs 5.4, 5.6, 5.7).
    pub exogenous_taps: usize,
    /// Taps of the fed-back output (3 for the FNN, eq 5.4d; 6 for the RNN, eqs 5.6d, 5.7d).
    pub output_taps: usize,
    /// Hidden-layer widths, tanh neurons (two layers of 18 in the thesis).
    pub hidden: Vec<usize>,
    /// Sample interval Δ (s); 0.001 in the thesis.
    pub dt: f64,
}

impl NarxSpec {
    /// The thesis's network of this kind: 3 taps of each input, 3 (FNN) or 6 (RNN) output
    /// taps, 2 × 18 tanh neurons, Δ = 1 ms.
    pub fn thesis(kind: NetworkKind) -> Self {
        let output_taps = match kind.feedback() {
            Feedback::SeriesParallel => 3,
            Feedback::Parallel => 6,
        };
        Self {
            direction: kind.direction(),
            feedback: kind.feedback(),
            exogenous_taps: 3,
            output_taps,
            hidden: vec![18, 18],
            dt: 1e-3,
        }
    }

    /// The kind this spec has (by direction and feedback; tap counts may differ).
    pub fn kind(&self) -> NetworkKind {
        match (self.direction, self.feedback) {
            (Direction::Direct, Feedback::SeriesParallel) => NetworkKind::DirectFnn,
            (Direction::Direct, Feedback::Parallel) => NetworkKind::DirectRnn,
            (Direction::Inverse, Feedback::SeriesParallel) => NetworkKind::InverseFnn,
            (Direction::Inverse, Feedback::Parallel) => NetworkKind::InverseRnn,
        }
    }

    /// Number of network inputs `2·exogenous_taps + output_taps`.
    pub fn inputs(&self) -> usize {
        2 * self.exogenous_taps + self.output_taps
    }

    /// Layer widths: inputs, hidden, 1.
    pub fn layer_sizes(&self) -> Vec<usize> {
        let mut s = vec![self.inputs()];
        s.extend(&self.hidden);
        s.push(1);
        s
    }

    /// Names of the two exogenous inputs and of the output, with units.
    pub fn channel_names(&self) -> [&'static str; 3] {
        match self.direction {
            Direction::Direct => ["v (V)", "x (m)", "F (N)"],
            Direction::Inverse => ["F (N)", "x (m)", "v (V)"],
        }
    }

    /// Checks tap counts (1..=64), hidden widths (1..=1024) and Δ.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the field.
    pub fn validate(&self) -> Result<(), Error> {
        if !(1..=64).contains(&self.exogenous_taps) {
            return Err(Error::invalid("exogenous_taps", self.exogenous_taps, "must be within [1, 64]"));
        }
        if !(1..=64).contains(&self.output_taps) {
            return Err(Error::invalid("output_taps", self.output_taps, "must be within [1, 64]"));
        }
        if let Some(i) = self.hidden.iter().position(|&h| !(1..=1024).contains(&h)) {
            return Err(Error::invalid(format!("hidden[{i}]"), self.hidden[i], "must be within [1, 1024]"));
        }
        mrdamp_core::ensure_positive("dt", self.dt, "s")
    }
}

/// Z-score normalisation of the three channels (exogenous input 0, displacement, output):
/// `s' = (s − mean)/std` with the training set's mean and population standard deviation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Normalisation {
    /// Means, in the channels' units (see [`NarxSpec::channel_names`]).
    pub mean: [f64; 3],
    /// Standard deviations, same units; each > 0.
    pub std: [f64; 3],
}

impl Normalisation {
    /// The normalisation of the training signals `e0`, `x`, `y`.
    ///
    /// # Errors
    /// When a channel is empty, not finite, or constant (zero standard deviation).
    pub fn fit(e0: &[f64], x: &[f64], y: &[f64]) -> Result<Self, Error> {
        let mut mean = [0.0; 3];
        let mut std = [0.0; 3];
        for (c, (name, s)) in [("exogenous[0]", e0), ("x", x), ("output", y)].into_iter().enumerate() {
            let m = mrdamp_signal::mean(s);
            let sd = mrdamp_signal::std_dev(s);
            if !(m.is_finite() && sd.is_finite() && sd > 0.0) {
                return Err(Error::invalid(
                    format!("{name}.std"),
                    sd,
                    "training channel must be finite and not constant",
                ));
            }
            mean[c] = m;
            std[c] = sd;
        }
        Ok(Self { mean, std })
    }

    /// Checks every std is finite and > 0 and every mean finite.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`].
    pub fn validate(&self) -> Result<(), Error> {
        for c in 0..3 {
            mrdamp_core::ensure_finite(&format!("normalisation.mean[{c}]"), self.mean[c])?;
            mrdamp_core::ensure_positive(&format!("normalisation.std[{c}]"), self.std[c], "channel unit")?;
        }
        Ok(())
    }

    /// `(s − mean[c]) / std[c]`.
    #[inline]
    pub fn to_norm(&self, c: usize, s: f64) -> f64 {
        to_normalised(s, self.mean[c], self.std[c])
    }

    /// `s'·std[c] + mean[c]`.
    #[inline]
    pub fn from_norm(&self, c: usize, s: f64) -> f64 {
        from_normalised(s, self.mean[c], self.std[c])
    }
}

/// The tapped delay lines of one network run, plus its evaluation scratch. Create it with
/// [`crate::Narx::state`]; zero initial conditions (every tap at the training mean, i.e. 0
/// in normalised units, as the thesis's `(·)'_k = 0` for `k < 1`).
#[derive(Clone, Debug)]
pub struct NarxState {
    /// The regressor, normalised: `[e0_k … e0_{k−n+1}, x_k … x_{k−n+1}, y_k … y_{k−m+1}]`.
    pub(crate) p: Vec<f64>,
    pub(crate) scratch: MlpScratch,
    pub(crate) n_exo: usize,
}

impl NarxState {
    pub(crate) fn new(spec: &NarxSpec, mlp: &Mlp) -> Self {
        Self { p: vec![0.0; spec.inputs()], scratch: mlp.scratch(), n_exo: spec.exogenous_taps }
    }

    /// Resets every tap to zero (normalised), i.e. to the training means.
    pub fn reset(&mut self) {
        self.p.iter_mut().for_each(|v| *v = 0.0);
    }

    /// The current regressor (normalised units), see eqs 5.4, 5.6, 5.7.
    pub fn regressor(&self) -> &[f64] {
        &self.p
    }

    #[inline]
    pub(crate) fn push_exogenous(&mut self, e0: f64, x: f64) {
        push_exogenous(&mut self.p, self.n_exo, e0, x);
    }

    #[inline]
    pub(crate) fn push_output(&mut self, y: f64) {
        push_output(&mut self.p, self.n_exo, y);
    }

    #[inline]
    pub(crate) fn set_newest_output(&mut self, y: f64) {
        set_newest_output(&mut self.p, self.n_exo, y);
    }
}

pub(crate) use mrdamp_embedded_control::narx::shift_in;
