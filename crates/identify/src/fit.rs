//! The output-error fit: global differential evolution, then Levenberg–Marquardt.

use std::collections::BTreeMap;
use std::time::Instant;

use mrdamp_bouc_wen::ParametricModel;
use mrdamp_core::{Error, ensure_positive};
use serde::{Deserialize, Serialize};

use crate::model::{
    ModelKind, ParamSpec, Sign, Substeps, from_values, model_substeps, replay_model, replay_model_scheduled,
    specs, voltage_parameters,
};
use mrdamp_optim::{
    DeConfig, ForwardDifference, GenerationReport, IterationReport, LmConfig, LmResult, Strategy,
    central_difference_jacobian, de, dense, lm,
};
use mrdamp_records::{DamperRecord, DataQuality, QualityConfig, assess};

/// Settings of one identification.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitConfig {
    /// The model to fit.
    pub model: ModelKind,
    /// Fraction of the record, at its end, held out for validation (`0 ≤ holdout < 1`).
    pub holdout: f64,
    /// Seed of the global stage's random stream (`identify/de`).
    pub seed: u64,
    /// The value at which the hysteresis scale `A` is held (Bouc-Wen models). The models
    /// are invariant under `z → s·z, A → s·A, α → α/s, β → β/s^(n−1), γ → γ/s^(n−1)`, so
    /// one of these must be fixed for the others to be identifiable; Table 4.1 has 58.
    pub a_gauge: f64,
    /// Fit the exponent `n` too; otherwise it is held at 2 (Table 4.1, Spencer et al. 1997).
    pub fit_n: bool,
    /// Further parameters held at given values, by name.
    pub fixed: Vec<(String, f64)>,
    /// Time (s) at the start of the record excluded from the residual while the model's
    /// internal states forget their rest initial condition.
    pub warmup: f64,
    /// Global stage settings.
    pub de: DeConfig,
    /// Length (s) of the start of the fit part on which the global stage scores candidates.
    pub de_duration: f64,
    /// Local stage settings.
    pub lm: LmConfig,
    /// Relative forward-difference step of the local stage's Jacobian (θ units).
    pub jacobian_step: f64,
    /// Local fits started from the best distinct global candidates (each polished on the
    /// global stage's segment; the best of them is then fitted on the whole fit part).
    pub starts: usize,
    /// Most Levenberg–Marquardt iterations of each start's polish on the global stage's
    /// segment: enough to rank the starts (the best then continues on the whole fit part
    /// for up to `lm.max_iterations`).
    #[serde(default = "default_polish_iterations")]
    pub polish_iterations: usize,
    /// Integration accuracy target `h·λ` of the local stage, at each sample interval's own
    /// speed (see [`Substeps::Local`]); the global stage uses twice this.
    pub h_lambda: f64,
    /// Most RK4 sub-steps per sample.
    pub max_substeps: usize,
    /// Score saturated samples too (see [`mrdamp_records::assess`]); by default they are
    /// left out of the residual and the error figures.
    #[serde(default)]
    pub keep_saturated: bool,
}

fn default_polish_iterations() -> usize {
    20
}

impl FitConfig {
    /// The defaults for `model`: no hold-out, seed 1, `A = 58`, `n = 2`, no warm-up, a global
    /// stage of 48 members × 100 generations on the first 4 s, four local starts polished for
    /// up to 20 iterations each (on the Dyke record the four reached the same cost to
    /// 2·10⁻⁴ and their ranking after 20 iterations named the same best as after 60), `h·λ ≤ 0.5`,
    /// local fits ending at a relative cost decrease below 10⁻⁶.
    pub fn new(model: ModelKind) -> Self {
        Self {
            model,
            holdout: 0.0,
            seed: 1,
            a_gauge: 58.0,
            fit_n: false,
            fixed: Vec::new(),
            warmup: 0.0,
            de: DeConfig {
                population: 48,
                generations: 100,
                strategy: Strategy::CurrentToBest,
                ..DeConfig::default()
            },
            de_duration: 4.0,
            // A relative cost decrease below 10⁻⁶ ends a local fit: on the whole Dyke record
            // the fit of the best start lowered its SSR by < 10⁻⁵ (relative) in 55 further
            // iterations with 10⁻¹⁰, i.e. NRMSE changes below 5·10⁻⁶, at 13 replays each.
            lm: LmConfig { ftol: 1e-6, ..LmConfig::marquardt() },
            jacobian_step: 1e-6,
            starts: 4,
            polish_iterations: default_polish_iterations(),
            h_lambda: 0.5,
            max_substeps: 200,
            keep_saturated: false,
        }
    }

