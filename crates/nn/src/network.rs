//! A trained (or initialised) NARX network: structure, normalisation, weights, provenance.

use std::collections::BTreeMap;
use std::path::Path;

use mrdamp_core::Error;
use serde::{Deserialize, Serialize};

use mrdamp_optim::TerminationReason;

use crate::mlp::Mlp;
use crate::narx::{Feedback, NarxSpec, NarxState, Normalisation};

/// Where a network's weights came from: enough to retrain it bit for bit.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// The training data, in words (e.g. `rig table_5_1, seed 1, 20 °C`).
    pub data: String,
    /// Machine-readable data settings (e.g. the rig's generator settings), if any.
    #[serde(default)]
    pub data_settings: serde_json::Value,
    /// The seed of the weight initialisation and of any training noise.
    pub seed: u64,
    /// Total Levenberg–Marquardt iterations over all stages.
    pub iterations: usize,
    /// The training stages, in order.
    #[serde(default)]
    pub stages: Vec<StageSummary>,
    /// Named errors (NRMSE fractions unless the name says otherwise), e.g.
    /// `train_one_step_nrmse`, `train_free_run_nrmse`, `validation_1_free_run_nrmse`.
    #[serde(default)]
    pub errors: BTreeMap<String, f64>,
    /// What wrote the file, e.g. `cargo xtask train-networks`.
    #[serde(default)]
    pub generated_by: String,
    /// The defects of a measured training record (`mrdamp train`): saturated runs, gaps and
    /// offsets, and whether saturated samples were left out of the error. Absent for the
    /// virtual rig's records (and in files written before it existed, which still load).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub data_quality: Option<mrdamp_records::DataQuality>,
}

/// One training stage's settings and outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StageSummary {
    /// `series-parallel` or `parallel`.
    pub mode: String,
    /// Segment length (samples) of a parallel stage; 0 for series-parallel.
    pub segment: usize,
    /// Iterations run.
    pub iterations: usize,
    /// Why it stopped (files written before the reason was an enum hold prose such as
    /// `"iteration cap"`; they still load).
    #[serde(deserialize_with = "stop_reason")]
    pub stop: TerminationReason,
    /// Mean squared error (normalised units) on the training part at the end.
    pub train_mse: f64,
    /// Best mean squared error (normalised units) on the early-stopping validation part
    /// (`None` without a split).
    pub validation_mse: Option<f64>,
    /// The per-iteration log.
    #[serde(default)]
    pub log: Vec<IterationLog>,
}

/// One Levenberg–Marquardt iteration of a training stage.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct IterationLog {
    /// Iteration number, from 1.
    pub iteration: usize,
    /// μ of the accepted step (or the last tried, if none was accepted).
    pub mu: f64,
    /// Training mean squared error after the iteration (normalised units).
    pub train_mse: f64,
    /// Validation mean squared error after the iteration (normalised units; `None` without
    /// a hold-out split).
    pub validation_mse: Option<f64>,
    /// Wall time of the iteration (s). Not serialised (it reads 0 from a file), so that
    /// training the same data with the same seed writes the same bytes.
    #[serde(skip)]
    pub seconds: f64,
}

/// Reads a [`TerminationReason`] by its kebab-case name, or from the prose of older files
/// (`"iteration cap"`, `"validation error rose 21 times (early stop)"`,
/// `"mu 1.0e10 above mu_max"`, `"gradient … below min_grad"`, `"non-finite training error …"`).
fn stop_reason<'de, D: serde::Deserializer<'de>>(d: D) -> Result<TerminationReason, D::Error> {
    let text = String::deserialize(d)?;
    let by_name = serde_json::from_value::<TerminationReason>(serde_json::Value::String(text.clone()));
    if let Ok(r) = by_name {
        return Ok(r);
    }
    let legacy = [
        ("iteration cap", TerminationReason::IterationCap),
        ("validation error rose", TerminationReason::EarlyStop),
        ("mu ", TerminationReason::DampingLimit),
        ("gradient ", TerminationReason::SmallGradient),
        ("non-finite", TerminationReason::NonFiniteCost),
    ];
    legacy
        .iter()
        .find(|(prefix, _)| text.starts_with(prefix))
        .map(|(_, r)| *r)
        .ok_or_else(|| serde::de::Error::custom(format!("unknown stop reason `{text}`")))
}

