//! `mrdamp chebyshev`: fit and validate Chebyshev restoring-force surfaces (thesis chapter 4).

use std::path::{Path, PathBuf};

use clap::Subcommand;
use comfy_table::Table;
use mrdamp_experiments::chebyshev::{
    self, Chapter4Config, ChebyshevFitFile, DykeChebyshevConfig, FigureOfMerit, FitSpec, RecordLayout,
    Source, ValidationTrace,
};
use mrdamp_records::{ColumnMap, Units};
use mrdamp_report::chebyshev_plots as plots;

use crate::cmd::record_args::column_names;
use crate::error::CliError;
use crate::output::{OutDir, OutFile, OutputFormat, Staging, print_json};

/// How the Dyke 1996 record shipped inside the binary is named in fit files and messages.
const DYKE_1996: &str = "dyke-1996 (shipped)";

/// The Dyke 1996 record (`fixtures/data/dyke-1996/ranran_50_converted.csv`, a real MR
/// damper's measured force; see that folder's README for its source and citation), the
/// default data of `chebyshev fit --set dyke`.
const DYKE_1996_CSV: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../fixtures/data/dyke-1996/ranran_50_converted.csv"
));

/// Arguments of `mrdamp chebyshev`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// `fit` or `validate`.
    #[command(subcommand)]
    pub command: Sub,
}

/// The `chebyshev` subcommands.
#[derive(Debug, Subcommand)]
pub enum Sub {
    /// Weave a Table 4.2 data set into a surface and fit it (eq 4.18), or fit the Dyke 1996
    /// record by least squares; writes the fit as JSON.
    Fit(FitArgs),
    /// Validate a fit on a Table 4.3 set (or the Dyke validation split): RMS figures.
    Validate(ValidateArgs),
}

/// Arguments of `mrdamp chebyshev fit`.
#[derive(Debug, clap::Args)]
pub struct FitArgs {
    /// Table 4.2 data set (1, 2: 2-D at 1.5 V; 3: 3-D) or `dyke` (the real Dyke 1996 data).
    #[arg(long, value_parser = ["1", "2", "3", "dyke"])]
    pub set: String,
    /// Terms per variable, e.g. `20x20` or `20x20x10`. Default: 20x20(x10) for bouc-wen,
    /// 18x18(x8) for rig (from a 20x20(x10) grid), 10x10x3 for dyke.
    #[arg(long)]
    pub terms: Option<String>,
    /// Source of the records for sets 1–3.
    #[arg(long, value_enum, default_value = "bouc-wen")]
    pub source: Source,
    /// Amplitude of data set 2 (m); the thesis prints none.
    #[arg(long, default_value_t = 0.01)]
    pub set2_amplitude: f64,
    /// Seed of the rig's noise (and of validation set 5's voltage, stored in the fit).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The Dyke 1996 CSV (for `--set dyke`; a file, a named pipe or /dev/stdin); default: the
    /// record shipped inside mrdamp (`fixtures/data/dyke-1996/ranran_50_converted.csv`), named
    /// `dyke-1996 (shipped)` in the fit. Read as every record is: its interval (1/`fs`, or the
    /// spacing of `t`) within [1e-7, 1e4] s, at least 100 rows, its displacement, velocity
    /// column and force varying, no two columns of one name.
    #[arg(long)]
    pub data: Option<PathBuf>,
    /// Column layout and units of `--data` (`--set dyke`; default: the Dyke record's own,
    /// `dyke`). Written into the fit, so that `validate` reads the record alike.
    #[arg(long, value_enum)]
    pub units: Option<Units>,
    /// Names of the time, displacement, voltage and force columns of `--data` (`--set dyke`),
    /// in that order (default `t,D,Y,F`, the Dyke record's; the defaults of `--units` when given).
    #[arg(long)]
    pub columns: Option<String>,
    /// Fit saturated samples too (`--set dyke`: runs of a channel's extreme value in the
    /// training part, see `data_quality` in the fit); by default they are left out of the
    /// least squares. Sets 1–3 come from the virtual rig or the model, without sensor defects.
    #[arg(long)]
    pub keep_saturated: bool,
    /// Output JSON file.
    #[arg(long)]
    pub out: PathBuf,
}

