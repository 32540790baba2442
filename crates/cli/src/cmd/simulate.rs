//! `mrdamp simulate`: one closed-loop run, its metrics, and optionally its time series. The
//! settings' flags are those of `mrdamp_scenario::ScenarioPatch` (parsed into their types by
//! clap), applied to the defaults by `mrdamp_scenario::resolve` or to a `--scenario` file by
//! `Scenario::apply`, then validated: the resolution the Python package shares.

use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_scenario::setting_names::{FrontEnd, in_words, name_of};
use mrdamp_scenario::{self as scenario, ScenarioPatch};

use crate::error::CliError;
use mrdamp_sim::{CsvRows, Discard, MAX_RECORD_EVERY};

use crate::output::{OutFile, OutputFormat, Staging, print_json, write_error};

/// Arguments of `mrdamp simulate`: the run's settings and its outputs; the plant, road and
/// suspension are required without a `--scenario` file.
#[derive(Debug, clap::Args)]
#[command(
    mut_arg("plant", |a| a.required_unless_present("scenario")),
    mut_arg("road", |a| a.required_unless_present("scenario")),
    mut_arg("suspension", |a| a.required_unless_present("scenario"))
)]
pub struct Args {
    /// The settings of the run (`--plant`, `--road`, …, `--smc-*`, `--controller-params`).
    #[command(flatten)]
    pub settings: ScenarioPatch,
    /// Output format.
    #[arg(
        long,
        default_value = "table",
        value_parser = OutputFormat::parser(
            "One JSON object `{\"scenario\", \"metrics\", \"comfort\"}` (comfort: ISO 2631-1 Wk a_w, VDV)",
            "A human-readable table",
        )
    )]
    pub format: OutputFormat,
    /// Also write the time series as CSV (header row, `t` first, then the reported signals),
    /// streamed as the run goes (memory does not grow with --duration).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// With --out: write every N-th sample only (t = 0, N·dt, 2N·dt, …), N within
    /// [1, 1000000000]; the metrics and comfort still use every sample [default: 1].
    #[arg(long, value_name = "N")]
    pub record_every: Option<usize>,
    /// Take every setting from a scenario file (TOML in the form of the JSON's `scenario`
    /// object, as written by --save-scenario; or that JSON); the flags given override it.
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Also write the run's scenario as TOML (rerun with --scenario FILE to the same bytes).
    #[arg(long)]
    pub save_scenario: Option<PathBuf>,
    /// A fault in the sensor stage or the coil supply, TARGET:KIND[=VALUE]@START[-END], e.g.
    /// sws:stuck@2.0, force:bias=5%@1-3, power:loss@2 (repeatable; see README "Fault injection");
    /// given, they replace the faults of a --scenario file.
    #[arg(long = "fault", value_name = "FAULT")]
    pub fault: Vec<String>,
}

