//! `mrdamp comfort`: ISO 2631-1 evaluation values of an acceleration column of a CSV file,
//! and the `comfort` object of `mrdamp simulate --format json`.

use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_comfort::{ComfortMetrics, WeightedSummary, Weighting};
use mrdamp_sim::Record;

use crate::error::CliError;
use crate::output::{OutputFormat, print_json};

/// Arguments of `mrdamp comfort`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A CSV file with a header row, a time column `t` (s, uniformly spaced) and the
    /// acceleration column (m/s²), e.g. the `--out` of `mrdamp simulate`.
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
    let column = mrdamp_records::read_column(&a.data, &a.column)
        .map_err(|e| CliError::Usage(format!("--data {} --column {}: {e}", a.data.display(), a.column)))?;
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

/// Wk `a_w` and VDV of `column` of `record`, or `None` when it has no such column.
fn summary(record: &Record, column: &str) -> Result<Option<WeightedSummary>, mrdamp_core::Error> {
    record.column(column).map(|c| WeightedSummary::of(c, record.dt, Weighting::Wk)).transpose()
}

/// The `comfort` object of `simulate --format json`: Wk-weighted `a_w` (m/s²) and VDV
/// (m/s^1.75) of the body acceleration (from `vehicle`, the quarter car beneath a seat, when
/// given) and of the seat acceleration where there is a seat; `null` when the sample
/// interval is too coarse for the weighting (`dt` > 2.5 ms).
pub fn simulate_comfort(record: &Record, vehicle: Option<&Record>) -> serde_json::Value {
    let body = summary(vehicle.unwrap_or(record), "body_acceleration");
    let seat = summary(record, "seat_acceleration");
    match (body, seat) {
        (Ok(body), Ok(seat)) => {
            let mut v = serde_json::json!({ "weighting": "wk", "body": body });
            if let Some(s) = seat {
                v["seat"] = serde_json::json!(s);
            }
            v
        }
        _ => serde_json::Value::Null,
    }
}
