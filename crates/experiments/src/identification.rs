//! Parametric identification studies (thesis §2.3.1): fitting the modified Bouc-Wen,
//! Bouc-Wen and Bingham models to virtual-rig records of the Table 4.1 damper, where the
//! true parameters are known, and to the real Dyke (1996) white-noise test.

use std::path::Path;

use mrdamp_bouc_wen::{ModifiedBoucWenParams, ParametricModel};
use mrdamp_core::Error;
use mrdamp_identify::{FitConfig, FitResult, ModelKind, Substeps, identify, replay_model};
use mrdamp_records::{ColumnMap, DamperRecord, Units, read_csv};
use mrdamp_rig::{Program, Rig, RigConfig};
use serde::{Deserialize, Serialize};

/// One fitted parameter beside its true (or published) value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParameterRow {
    /// Parameter name.
    pub name: String,
    /// Fitted value (SI).
    pub fitted: f64,
    /// Its standard error (SI); `None` when held.
    pub standard_error: Option<f64>,
    /// The reference value (SI): the truth for rig records, the published value for the
    /// Dyke record's modified Bouc-Wen fit; `None` when unknown.
    pub reference: Option<f64>,
    /// `fitted/reference − 1`.
    pub relative_error: Option<f64>,
    /// `(fitted − reference)/standard_error`.
    pub z: Option<f64>,
}

fn rows(fit: &FitResult, reference: Option<&ParametricModel>) -> Vec<ParameterRow> {
    let refs: Vec<Option<f64>> = match reference {
        Some(m) => m.named().into_iter().map(|(_, v)| Some(v)).collect(),
        None => vec![None; fit.model.named().len()],
    };
    fit.model
        .named()
        .into_iter()
        .zip(refs)
        .map(|((name, fitted), reference)| {
            let standard_error = fit.standard_errors.get(name).copied().flatten();
            ParameterRow {
                name: name.to_string(),
                fitted,
                standard_error,
                reference,
                relative_error: reference.map(|r| fitted / r - 1.0),
                z: reference.zip(standard_error).map(|(r, s)| (fitted - r) / s),
            }
        })
        .collect()
}

/// One fit of a study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitSummary {
    /// What was fitted to what.
    pub label: String,
    /// Parameters beside their references.
    pub parameters: Vec<ParameterRow>,
    /// The full result (parameter file, standard errors, NRMSEs, wall time).
    pub fit: FitResult,
}

/// Settings of [`rig_recovery`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigRecoveryConfig {
    /// Seconds of the Table 5.1 program used (fit part + hold-out).
    pub seconds: f64,
    /// Hold-out fraction at the end.
    pub holdout: f64,
    /// Seed of the Table 5.1 program.
    pub program_seed: u64,
    /// Fit settings (the model field is set per fit).
    pub fit: FitConfig,
}

impl Default for RigRecoveryConfig {
    /// 25 s of Table 5.1 with the last 20 % held out: a 20 s fit record at 1 kHz.
    fn default() -> Self {
        Self { seconds: 25.0, holdout: 0.2, program_seed: 3, fit: FitConfig::new(ModelKind::ModifiedBoucWen) }
    }
}

/// What [`rig_recovery`] found.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigRecoveryResult {
    /// Settings.
    pub config: RigRecoveryConfig,
    /// Modified Bouc-Wen on the ideal (noise-free, lag-free) rig, against Table 4.1.
    pub ideal: FitSummary,
    /// Modified Bouc-Wen on the default rig (load-cell noise, LVDT, actuator lag).
    pub noisy: FitSummary,
    /// As `noisy` with the exponent `n` fitted too (13 of the 14 parameters; `A` is the gauge).
    pub noisy_n_free: FitSummary,
    /// Bouc-Wen and Bingham fitted to the noisy record (no true values: different models).
    pub simpler_models: Vec<FitSummary>,
    /// Largest `|relative error|` of the ideal fit over its fitted parameters.
    pub ideal_worst_relative_error: f64,
    /// Fraction of the noisy fit's parameters within 1, 2 and 3 standard errors of the truth.
    pub noisy_within_se: [f64; 3],
}

