//! `mrdamp simulate`: one closed-loop run, its metrics, and optionally its time series.

use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_scenario::{self as scenario, PlantKind};

use crate::error::CliError;
use crate::output::{OutputFormat, print_json, write_atomic};

/// Arguments of `mrdamp simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The plant: quarter-car or seat.
    #[arg(long, value_parser = PlantKind::NAMES.to_vec())]
    pub plant: String,
    /// The road: bump, random, band-limited, or csv:PATH (a t,x profile in s and m).
    #[arg(long)]
    pub road: String,
    /// Vehicle speed (m/s) for bump (default 0.856) and random (default 20).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Seed of the random and band-limited roads.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The plant's own suspension: passive, mr-passive, or SYSTEM+DAMPER with SYSTEM one of
    /// smc, skyhook, groundhook, hybrid and DAMPER one of cs, hsf, sfm, inverse-rnn.
    #[arg(long)]
    pub suspension: String,
    /// For the seat: the suspension of the quarter car beneath it (default passive).
    #[arg(long)]
    pub base: Option<String>,
    /// The inverse network for `…+inverse-rnn` (default: the shipped fixtures/networks/inverse-rnn.json).
    #[arg(long)]
    pub network: Option<PathBuf>,
    /// Simulated time (s); default 5 (bump), 10 (random, band-limited), the profile's length (csv).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Controller sample interval (s).
    #[arg(long, default_value_t = 1e-3)]
    pub dt: f64,
    /// RK4 sub-steps per sample.
    #[arg(long, default_value_t = 10)]
    pub substeps: usize,
    /// Output format.
    #[arg(
        long,
        default_value = "table",
        value_parser = OutputFormat::parser(
            "One JSON object `{\"scenario\", \"metrics\"}`",
            "A human-readable table",
        )
    )]
    pub format: OutputFormat,
    /// Also write the time series as CSV (header row, `t` first).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The MR damper's model and parameters from a file (`{"model", "parameters"}` with model
    /// modified-bouc-wen, bouc-wen or bingham, e.g. written by `mrdamp identify`) instead of
    /// Table 4.1.
    #[arg(long)]
    pub damper_params: Option<PathBuf>,
}

const FLAGS: &[&str] = &["speed", "seed", "duration", "dt", "substeps"];

impl Args {
    /// The settings of the run (everything but the output flags).
    fn settings(&self) -> scenario::SimulateArgs {
        scenario::SimulateArgs {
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
        }
    }
}

/// Runs `mrdamp simulate`.
pub fn run(a: Args) -> Result<(), CliError> {
    let network = super::shipped_networks_dir().join("inverse-rnn.json");
    let scenario = scenario::resolve(&a.settings(), &network).map_err(|e| CliError::from_core(e, FLAGS))?;
    let (suspension, duration) = (scenario.suspension, scenario.sim.duration);
    let result = scenario::run(&scenario).map_err(|e| CliError::from_core(e, FLAGS))?;

    if let Some(path) = &a.out {
        let cols: Vec<&str> = result.signals.iter().map(String::as_str).collect();
        write_atomic(path, |w| result.record.write_csv(w, &cols))?;
    }
    match a.format {
        OutputFormat::Json => {
            print_json(&serde_json::json!({ "scenario": result.scenario, "metrics": result.metrics }))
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
            outln!(
                "{} with {} suspension{base}, road {}, {} s (SI units)",
                a.plant,
                suspension,
                a.road,
                duration
            );
            outln!("{t}");
            Ok(())
        }
    }
}
