//! The results file of `mrdamp sweep`, a journal of its runs: one JSON line per run, in grid
//! order,
//!
//! `{"index":I,"scenario":{…},"inputs":{…},"metrics":{…}}`
//!
//! - `index`: the run's place in the grid (0-based);
//! - `scenario`: the run's scenario, as `mrdamp simulate --format json` shows it;
//! - `inputs`: only in the line of a run that reads files (a `csv:` road profile, a network
//!   file): each file's content hash by the setting that names it,
//!   `{"road":"fnv1a64:…"}` ([`Inputs`]);
//! - `metrics` by signal, or `error`, a string, for a run that failed.
//!
//! A resumed sweep reads it ([`Existing::read`]) and keeps the lines that are this grid's runs
//! from unchanged files. A line without `inputs` keeps a run that reads no file; a run that
//! reads files is run again when its line holds no hash of one of them.

use std::collections::BTreeMap;
use std::path::Path;

use mrdamp_core::Error;
use mrdamp_scenario::{GridRun, RunSummary};
use serde_json::Value;

use super::inputs::{FileHashes, Inputs, Stale};
use crate::error::CliError;

/// What every line of the journal starts with.
const LINE_START: &str = "{\"index\":";

/// The start of run `index`'s line, up to its outcome: what a kept line must begin with to
/// count as this grid's run, read from unchanged files.
#[derive(Clone, Debug)]
pub struct Prefix {
    /// `{"index":I,"scenario":{…},`: the run's part.
    run: String,
    /// The files it reads.
    inputs: Inputs,
    /// The run's part, then its inputs' (`"inputs":{…},`, or nothing).
    start: String,
}

impl Prefix {
    /// The prefixes of every run of the grid file `grid`, each input file hashed once.
    pub fn all(runs: &[GridRun], grid: &Path) -> Result<Vec<Self>, CliError> {
        let mut hashes = FileHashes::default();
        runs.iter().map(|run| Self::of(run, Inputs::of(run, grid, &mut hashes)?)).collect()
    }

    /// The prefix of `run`'s line, which read `inputs`.
    fn of(run: &GridRun, inputs: Inputs) -> Result<Self, CliError> {
        let scenario = serde_json::to_string(&run.scenario).map_err(anyhow::Error::from)?;
        let run = format!("{LINE_START}{},\"scenario\":{scenario},", run.index);
        let start = format!("{run}{}", inputs.json_field());
        Ok(Self { run, inputs, start })
    }
}

/// Run `prefix`'s whole line (with its newline): its metrics, or its error.
pub fn line(prefix: &Prefix, outcome: Result<RunSummary, Error>) -> String {
    let rest = match outcome {
        Ok(result) => serde_json::to_string(&result.metrics).map(|m| format!("\"metrics\":{m}")),
        Err(e) => serde_json::to_string(&e.to_string()).map(|m| format!("\"error\":{m}")),
    };
    // Metrics are plain numbers by name and errors strings: neither can fail to serialise.
    format!("{}{}}}\n", prefix.start, rest.unwrap_or_default())
}

/// What an existing results file holds.
#[derive(Debug, Default)]
pub struct Existing {
    /// The kept lines (each with its newline), by run index.
    pub kept: BTreeMap<usize, String>,
    /// The runs whose line is dropped because a file they read has changed since, by run
    /// index.
    pub stale: BTreeMap<usize, Stale>,
    /// The length (bytes) of its complete lines: what stays when it is appended to.
    pub valid_len: u64,
    /// Whether new lines can go after its complete lines: the kept lines are in increasing
    /// index order and none was dropped (else the file is rewritten).
    pub appendable: bool,
}

impl Existing {
    /// Reads a results file's bytes (`path` names it in messages; an empty file is an empty
    /// journal). Every complete line must be a run of this grid: a JSON object whose index
    /// is in the grid and seen once, beginning with that run's scenario, with its metrics or
    /// error. It is kept when the files the run read are unchanged (their hashes, `inputs`,
    /// are those of the files now), and dropped to be run again when one changed. Anything
    /// else refuses the file (exit 2), before it is touched.
    ///
    /// A last line without its newline is a write cut short (a crash, SIGKILL) and is
    /// dropped, when it can be one: it begins as every line does (`{"index":`, or as much of
    /// it as was written) and follows at least one complete line (all of them, as above,
    /// runs of this grid). So only a journal of this grid is ever cut, and only in its last
    /// line: any other incomplete last line, and a file of some bytes but no complete line
    /// (which could be anything), are refused.
    pub fn read(bytes: &[u8], path: &Path, prefixes: &[Prefix]) -> Result<Self, CliError> {
        let complete = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        let (lines, tail) = bytes.split_at(complete);
        let mut out = Self { appendable: true, ..Self::default() };
        let mut previous = None;
        for (n, chunk) in lines.split_inclusive(|&b| b == b'\n').enumerate() {
            let (index, verdict) = classify(chunk, prefixes).map_err(|f| f.at(path, n + 1))?;
            if out.kept.contains_key(&index) || out.stale.contains_key(&index) {
                return Err(Foreign::OtherGrid(format!("repeats run {index}")).at(path, n + 1));
            }
            match verdict {
                Verdict::Kept(text) => {
                    out.kept.insert(index, text.to_string());
                }
                Verdict::Stale(why) => {
                    out.stale.insert(index, why);
                    out.appendable = false;
                }
            }
            out.appendable &= previous.is_none_or(|p| p < index);
            previous = Some(index);
        }
        if !tail.is_empty() {
            let line_number = lines.iter().filter(|&&b| b == b'\n').count() + 1;
            check_torn(tail, line_number, path)?;
        }
        out.valid_len = complete as u64;
        Ok(out)
    }
}