    /// Checks the settings.
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.holdout.is_finite() && (0.0..1.0).contains(&self.holdout)) {
            return Err(Error::invalid("holdout", self.holdout, "must be within [0, 1) (fraction)"));
        }
        ensure_positive("a_gauge", self.a_gauge, "dimensionless")?;
        ensure_positive("de_duration", self.de_duration, "s")?;
        ensure_positive("h_lambda", self.h_lambda, "dimensionless")?;
        ensure_positive("jacobian_step", self.jacobian_step, "θ units")?;
        if !(self.warmup.is_finite() && self.warmup >= 0.0) {
            return Err(Error::invalid("warmup", self.warmup, "must be finite and >= 0 (s)"));
        }
        if self.polish_iterations == 0 {
            return Err(Error::invalid("polish_iterations", 0, "must be >= 1"));
        }
        if self.de.population < 4 {
            return Err(Error::invalid("de.population", self.de.population, "must be >= 4"));
        }
        if !(1..=10_000).contains(&self.max_substeps) {
            return Err(Error::invalid("max_substeps", self.max_substeps, "must be within [1, 10000]"));
        }
        Ok(())
    }
}

/// What an identification found.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitResult {
    /// The fitted model: serialised as `"model"` and `"parameters"`, the parameter-file
    /// format ([`ParametricModel::from_json_str`] loads the whole result).
    #[serde(flatten)]
    pub model: ParametricModel,
    /// Standard error of each parameter (its unit), `σ·sqrt(diag (JᵀJ)⁻¹)` with `J` the
    /// Jacobian of the residual at the optimum and `σ² = SSR/(N − p)`; `null` for a held
    /// parameter or when `JᵀJ` is numerically singular.
    pub standard_errors: BTreeMap<String, Option<f64>>,
    /// The parameters held fixed (not fitted).
    pub fixed: Vec<String>,
    /// Positive parameters the fit drove to ≈ 0 (below 10⁻⁶ of their search box's lower
    /// end): the data do not support them; no standard error.
    pub at_zero: Vec<String>,
    /// NRMSE `rms(F̂ − F)/rms(F)` on the fitted part (after the warm-up), a fraction.
    pub nrmse_fit: f64,
    /// NRMSE on the held-out part (the model replayed through the whole record, scored on
    /// the hold-out samples only); `null` without a hold-out.
    pub nrmse_holdout: Option<f64>,
    /// Samples scored in the fit.
    pub samples_fit: usize,
    /// Samples in the hold-out part.
    pub samples_holdout: usize,
    /// Residual standard deviation σ (N).
    pub residual_std: f64,
    /// The most RK4 sub-steps of any sample interval in the final replay (each interval has
    /// as many as `h·λ` at its own speed needs, see [`Substeps::Local`]).
    pub substeps: usize,
    /// NRMSE of the best global candidate on the global stage's segment.
    pub global_nrmse: f64,
    /// Cost evaluations of the global stage.
    pub global_evaluations: usize,
    /// Levenberg–Marquardt iterations of the best local start.
    pub lm_iterations: usize,
    /// Wall time of the whole identification (s).
    pub wall_time: f64,
    /// The record's sensor defects, and whether saturated samples were left out.
    pub data_quality: DataQuality,
    /// The settings used.
    pub config: FitConfig,
}

/// Maps the free internal coordinates θ to the full physical parameter vector.
#[derive(Clone, Debug)]
struct Codec {
    kind: ModelKind,
    base: Vec<f64>,
    free: Vec<usize>,
    specs: Vec<ParamSpec>,
    scale: Vec<f64>,
}