/// Arguments of `mrdamp chebyshev validate`.
#[derive(Debug, clap::Args)]
pub struct ValidateArgs {
    /// A fit written by `mrdamp chebyshev fit`.
    #[arg(long)]
    pub fit: PathBuf,
    /// Table 4.3 validation set (1–2 for a 2-D fit, 3–5 for a 3-D fit) or `dyke` for a Dyke
    /// fit (its validation split).
    #[arg(long, value_parser = ["1", "2", "3", "4", "5", "dyke"])]
    pub set: String,
    /// Write SVG figures (the surface and the validation loops) into this directory.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Score saturated samples too (a Dyke fit: runs of a channel's extreme value in the
    /// validation split, see `data_quality` in the output); by default they are left out of
    /// the figures. Sets 1–5 are simulated on the virtual rig or the model, without sensor
    /// defects: their output has no `data_quality`.
    #[arg(long)]
    pub keep_saturated: bool,
    /// Output format.
    #[arg(
        long,
        default_value = "json",
        value_parser = OutputFormat::parser(
            "`{\"reference_rms\", \"predicted_rms\", \"rms_difference\", \"nrmse\"}` \
             (N, N, fraction, fraction), and `\"data_quality\": {…}` of the split for a Dyke fit",
            "A one-row table",
        )
    )]
    pub format: OutputFormat,
}

/// What `chebyshev validate` prints for a Dyke fit: the figures and the split's defects.
#[derive(serde::Serialize)]
struct DykeValidation {
    #[serde(flatten)]
    merit: FigureOfMerit,
    data_quality: mrdamp_records::DataQuality,
}

/// Runs `mrdamp chebyshev`.
pub fn run(args: Args) -> Result<(), CliError> {
    match args.command {
        Sub::Fit(a) => fit(a),
        Sub::Validate(a) => validate(a),
    }
}

fn parse_terms(s: &str, dim: usize) -> Result<Vec<usize>, CliError> {
    let expected =
        format!("must be {dim} positive integers joined by 'x' (e.g. {})", ["20"; 3][..dim].join("x"));
    let t: Vec<usize> = s
        .split(['x', 'X', '×'])
        .map(|p| p.trim().parse::<usize>())
        .collect::<Result<_, _>>()
        .map_err(|_| CliError::usage("--terms", s, &expected))?;
    if t.len() != dim || t.iter().any(|&n| n == 0 || n > mrdamp_chebyshev_max()) {
        return Err(CliError::usage(
            "--terms",
            s,
            format!("{expected}, each within [1, {}]", mrdamp_chebyshev_max()),
        ));
    }
    Ok(t)
}

/// Largest terms per variable accepted on the command line.
fn mrdamp_chebyshev_max() -> usize {
    64
}

fn core(flags: &'static [&'static str]) -> impl Fn(mrdamp_core::Error) -> CliError {
    move |e| CliError::from_core(e, flags)
}

