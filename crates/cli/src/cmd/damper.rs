//! `mrdamp damper`: a damper model on an ideal test machine.

use std::io::Write;

use clap::ValueEnum;
use mrdamp_bouc_wen::MODEL_NAMES;
use mrdamp_experiments::damper_test::{self, DamperTest, Sine};
use mrdamp_records::Channel::{Displacement, Force, Time, Velocity, Voltage};
use mrdamp_records::to_csv;
use mrdamp_sim::SimConfig;

use crate::error::CliError;
use crate::output::print_json;

/// What `damper` prints: the time series or its metrics.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DamperOutput {
    /// CSV on stdout: `t,x,xdot,voltage,force` (the one record writer, `mrdamp_records::to_csv`).
    Csv,
    /// One JSON object `{"scenario", "metrics"}`.
    Json,
}

/// Arguments of `mrdamp damper`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The model, with its preset parameters (or give `--params`).
    #[arg(long, value_parser = MODEL_NAMES.to_vec(), required_unless_present = "params")]
    pub model: Option<String>,
    /// A parameter file (`{"model", "parameters"}`, e.g. written by `mrdamp identify`).
    #[arg(long, conflicts_with = "model")]
    pub params: Option<std::path::PathBuf>,
    /// Displacement amplitude A (m).
    #[arg(long)]
    pub amplitude: f64,
    /// Frequency f (Hz).
    #[arg(long)]
    pub frequency: f64,
    /// Constant command voltage (V), within [0, 10].
    #[arg(long)]
    pub voltage: f64,
    /// Duration (s).
    #[arg(long, default_value_t = 2.0)]
    pub duration: f64,
    /// Sample interval (s).
    #[arg(long, default_value_t = 1e-3)]
    pub dt: f64,
    /// RK4 sub-steps per sample.
    #[arg(long, default_value_t = 10)]
    pub substeps: usize,
    /// Output format.
    #[arg(long, value_enum)]
    pub format: DamperOutput,
}

const FLAGS: &[&str] = &["amplitude", "frequency", "voltage", "duration", "dt", "substeps"];

/// Runs `mrdamp damper`.
pub fn run(a: Args) -> Result<(), CliError> {
    let test = DamperTest {
        damper: match (&a.params, &a.model) {
            (Some(p), _) => mrdamp_bouc_wen::ParametricModel::load(p)
                .map_err(|e| CliError::Usage(format!("--params {}: {e}", p.display())))?,
            (None, m) => {
                damper_test::preset(m.as_deref().unwrap_or("")).map_err(|e| CliError::from_core(e, FLAGS))?
            }
        },
        motion: Sine { amplitude: a.amplitude, frequency: a.frequency },
        voltage: a.voltage,
        sim: SimConfig { dt: a.dt, substeps: a.substeps, duration: a.duration, ..SimConfig::default() },
    };
    let result = damper_test::run(&test).map_err(|e| CliError::from_core(e, FLAGS))?;
    match a.format {
        DamperOutput::Json => {
            print_json(&serde_json::json!({ "scenario": result.scenario, "metrics": result.metrics }))
        }
        DamperOutput::Csv => {
            let text = to_csv(&result.record, &[Time, Displacement, Velocity, Voltage, Force])
                .map_err(|e| CliError::from_core(e, FLAGS))?;
            std::io::stdout().lock().write_all(text.as_bytes())?;
            Ok(())
        }
    }
}