fn rig_record(config: RigConfig, program: &Program, n: usize) -> Result<DamperRecord, Error> {
    let short = Program::new(program.dt(), program.x()[..n].to_vec(), program.voltage()[..n].to_vec())?;
    let r = Rig::new(config)?.run(&short)?.into_record();
    if config.actuator_tau == 0.0 {
        DamperRecord::from_ramps(r.dt, r.t0, r.x, r.voltage, r.force)
    } else {
        DamperRecord::new(r.dt, r.t0, r.x, None, r.voltage, r.force)
    }
}

/// Fits to virtual-rig records of the Table 4.1 damper driven by the Table 5.1 program.
///
/// # Errors
/// Invalid settings, or a fit that fails.
pub fn rig_recovery(cfg: &RigRecoveryConfig) -> Result<RigRecoveryResult, Error> {
    let program = Program::table_5_1(cfg.program_seed)?;
    let n = ((cfg.seconds / program.dt()).round() as usize + 1).min(program.len());
    let truth = ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::table_4_1());
    let fit_cfg =
        |model: ModelKind, fit_n: bool| FitConfig { model, fit_n, holdout: cfg.holdout, ..cfg.fit.clone() };
    let summary = |label: &str, rec: &DamperRecord, c: FitConfig, reference: Option<&ParametricModel>| {
        identify(rec, &c).map(|fit| FitSummary {
            label: label.into(),
            parameters: rows(&fit, reference),
            fit,
        })
    };
    let ideal_rec = rig_record(RigConfig::ideal(), &program, n)?;
    let noisy_rec = rig_record(RigConfig::default(), &program, n)?;
    let ideal = summary(
        "modified Bouc-Wen, ideal rig",
        &ideal_rec,
        fit_cfg(ModelKind::ModifiedBoucWen, false),
        Some(&truth),
    )?;
    let noisy = summary(
        "modified Bouc-Wen, default rig",
        &noisy_rec,
        fit_cfg(ModelKind::ModifiedBoucWen, false),
        Some(&truth),
    )?;
    let noisy_n_free = summary(
        "modified Bouc-Wen (n free), default rig",
        &noisy_rec,
        fit_cfg(ModelKind::ModifiedBoucWen, true),
        Some(&truth),
    )?;
    let simpler_models = vec![
        summary("Bouc-Wen, default rig", &noisy_rec, fit_cfg(ModelKind::BoucWen, false), None)?,
        summary("Bingham, default rig", &noisy_rec, fit_cfg(ModelKind::Bingham, false), None)?,
    ];
    let ideal_worst_relative_error = ideal
        .parameters
        .iter()
        .filter(|r| r.standard_error.is_some())
        .filter_map(|r| r.relative_error.map(f64::abs))
        .fold(0.0, f64::max);
    let zs: Vec<f64> = noisy.parameters.iter().filter_map(|r| r.z.map(f64::abs)).collect();
    let frac = |k: f64| zs.iter().filter(|z| **z < k).count() as f64 / zs.len().max(1) as f64;
    Ok(RigRecoveryResult {
        config: cfg.clone(),
        ideal,
        noisy,
        noisy_n_free,
        simpler_models,
        ideal_worst_relative_error,
        noisy_within_se: [frac(1.0), frac(2.0), frac(3.0)],
    })
}

/// Settings of [`dyke`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DykeIdentificationConfig {
    /// Decimation factor (3: ≈ 3005 Hz → ≈ 1002 Hz, after a centred 3-point mean).
    pub decimate: usize,
    /// Fraction of the record, at its end, used for validation.
    pub holdout: f64,
    /// Seconds excluded from the residual at the start (the record begins in motion, the
    /// model at rest).
    pub warmup: f64,
    /// The gauge `A`. 301 is the value usually quoted for this damper; with it `α`, `β`,
    /// `γ` are on the published scale (the fit itself does not depend on the choice).
    pub a_gauge: f64,
    /// Fit settings (model, holdout, warm-up and gauge are set per fit).
    pub fit: FitConfig,
}