fn fit(a: FitArgs) -> Result<(), CliError> {
    let out = OutFile::check("--out", &a.out)?;
    let file = if a.set == "dyke" {
        let terms = a.terms.as_deref().map(|t| parse_terms(t, 3)).transpose()?;
        let config = DykeChebyshevConfig {
            terms: terms.unwrap_or_else(|| DykeChebyshevConfig::default().terms),
            ..DykeChebyshevConfig::default()
        };
        let data = a.data.clone().unwrap_or_else(|| PathBuf::from(DYKE_1996));
        let layout = match (a.units, &a.columns) {
            (None, None) => None,
            (units, columns) => {
                let units = units.unwrap_or(Units::Dyke);
                Some(RecordLayout { units, columns: column_names(units, columns.as_deref())? })
            }
        };
        let rec = read_data(&data, None, layout.as_ref(), config.decimate)?;
        let f = chebyshev::fit_dyke(&rec, &config, a.keep_saturated).map_err(core(&[]))?;
        for warning in f.data_quality.warnings() {
            note!("{warning} (training part)");
        }
        ChebyshevFitFile::Dyke { data, layout, config, data_quality: Some(f.data_quality), series: f.series }
    } else {
        if let Some(flag) = [(a.units.is_some(), "--units"), (a.columns.is_some(), "--columns")]
            .into_iter()
            .find_map(|(given, flag)| given.then_some(flag))
        {
            return Err(CliError::usage(
                flag,
                "given",
                format!("applies to --set dyke only (not set {})", a.set),
            ));
        }
        if !(a.set2_amplitude.is_finite() && a.set2_amplitude > 0.0 && a.set2_amplitude <= 0.015) {
            return Err(CliError::usage(
                "--set2-amplitude",
                a.set2_amplitude,
                "must be within (0, 0.015] (m): set 2 runs up to 10 Hz and the rig follows at most 1 m/s",
            ));
        }
        let set: u8 =
            a.set.parse().map_err(|_| CliError::usage("--set", &a.set, "must be 1, 2, 3 or dyke"))?;
        let source = a.source;
        let mut spec = FitSpec::thesis(source, set, a.set2_amplitude).map_err(core(&["set"]))?;
        if let Some(t) = &a.terms {
            let terms = parse_terms(t, spec.points.len())?;
            spec.points = spec.points.iter().zip(&terms).map(|(p, t)| (*p).max(*t)).collect();
            spec.terms = terms;
        }
        let mut config =
            Chapter4Config { set2_amplitude: a.set2_amplitude, seed: a.seed, ..Chapter4Config::default() };
        config.acquisition.rig = config.acquisition.rig.with_seed(a.seed);
        let fit = chebyshev::fit(&spec, &config).map_err(core(&["set", "set2-amplitude"]))?;
        ChebyshevFitFile::Surface { config, fit: Box::new(fit) }
    };
    let text = file.to_json().map_err(core(&[]))?;
    out.write(|w| w.write_all(text.as_bytes()))
}

/// Reads the Dyke record `data` names: the shipped one, or a file — as given, or, for a
/// relative path written into a fit file, relative to that file's directory (`fit_file`) —
/// with its columns as `layout` says (`None`: the Dyke record's own).
fn read_data(
    data: &Path,
    fit_file: Option<&Path>,
    layout: Option<&RecordLayout>,
    decimate: usize,
) -> Result<mrdamp_records::DamperRecord, CliError> {
    let map = layout.map_or_else(|| ColumnMap::of(Units::Dyke), RecordLayout::column_map);
    if data == Path::new(DYKE_1996) {
        return chebyshev::dyke::parse_dyke(DYKE_1996_CSV, DYKE_1996, &map, decimate).map_err(core(&[]));
    }
    // Whatever can be read as a file is read (a regular file, a named pipe, /dev/stdin),
    // as by every record command.
    let beside_fit = fit_file.and_then(Path::parent).map(|dir| dir.join(data));
    let path = match beside_fit {
        Some(p) if !data.exists() && data.is_relative() && p.exists() => p,
        _ => data.to_path_buf(),
    };
    if !path.exists() {
        let flag = if fit_file.is_some() { "--fit (its `data`)" } else { "--data" };
        return Err(CliError::usage(
            flag,
            path.display(),
            "must be the Dyke 1996 CSV (ranran_50_converted.csv); leave --data out for the shipped record",
        ));
    }
    crate::output::reads("--data", &path)?;
    chebyshev::read_dyke(&path, &map, decimate).map_err(core(&[]))
}