/// A NARX network (thesis sections 5.4–5.5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Narx {
    /// Structure.
    pub spec: NarxSpec,
    /// Z-score normalisation of the training set, stored with the weights.
    pub normalisation: Normalisation,
    /// The perceptron, in normalised units.
    pub mlp: Mlp,
    /// Where it came from.
    #[serde(default)]
    pub provenance: Provenance,
}

impl Narx {
    /// A network with the given structure and normalisation and all weights zero.
    ///
    /// # Errors
    /// When the spec or the normalisation is invalid.
    pub fn zeros(spec: NarxSpec, normalisation: Normalisation) -> Result<Self, Error> {
        spec.validate()?;
        normalisation.validate()?;
        let mlp = Mlp::zeros(&spec.layer_sizes())?;
        Ok(Self { spec, normalisation, mlp, provenance: Provenance::default() })
    }

    /// Checks the spec, the normalisation and that the weights fit the spec.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the field.
    pub fn validate(&self) -> Result<(), Error> {
        self.spec.validate()?;
        self.normalisation.validate()?;
        self.mlp.validate()?;
        if self.mlp.sizes != self.spec.layer_sizes() {
            return Err(Error::invalid(
                "mlp.sizes",
                format!("{:?}", self.mlp.sizes),
                format!("must be {:?} for this spec", self.spec.layer_sizes()),
            ));
        }
        Ok(())
    }

    /// A fresh run state with zero initial conditions.
    pub fn state(&self) -> NarxState {
        NarxState::new(&self.spec, &self.mlp)
    }

    /// One free-run step, allocation-free (≈ 0.5 µs for the 595-weight network).
    ///
    /// `exogenous = [e0_k, x_k]` in physical units: `[v_k (V), x_k (m)]` for a direct network,
    /// `[F_k (N), x_k (m)]` for an inverse one. The sample enters the tapped delay lines, the
    /// network evaluates eq 5.3 and returns its prediction of the *next* output `ŷ_{k+1}`
    /// (`F̂_{k+1}` in N or `v̂_{k+1}` in V), which is also pushed into the output taps — so
    /// calling `step` repeatedly runs the network in parallel (free-run, RNN) mode. For
    /// series-parallel (FNN) use call [`Narx::observe`] with the measured `y_{k+1}` before the
    /// next step.
    #[inline]
    pub fn step(&self, state: &mut NarxState, exogenous: [f64; 2]) -> f64 {
        let n = &self.normalisation;
        state.push_exogenous(n.to_norm(0, exogenous[0]), n.to_norm(1, exogenous[1]));
        let y = self.mlp.forward(&state.p, &mut state.scratch);
        state.push_output(y);
        n.from_norm(2, y)
    }

    /// Replaces the newest output tap (the last prediction) by the measured output `y`
    /// (physical units): the series-parallel feed of an FNN.
    #[inline]
    pub fn observe(&self, state: &mut NarxState, y: f64) {
        state.set_newest_output(self.normalisation.to_norm(2, y));
    }

    /// Free-run prediction over a record: `out[0]` is the initial condition (the training
    /// mean), `out[k+1] = step([e0_k, x_k])`. Every network runs on its own output here.
    ///
    /// # Errors
    /// When the slices differ in length.
    pub fn free_run(&self, e0: &[f64], x: &[f64]) -> Result<Vec<f64>, Error> {
        check_len(e0.len(), x.len(), x.len())?;
        let mut st = self.state();
        let mut out = Vec::with_capacity(e0.len());
        if !e0.is_empty() {
            out.push(self.normalisation.mean[2]);
        }
        for k in 0..e0.len().saturating_sub(1) {
            out.push(self.step(&mut st, [e0[k], x[k]]));
        }
        Ok(out)
    }

