//! Thesis chapter 4: Chebyshev restoring-force surfaces of the MR damper (§§4.4–4.6), on
//! the ideal modified Bouc-Wen model (§4.5), on the virtual rig standing in for the ESH
//! machine (§4.6, "experimental"), and a least-squares fit on real data (Dyke 1996).
//!
//! Every fit is woven from the constant-voltage sine tests of Table 4.2 and validated on a
//! program of Table 4.3; each validation case reports the [`FigureOfMerit`]s. The choices
//! the thesis leaves open are listed in [`NOTES`] and in `mrdamp-chebyshev`'s README.

pub mod dyke;
mod fit_file;
pub mod programs;

use std::path::PathBuf;

use mrdamp_chebyshev::{Grid, WeaveConfig, weave_fit};
use mrdamp_core::{Error, Result};
use mrdamp_signal::{nrmse, rms};
use serde::{Deserialize, Serialize};

pub use dyke::{DykeChebyshevConfig, DykeFit, fit_dyke, read_dyke, split_dyke};
pub use fit_file::{ChebyshevFitFile, RecordLayout};
pub use mrdamp_chebyshev::{ChebyshevSeries, DataSet};
pub use programs::{Acquisition, Sine, Source, ValidationProgram};

/// The choices this reproduction makes where the thesis is silent or ambiguous.
pub const NOTES: &[&str] = &[
    "Section 4.6's 'experimental' data come from the virtual rig (Table 4.1 modified Bouc-Wen with load-cell noise, LVDT quantisation and actuator lag), not from a real ESH machine; velocity is the central difference of the measured displacement.",
    "Set 2's amplitude is not printed (Tables 4.2/4.3 show sin(2k pi t)); we use 0.01 m, the largest amplitude of set 1, for both the data set and validation set 2.",
    "Normalisation limits (eq 4.11) are the tests' design envelope: x in +-A_max, xdot in +-2 pi f_max A_max, v in [0.5, 5] V.",
    "Grid nodes outside the convex hull of the woven samples (the corners of the (x, xdot) square) take the value at the nearest point of the hull boundary; griddata would give NaN there.",
    "Set 3's surfaces are at 0.5:0.5:5 V (Table 4.2); the forces at the voltage nodes of eq 4.17 are interpolated linearly in voltage between the bracketing surfaces.",
    "Samples before t = settle (0.5 s, one period at 2 Hz) of each identification test are left out of the surfaces (start-up transient from rest); validations use the whole 2 s.",
    "Section 4.6's 18 x 18 and 18 x 18 x 8 fits are the 20 x 20 (x 10) quadrature coefficients truncated to the lower orders (the text says both '20 x 20 x 10 coefficients were determined' and '18 x 18 x 8 terms').",
    "Fig 4.15 is printed as 'validation set 1 with k = 2 Hz'; k belongs to set 2, so set 2 (A sin(2 k pi t), k = 2 Hz) is used.",
    "rms_difference = (reference_rms - predicted_rms)/reference_rms, a signed fraction (the thesis's 2.22 % is relative to the Bouc-Wen RMS); nrmse = rms(predicted - reference)/rms(reference).",
    "Dyke 1996: least-squares fit (no grid) of force on (D, V, Y) decimated 3:1 to ~1 kHz, trained on the first 2/3 of the record in time and validated on the last 1/3.",
];

/// Settings of the chapter-4 studies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Chapter4Config {
    /// Sample interval and rig settings.
    pub acquisition: Acquisition,
    /// Samples before this time (s) of each identification test are not woven in.
    pub settle: f64,
    /// Amplitude of data set 2 and validation set 2 (m); not printed in the thesis.
    pub set2_amplitude: f64,
    /// Seed of validation set 5's voltage noise.
    pub seed: u64,
    /// Path of `ranran_50_converted.csv` (Dyke 1996); `None` skips that study.
    pub dyke_path: Option<PathBuf>,
    /// The Dyke fit's settings.
    pub dyke: DykeChebyshevConfig,
}

impl Default for Chapter4Config {
    fn default() -> Self {
        Self {
            acquisition: Acquisition::default(),
            settle: 0.5,
            set2_amplitude: 0.01,
            seed: 0,
            dyke_path: None,
            dyke: DykeChebyshevConfig::default(),
        }
    }
}

/// The figures of merit of one validation case (forces in N, ratios as fractions).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FigureOfMerit {
    /// RMS of the reference (simulated or measured) force (N).
    pub reference_rms: f64,
    /// RMS of the Chebyshev prediction (N).
    pub predicted_rms: f64,
    /// `(reference_rms − predicted_rms)/reference_rms`, a signed fraction.
    pub rms_difference: f64,
    /// `rms(predicted − reference)/rms(reference)`, a fraction.
    pub nrmse: f64,
}

