//! The summary table of `mrdamp sweep`: one row per point of the grid's axes other than the
//! seeds, with the mean over its seeds of each chosen metric's RMS.

use std::collections::BTreeMap;

use comfy_table::Table;
use mrdamp_scenario::{GridRun, SweepGrid};
use serde_json::Value;

use super::results::metrics_of;
use crate::error::CliError;

/// A run's values of the grid's axes other than the seed: `(key, value)` in axis order.
type GridPoint = Vec<(String, Value)>;

/// The metrics shown by default, where a run has them: comfort, working space, road holding.
const DEFAULT_METRICS: [&str; 6] = [
    "body_acceleration",
    "sws",
    "dynamic_tyre_load",
    "seat_acceleration",
    "seat_travel",
    "heave_acceleration",
];

/// Prints the table of `runs` with their result `lines` (by index).
pub fn print(
    grid: &SweepGrid,
    runs: &[GridRun],
    lines: &BTreeMap<usize, String>,
    ran: usize,
    metrics: &[String],
) -> Result<(), CliError> {
    let seed_keys: Vec<&str> = grid.axes.iter().filter(|a| a.is_seed()).map(|a| a.key.as_str()).collect();
    let is_seed = |key: &str| seed_keys.contains(&key);
    let results: Vec<Option<BTreeMap<String, Value>>> =
        runs.iter().map(|r| lines.get(&r.index).and_then(|l| metrics_of(l))).collect();
    let names: Vec<String> = if metrics.is_empty() {
        let first = results.iter().flatten().next();
        DEFAULT_METRICS
            .iter()
            .filter(|m| first.is_some_and(|f| f.contains_key(**m)))
            .map(|m| (*m).to_string())
            .collect()
    } else {
        metrics.to_vec()
    };
    if let Some(missing) = names.iter().find(|m| !results.iter().flatten().any(|r| r.contains_key(*m))) {
        let known: Vec<&String> =
            results.iter().flatten().next().map(|r| r.keys().collect()).unwrap_or_default();
        let known: Vec<&str> = known.iter().map(|s| s.as_str()).collect();
        return Err(CliError::usage(
            "--metric",
            missing,
            format!("no run reports it; they report {}", known.join(", ")),
        ));
    }
    // Groups in grid order of their first run.
    let mut groups: Vec<(GridPoint, Vec<usize>)> = Vec::new();
    for (i, run) in runs.iter().enumerate() {
        let key: GridPoint = run.point.iter().filter(|(k, _)| !is_seed(k)).cloned().collect();
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, members)) => members.push(i),
            None => groups.push((key, vec![i])),
        }
    }
    let axes: Vec<String> =
        groups.first().map(|(k, _)| k.iter().map(|(n, _)| n.clone()).collect()).unwrap_or_default();
    let failed_any = results.iter().any(Option::is_none);
    let mut table = Table::new();
    let mut header: Vec<String> = axes.clone();
    header.push("runs".into());
    if failed_any {
        header.push("failed".into());
    }
    header.extend(names.iter().map(|m| format!("{m} rms")));
    table.set_header(header);
    for (key, members) in &groups {
        let mut row: Vec<String> =
            key.iter().map(|(_, v)| v.as_str().map_or_else(|| v.to_string(), String::from)).collect();
        let ok: Vec<&BTreeMap<String, Value>> = members.iter().filter_map(|&i| results[i].as_ref()).collect();
        row.push(members.len().to_string());
        if failed_any {
            row.push((members.len() - ok.len()).to_string());
        }
        for m in &names {
            let values: Vec<f64> = ok
                .iter()
                .filter_map(|r| r.get(m).and_then(|v| v.get("rms")).and_then(Value::as_f64))
                .collect();
            row.push(if values.is_empty() {
                "-".into()
            } else {
                format!("{:.4e}", values.iter().sum::<f64>() / values.len() as f64)
            });
        }
        table.add_row(row);
    }
    let seeds = !seed_keys.is_empty();
    outln!(
        "{} runs ({ran} run now, {} kept from the results file){}; RMS in SI units",
        runs.len(),
        runs.len() - ran,
        if seeds { ", each row the mean over its seeds" } else { "" }
    );
    outln!("{table}");
    Ok(())
}