    /// One-step-ahead prediction (series-parallel): like [`Narx::free_run`] but the output
    /// taps hold the measured `y` (`y[0..=k]` when predicting `out[k+1]`).
    ///
    /// # Errors
    /// When the slices differ in length.
    pub fn one_step(&self, e0: &[f64], x: &[f64], y: &[f64]) -> Result<Vec<f64>, Error> {
        check_len(e0.len(), x.len(), y.len())?;
        let mut st = self.state();
        let mut out = Vec::with_capacity(e0.len());
        if !e0.is_empty() {
            out.push(self.normalisation.mean[2]);
        }
        for k in 0..e0.len().saturating_sub(1) {
            self.observe(&mut st, y[k]);
            out.push(self.step(&mut st, [e0[k], x[k]]));
        }
        Ok(out)
    }

    /// The network's own mode of use: one-step for an FNN, free-run for an RNN.
    ///
    /// # Errors
    /// When the slices differ in length.
    pub fn predict(&self, e0: &[f64], x: &[f64], y: &[f64]) -> Result<Vec<f64>, Error> {
        match self.spec.feedback {
            Feedback::SeriesParallel => self.one_step(e0, x, y),
            Feedback::Parallel => self.free_run(e0, x),
        }
    }

    /// The network as pretty JSON.
    ///
    /// # Errors
    /// Only if serialisation fails (non-string map keys; not expected).
    pub fn to_json(&self) -> Result<String, Error> {
        serde_json::to_string_pretty(self).map_err(|e| Error::data("network", e.to_string()))
    }

    /// A network from JSON, validated.
    ///
    /// # Errors
    /// [`Error::Data`] for malformed JSON, [`Error::InvalidParameter`] for invalid contents.
    pub fn from_json(source_name: &str, s: &str) -> Result<Self, Error> {
        let n: Self = serde_json::from_str(mrdamp_core::strip_bom(s))
            .map_err(|e| Error::data(source_name, e.to_string()))?;
        n.validate()?;
        Ok(n)
    }

    /// Reads and validates a network file.
    ///
    /// # Errors
    /// [`Error::Data`] when the file cannot be read or parsed.
    pub fn load(path: &Path) -> Result<Self, Error> {
        let name = path.display().to_string();
        let s = std::fs::read_to_string(path).map_err(|e| mrdamp_core::read_failure(&name, &e))?;
        Self::from_json(&name, &s)
    }
}

fn check_len(a: usize, b: usize, c: usize) -> Result<(), Error> {
    if a != b || a != c {
        return Err(Error::invalid("record lengths", format!("{a}, {b}, {c}"), "must be equal (samples)"));
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn stop_reasons_load_by_name_and_from_older_prose() {
        let stage = |stop: &str| {
            let text = format!(
                r#"{{"mode":"parallel","segment":20,"iterations":3,"stop":"{stop}","train_mse":0.1,"validation_mse":null}}"#
            );
            serde_json::from_str::<StageSummary>(&text).map(|s| s.stop)
        };
        assert_eq!(stage("iteration cap").unwrap(), TerminationReason::IterationCap);
        assert_eq!(
            stage("validation error rose 21 times (early stop)").unwrap(),
            TerminationReason::EarlyStop
        );
        assert_eq!(stage("mu 1.0e10 above mu_max").unwrap(), TerminationReason::DampingLimit);
        assert_eq!(stage("early-stop").unwrap(), TerminationReason::EarlyStop);
        assert!(stage("gave up").is_err());
        let s = StageSummary {
            mode: "parallel".into(),
            segment: 20,
            iterations: 3,
            stop: TerminationReason::SmallGradient,
            train_mse: 0.1,
            validation_mse: None,
            log: vec![],
        };
        let json = serde_json::to_string(&s).unwrap();
        assert!(json.contains(r#""stop":"small-gradient""#), "{json}");
        assert_eq!(serde_json::from_str::<StageSummary>(&json).unwrap(), s);
    }
}
