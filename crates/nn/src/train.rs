//! Training a NARX network: seeded Nguyen–Widrow initialisation, a series-parallel LM fit,
//! then (for an RNN) closed-loop LM stages over segments of growing length with derivatives
//! through the recurrence.

use mrdamp_core::Error;
use rand::RngExt;
use serde::{Deserialize, Serialize};

use faer::MatMut;
use mrdamp_optim::{IterationReport, LeastSquares, LmConfig};

use crate::mlp::Mlp;
use crate::narx::{Feedback, NarxSpec, Normalisation};
use crate::network::{IterationLog, Narx, Provenance, StageSummary};
use crate::problem::{Mode, NormData, Problem, split};
use mrdamp_records::DamperRecord;

/// What [`train_with_observer`] reports after each Levenberg–Marquardt iteration.
#[derive(Clone, Copy, Debug)]
pub struct TrainProgress<'a> {
    /// The stage: `series-parallel` or `parallel/<segment>`.
    pub stage: &'a str,
    /// The solver's report (costs are sums of squares in normalised units).
    pub report: &'a IterationReport,
    /// The iteration's log entry (mean squared errors).
    pub log: &'a IterationLog,
}

/// The training problem over a network's weights, as the optimiser sees it: residuals
/// `ŷ − y`, so `Jᵀr = −Jᵀe` with `e = y − ŷ`.
struct Weights<'a> {
    problem: &'a Problem<'a>,
    sizes: &'a [usize],
}

impl Weights<'_> {
    fn mlp(&self, theta: &[f64]) -> Mlp {
        Mlp { sizes: self.sizes.to_vec(), weights: theta.to_vec() }
    }
}

impl LeastSquares for Weights<'_> {
    fn parameter_count(&self) -> usize {
        Mlp::weight_count(self.sizes)
    }

    fn residual_count(&self) -> usize {
        self.problem.n_train()
    }

    fn cost(&self, theta: &[f64]) -> Option<f64> {
        Some(self.problem.sse(&self.mlp(theta), &self.problem.train))
    }

    fn normal_equations(&self, theta: &[f64], jtj: MatMut<'_, f64>, jtr: &mut [f64]) -> Option<f64> {
        let sse = self.problem.normal_equations(&self.mlp(theta), jtj, jtr);
        jtr.iter_mut().for_each(|g| *g = -*g);
        Some(sse)
    }

    fn validation_cost(&self, theta: &[f64]) -> Option<f64> {
        let n_val = self.problem.n_val();
        (n_val > 0).then(|| self.problem.sse(&self.mlp(theta), &self.problem.val) / n_val as f64)
    }
}

/// One closed-loop (parallel) training stage.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParallelStage {
    /// Segment length (samples): each segment starts from the recorded outputs and then runs
    /// on the network's own outputs for this many steps.
    pub segment: usize,
    /// LM iteration cap of the stage.
    pub iterations: usize,
}

/// Training settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainConfig {
    /// Seed of the initial weights and of the fed-back noise.
    pub seed: u64,
    /// LM iterations of the series-parallel (teacher-forced) stage.
    pub series_parallel_iterations: usize,
    /// Standard deviation (normalised units) of Gaussian noise added to the fed-back output
    /// taps in the series-parallel stage of an RNN (0 for none). Never applied to an FNN.
    ///
    /// It decides whether an RNN survives free run. With little noise (0.02) the
    /// teacher-forced fit leans on its own past outputs (a smooth signal is best predicted
    /// by extrapolating it), which is a marginally unstable recurrence: on the Table 5.1
    /// record the inverse RNN's closed-loop stages then stalled (μ above `damping_max`) with a
    /// hold-out free-run MSE of 0.22, and its two-step force error was 15–55 %. With 0.3
    /// the fit must use the exogenous inputs, the closed-loop stages converge (hold-out
    /// MSE 0.0044) and the two-step force error is 2–8 %; the direct RNN's hold-out MSE
    /// falls from 0.0028 (0.02) and 0.00086 (0.1) to 0.00048 (0.3).
    pub feedback_noise: f64,
    /// Closed-loop stages of an RNN, in order (ignored for an FNN).
    pub parallel_stages: Vec<ParallelStage>,
    /// Fraction of the record held out for early stopping (blocks spread evenly).
    pub validation_fraction: f64,
    /// Block length (samples) of the hold-out split.
    pub validation_block: usize,
    /// LM settings (its `max_iterations` is replaced by each stage's cap).
    pub lm: LmConfig,
    /// Threads for the `JᵀJ` products (1 = sequential, 2 = two halves of the output;
    /// results are bit-identical either way).
    pub threads: usize,
}