impl FigureOfMerit {
    /// The figures of `predicted` against `reference`.
    ///
    /// # Errors
    /// When the lengths differ, are zero, or the reference has zero RMS.
    pub fn of(reference: &[f64], predicted: &[f64]) -> Result<Self> {
        let nrmse = nrmse(predicted, reference)?;
        let (r, p) = (rms(reference), rms(predicted));
        Ok(Self { reference_rms: r, predicted_rms: p, rms_difference: (r - p) / r, nrmse })
    }
}

/// What a fit is made from: a source, a data set of Table 4.2, the quadrature grid and the
/// terms kept.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitSpec {
    /// Where the identification tests come from.
    pub source: Source,
    /// The data set of Table 4.2.
    pub data_set: DataSet,
    /// Grid points per variable (eq 4.17).
    pub points: Vec<usize>,
    /// Terms kept per variable (≤ points).
    pub terms: Vec<usize>,
}

impl FitSpec {
    /// The thesis's fit of data set `set` (1, 2, 3) for `source`: 20 × 20 (× 10) grid;
    /// 20 × 20 (× 10) terms for the Bouc-Wen model (§4.5), 18 × 18 (× 8) for the rig (§4.6).
    ///
    /// # Errors
    /// For a set other than 1, 2, 3.
    pub fn thesis(source: Source, set: u8, set2_amplitude: f64) -> Result<Self> {
        let data_set = match set {
            1 => DataSet::Set1,
            2 => DataSet::Set2 { amplitude: set2_amplitude },
            3 => DataSet::Set3,
            _ => return Err(Error::invalid("set", set, "must be 1, 2 or 3 (Table 4.2)")),
        };
        let points = if set == 3 { vec![20, 20, 10] } else { vec![20, 20] };
        let terms = match source {
            Source::BoucWen => points.clone(),
            Source::Rig => points.iter().map(|p| p - 2).collect(),
        };
        Ok(Self { source, data_set, points, terms })
    }

    /// The Table 4.2 set number.
    pub fn set(&self) -> u8 {
        match self.data_set {
            DataSet::Set1 => 1,
            DataSet::Set2 { .. } => 2,
            DataSet::Set3 => 3,
        }
    }
}

/// A fitted surface with its provenance: what `mrdamp chebyshev fit` writes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StoredFit {
    /// What it was made from.
    pub spec: FitSpec,
    /// The quadrature grid.
    pub grid: Grid,
    /// Forces at the grid points (N), row-major.
    pub grid_forces: Vec<f64>,
    /// Grid points of each surface outside the samples' convex hull.
    pub outside_hull: usize,
    /// The series with `spec.terms` terms.
    pub series: ChebyshevSeries,
}

/// Runs the identification tests of `spec` and fits them.
///
/// # Errors
/// An invalid spec or config, a diverged test, or a degenerate surface.
pub fn fit(spec: &FitSpec, cfg: &Chapter4Config) -> Result<StoredFit> {
    spec.data_set.validate()?;
    let tests = spec.data_set.tests();
    let mut records = Vec::with_capacity(tests.len());
    for (i, t) in tests.iter().enumerate() {
        let name = format!("chapter-4/set-{}/test-{i}", spec.set());
        records.push(cfg.acquisition.sine_test(spec.source, t, &name)?);
    }
    let wcfg =
        WeaveConfig { ranges: spec.data_set.ranges(), points: spec.points.clone(), settle: cfg.settle };
    let woven = weave_fit(&records, &wcfg, &spec.points)?;
    Ok(StoredFit {
        spec: spec.clone(),
        series: woven.series.truncated(&spec.terms)?,
        grid: woven.grid,
        grid_forces: woven.grid_forces,
        outside_hull: woven.outside_hull,
    })
}

/// A validation run: the reference record and the prediction along it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidationTrace {
    /// Sample interval (s).
    pub dt: f64,
    /// Displacement (m).
    pub x: Vec<f64>,
    /// Velocity (m/s).
    pub xdot: Vec<f64>,
    /// Command voltage (V).
    pub voltage: Vec<f64>,
    /// Reference force (N).
    pub reference: Vec<f64>,
    /// Chebyshev prediction (N).
    pub predicted: Vec<f64>,
}

