//! The results file of `mrdamp sweep`: one JSON line per run, `{"index", "scenario",
//! "metrics"}` (or `"error"` for a run that failed), and the reading of an existing one for
//! a resumed sweep.

use std::collections::BTreeMap;
use std::path::Path;

use mrdamp_core::Error;
use mrdamp_scenario::{GridRun, RunSummary};
use serde_json::Value;

use crate::error::CliError;

/// The start of run `index`'s line, `{"index":I,"scenario":{…},`: what a kept line must
/// begin with to count as this grid's run.
#[derive(Clone, Debug)]
pub struct Prefix(String);

impl Prefix {
    /// The prefix of `run`'s line.
    pub fn of(run: &GridRun) -> Result<Self, CliError> {
        let scenario = serde_json::to_string(&run.scenario).map_err(anyhow::Error::from)?;
        Ok(Self(format!("{{\"index\":{},\"scenario\":{scenario},", run.index)))
    }
}

/// Run `prefix`'s whole line (with its newline): its metrics, or its error.
pub fn line(prefix: &Prefix, outcome: Result<RunSummary, Error>) -> String {
    let rest = match outcome {
        Ok(result) => serde_json::to_string(&result.metrics).map(|m| format!("\"metrics\":{m}")),
        Err(e) => serde_json::to_string(&e.to_string()).map(|m| format!("\"error\":{m}")),
    };
    // Metrics are plain numbers by name and errors strings: neither can fail to serialise.
    format!("{}{}}}\n", prefix.0, rest.unwrap_or_default())
}

/// What an existing results file holds.
#[derive(Debug, Default)]
pub struct Existing {
    /// The kept lines (each with its newline), by run index.
    pub kept: BTreeMap<usize, String>,
    /// The length (bytes) of its complete lines: what stays when it is appended to.
    pub valid_len: u64,
    /// Whether the kept lines are in increasing index order (else the file is rewritten).
    pub in_order: bool,
}

impl Existing {
    /// Reads a results file's bytes (`path` names it in messages; an empty file is an empty
    /// journal). A last line without its newline (an interrupted write) is dropped; any
    /// complete line that is not a run of this grid — not JSON, an index out of range or seen
    /// twice, another scenario — refuses the file (exit 2).
    pub fn read(bytes: &[u8], path: &Path, prefixes: &[Prefix]) -> Result<Self, CliError> {
        let foreign = |line_number: usize, why: String| {
            CliError::usage(
                "--out",
                path.display(),
                format!(
                    "line {line_number} {why}: the file holds results of another grid; name a new --out, \
                     or remove it to start again"
                ),
            )
        };
        let mut out = Self { in_order: true, ..Self::default() };
        let mut offset = 0usize;
        let mut previous = None;
        for (n, chunk) in bytes.split_inclusive(|&b| b == b'\n').enumerate() {
            if !chunk.ends_with(b"\n") {
                break; // a torn last line: redone
            }
            let text = std::str::from_utf8(chunk).map_err(|_| foreign(n + 1, "is not UTF-8 text".into()))?;
            let value: Value = serde_json::from_str(text)
                .map_err(|e| foreign(n + 1, format!("is not a JSON object ({e})")))?;
            let index = value
                .get("index")
                .and_then(Value::as_u64)
                .and_then(|i| usize::try_from(i).ok())
                .ok_or_else(|| foreign(n + 1, "has no run index".into()))?;
            let prefix = prefixes.get(index).ok_or_else(|| {
                foreign(n + 1, format!("is run {index}, beyond this grid's {} runs", prefixes.len()))
            })?;
            let outcome = value.get("metrics").is_some() || value.get("error").is_some();
            if !text.starts_with(&prefix.0) || !outcome {
                return Err(foreign(n + 1, format!("is run {index} of a different scenario")));
            }
            if out.kept.insert(index, text.to_string()).is_some() {
                return Err(foreign(n + 1, format!("repeats run {index}")));
            }
            out.in_order &= previous.is_none_or(|p| p < index);
            previous = Some(index);
            offset += chunk.len();
        }
        out.valid_len = offset as u64;
        Ok(out)
    }
}

/// The metrics of a line (none for a failed run).
pub fn metrics_of(line: &str) -> Option<BTreeMap<String, Value>> {
    let value: Value = serde_json::from_str(line).ok()?;
    serde_json::from_value(value.get("metrics")?.clone()).ok()
}