/// Runs `mrdamp simulate`.
pub fn run(a: Args) -> Result<(), CliError> {
    let out = a.out.as_deref().map(|p| OutFile::check("--out", p)).transpose()?;
    let every = record_every(a.record_every, out.is_some())?;
    let save = a.save_scenario.as_deref().map(|p| OutFile::check("--save-scenario", p)).transpose()?;
    let settings = &a.settings;
    for (setting, path) in settings.files() {
        crate::output::reads(&name_of(setting, FrontEnd::Cli), path)?;
    }
    let in_flags = |e| CliError::from_core(in_words(e, FrontEnd::Cli), &[]);
    let mut scenario = match &a.scenario {
        Some(path) => {
            crate::output::reads("--scenario", path)?;
            let base = scenario::read_scenario(path)
                .map_err(|e| CliError::of_input(&e, format!("--scenario {e}")))?;
            base.apply(settings)
        }
        None => scenario::resolve(settings),
    }
    .map_err(in_flags)?;
    if !a.fault.is_empty() {
        scenario.faults = a.fault.iter().map(|f| parse_fault(f)).collect::<Result<_, _>>()?;
    }
    let scenario = scenario.validate().map_err(in_flags)?;
    for (setting, path) in scenario.files_read() {
        crate::output::reads(&name_of(setting, FrontEnd::Cli), path)?;
    }
    let (suspension, duration) = (scenario.suspension, scenario.sim.duration);
    let flags: Vec<&str> = scenario::SIMULATE_FLAGS.iter().copied().chain(["fault"]).collect();
    let core = |e| CliError::from_core(in_words(e, FrontEnd::Cli), &flags);

    // The rows stream into --out's temporary file as the run goes; the metrics and comfort
    // are running sums (`mrdamp_scenario::run_streaming`), so memory does not grow with the
    // duration.
    let mut staged = Staging::default();
    let result = match &out {
        Some(out) => staged.stream(out, |w| {
            let mut csv = CsvRows::every_column(w, every).map_err(core)?;
            let run = scenario::run_streaming(&scenario, &mut csv);
            run.map_err(|e| csv.take_io_error().map_or_else(|| core(e), |io| write_error(out.path(), io)))
        })?,
        None => scenario::run_streaming(&scenario, &mut Discard).map_err(core)?,
    };
    if let Some(save) = &save {
        let text =
            scenario::scenario_to_toml(&result.scenario).map_err(|e| CliError::Usage(e.to_string()))?;
        staged.file(save, |w| w.write_all(text.as_bytes()))?;
    }
    staged.commit()?;
    match a.format {
        OutputFormat::Json => {
            let comfort = result.comfort;
            let mut json = serde_json::json!({ "scenario": result.scenario, "metrics": result.metrics, "comfort": comfort });
            if let Some(faults) = &result.faults {
                json["faults"] = serde_json::json!(faults);
            }
            print_json(&json)
        }
        OutputFormat::Table => {
            let mut t = Table::new();
            t.set_header(["signal", "ptp", "rms", "max_abs"]);
            for name in &result.signals {
                if let Some(m) = result.metrics.get(name) {
                    t.add_row([
                        name.clone(),
                        format!("{:.6e}", m.ptp),
                        format!("{:.6e}", m.rms),
                        format!("{:.6e}", m.max_abs),
                    ]);
                }
            }
            let base = result.scenario.base.map(|b| format!(" on a {b} quarter car")).unwrap_or_default();
            let road = match (&settings.road, &a.scenario) {
                (Some(road), _) => road.to_string(),
                (None, Some(file)) => format!("of {}", file.display()),
                (None, None) => String::new(),
            };
            outln!(
                "{} with {} suspension{base}, road {road}, {} s (SI units)",
                result.scenario.plant.name(),
                suspension,
                duration
            );
            outln!("{t}");
            for f in result.faults.iter().flat_map(|r| &r.faults) {
                let at = |t: Option<f64>| t.map_or("never".to_string(), |t| format!("{t} s"));
                let corner = f.corner.map_or(String::new(), |c| format!(" at corner {c}"));
                outln!(
                    "fault {}: detected {}{corner}, passive from {}",
                    f.fault,
                    at(f.detected_at),
                    at(f.fallback_at)
                );
            }
            Ok(())
        }
    }
}

/// The `--record-every` of a run: 1 by default; given, it must be within [1,
/// `MAX_RECORD_EVERY`] and come with --out (it thins the rows written there, nothing else).
fn record_every(every: Option<usize>, has_out: bool) -> Result<usize, CliError> {
    let Some(n) = every else { return Ok(1) };
    if !(1..=MAX_RECORD_EVERY).contains(&n) {
        return Err(CliError::usage(
            "--record-every",
            n,
            format!("must be within [1, {MAX_RECORD_EVERY}] (write every N-th sample to --out)"),
        ));
    }
    if !has_out {
        return Err(CliError::usage(
            "--record-every",
            n,
            "needs --out (it thins the rows written there; the metrics use every sample)",
        ));
    }
    Ok(n)
}

/// One `--fault` value, parsed by the library's grammar (`mrdamp_sim::fault`).
fn parse_fault<T: std::str::FromStr<Err = mrdamp_core::Error>>(text: &str) -> Result<T, CliError> {
    text.parse().map_err(|e: mrdamp_core::Error| match e {
        mrdamp_core::Error::InvalidParameter { value, expected, .. } => {
            CliError::usage("--fault", value, expected)
        }
        other => CliError::Usage(format!("--fault {text}: {other}")),
    })
}