impl Default for DykeIdentificationConfig {
    fn default() -> Self {
        Self {
            decimate: 3,
            holdout: 0.5,
            warmup: 0.5,
            a_gauge: 301.0,
            fit: FitConfig::new(ModelKind::ModifiedBoucWen),
        }
    }
}

/// What [`dyke`] found.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DykeResult {
    /// Settings.
    pub config: DykeIdentificationConfig,
    /// Sample interval after decimation (s).
    pub dt: f64,
    /// Samples after decimation.
    pub samples: usize,
    /// The three models, fitted on the first part and validated on the rest.
    pub fits: Vec<FitSummary>,
    /// The published parameters of this damper (Spencer, Dyke, Sain & Carlson 1997, J. Eng.
    /// Mech. 123(3), 230–238, Table 1), in SI:
    /// [`ModifiedBoucWenParams::spencer_1997`]. They are also the `reference` of the
    /// modified Bouc-Wen fit's parameter rows (same model, same gauge `A = 301`, `n = 2`).
    pub published: Option<Vec<(String, f64)>>,
    /// The published parameters replayed on this record with the fit's split and warm-up.
    pub published_replay: Option<PublishedReplay>,
    /// Where the data and the published values come from, and how the values were checked.
    pub sources: Vec<String>,
}

/// A fixed (published) parameter set replayed on a record, scored like a fit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PublishedReplay {
    /// What was replayed.
    pub label: String,
    /// The model and its parameters (SI).
    pub model: ParametricModel,
    /// NRMSE on the fit part after the warm-up, a fraction (as [`FitResult::nrmse_fit`]).
    pub nrmse_fit: f64,
    /// NRMSE on the hold-out part, the model replayed from rest through the whole record (as
    /// [`FitResult::nrmse_holdout`]); `None` without a hold-out.
    pub nrmse_holdout: Option<f64>,
    /// Samples scored on the fit part.
    pub samples_fit: usize,
    /// Samples of the hold-out part.
    pub samples_holdout: usize,
    /// RK4 sub-steps per sample of the replay.
    pub substeps: usize,
}

/// Replays `model` from rest over the whole of `rec` and scores it as [`identify`] scores a
/// fit with `holdout` and `warmup` (s): NRMSE on samples `[warm, split)` and on `[split, N)`.
/// The sub-steps keep `h·λ ≤ 0.5` (at most 400 per sample).
///
/// # Errors
/// A bad `holdout` or `warmup`, the model's validation error, or [`Error::Diverged`].
pub fn replay_on_split(
    label: &str,
    model: &ParametricModel,
    rec: &DamperRecord,
    holdout: f64,
    warmup: f64,
) -> Result<PublishedReplay, Error> {
    let split = rec.split_index(holdout)?;
    if !(warmup.is_finite() && warmup >= 0.0) {
        return Err(Error::invalid("warmup", warmup, "must be finite and >= 0 (s)"));
    }
    let warm = ((warmup / rec.dt).round() as usize).min(split.saturating_sub(3));
    let (f, substeps) = replay_model(model, rec, Substeps::Auto { h_lambda: 0.5, min: 4, max: 400 })?;
    let nrmse_fit = mrdamp_signal::nrmse(&f[warm..split], &rec.force[warm..split])?;
    let nrmse_holdout =
        if split < rec.len() { Some(mrdamp_signal::nrmse(&f[split..], &rec.force[split..])?) } else { None };
    Ok(PublishedReplay {
        label: label.into(),
        model: *model,
        nrmse_fit,
        nrmse_holdout,
        samples_fit: split - warm,
        samples_holdout: rec.len() - split,
        substeps,
    })
}

/// The Dyke (1996) record at `csv` in SI, decimated as `cfg` says (the record [`dyke`] fits).
///
/// # Errors
/// The file cannot be read or parsed.
pub fn dyke_record(csv: &Path, cfg: &DykeIdentificationConfig) -> Result<DamperRecord, Error> {
    Ok(read_csv(csv, &ColumnMap::of(Units::Dyke))?.decimate(cfg.decimate))
}

