//! `mrdamp identify`: fit a parametric damper model to a test record.

use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_bouc_wen::{MODEL_NAMES, ParametricModel};
use mrdamp_experiments::identification::{PublishedReplay, replay_on_split};
use mrdamp_identify::{FitConfig, FitProgress, ModelKind, identify_with_observer};
use mrdamp_records::{DamperRecord, MIN_RECORD_SAMPLES, Motion, parse_csv};

use super::record_args::RecordArgs;
use crate::error::CliError;
use crate::output::{OutDir, OutFile, OutputFormat, Staging, print_json};

/// Arguments of `mrdamp identify`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The model to fit.
    #[arg(long, value_parser = MODEL_NAMES.to_vec())]
    pub model: String,
    /// The test record.
    #[command(flatten)]
    pub record: RecordArgs,
    /// Fraction of the record, at its end, held out for validation, within [0, 1).
    #[arg(long, default_value_t = 0.2)]
    pub holdout: f64,
    /// Seed of the global search.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The fitted parameter file (JSON), written atomically (checked before the fit starts).
    #[arg(long)]
    pub out: PathBuf,
    /// Output format on stdout.
    #[arg(
        long,
        default_value = "table",
        value_parser = OutputFormat::parser(
            "The fit result as JSON (the same object as the `--out` file)",
            "A table of parameters and standard errors",
        )
    )]
    pub format: OutputFormat,
    /// Keep every N-th sample after a centred N-point mean (e.g. 3 for the ≈ 3 kHz Dyke data),
    /// N within [1, 100]; at least 100 samples must remain.
    #[arg(long, default_value_t = 1)]
    pub decimate: usize,
    /// Seconds at the start excluded from the residual (records that begin in motion),
    /// within [0, the fitted part's duration) (s).
    #[arg(long, default_value_t = 0.0)]
    pub warmup: f64,
    /// Motion between samples.
    #[arg(long, value_enum, default_value_t = Motion::Hermite)]
    pub motion: Motion,
    /// The value at which the hysteresis scale A is held (it is not identifiable, see docs):
    /// 58 as in Table 4.1; 301 as Spencer et al. (1997) for the Dyke damper, which puts α, β, γ
    /// on the scale of fixtures/parameters/spencer-1997.json.
    #[arg(long, default_value_t = 58.0)]
    pub a_gauge: f64,
    /// Fit the exponent n too (default: held at 2).
    #[arg(long)]
    pub fit_n: bool,
    /// Generations of the global search, within [1, 100000].
    #[arg(long, default_value_t = 100)]
    pub generations: usize,
    /// Population of the global search, within [4, 10000].
    #[arg(long, default_value_t = 48)]
    pub population: usize,
    /// Also write force, force-displacement and force-velocity plots (SVG) into this existing
    /// directory; they and `--out` are renamed into place together, after the fit.
    #[arg(long)]
    pub plots: Option<PathBuf>,
    /// A reference parameter file (e.g. published values: fixtures/parameters/spencer-1997.json
    /// for the Dyke record) replayed with the same split and warm-up; its NRMSEs, and for the
    /// same model its parameters, are shown beside the fit (`reference` in the JSON).
    #[arg(long)]
    pub compare: Option<PathBuf>,
}

const FLAGS: &[&str] = &["holdout", "warmup", "a-gauge", "population", "decimate"];

/// The plot files `--plots` receives, in the order of `fit_plots`' fields.
const PLOT_NAMES: [&str; 3] = ["force_time.svg", "force_displacement.svg", "force_velocity.svg"];

/// Largest `--decimate` factor: beyond it the N-point mean filters away the damper's
/// dynamics at any sampling rate a damper test uses (100 at 3 kHz leaves 30 Hz sampling).
const MAX_DECIMATE: usize = 100;