/// Validates `fit` on `program`, the reference coming from the fit's own source.
///
/// # Errors
/// When the program's dimension (2-D sets 1–2, 3-D sets 3–5) differs from the fit's, or
/// the program is invalid.
pub fn validate(
    fit: &StoredFit,
    program: &ValidationProgram,
    acq: &Acquisition,
) -> Result<(FigureOfMerit, ValidationTrace)> {
    if program.dim() != fit.series.dim() {
        return Err(Error::invalid(
            "set",
            program.set(),
            format!(
                "a {}-D fit validates on sets {} of Table 4.3",
                fit.series.dim(),
                if fit.series.dim() == 2 { "1-2" } else { "3-5" }
            ),
        ));
    }
    let rec = program.record(acq, fit.spec.source)?;
    let mut e = fit.series.evaluator();
    let predicted: Vec<f64> = (0..rec.len())
        .map(|k| {
            if fit.series.dim() == 2 {
                e.eval2(rec.x[k], rec.xdot[k])
            } else {
                e.eval3(rec.x[k], rec.xdot[k], rec.voltage[k])
            }
        })
        .collect();
    let merit = FigureOfMerit::of(&rec.force, &predicted)?;
    Ok((
        merit,
        ValidationTrace {
            dt: rec.dt,
            x: rec.x,
            xdot: rec.xdot,
            voltage: rec.voltage,
            reference: rec.force,
            predicted,
        },
    ))
}

/// The validation program the thesis shows for Table 4.3 set `set` and `source` (§4.5:
/// A = 0.007 m; k = 3 Hz; A = 0.008 m, V = 3 V; A = 0.01 m, k = 2 Hz; A = 0.008 m,
/// E = 2.5 V. §4.6: A = 0.007 m; k = 2 Hz; A = 0.008 m, V = 3 V; A = 0.003 m, k = 2 Hz;
/// A = 0.0025 m, E = 2 V).
///
/// # Errors
/// For a set other than 1–5.
pub fn thesis_program(source: Source, set: u8, cfg: &Chapter4Config) -> Result<ValidationProgram> {
    programs::check_set(set)?;
    let a2 = cfg.set2_amplitude;
    Ok(match (source, set) {
        (_, 1) => ValidationProgram::Set1 { amplitude: 0.007 },
        (Source::BoucWen, 2) => ValidationProgram::Set2 { amplitude: a2, frequency: 3.0 },
        (Source::Rig, 2) => ValidationProgram::Set2 { amplitude: a2, frequency: 2.0 },
        (_, 3) => ValidationProgram::Set3 { amplitude: 0.008, voltage: 3.0 },
        (Source::BoucWen, 4) => ValidationProgram::Set4 { amplitude: 0.01, frequency: 2.0 },
        (Source::Rig, 4) => ValidationProgram::Set4 { amplitude: 0.003, frequency: 2.0 },
        (Source::BoucWen, _) => ValidationProgram::Set5 { amplitude: 0.008, offset: 2.5, seed: cfg.seed },
        (Source::Rig, _) => ValidationProgram::Set5 { amplitude: 0.0025, offset: 2.0, seed: cfg.seed },
    })
}

/// The printed RMS pair of §4.5 (Fig 4.5(a)), read from `fixtures/thesis/chapter-4.json`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PrintedRms {
    /// Printed RMS of the Bouc-Wen force (N).
    pub reference_rms: f64,
    /// Printed RMS of the Chebyshev force (N).
    pub predicted_rms: f64,
    /// Printed difference as a fraction (2.22 % → 0.0222).
    pub rms_difference: f64,
}

fn printed_fig_4_5() -> Result<PrintedRms> {
    let t = crate::thesis::table("4")?;
    let f = &t["rms_figures"][0];
    let num = |k: &str| {
        f[k].as_f64().ok_or_else(|| Error::data("fixtures/thesis/chapter-4.json", format!("no `{k}`")))
    };
    Ok(PrintedRms {
        reference_rms: num("rms_force_bouc_wen")?,
        predicted_rms: num("rms_force_chebyshev")?,
        rms_difference: num("difference_percent")? / 100.0,
    })
}

/// One validation case of §§4.5–4.6.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    /// Thesis section (`4.5` or `4.6`).
    pub section: String,
    /// The thesis figure it reproduces.
    pub figure: String,
    /// Source of the identification and validation records.
    pub source: Source,
    /// The Table 4.2 data set of the fit.
    pub fit_set: u8,
    /// Terms of the fit.
    pub terms: Vec<usize>,
    /// The Table 4.3 program.
    pub validation: ValidationProgram,
    /// Our figures of merit.
    pub merit: FigureOfMerit,
    /// The thesis's printed figures, where it prints any (only Fig 4.5(a)).
    pub printed: Option<PrintedRms>,
}

