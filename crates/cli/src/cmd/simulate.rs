//! `mrdamp simulate`: one closed-loop run, its metrics, and optionally its time series. The
//! flags become `mrdamp_scenario::SimulateArgs`, resolved by `mrdamp_scenario::resolve` (onto
//! a `--scenario` file when given): the resolution the Python package shares.

use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_scenario::setting_names::{FrontEnd, in_words};
use mrdamp_scenario::{self as scenario, PlantKind, SimulateArgs};

use crate::error::CliError;
use mrdamp_sim::{CsvRows, Discard, MAX_RECORD_EVERY};

use crate::output::{OutFile, OutputFormat, Staging, print_json, write_error};

mod smc_flags;

/// Arguments of `mrdamp simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The plant: quarter-car, seat, half-car or full-car.
    #[arg(long, value_parser = PlantKind::NAMES.to_vec(), required_unless_present = "scenario")]
    pub plant: Option<String>,
    /// The road: bump, random, band-limited, csv:PATH (a t,x profile in s and m), or
    /// iso8608:CLASS / iso8608:gd=G,w=W[,…] (see `mrdamp road --help`). Random and
    /// band-limited roads are built whole before the run (band-limited: one FFT over the
    /// duration, ≈ 0.9 GB at 10 000 s).
    #[arg(long, required_unless_present = "scenario")]
    pub road: Option<String>,
    /// Vehicle speed (m/s), within (0, 100], for bump (default 0.856), random and iso8608
    /// (default 20); for the half and full car on other roads, the forward speed that delays
    /// the rear wheels (default 20).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Seed of the random, band-limited and iso8608 roads [default: 1].
    #[arg(long)]
    pub seed: Option<u64>,
    /// The plant's own suspension: passive, mr-passive, or SYSTEM+DAMPER with SYSTEM one of
    /// smc, skyhook, groundhook, hybrid (per corner on a car) or modal-skyhook (cars only) and
    /// DAMPER one of cs, hsf, sfm, inverse-rnn.
    #[arg(long, required_unless_present = "scenario")]
    pub suspension: Option<String>,
    /// For the seat: the suspension of the quarter car beneath it (default passive).
    #[arg(long)]
    pub base: Option<String>,
    /// The inverse network for `…+inverse-rnn`: a network file (JSON), trained at --dt
    /// (default: the shipped inverse-rnn, built into the binary).
    #[arg(long)]
    pub network: Option<PathBuf>,
    /// Simulated time (s); default 5 (bump), 10 (random, band-limited), the profile's length (csv).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Controller sample interval (s), within [1e-6, 0.1] [default: 0.001].
    #[arg(long)]
    pub dt: Option<f64>,
    /// RK4 sub-steps per sample [default: 10].
    #[arg(long)]
    pub substeps: Option<usize>,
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
    /// The MR damper's model and parameters from a file (`{"model", "parameters"}` with model
    /// modified-bouc-wen, bouc-wen or bingham, e.g. written by `mrdamp identify`) instead of
    /// Table 4.1.
    #[arg(long)]
    pub damper_params: Option<PathBuf>,
    /// The sliding mode's settings (`--smc-lambda`, …; Table 6.2 by default).
    #[command(flatten)]
    pub smc: smc_flags::SmcFlags,
    /// For --plant half-car|full-car: the vehicle's parameters from a file (the form of
    /// fixtures/vehicles/sedan.json) instead of the shipped sedan.
    #[arg(long)]
    pub vehicle_params: Option<PathBuf>,
    /// Controller settings from a JSON file: any of the scenario's `controllers` fields
    /// (passive, skyhook, groundhook, hybrid, hsf, sfm, cs, inverse_rnn; each object partial)
    /// and `sliding_mode`, over the presets (or the --scenario file's); --smc-* override it.
    #[arg(long, value_name = "FILE")]
    pub controller_params: Option<PathBuf>,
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

impl Args {
    /// The settings of the run (everything but the outputs and the base scenario).
    fn settings(&self) -> SimulateArgs {
        SimulateArgs {
            plant: self.plant.clone(),
            road: self.road.clone(),
            speed: self.speed,
            seed: self.seed,
            suspension: self.suspension.clone(),
            base: self.base.clone(),
            network: self.network.clone(),
            duration: self.duration,
            dt: self.dt,
            substeps: self.substeps,
            damper_params: self.damper_params.clone(),
            smc: self.smc.settings(),
            vehicle_params: self.vehicle_params.clone(),
            controller_params: self.controller_params.clone(),
        }
    }
}

/// Runs `mrdamp simulate`.
pub fn run(a: Args) -> Result<(), CliError> {
    let out = a.out.as_deref().map(|p| OutFile::check("--out", p)).transpose()?;
    let every = record_every(a.record_every, out.is_some())?;
    let save = a.save_scenario.as_deref().map(|p| OutFile::check("--save-scenario", p)).transpose()?;
    let settings = a.settings();
    let scenario = match &a.scenario {
        Some(path) => {
            let base = scenario::read_scenario(path)
                .map_err(|e| CliError::of_input(&e, format!("--scenario {e}")))?;
            scenario::resolve_onto(&base, &settings)
        }
        None => scenario::resolve(&settings),
    }
    .map_err(|e| CliError::from_core(in_words(e, FrontEnd::Cli), &[]))?;
    let mut scenario = scenario;
    if !a.fault.is_empty() {
        scenario.faults = a.fault.iter().map(|f| parse_fault(f)).collect::<Result<_, _>>()?;
    }
    let (suspension, duration) = (scenario.suspension, scenario.sim.duration);
    let flags: Vec<&str> = scenario::SIMULATE_FLAGS.iter().copied().chain(["fault"]).collect();
    let core = |e| CliError::from_core(e, &flags);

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
            let road = match (&a.road, &a.scenario) {
                (Some(road), _) => road.clone(),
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