/// Reads `--data` in the layout of `--units` and `--columns`, at its own uniform time base
/// (shared with `evaluate`).
pub fn load_record(record: &RecordArgs, decimate: usize, motion: Motion) -> Result<DamperRecord, CliError> {
    if !(1..=MAX_DECIMATE).contains(&decimate) {
        return Err(CliError::usage("--decimate", decimate, format!("must be within [1, {MAX_DECIMATE}]")));
    }
    let map = record.column_map()?;
    let path = &record.data;
    let text = record.read_text()?;
    let rec = parse_csv(&text, &path.display().to_string(), &map)
        .map_err(|e| CliError::from_core(e, FLAGS))?
        .decimate(decimate);
    // A decimated record needs as many samples as a record read.
    if decimate > 1 && rec.len() < MIN_RECORD_SAMPLES {
        return Err(CliError::usage(
            "--decimate",
            decimate,
            format!(
                "leaves {} samples of {} (at least {MIN_RECORD_SAMPLES} must remain): use a smaller factor",
                rec.len(),
                path.display()
            ),
        ));
    }
    Ok(match motion {
        Motion::Hermite => rec,
        Motion::Linear => DamperRecord::from_ramps(rec.dt, rec.t0, rec.x, rec.voltage, rec.force)
            .map_err(|e| CliError::from_core(e, FLAGS))?,
    })
}