impl Codec {
    fn phys(&self, theta: &[f64]) -> Vec<f64> {
        let mut p = self.base.clone();
        for (t, &i) in theta.iter().zip(&self.free) {
            p[i] = match self.specs[i].sign {
                Sign::Positive => t.exp(),
                Sign::Signed => t * self.scale[i],
            };
        }
        p
    }
    /// `∂p_i/∂θ` for free parameter `i` at `p_i`.
    fn dp_dtheta(&self, i: usize, p: f64) -> f64 {
        match self.specs[i].sign {
            Sign::Positive => p,
            Sign::Signed => self.scale[i],
        }
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let f = |i: usize, v: f64| match self.specs[i].sign {
            Sign::Positive => v.ln(),
            Sign::Signed => v / self.scale[i],
        };
        let lo = self.free.iter().map(|&i| f(i, self.specs[i].lo)).collect();
        let hi = self.free.iter().map(|&i| f(i, self.specs[i].hi)).collect();
        (lo, hi)
    }
    fn model(&self, theta: &[f64]) -> ParametricModel {
        from_values(self.kind, &self.phys(theta))
    }
}

fn codec(cfg: &FitConfig, fit: &DamperRecord) -> Result<Codec, Error> {
    let sp = specs(cfg.model, fit, cfg.a_gauge);
    let mut base: Vec<f64> = sp.iter().map(|s| (s.lo * s.hi).abs().sqrt()).collect();
    let mut held: Vec<(String, f64)> = Vec::new();
    if cfg.model != ModelKind::Bingham {
        held.push(("a".into(), cfg.a_gauge));
        if !cfg.fit_n {
            held.push(("n".into(), 2.0));
        }
    }
    if fit.voltage_span() < crate::model::CONSTANT_VOLTAGE_SPAN {
        // A constant voltage cannot separate `c0a` from `c0b·u` nor reveal η.
        for &name in voltage_parameters(cfg.model) {
            held.push((name.into(), if name == "eta" { 190.0 } else { 0.0 }));
        }
    }
    held.extend(cfg.fixed.iter().cloned());
    let mut is_free = vec![true; sp.len()];
    for (name, v) in &held {
        let Some(i) = sp.iter().position(|s| s.name == name) else {
            let names: Vec<&str> = sp.iter().map(|s| s.name).collect();
            return Err(Error::invalid(
                "fixed",
                name,
                format!("must name a parameter of {}: {names:?}", cfg.model.name()),
            ));
        };
        if !v.is_finite() {
            return Err(Error::invalid(name.as_str(), v, "must be finite"));
        }
        base[i] = *v;
        is_free[i] = false;
    }
    let scale = sp.iter().map(|s| s.lo.abs().max(s.hi.abs()) / 20.0).collect();
    let free = (0..sp.len()).filter(|&i| is_free[i]).collect();
    Ok(Codec { kind: cfg.model, base, free, specs: sp, scale })
}

fn distinct(a: &[f64], b: &[f64], lo: &[f64], hi: &[f64]) -> bool {
    a.iter().zip(b).zip(lo.iter().zip(hi)).any(|((x, y), (l, h))| (x - y).abs() > 0.05 * (h - l))
}

/// What [`identify_with_observer`] reports while it works.
#[derive(Clone, Copy, Debug)]
pub enum FitProgress<'a> {
    /// A generation of the global stage finished.
    Global(&'a GenerationReport),
    /// A Levenberg–Marquardt iteration of the local stage finished; `stage` says which fit
    /// (`polish <start>` on the global stage's segment, or `fit` on the whole fit part).
    Local {
        /// Which local fit.
        stage: &'a str,
        /// The solver's report (costs in N²).
        report: &'a IterationReport,
    },
}

/// Fits `cfg.model` to `rec`: the first `1 − holdout` of the samples are fitted, the rest
/// validate. See the crate documentation for the method.
///
/// # Errors
/// [`Error::InvalidParameter`] for bad settings or a record too short for the split;
/// [`Error::Data`] when no candidate of the global stage can be replayed over the record.
pub fn identify(rec: &DamperRecord, cfg: &FitConfig) -> Result<FitResult, Error> {
    identify_with_observer(rec, cfg, &mut |_| {})
}