impl TrainConfig {
    /// Settings for the full-size networks: 60 series-parallel iterations with fed-back
    /// noise 0.3, then closed-loop stages of 20, 100, 500 and 2000 samples with at most 30,
    /// 40, 60 and 100 iterations; early stopping after 20 iterations without a better
    /// hold-out error.
    pub fn standard(seed: u64) -> Self {
        Self {
            seed,
            series_parallel_iterations: 60,
            feedback_noise: 0.3,
            parallel_stages: vec![
                ParallelStage { segment: 20, iterations: 30 },
                ParallelStage { segment: 100, iterations: 40 },
                ParallelStage { segment: 500, iterations: 60 },
                ParallelStage { segment: 2000, iterations: 100 },
            ],
            validation_fraction: 0.15,
            validation_block: 1000,
            lm: LmConfig { max_fail: 20, ..LmConfig::default() },
            threads: 2,
        }
    }

    /// Checks fractions, block length and thread count.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the field.
    pub fn validate(&self) -> Result<(), Error> {
        mrdamp_core::ensure_range("validation_fraction", self.validation_fraction, 0.0, 0.5, "fraction")?;
        mrdamp_core::ensure_non_negative("feedback_noise", self.feedback_noise, "normalised units")?;
        if self.validation_block == 0 {
            return Err(Error::invalid("validation_block", 0, "must be >= 1 (samples)"));
        }
        if let Some(s) = self.parallel_stages.iter().find(|s| s.segment == 0) {
            return Err(Error::invalid("parallel_stages.segment", s.segment, "must be >= 1 (samples)"));
        }
        Ok(())
    }
}

/// Trains a network of structure `spec` on `record` (Δ must equal `spec.dt`); `data` names
/// the record for the provenance.
///
/// # Errors
/// Invalid spec, config or record (too short, constant channel, wrong Δ).
pub fn train(spec: NarxSpec, record: &DamperRecord, data: &str, cfg: &TrainConfig) -> Result<Narx, Error> {
    train_with_observer(spec, record, data, cfg, &mut |_| {})
}