/// Summary of one fit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChebyshevFitSummary {
    /// Source.
    pub source: Source,
    /// Table 4.2 set.
    pub set: u8,
    /// Grid points per variable.
    pub points: Vec<usize>,
    /// Terms kept.
    pub terms: Vec<usize>,
    /// Grid points per surface outside the samples' hull (nearest-boundary values).
    pub outside_hull: usize,
    /// Smallest and largest grid force (N).
    pub grid_force_range: [f64; 2],
}

/// The Dyke 1996 study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DykeChebyshevResult {
    /// Settings.
    pub config: DykeChebyshevConfig,
    /// Samples in the training part.
    pub train_samples: usize,
    /// Samples in the validation part.
    pub validation_samples: usize,
    /// Time (s) at which validation starts.
    pub split_time: f64,
    /// Figures on the training part.
    pub train: FigureOfMerit,
    /// Figures on the validation part.
    pub validation: FigureOfMerit,
}

/// Everything chapter 4 reproduces.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Chapter4Results {
    /// The choices made where the thesis is silent.
    pub notes: Vec<String>,
    /// The settings (the Dyke path is not recorded).
    pub settle: f64,
    /// Set 2's amplitude (m).
    pub set2_amplitude: f64,
    /// The fits.
    pub fits: Vec<ChebyshevFitSummary>,
    /// The validation cases, in the thesis's order (§4.5 Figs 4.5, 4.7, 4.9–4.11; §4.6 Figs
    /// 4.13, 4.15, 4.17–4.19).
    pub cases: Vec<CaseResult>,
    /// The Dyke 1996 least-squares study, when its file was given.
    pub dyke: Option<DykeChebyshevResult>,
}

/// The thesis figure of each (source, validation set).
fn figure(source: Source, set: u8) -> &'static str {
    match (source, set) {
        (Source::BoucWen, 1) => "4.5",
        (Source::BoucWen, 2) => "4.7",
        (Source::BoucWen, 3) => "4.9",
        (Source::BoucWen, 4) => "4.10",
        (Source::BoucWen, _) => "4.11",
        (Source::Rig, 1) => "4.13",
        (Source::Rig, 2) => "4.15",
        (Source::Rig, 3) => "4.17",
        (Source::Rig, 4) => "4.18",
        (Source::Rig, _) => "4.19",
    }
}

/// Runs every chapter-4 study, deterministically (fixed seeds).
///
/// # Errors
/// An invalid config, a failed fit, or an unreadable Dyke file.
pub fn chapter_4(cfg: &Chapter4Config, progress: &mut dyn FnMut(&str)) -> Result<Chapter4Results> {
    let mut fits = Vec::new();
    let mut cases = Vec::new();
    let printed = printed_fig_4_5()?;
    for source in [Source::BoucWen, Source::Rig] {
        for set in 1..=3u8 {
            progress(&format!("chapter 4: {} data set {set}", source.name()));
            let f = fit(&FitSpec::thesis(source, set, cfg.set2_amplitude)?, cfg)?;
            let (lo, hi) = f
                .grid_forces
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
            fits.push(ChebyshevFitSummary {
                source,
                set,
                points: f.spec.points.clone(),
                terms: f.spec.terms.clone(),
                outside_hull: f.outside_hull,
                grid_force_range: [lo, hi],
            });
            let sets: &[u8] = if set == 3 { &[3, 4, 5] } else { std::slice::from_ref(&set) };
            for &vset in sets {
                let program = thesis_program(source, vset, cfg)?;
                let (merit, _) = validate(&f, &program, &cfg.acquisition)?;
                cases.push(CaseResult {
                    section: if source == Source::BoucWen { "4.5" } else { "4.6" }.to_string(),
                    figure: figure(source, vset).to_string(),
                    source,
                    fit_set: set,
                    terms: f.spec.terms.clone(),
                    validation: program,
                    merit,
                    printed: (source == Source::BoucWen && vset == 1).then_some(printed),
                });
            }
        }
    }
    let dyke = match &cfg.dyke_path {
        Some(path) => {
            progress("chapter 4: Dyke 1996 least-squares fit");
            let map = mrdamp_records::ColumnMap::of(mrdamp_records::Units::Dyke);
            Some(dyke_study(&read_dyke(path, &map, cfg.dyke.decimate)?, &cfg.dyke)?)
        }
        None => None,
    };
    Ok(Chapter4Results {
        notes: NOTES.iter().map(|s| (*s).to_string()).collect(),
        settle: cfg.settle,
        set2_amplitude: cfg.set2_amplitude,
        fits,
        cases,
        dyke,
    })
}