/// [`identify`], calling `observer` after every generation and iteration (for progress
/// display; the library itself prints nothing).
///
/// # Errors
/// As [`identify`].
pub fn identify_with_observer(
    rec: &DamperRecord,
    cfg: &FitConfig,
    observer: &mut dyn FnMut(&FitProgress<'_>),
) -> Result<FitResult, Error> {
    let start = Instant::now();
    cfg.validate()?;
    rec.validate()?;
    let split = rec.split_index(cfg.holdout)?;
    let fit = rec.slice(0..split);
    let fitted_duration = split as f64 * rec.dt;
    if cfg.warmup > 0.5 * fitted_duration {
        return Err(Error::invalid(
            "warmup",
            format!("{} s", cfg.warmup),
            format!(
                "must leave at least half of the fitted part of the record: <= {:.3} s (the fitted part lasts {:.3} s)",
                0.5 * fitted_duration,
                fitted_duration
            ),
        ));
    }
    let warm = ((cfg.warmup / rec.dt).round() as usize).min(split.saturating_sub(3));
    let mut data_quality = assess(rec, &QualityConfig::default());
    let scored = data_quality.scored(!cfg.keep_saturated);
    let codec = codec(cfg, &fit)?;
    let (lo, hi) = codec.bounds();

    // Global stage on the first `de_duration` seconds.
    let n_de = (((cfg.de_duration / rec.dt).round() as usize).max(warm + 3)).min(split);
    let seg = fit.slice(0..n_de);
    let seg_ref: f64 =
        seg.force.iter().zip(&scored).skip(warm).filter(|(_, s)| **s).map(|(f, _)| f * f).sum::<f64>();
    let seg_ref = seg_ref.max(1e-300);
    let de_sub = Substeps::Local { h_lambda: 2.0 * cfg.h_lambda, min: 2, max: cfg.max_substeps / 2 + 1 };
    let cost = |theta: &[f64]| -> f64 {
        match replay_model(&codec.model(theta), &seg, de_sub) {
            Ok((f, _)) => {
                residuals(&f, &seg.force, &scored, warm).iter().map(|r| r * r).sum::<f64>() / seg_ref
            }
            Err(_) => f64::INFINITY,
        }
    };
    let mut rng = mrdamp_signal::stream(cfg.seed, "identify/de");
    let global = if codec.free.is_empty() {
        de::DeResult { members: vec![Vec::new()], costs: vec![cost(&[])], evaluations: 1 }
    } else {
        de::minimise_observed(cost, &lo, &hi, &cfg.de, &mut rng, &mut |g| observer(&FitProgress::Global(g)))
    };
    if !global.costs[0].is_finite() {
        return Err(Error::data(
            "identify",
            "no candidate of the global stage could be replayed over the record",
        ));
    }

    // Local stage from the best distinct candidates, on the whole fit part.
    let mut starts: Vec<&Vec<f64>> = Vec::new();
    for (m, c) in global.members.iter().zip(&global.costs) {
        if starts.len() >= cfg.starts.max(1) || !c.is_finite() {
            break;
        }
        if starts.iter().all(|s| distinct(s, m, &lo, &hi)) {
            starts.push(m);
        }
    }
    // The sub-steps of each sample interval are chosen at the start of a local fit and held
    // while it runs (a count that moved with θ would make the residuals jump under the
    // finite differences).
    let schedule = |t: &[f64], data: &DamperRecord| {
        model_substeps(&codec.model(t), data, cfg.h_lambda, 4, cfg.max_substeps).ok()
    };
    let polish_lm = LmConfig { max_iterations: cfg.polish_iterations, ..cfg.lm.clone() };
    let mut local = |data: &DamperRecord,
                     theta0: &[f64],
                     stage: &str,
                     lm_cfg: &LmConfig|
     -> Option<(LmResult, Vec<usize>)> {
        let mut sub = schedule(theta0, data)?;
        let mut theta = theta0.to_vec();
        let mut best = None;
        for _ in 0..2 {
            let resid = |t: &[f64]| -> Option<Vec<f64>> {
                let f = replay_model_scheduled(&codec.model(t), data, &sub).ok()?;
                Some(residuals(&f, &data.force, &scored, warm))
            };
            let problem = ForwardDifference::new(resid, theta.len(), data.len() - warm, cfg.jacobian_step);
            let r = lm::minimise(&problem, &theta, lm_cfg, &mut |report| {
                observer(&FitProgress::Local { stage, report })
            })?;
            theta = r.theta.clone();
            // Re-fit once if the optimum is stiffer than the sub-steps chosen at the start.
            let need = schedule(&theta, data)?;
            let stiffer = need.iter().zip(&sub).any(|(n, s)| n > s);
            let merged = need.iter().zip(&sub).map(|(n, s)| *n.max(s)).collect();
            best = Some((r, sub));
            if !stiffer {
                break;
            }
            sub = merged;
        }
        best
    };
    // Every start is polished on the global stage's segment (cheap); the best of them is
    // then fitted on the whole fit part.
    let polished = if n_de < split {
        starts
            .iter()
            .enumerate()
            .filter_map(|(i, s)| local(&seg, s, &format!("polish {}", i + 1), &polish_lm))
            .min_by(|a, b| a.0.cost.total_cmp(&b.0.cost))
            .map(|(r, _)| r.theta)
            .into_iter()
            .collect::<Vec<_>>()
    } else {
        starts.iter().map(|s| s.to_vec()).collect()
    };
    let (best, sub) = polished
        .iter()
        .filter_map(|s| local(&fit, s, "fit", &cfg.lm))
        .min_by(|a, b| a.0.cost.total_cmp(&b.0.cost))
        .ok_or_else(|| Error::data("identify", "every local fit failed to replay the record"))?;

    // Standard errors from a central-difference Jacobian at the optimum.
    let theta = &best.theta;
    let model = codec.model(theta);
    model.validate()?;
    let resid = |t: &[f64]| -> Option<Vec<f64>> {
        let f = replay_model_scheduled(&codec.model(t), &fit, &sub).ok()?;
        Some(residuals(&f, &fit.force, &scored, warm))
    };
    let n_res = scored[warm..split].iter().filter(|s| **s).count();
    let dof = n_res.saturating_sub(codec.free.len()).max(1);
    let sigma2 = best.cost / dof as f64;
    let jacobian = central_difference_jacobian(&resid, theta, 1e-5);
    let phys = codec.phys(theta);
    // A positive parameter driven far below its search box (to ~0: the data want it absent)
    // has no influence and would make JᵀJ singular; it is reported in `at_zero` and left out
    // of the covariance of the others.
    let at_zero: Vec<usize> = (0..theta.len())
        .filter(|&j| {
            let i = codec.free[j];
            codec.specs[i].sign == Sign::Positive && phys[i] < 1e-6 * codec.specs[i].lo
        })
        .collect();
    let kept: Vec<usize> = (0..theta.len()).filter(|j| !at_zero.contains(j)).collect();
    let inv = jacobian.as_ref().and_then(|j| {
        let sub = faer::Mat::from_fn(j.nrows(), kept.len(), |r, c| j[(r, kept[c])]);
        dense::inverse_normal(sub.as_ref())
    });
    let mut standard_errors = BTreeMap::new();
    for (i, s) in codec.specs.iter().enumerate() {
        let se = codec.free.iter().position(|&f| f == i).and_then(|j| {
            let inv = inv.as_ref()?;
            let k = kept.iter().position(|&q| q == j)?;
            Some(codec.dp_dtheta(i, phys[i]).abs() * (sigma2 * inv[(k, k)]).sqrt())
        });
        standard_errors.insert(s.name.to_string(), se);
    }
    let at_zero = at_zero.iter().map(|&j| codec.specs[codec.free[j]].name.to_string()).collect();
    let fixed = (0..codec.specs.len())
        .filter(|i| !codec.free.contains(i))
        .map(|i| codec.specs[i].name.into())
        .collect();

    // Scores.
    // The whole record: the fit part with the fit's own sub-steps, the hold-out with the
    // model's at its local speed.
    let mut sub_all = model_substeps(&model, rec, cfg.h_lambda, 4, cfg.max_substeps)?;
    for (a, s) in sub_all.iter_mut().zip(&sub) {
        *a = (*a).max(*s);
    }
    let f_all = replay_model_scheduled(&model, rec, &sub_all)?;
    let nrmse_fit = scored_nrmse(&f_all, &rec.force, &scored, warm..split)?;
    let nrmse_holdout = if split < rec.len() {
        Some(scored_nrmse(&f_all, &rec.force, &scored, split..rec.len())?)
    } else {
        None
    };
    Ok(FitResult {
        model,
        standard_errors,
        fixed,
        at_zero,
        nrmse_fit,
        nrmse_holdout,
        samples_fit: n_res,
        samples_holdout: scored[split..].iter().filter(|s| **s).count(),
        residual_std: sigma2.sqrt(),
        substeps: sub_all.iter().copied().max().unwrap_or(4),
        global_nrmse: global.costs[0].sqrt(),
        global_evaluations: global.evaluations,
        lm_iterations: best.iterations,
        wall_time: start.elapsed().as_secs_f64(),
        data_quality,
        config: cfg.clone(),
    })
}

/// The NRMSE of `model` replayed over the whole of `rec` from rest, scored after
/// `warmup` seconds, and the number of samples scored.
///
/// # Errors
/// The model's validation error, [`Error::Diverged`], or [`Error::InvalidParameter`] when
/// the warm-up leaves fewer than 1 sample or the measured force is identically zero.
pub fn evaluate(model: &ParametricModel, rec: &DamperRecord, warmup: f64) -> Result<(f64, usize), Error> {
    let e = evaluate_scored(model, rec, warmup, false)?;
    Ok((e.nrmse, e.samples))
}

/// The score of a model on a record: [`evaluate_scored`]'s answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// NRMSE `rms(F̂ − F)/rms(F)` over the scored samples, a fraction.
    pub nrmse: f64,
    /// Samples scored.
    pub samples: usize,
    /// The record's sensor defects, and whether saturated samples were left out.
    pub data_quality: DataQuality,
}