/// Runs `mrdamp identify`.
pub fn run(a: Args) -> Result<(), CliError> {
    let model: ModelKind = a.model.parse().map_err(|e| CliError::from_core(e, FLAGS))?;
    if !(1..=100_000).contains(&a.generations) {
        return Err(CliError::usage("--generations", a.generations, "must be within [1, 100000]"));
    }
    if !(4..=10_000).contains(&a.population) {
        return Err(CliError::usage("--population", a.population, "must be within [4, 10000]"));
    }
    // Every destination is checked before the fit (which takes up to minutes).
    let out = OutFile::check("--out", &a.out)?;
    let plot_files = match &a.plots {
        Some(dir) => {
            let dir = OutDir::check("--plots", dir, false)?;
            let files: Result<Vec<OutFile>, CliError> =
                PLOT_NAMES.iter().map(|name| dir.file(name)).collect();
            Some(files?)
        }
        None => None,
    };
    let reference = a
        .compare
        .as_ref()
        .map(|p| {
            crate::output::reads("--compare", p)?;
            ParametricModel::load(p)
                .map_err(|e| CliError::of_input(&e, format!("--compare {}: {e}", p.display())))
        })
        .transpose()?;
    let rec = load_record(&a.record, a.decimate, a.motion)?;
    let reference = match (&a.compare, reference) {
        (Some(path), Some(m)) => {
            let label = path.display().to_string();
            let r = replay_on_split(&label, &m, &rec, a.holdout, a.warmup)
                .map_err(|e| CliError::from_core(e, FLAGS))?;
            Some(r)
        }
        _ => None,
    };
    let mut cfg = FitConfig::new(model);
    cfg.holdout = a.holdout;
    cfg.seed = a.seed;
    cfg.warmup = a.warmup;
    cfg.a_gauge = a.a_gauge;
    cfg.fit_n = a.fit_n;
    cfg.keep_saturated = a.record.keep_saturated;
    cfg.de.generations = a.generations;
    cfg.de.population = a.population;
    let mut progress = |p: &FitProgress<'_>| match p {
        FitProgress::Global(g) if g.generation % 10 == 0 || g.generation == g.generations => note!(
            "global generation {:4}/{} best NRMSE {:.4} ({} evaluations)",
            g.generation,
            g.generations,
            g.best_cost.sqrt(),
            g.evaluations
        ),
        FitProgress::Global(_) => {}
        FitProgress::Local { stage, report } => {
            note!(
                "local {stage} it {:3}/{} SSR {:.6e} N² damping {:.1e} {:.2} s",
                report.iteration,
                report.max_iterations,
                report.cost,
                report.damping,
                report.seconds
            );
        }
    };
    let fit = identify_with_observer(&rec, &cfg, &mut progress).map_err(|e| {
        let e = match e {
            mrdamp_core::Error::InvalidParameter { field, value, expected } if field == "de.population" => {
                mrdamp_core::Error::InvalidParameter { field: "population".into(), value, expected }
            }
            other => other,
        };
        CliError::from_core(e, FLAGS)
    })?;
    /// The fit result with the reference beside it as one extra key: the file still loads
    /// as a parameter file (unknown keys are ignored).
    #[derive(serde::Serialize)]
    struct WithReference<'a> {
        #[serde(flatten)]
        fit: &'a mrdamp_identify::FitResult,
        #[serde(skip_serializing_if = "Option::is_none")]
        reference: Option<&'a PublishedReplay>,
    }
    // The wall time goes to stderr, not into the file: the same command writes the same bytes.
    let mut json = serde_json::to_value(WithReference { fit: &fit, reference: reference.as_ref() })
        .map_err(anyhow::Error::from)?;
    if let Some(map) = json.as_object_mut() {
        map.remove("wall_time");
    }
    note!("identify: wall time {:.1} s", fit.wall_time);
    for warning in fit.data_quality.warnings() {
        note!("{warning}");
    }
    for warning in mrdamp_identify::identifiability::warnings(&rec, &cfg, &fit) {
        note!("warning: {warning}");
    }
    let text = serde_json::to_string_pretty(&json).map_err(anyhow::Error::from)?;
    let mut staging = Staging::default();
    staging.file(&out, |w| writeln!(w, "{text}"))?;
    if let Some(files) = &plot_files {
        let (force, _) =
            mrdamp_identify::replay_model(&fit.model, &rec, mrdamp_identify::Substeps::Fixed(fit.substeps))
                .map_err(|e| CliError::Other(e.into()))?;
        let plots = mrdamp_report::identify_plot::fit_plots(
            &rec,
            &force,
            0..rec.len(),
            &format!("{} fit", fit.model.name()),
        )
        .map_err(|e| CliError::Other(e.into()))?;
        for (file, svg) in
            files.iter().zip([&plots.force_time, &plots.force_displacement, &plots.force_velocity])
        {
            staging.file(file, |w| w.write_all(svg.as_bytes()))?;
        }
    }
    staging.commit()?;
    match a.format {
        OutputFormat::Json => print_json(&json),
        OutputFormat::Table => {
            // The reference's parameters, when it is the same model.
            let ref_values: Option<Vec<(&str, f64)>> =
                reference.as_ref().filter(|r| r.model.name() == fit.model.name()).map(|r| r.model.named());
            let mut t = Table::new();
            let mut header = vec!["parameter", "value (SI)", "standard error", "relative SE"];
            if ref_values.is_some() {
                header.extend(["reference (SI)", "value/reference"]);
            }
            t.set_header(header);
            for (i, (name, v)) in fit.model.named().into_iter().enumerate() {
                let se = fit.standard_errors.get(name).copied().flatten();
                let (se_s, rel) = match se {
                    Some(s) => (format!("{s:.4e}"), format!("{:.2} %", 100.0 * s / v.abs())),
                    None if fit.fixed.iter().any(|f| f == name) => ("held".into(), String::new()),
                    None if fit.at_zero.iter().any(|f| f == name) => ("at zero".into(), String::new()),
                    None => ("singular".into(), String::new()),
                };
                let mut row = vec![name.to_string(), format!("{v:.6e}"), se_s, rel];
                if let Some((_, r)) = ref_values.as_ref().and_then(|rv| rv.get(i)) {
                    row.extend([format!("{r:.6e}"), format!("{:.3}", v / r)]);
                }
                t.add_row(row);
            }
            outln!(
                "{} fitted to {} ({} samples, dt = {} s)",
                fit.model.name(),
                a.record.data.display(),
                rec.len(),
                rec.dt
            );
            outln!("{t}");
            let hold = fit.nrmse_holdout.map_or("none".to_string(), |v| format!("{v:.4}"));
            outln!("NRMSE fit {:.4}, hold-out {hold}", fit.nrmse_fit);
            if let Some(r) = &reference {
                let hold = r.nrmse_holdout.map_or("none".to_string(), |v| format!("{v:.4}"));
                outln!(
                    "reference {} ({}) replayed: NRMSE fit {:.4}, hold-out {hold}",
                    r.label,
                    r.model.name(),
                    r.nrmse_fit
                );
                let gauge = |m: &ParametricModel| m.named().into_iter().find(|(n, _)| *n == "a").map(|p| p.1);
                if let (Some(_), Some(mine), Some(theirs)) = (&ref_values, gauge(&fit.model), gauge(&r.model))
                    && mine != theirs
                {
                    outln!(
                        "note: A = {mine} here, {theirs} in the reference; alpha, beta and gamma scale with \
                         A (z -> s·z), so compare them with --a-gauge {theirs}"
                    );
                }
            }
            Ok(())
        }
    }
}