/// The Dyke least-squares fit and its figures on both parts of the split, saturated samples
/// left out of both (the default of `mrdamp chebyshev fit` and `validate`; the shipped
/// record has none).
///
/// # Errors
/// As [`fit_dyke`].
pub fn dyke_study(
    rec: &mrdamp_records::DamperRecord,
    cfg: &DykeChebyshevConfig,
) -> Result<DykeChebyshevResult> {
    let f = fit_dyke(rec, cfg, false)?;
    let (train, _) = dyke::scored_merit(&f.train, &dyke::predict(&f.series, &f.train), false)?;
    let (validation, _) = dyke::scored_merit(&f.validation, &dyke::predict(&f.series, &f.validation), false)?;
    Ok(DykeChebyshevResult {
        config: cfg.clone(),
        train_samples: f.train.len(),
        validation_samples: f.validation.len(),
        split_time: f.validation.t0,
        train,
        validation,
    })
}

/// A Markdown section setting the reproduced figures beside the printed ones.
pub fn markdown(r: &Chapter4Results) -> String {
    let mut s = String::from(
        "| section | figure | source | fit | terms | validation | reference RMS (N) | predicted RMS (N) | RMS difference | NRMSE | printed |\n|---|---|---|---|---|---|---:|---:|---:|---:|---|\n",
    );
    for c in &r.cases {
        let terms = c.terms.iter().map(|t| t.to_string()).collect::<Vec<_>>().join("×");
        let printed = c.printed.map_or("—".into(), |p| {
            format!("{} / {} N, {:.2} %", p.reference_rms, p.predicted_rms, 100.0 * p.rms_difference)
        });
        s.push_str(&format!(
            "| {} | {} | {} | set {} | {terms} | {} | {:.2} | {:.2} | {:+.2} % | {:.2} % | {printed} |\n",
            c.section,
            c.figure,
            c.source.name(),
            c.fit_set,
            c.validation,
            c.merit.reference_rms,
            c.merit.predicted_rms,
            100.0 * c.merit.rms_difference,
            100.0 * c.merit.nrmse
        ));
    }
    if let Some(d) = &r.dyke {
        s.push_str(&format!(
            "\nDyke 1996 (real damper), least squares {} terms: training NRMSE {:.2} %, validation NRMSE {:.2} % (RMS {:.1} vs {:.1} N).\n",
            d.config.terms.iter().map(|t| t.to_string()).collect::<Vec<_>>().join("×"),
            100.0 * d.train.nrmse,
            100.0 * d.validation.nrmse,
            d.validation.reference_rms,
            d.validation.predicted_rms
        ));
    }
    s
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn figures_of_merit() {
        let r = [1.0, -1.0, 1.0, -1.0];
        let p = [0.9, -0.9, 0.9, -0.9];
        let m = FigureOfMerit::of(&r, &p).unwrap();
        assert!((m.rms_difference - 0.1).abs() < 1e-12 && (m.nrmse - 0.1).abs() < 1e-12);
        assert!(FigureOfMerit::of(&r, &p[..3]).is_err());
    }

    #[test]
    fn printed_pair_is_read_from_the_fixture() {
        let p = printed_fig_4_5().unwrap();
        assert_eq!((p.reference_rms, p.predicted_rms), (544.33, 532.23));
    }

    #[test]
    fn bouc_wen_set_1_fit_predicts_validation_set_1() {
        // The 2-D 20 × 20 fit of the ideal Bouc-Wen set-1 surface predicts validation set 1
        // (A = 0.007 m, 1.5 V). A memoryless surface cannot follow the start-up transient or
        // the hysteresis branches exactly; 15 % NRMSE is a loose bound well above what the
        // fit achieves and far below a failed fit (a zero prediction gives 100 %).
        let cfg = Chapter4Config::default();
        let f = fit(&FitSpec::thesis(Source::BoucWen, 1, cfg.set2_amplitude).unwrap(), &cfg).unwrap();
        assert!(f.outside_hull > 0);
        let p = thesis_program(Source::BoucWen, 1, &cfg).unwrap();
        let (m, trace) = validate(&f, &p, &cfg.acquisition).unwrap();
        assert_eq!(trace.reference.len(), 2001);
        assert!(m.nrmse < 0.15, "{m:?}");
        assert!(m.rms_difference.abs() < 0.1, "{m:?}");
        let p3 = thesis_program(Source::BoucWen, 3, &cfg).unwrap();
        assert!(validate(&f, &p3, &cfg.acquisition).is_err());
    }
}