/// [`train`], calling `observer` after every Levenberg–Marquardt iteration (for progress
/// display; the library itself prints nothing).
///
/// # Errors
/// As [`train`].
pub fn train_with_observer(
    spec: NarxSpec,
    record: &DamperRecord,
    data: &str,
    cfg: &TrainConfig,
    observer: &mut dyn FnMut(&TrainProgress<'_>),
) -> Result<Narx, Error> {
    train_scored(spec, record, None, data, cfg, observer)
}

/// [`train_with_observer`] with only the samples `k` where `scored[k]` in the error (all of
/// them for `None`; `mrdamp train` leaves out saturated samples and gaps, see
/// [`mrdamp_records::DataQuality::scored`]). In every stage, series-parallel and closed-loop,
/// the residual predicting an unscored sample enters neither the Levenberg–Marquardt error
/// nor its Jacobian, nor the early-stopping validation error, nor the training NRMSEs of the
/// provenance; the network still runs through such samples (in closed loop on its own
/// outputs). The mask is per sample, whatever the direction: a sample whose force is
/// clipped is a bad target for a direct network and a bad input for an inverse one. The
/// normalisation still uses every sample.
///
/// # Errors
/// As [`train`], and when `scored` is not as long as the record or scores fewer samples than
/// the record must have.
pub fn train_scored(
    spec: NarxSpec,
    record: &DamperRecord,
    scored: Option<&[bool]>,
    data: &str,
    cfg: &TrainConfig,
    observer: &mut dyn FnMut(&TrainProgress<'_>),
) -> Result<Narx, Error> {
    spec.validate()?;
    cfg.validate()?;
    record.validate()?;
    if (record.dt - spec.dt).abs() > 1e-9 * spec.dt {
        return Err(Error::invalid(
            "record.dt",
            record.dt,
            format!("must equal the network's dt = {} s", spec.dt),
        ));
    }
    let min_len = 4 * spec.inputs().max(cfg.validation_block.min(100));
    if record.len() < min_len {
        return Err(Error::invalid("record.len", record.len(), format!("must be >= {min_len} samples")));
    }
    if let Some(m) = scored {
        if m.len() != record.len() {
            return Err(Error::invalid(
                "scored.len",
                m.len(),
                format!("must equal record.len = {}", record.len()),
            ));
        }
        let n = m.iter().filter(|&&s| s).count();
        if n < min_len {
            return Err(Error::invalid("scored samples", n, format!("must be >= {min_len} samples")));
        }
    }
    let (e0, x, y) = spec.direction.channels(record);
    let norm = Normalisation::fit(e0, x, y)?;
    let mut net = Narx::zeros(spec, norm)?;
    nguyen_widrow(&mut net.mlp, cfg.seed);

    let yn: Vec<f64> = y.iter().map(|&v| norm.to_norm(2, v)).collect();
    let mut nd = NormData {
        e0: e0.iter().map(|&v| norm.to_norm(0, v)).collect(),
        x: x.iter().map(|&v| norm.to_norm(1, v)).collect(),
        y_fb: yn.clone(),
        y: yn,
        scored: scored.map(<[bool]>::to_vec),
    };
    let rnn = net.spec.feedback == Feedback::Parallel;
    if rnn && cfg.feedback_noise > 0.0 {
        let mut rng = mrdamp_signal::stream(cfg.seed, "nn-feedback-noise");
        for (fb, t) in nd.y_fb.iter_mut().zip(&nd.y) {
            *fb = t + cfg.feedback_noise * mrdamp_signal::standard_normal(&mut rng);
        }
    }
    let n_pred = record.len() - 1;
    let mut stages = Vec::new();
    let mut iterations = 0;
    let mut run =
        |mode: Mode, seg: usize, iters: usize, nd: &NormData, mlp: &mut Mlp, stages: &mut Vec<_>| {
            let (train, val) = split(n_pred, cfg.validation_block, cfg.validation_fraction, seg);
            let problem = Problem {
                n_exo: net.spec.exogenous_taps,
                n_out: net.spec.output_taps,
                data: nd,
                train,
                val,
                mode,
                threads: cfg.threads,
            };
            let lm = LmConfig { max_iterations: iters, ..cfg.lm.clone() };
            let label = match mode {
                Mode::SeriesParallel => "series-parallel".to_string(),
                Mode::Parallel => format!("parallel/{seg}"),
            };
            let n_train = problem.n_train().max(1) as f64;
            let weights = Weights { problem: &problem, sizes: &mlp.sizes };
            let mut log = Vec::new();
            let result = mrdamp_optim::lm::minimise(&weights, &mlp.weights, &lm, &mut |rep| {
                let entry = IterationLog {
                    iteration: rep.iteration,
                    mu: rep.damping,
                    train_mse: rep.cost / n_train,
                    validation_mse: rep.validation_cost.filter(|v| v.is_finite()),
                    seconds: rep.seconds,
                };
                observer(&TrainProgress { stage: &label, report: rep, log: &entry });
                log.push(entry);
            });
            // The problem is always evaluable (a non-finite error is a stop reason), so
            // `None` cannot occur; keep the weights unchanged if it did.
            let Some(r) = result else { return };
            mlp.weights = r.theta;
            iterations += log.len();
            stages.push(StageSummary {
                mode: if mode == Mode::Parallel { "parallel".into() } else { "series-parallel".into() },
                segment: if mode == Mode::Parallel { seg } else { 0 },
                iterations: log.len(),
                stop: r.reason,
                train_mse: r.cost / n_train,
                validation_mse: r.validation_cost.filter(|v| v.is_finite()),
                log,
            });
        };
    run(
        Mode::SeriesParallel,
        cfg.validation_block,
        cfg.series_parallel_iterations,
        &nd,
        &mut net.mlp,
        &mut stages,
    );
    if rnn {
        nd.y_fb.clone_from(&nd.y);
        for st in &cfg.parallel_stages {
            run(Mode::Parallel, st.segment, st.iterations, &nd, &mut net.mlp, &mut stages);
        }
    }
    let one = net.one_step(e0, x, y)?;
    let free = net.free_run(e0, x)?;
    let mut prov =
        Provenance { data: data.to_string(), seed: cfg.seed, iterations, stages, ..Provenance::default() };
    prov.errors.insert("train_one_step_nrmse".into(), crate::prediction_nrmse_scored(&one, y, scored)?);
    prov.errors.insert("train_free_run_nrmse".into(), crate::prediction_nrmse_scored(&free, y, scored)?);
    net.provenance = prov;
    Ok(net)
}

/// Nguyen–Widrow initialisation of every tanh layer (row norms `0.7·S^(1/R)`, biases spread
/// over `±` that), small uniform output weights; seeded by the stream `nn-init`.
pub fn nguyen_widrow(mlp: &mut Mlp, seed: u64) {
    let mut rng = mrdamp_signal::stream(seed, "nn-init");
    let nl = mlp.sizes.len() - 1;
    let mut off = 0;
    for l in 1..=nl {
        let (nin, nout) = (mlp.sizes[l - 1], mlp.sizes[l]);
        let (w, rest) = mlp.weights[off..].split_at_mut(nout * nin);
        let b = &mut rest[..nout];
        if l < nl {
            let beta = 0.7 * (nout as f64).powf(1.0 / nin as f64);
            for i in 0..nout {
                let row = &mut w[i * nin..(i + 1) * nin];
                row.iter_mut().for_each(|v| *v = rng.random_range(-1.0..1.0));
                let norm = row.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-12);
                row.iter_mut().for_each(|v| *v *= beta / norm);
                // Biases evenly spread over [−β, β], as MATLAB's initnw, with a random sign.
                let frac = if nout > 1 { 2.0 * i as f64 / (nout - 1) as f64 - 1.0 } else { 0.0 };
                b[i] = beta * frac * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            }
        } else {
            let s = 1.0 / (nin as f64).sqrt();
            w.iter_mut().for_each(|v| *v = s * rng.random_range(-1.0..1.0));
            b.iter_mut().for_each(|v| *v = 0.0);
        }
        off += nout * (nin + 1);
    }
}