fn validate(a: ValidateArgs) -> Result<(), CliError> {
    let plot_dir = a.plot.as_deref().map(|d| OutDir::check("--plot", d, true)).transpose()?;
    crate::output::reads("--fit", &a.fit)?;
    let text = std::fs::read_to_string(&a.fit).map_err(|e| CliError::unreadable("--fit", &a.fit, &e))?;
    let file = ChebyshevFitFile::from_json(&text, "--fit").map_err(|e| {
        CliError::usage("--fit", a.fit.display(), e.to_string().trim_start_matches("--fit: "))
    })?;
    let (merit, trace, title, surfaces, data_quality) = match &file {
        ChebyshevFitFile::Surface { config, fit } => {
            if a.set == "dyke" {
                return Err(CliError::usage("--set", "dyke", "a Table 4.2 surface validates on sets 1-5"));
            }
            let set: u8 =
                a.set.parse().map_err(|_| CliError::usage("--set", &a.set, "must be 1..5 or dyke"))?;
            let want = if fit.series.dim() == 2 { 1..=2 } else { 3..=5 };
            if !want.contains(&set) {
                return Err(CliError::usage(
                    "--set",
                    set,
                    format!(
                        "a {}-D fit validates on Table 4.3 sets {}..{}",
                        fit.series.dim(),
                        want.start(),
                        want.end()
                    ),
                ));
            }
            let program = chebyshev::thesis_program(fit.spec.source, set, config).map_err(core(&["set"]))?;
            let (m, tr) = chebyshev::validate(fit, &program, &config.acquisition).map_err(core(&["set"]))?;
            let title =
                format!("{} fit of set {}, validation set {set}", fit.spec.source.name(), fit.spec.set());
            (m, tr, title, Some(fit), None)
        }
        ChebyshevFitFile::Dyke { data, layout, config, series, .. } => {
            if a.set != "dyke" {
                return Err(CliError::usage(
                    "--set",
                    &a.set,
                    "a Dyke fit validates only on `dyke` (its validation split)",
                ));
            }
            let rec = read_data(data, Some(&a.fit), layout.as_ref(), config.decimate)?;
            let (_, val) = chebyshev::split_dyke(&rec, config).map_err(core(&[]))?;
            let predicted = chebyshev::dyke::predict(series, &val);
            let (m, quality) =
                chebyshev::dyke::scored_merit(&val, &predicted, a.keep_saturated).map_err(core(&[]))?;
            for warning in quality.warnings() {
                note!("{warning} (validation split)");
            }
            let tr = ValidationTrace {
                dt: val.dt,
                x: val.x,
                xdot: val.xdot,
                voltage: val.voltage,
                reference: val.force,
                predicted,
            };
            (m, tr, "Dyke 1996 least-squares fit, validation split".to_string(), None, Some(quality))
        }
    };
    if let Some(dir) = &plot_dir {
        let mut staging = Staging::default();
        staging.dir(dir)?;
        let svg = plots::validation_svg(&trace, &title).map_err(core(&[]))?;
        staging.file(&dir.file(&format!("validation-{}.svg", a.set))?, |w| w.write_all(svg.as_bytes()))?;
        if let Some(fit) = surfaces {
            let voltages: Vec<Option<f64>> =
                if fit.series.dim() == 3 { vec![Some(0.5), Some(2.5), Some(4.5)] } else { vec![None] };
            for u in voltages {
                let name = u.map_or("surface.svg".to_string(), |u| format!("surface-{u}V.svg"));
                let t = format!(
                    "Chebyshev surface, {} data set {}{}",
                    fit.spec.source.name(),
                    fit.spec.set(),
                    u.map_or(String::new(), |u| format!(" at {u} V"))
                );
                let svg = plots::surface_svg(fit, u, &t).map_err(core(&[]))?;
                staging.file(&dir.file(&name)?, |w| w.write_all(svg.as_bytes()))?;
            }
        }
        staging.commit()?;
    }
    match a.format {
        OutputFormat::Json => match data_quality {
            Some(data_quality) => print_json(&DykeValidation { merit, data_quality }),
            None => print_json(&merit),
        },
        OutputFormat::Table => {
            let mut t = Table::new();
            t.set_header(["reference RMS (N)", "predicted RMS (N)", "RMS difference", "NRMSE"]);
            t.add_row([
                format!("{:.2}", merit.reference_rms),
                format!("{:.2}", merit.predicted_rms),
                format!("{:+.2} %", 100.0 * merit.rms_difference),
                format!("{:.2} %", 100.0 * merit.nrmse),
            ]);
            outln!("{t}");
            Ok(())
        }
    }
}
