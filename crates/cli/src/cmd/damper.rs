//! `mrdamp damper`: a damper model on an ideal test machine.

use std::io::Write;

use clap::ValueEnum;
use mrdamp_bouc_wen::MODEL_NAMES;
use mrdamp_experiments::damper_test::{self, DamperTest, Sine};
use mrdamp_sim::{CsvRows, Discard, SimConfig};

use crate::error::CliError;
use crate::output::print_json;

/// What `damper` prints: the time series or its metrics.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DamperOutput {
    /// CSV on stdout: `t,x,xdot,voltage,force`, written as the run goes.
    Csv,
    /// One JSON object `{"scenario", "metrics"}`.
    Json,
    /// A table of the metrics (PTP, RMS, max |·| of x, ẋ, force).
    Table,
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
    /// Displacement amplitude A (m), finite and ≥ 0; a run whose peak stroke speed 2πAf is
    /// beyond what --dt and --substeps integrate stably exits 2 saying what would be stable.
    #[arg(long)]
    pub amplitude: f64,
    /// Frequency f (Hz), within (0, 1/(10·dt)]: at least 10 samples per period.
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
    #[arg(long, value_enum, default_value_t = DamperOutput::Table)]
    pub format: DamperOutput,
}

const FLAGS: &[&str] = &["amplitude", "frequency", "voltage", "duration", "dt", "substeps"];

/// Runs `mrdamp damper`.
pub fn run(a: Args) -> Result<(), CliError> {
    let (lo, hi) = mrdamp_sim::DT_RANGE;
    if !(a.dt.is_finite() && (lo..=hi).contains(&a.dt)) {
        return Err(CliError::usage("--dt", a.dt, format!("must be within [{lo:e}, {hi}] (s)")));
    }
    if a.dt.is_finite() && a.dt > 0.0 && a.frequency.is_finite() && a.frequency * a.dt * 10.0 > 1.0 {
        return Err(CliError::usage(
            "--frequency",
            a.frequency,
            format!(
                "must be within (0, {}] Hz: at least 10 samples per period at --dt {} s",
                0.1 / a.dt,
                a.dt
            ),
        ));
    }
    let test = DamperTest {
        damper: match (&a.params, &a.model) {
            (Some(p), _) => mrdamp_bouc_wen::ParametricModel::load(p)
                .map_err(|e| CliError::of_input(&e, format!("--params {}: {e}", p.display())))?,
            (None, m) => {
                damper_test::preset(m.as_deref().unwrap_or("")).map_err(|e| CliError::from_core(e, FLAGS))?
            }
        },
        motion: Sine { amplitude: a.amplitude, frequency: a.frequency },
        voltage: a.voltage,
        sim: SimConfig { dt: a.dt, substeps: a.substeps, duration: a.duration, ..SimConfig::default() },
    };
    let inputs =
        format!("--amplitude {} m, --frequency {} Hz, --voltage {} V", a.amplitude, a.frequency, a.voltage);
    let advice = format!(
        "the peak stroke speed 2πAf = {:.3e} m/s is beyond what the model integrates stably at --dt {} s \
         with --substeps {}: lower --amplitude or --frequency, or raise --substeps",
        std::f64::consts::TAU * a.amplitude * a.frequency,
        a.dt,
        a.substeps
    );
    let diverged = |e| CliError::diverged_on(e, FLAGS, &inputs, &advice);
    // CSV rows go to stdout as the run computes them; the metrics are running sums, so the
    // memory does not grow with the duration.
    if a.format == DamperOutput::Csv {
        let mut csv = CsvRows::every_column(std::io::BufWriter::new(std::io::stdout().lock()), 1)
            .map_err(|e| CliError::from_core(e, FLAGS))?;
        let run = damper_test::run(&test, &mut csv);
        run.map_err(|e| csv.take_io_error().map_or_else(|| diverged(e), CliError::stdout))?;
        csv.into_inner().flush().map_err(CliError::stdout)?;
        return Ok(());
    }
    let result = damper_test::run(&test, &mut Discard).map_err(diverged)?;
    match a.format {
        DamperOutput::Json => {
            print_json(&serde_json::json!({ "scenario": result.scenario, "metrics": result.metrics }))
        }
        DamperOutput::Table => {
            let mut t = comfy_table::Table::new();
            t.set_header(["signal", "ptp", "rms", "max_abs"]);
            for (name, m) in &result.metrics {
                t.add_row([
                    name.clone(),
                    format!("{:.6e}", m.ptp),
                    format!("{:.6e}", m.rms),
                    format!("{:.6e}", m.max_abs),
                ]);
            }
            outln!(
                "{} at x = {} sin(2π·{} t) m, {} V, {} s (SI units)",
                result.scenario.damper.name(),
                a.amplitude,
                a.frequency,
                a.voltage,
                a.duration
            );
            outln!("{t}");
            Ok(())
        }
        DamperOutput::Csv => Ok(()), // streamed above
    }
}