/// What a complete line of the journal is to this grid.
enum Verdict<'a> {
    /// A run of this grid whose input files are unchanged: its text.
    Kept(&'a str),
    /// A run of this grid that read a file since changed.
    Stale(Stale),
}

/// Why a line refuses the file.
enum Foreign {
    /// It is no line of a sweep's results: the file is something else.
    NotJournal(String),
    /// It is a line of a sweep's results, but not of this grid.
    OtherGrid(String),
}

impl Foreign {
    /// The error of the file `path` whose line `line_number` is this.
    fn at(self, path: &Path, line_number: usize) -> CliError {
        let (why, what) = match self {
            Self::NotJournal(why) => (why, NOT_A_JOURNAL),
            Self::OtherGrid(why) => {
                (why, "the file holds results of another grid; name a new --out, or remove it to start again")
            }
        };
        CliError::usage("--out", path.display(), format!("line {line_number} {why}: {what}"))
    }
}

/// The end of the message refusing a file that is not a sweep's results.
const NOT_A_JOURNAL: &str = "it is not a results file of mrdamp sweep; name another --out";

/// The verdict on one complete line (with its newline), and the run it is.
fn classify<'a>(chunk: &'a [u8], prefixes: &[Prefix]) -> Result<(usize, Verdict<'a>), Foreign> {
    let text = std::str::from_utf8(chunk).map_err(|_| Foreign::NotJournal("is not UTF-8 text".into()))?;
    let value: Value =
        serde_json::from_str(text).map_err(|e| Foreign::NotJournal(format!("is not a JSON object ({e})")))?;
    let index = value
        .get("index")
        .and_then(Value::as_u64)
        .and_then(|i| usize::try_from(i).ok())
        .ok_or_else(|| Foreign::NotJournal("has no run index".into()))?;
    let prefix = prefixes.get(index).ok_or_else(|| {
        Foreign::OtherGrid(format!("is run {index}, beyond this grid's {} runs", prefixes.len()))
    })?;
    let other = || Foreign::OtherGrid(format!("is run {index} of a different scenario"));
    let outcome = value.get("metrics").is_some() || value.get("error").is_some();
    if !outcome || !text.starts_with(&prefix.run) {
        return Err(other());
    }
    if text.starts_with(&prefix.start) {
        return Ok((index, Verdict::Kept(text)));
    }
    let changed = prefix.inputs.changed(value.get("inputs")).ok_or_else(other)?;
    Ok((index, Verdict::Stale(changed)))
}

/// Checks the incomplete last line `tail`, line `line_number` of the file: a write cut short,
/// or the file refused (see [`Existing::read`]).
fn check_torn(tail: &[u8], line_number: usize, path: &Path) -> Result<(), CliError> {
    let common = tail.len().min(LINE_START.len());
    let torn = tail[..common] == LINE_START.as_bytes()[..common];
    let after_a_line = line_number > 1;
    if torn && after_a_line {
        return Ok(());
    }
    let message = if after_a_line {
        format!(
            "line {line_number}, the last, has no newline and is not the start of a results line: \
             {NOT_A_JOURNAL}"
        )
    } else if torn {
        format!(
            "has no complete line, only the start of one ({} bytes): {NOT_A_JOURNAL} (a sweep killed \
             within its first line leaves such a file: remove it to start again)",
            tail.len()
        )
    } else {
        format!("has no complete line ({} bytes without a newline): {NOT_A_JOURNAL}", tail.len())
    };
    Err(CliError::usage("--out", path.display(), message))
}

/// The metrics of a line (none for a failed run).
pub fn metrics_of(line: &str) -> Option<BTreeMap<String, Value>> {
    let value: Value = serde_json::from_str(line).ok()?;
    serde_json::from_value(value.get("metrics")?.clone()).ok()
}