/// [`evaluate`], leaving saturated samples out of the score unless `keep_saturated`.
///
/// # Errors
/// As [`evaluate`].
pub fn evaluate_scored(
    model: &ParametricModel,
    rec: &DamperRecord,
    warmup: f64,
    keep_saturated: bool,
) -> Result<Evaluation, Error> {
    model.validate()?;
    let warm = (warmup / rec.dt).round() as usize;
    if !(warmup.is_finite() && warmup >= 0.0) || warm >= rec.len() {
        return Err(Error::invalid("warmup", warmup, format!("must be within [0, {}) (s)", rec.duration())));
    }
    let sub = Substeps::Auto { h_lambda: 0.5, min: 4, max: 200 };
    let (f, _) = replay_model(model, rec, sub)?;
    let mut data_quality = assess(rec, &QualityConfig::default());
    let scored = data_quality.scored(!keep_saturated);
    let nrmse = scored_nrmse(&f, &rec.force, &scored, warm..rec.len())?;
    Ok(Evaluation { nrmse, samples: scored[warm..].iter().filter(|s| **s).count(), data_quality })
}

/// `F̂ − F` from sample `warm` on, zero where a sample is not `scored` (so that a left-out
/// sample weighs nothing and the residual vector keeps its length).
fn residuals(model_force: &[f64], measured: &[f64], scored: &[bool], warm: usize) -> Vec<f64> {
    let pairs = model_force.iter().zip(measured).zip(scored).skip(warm);
    pairs.map(|((f, m), s)| if *s { f - m } else { 0.0 }).collect()
}

/// The NRMSE of `model_force` against `measured` over the scored samples of `range`.
fn scored_nrmse(
    model_force: &[f64],
    measured: &[f64],
    scored: &[bool],
    range: std::ops::Range<usize>,
) -> Result<f64, Error> {
    let keep = |v: &[f64]| -> Vec<f64> { range.clone().filter(|&k| scored[k]).map(|k| v[k]).collect() };
    mrdamp_signal::nrmse(&keep(model_force), &keep(measured))
}