/// The published parameters of the damper ([`ModifiedBoucWenParams::spencer_1997`]) replayed
/// on the Dyke record with the split and warm-up of [`dyke`]: no fitting, a second or so.
///
/// # Errors
/// As [`dyke_record`] and [`replay_on_split`].
pub fn dyke_published(csv: &Path, cfg: &DykeIdentificationConfig) -> Result<PublishedReplay, Error> {
    let rec = dyke_record(csv, cfg)?;
    replay_on_split(
        "Spencer et al. 1997 Table 1, replayed on Dyke 1996",
        &ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::spencer_1997()),
        &rec,
        cfg.holdout,
        cfg.warmup,
    )
}

/// The sources of [`DykeResult`]: the data, the paper, and how its table was checked.
pub const SOURCES: [&str; 3] = [
    "S. J. Dyke, Prototype MR Damper Characterization Tests Using White Noise, NEES-2012-1158, \
     doi:10.4231/D3V11VM6X (converted copy: Abhay3757/PSO-Optimized-Dual-Attention-LSTM-for-MR-Damper-Force-Prediction, MIT)",
    "B. F. Spencer Jr., S. J. Dyke, M. K. Sain, J. D. Carlson, Phenomenological model for \
     magnetorheological dampers, J. Eng. Mech. 123(3) (1997) 230-238, Table 1 (also Dyke, Spencer, \
     Sain, Carlson 1996, Smart Mater. Struct. 5:565-575): the 14 values as widely reprinted. A stored \
     copy of the preprint (ru.scribd.com/document/310367121) was found, but only its first page \
     could be read, not the table.",
    "Checked against two public MATLAB scripts in a code index (not citable by repository) that \
     set exactly these 14 numbers, one labelling c0a in N-s/cm and k0 in N/cm; and by replaying \
     them on this record (published_replay): NRMSE 0.23 on both parts, against 0.38 for the \
     Table 4.1 damper, 0.34 and 0.71 with alpha_a, alpha_b halved or doubled, and 2.0 with the \
     force sign reversed.",
];

/// Fits the three models to the Dyke (1996) white-noise record at `csv` (the
/// `ranran_50_converted.csv` of `fixtures/data/dyke-1996/`).
///
/// # Errors
/// The file cannot be read or parsed, or a fit fails.
pub fn dyke(csv: &Path, cfg: &DykeIdentificationConfig) -> Result<DykeResult, Error> {
    let rec = dyke_record(csv, cfg)?;
    let published = ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::spencer_1997());
    let mut fits = Vec::new();
    for (model, label) in [
        (ModelKind::ModifiedBoucWen, "modified Bouc-Wen"),
        (ModelKind::BoucWen, "Bouc-Wen"),
        (ModelKind::Bingham, "Bingham"),
    ] {
        let c = FitConfig {
            model,
            holdout: cfg.holdout,
            warmup: cfg.warmup,
            a_gauge: cfg.a_gauge,
            ..cfg.fit.clone()
        };
        let fit = identify(&rec, &c)?;
        // Only the modified model is the published one; with `A` held at 301 and `n` at 2
        // its parameters are on the published scale (see `DykeIdentificationConfig::a_gauge`).
        let reference = (model == ModelKind::ModifiedBoucWen && cfg.a_gauge == 301.0).then_some(&published);
        fits.push(FitSummary {
            label: format!("{label}, Dyke 1996"),
            parameters: rows(&fit, reference),
            fit,
        });
    }
    let published_replay = replay_on_split(
        "Spencer et al. 1997 Table 1, replayed on Dyke 1996",
        &published,
        &rec,
        cfg.holdout,
        cfg.warmup,
    )?;
    Ok(DykeResult {
        config: cfg.clone(),
        dt: rec.dt,
        samples: rec.len(),
        fits,
        published: Some(published.named().into_iter().map(|(n, v)| (n.to_string(), v)).collect()),
        published_replay: Some(published_replay),
        sources: SOURCES.iter().map(|s| (*s).to_string()).collect(),
    })
}
