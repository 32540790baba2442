//! `mrdamp comfort`: ISO 2631-1 evaluation values of an acceleration column of a CSV file
//! (the `comfort` object of `mrdamp simulate --format json` is `ScenarioResult::comfort`).

use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_comfort::{ComfortMetrics, Weighting};

use crate::error::CliError;
use crate::output::{OutputFormat, print_json};

/// Arguments of `mrdamp comfort`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A CSV file (a file, a named pipe or /dev/stdin) with a header row, a time column `t`
    /// (s, uniformly spaced at an interval within [1e-7, 1e4] s) and the acceleration column
    /// (m/s²; no two columns of one name), e.g. the `--out` of `mrdamp simulate`.
    #[arg(long)]
    pub data: PathBuf,
    /// The header name of the acceleration column (e.g. body_acceleration, seat_acceleration).
    #[arg(long)]
    pub column: String,
    /// The ISO 2631-1 frequency weighting: wk (vertical), wd (horizontal), wf (motion sickness).
    #[arg(long, default_value = "wk", value_parser = Weighting::NAMES)]
    pub weighting: String,
    /// Output format.
    #[arg(
        long,
        default_value = "table",
        value_parser = OutputFormat::parser(
            "One JSON object {\"a_w\", \"vdv\", \"mtvv\", \"crest_factor\", \"rms\"} (m/s², m/s^1.75)",
            "A human-readable table",
        )
    )]
    pub format: OutputFormat,
}

/// Runs `mrdamp comfort`.
pub fn run(a: Args) -> Result<(), CliError> {
    let weighting: Weighting =
        a.weighting.parse().map_err(|e| CliError::usage("--weighting", &a.weighting, e))?;
    let column = mrdamp_records::read_column(&a.data, &a.column).map_err(|e| {
        CliError::of_input(&e, format!("--data {} --column {}: {e}", a.data.display(), a.column))
    })?;
    let m = ComfortMetrics::of(&column.values, column.dt, weighting)
        .map_err(|e| CliError::Usage(format!("--data {} (dt = {} s): {e}", a.data.display(), column.dt)))?;
    match a.format {
        OutputFormat::Json => print_json(&m),
        OutputFormat::Table => {
            let mut t = Table::new();
            t.set_header(["quantity", "value", "unit"]);
            for (name, value, unit) in [
                ("a_w (weighted RMS)", m.a_w, "m/s²"),
                ("VDV", m.vdv, "m/s^1.75"),
                ("MTVV (1 s)", m.mtvv, "m/s²"),
                ("crest factor", m.crest_factor, "-"),
                ("RMS (unweighted)", m.rms, "m/s²"),
            ] {
                t.add_row([name.to_string(), format!("{value:.6e}"), unit.to_string()]);
            }
            outln!(
                "ISO 2631-1 {weighting} of `{}` in {} ({} samples at {} s)",
                a.column,
                a.data.display(),
                column.values.len(),
                column.dt
            );
            outln!("{t}");
            Ok(())
        }
    }
}
