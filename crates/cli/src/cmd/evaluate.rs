//! `mrdamp evaluate`: replay a parameter file's model over a test record.

use std::path::PathBuf;

use mrdamp_bouc_wen::ParametricModel;

use mrdamp_records::Motion;

use crate::cmd::identify::load_record;
use crate::cmd::record_args::RecordArgs;
use crate::error::CliError;
use crate::output::{OutputFormat, print_json};

/// Arguments of `mrdamp evaluate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A parameter file (`{"model", "parameters"}`, e.g. written by `mrdamp identify`).
    #[arg(long)]
    pub params: PathBuf,
    /// The test record.
    #[command(flatten)]
    pub record: RecordArgs,
    /// Keep every N-th sample after a centred N-point mean, N within [1, 100]; at least 100
    /// samples must remain.
    #[arg(long, default_value_t = 1)]
    pub decimate: usize,
    /// Seconds at the start excluded from the score.
    #[arg(long, default_value_t = 0.0)]
    pub warmup: f64,
    /// Motion between samples.
    #[arg(long, value_enum, default_value_t = Motion::Hermite)]
    pub motion: Motion,
    /// Output format.
    #[arg(
        long,
        default_value = "json",
        value_parser = OutputFormat::parser(
            "`{\"nrmse\": f, \"samples\": n, \"data_quality\": {…}}`",
            "A one-row table"
        )
    )]
    pub format: OutputFormat,
}

/// Runs `mrdamp evaluate`.
pub fn run(a: Args) -> Result<(), CliError> {
    let model = ParametricModel::load(&a.params).map_err(|e| match e {
        mrdamp_core::Error::InvalidParameter { field, value, expected } => {
            CliError::usage(&format!("--params {}: {field}", a.params.display()), value, expected)
        }
        other => CliError::of_input(&other, format!("--params {other}")),
    })?;
    let rec = load_record(&a.record, a.decimate, a.motion)?;
    let score = mrdamp_identify::evaluate_scored(&model, &rec, a.warmup, a.record.keep_saturated)
        .map_err(|e| CliError::from_core(e, &["warmup"]))?;
    for warning in score.data_quality.warnings() {
        note!("{warning}");
    }
    let (nrmse, samples) = (score.nrmse, score.samples);
    match a.format {
        OutputFormat::Json => print_json(&serde_json::json!({
            "nrmse": nrmse,
            "samples": samples,
            "data_quality": score.data_quality,
        })),
        OutputFormat::Table => {
            let mut t = comfy_table::Table::new();
            t.set_header(["NRMSE", "samples scored"]);
            t.add_row([format!("{:.4} %", 100.0 * nrmse), samples.to_string()]);
            outln!("{t}");
            Ok(())
        }
    }
}
