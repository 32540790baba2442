//! The tasks behind `cargo xtask`: regenerate (or check) the reproduced fixtures and report.
#![warn(missing_docs)]

pub mod fmu;

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use mrdamp_report::reproduce::{Artifact, Generator, Sources, all, report};
use serde_json::Value;

/// Drift allowed by `--check` between a regenerated and a committed number, relative to the
/// larger magnitude or to 1 when both are below 1 (so that ratios near zero, such as a 0.2 %
/// relative difference, are held to 1e-9 absolute): the runs are deterministic, so anything
/// beyond rounding noise is a real change.
pub const CHECK_TOLERANCE: f64 = 1e-9;

/// The workspace root (the parent of `xtask/`).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

fn pretty(v: &Value) -> Result<String> {
    Ok(serde_json::to_string_pretty(v)? + "\n")
}

/// The Dyke 1996 record shipped under `root` (`fixtures/data/dyke-1996/`).
pub fn dyke_record(root: &Path) -> PathBuf {
    root.join("fixtures/data/dyke-1996/ranran_50_converted.csv")
}

/// The files the studies read, in the repository at `root`.
pub fn sources(root: &Path) -> Sources {
    let dyke = dyke_record(root);
    Sources {
        root: root.to_path_buf(),
        networks_dir: root.join("fixtures/networks"),
        dyke_record: dyke.exists().then_some(dyke),
    }
}

/// Runs every study, printing progress to stderr.
pub fn artifacts() -> Result<Vec<Artifact>> {
    let start = std::time::Instant::now();
    let sources = sources(&root());
    // The fixtures include the Chebyshev fit on the real Dyke 1996 record, shipped in
    // `fixtures/data/dyke-1996/`; without it they cannot be regenerated or checked.
    if sources.dyke_record.is_none() {
        bail!(
            "the Dyke 1996 record is missing: expected fixtures/data/dyke-1996/ranran_50_converted.csv in the repository"
        );
    }
    let arts = all(&sources, &mut |s| eprintln!("[{:7.1} s] {s}", start.elapsed().as_secs_f64()))?;
    eprintln!("[{:7.1} s] done", start.elapsed().as_secs_f64());
    Ok(arts)
}

/// The bytes of a figure: the SVG itself, or its PNG for a name ending in `.png`.
fn figure_bytes(name: &str, svg: &str) -> Result<Vec<u8>> {
    if name.ends_with(".png") {
        return mrdamp_report::png::svg_to_png(svg).with_context(|| format!("rasterising {name}"));
    }
    Ok(svg.as_bytes().to_vec())
}

/// Writes `fixtures/reproduced/*.json`, the figures `docs/figures/*.svg` and
/// `docs/reproduction.md` under `root`.
pub fn write(root: &Path, arts: &[Artifact]) -> Result<()> {
    let dir = root.join("fixtures/reproduced");
    fs::create_dir_all(&dir)?;
    for a in arts {
        fs::write(dir.join(&a.file), pretty(&a.json)?).with_context(|| format!("writing {}", a.file))?;
    }
    let figures = root.join("docs/figures");
    for (name, svg) in arts.iter().flat_map(|a| &a.figures) {
        fs::create_dir_all(&figures)?;
        fs::write(figures.join(name), figure_bytes(name, svg)?)
            .with_context(|| format!("writing docs/figures/{name}"))?;
    }
    fs::write(root.join("docs/reproduction.md"), report(arts, Generator::Xtask))
        .context("writing docs/reproduction.md")?;
    Ok(())
}

/// Compares two JSON values; numbers within [`CHECK_TOLERANCE`] (relative) are equal.
/// Returns the path of the first difference.
pub fn diff(a: &Value, b: &Value, path: &str) -> Option<String> {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap_or(f64::NAN), y.as_f64().unwrap_or(f64::NAN));
            let scale = x.abs().max(y.abs()).max(1.0);
            ((x - y).abs() / scale > CHECK_TOLERANCE).then(|| format!("{path}: {x} vs {y}"))
        }
        (Value::Array(x), Value::Array(y)) => {
            if x.len() != y.len() {
                return Some(format!("{path}: {} vs {} elements", x.len(), y.len()));
            }
            x.iter().zip(y).enumerate().find_map(|(i, (p, q))| diff(p, q, &format!("{path}[{i}]")))
        }
        (Value::Object(x), Value::Object(y)) => {
            if let Some(k) =
                x.keys().find(|k| !y.contains_key(*k)).or_else(|| y.keys().find(|k| !x.contains_key(*k)))
            {
                return Some(format!("{path}.{k}: present on one side only"));
            }
            x.iter().find_map(|(k, v)| diff(v, &y[k], &format!("{path}.{k}")))
        }
        _ => (a != b).then(|| format!("{path}: {a} vs {b}")),
    }
}

/// Checks the committed fixtures and report under `root` against a fresh run: fails on any
/// missing, extra or drifted file.
pub fn check(root: &Path, arts: &[Artifact]) -> Result<()> {
    let dir = root.join("fixtures/reproduced");
    let mut problems = Vec::new();
    for a in arts {
        let path = dir.join(&a.file);
        match fs::read_to_string(&path) {
            Err(_) => problems.push(format!("{}: missing", a.file)),
            Ok(text) => match serde_json::from_str::<Value>(&text) {
                Err(e) => problems.push(format!("{}: not JSON ({e})", a.file)),
                Ok(old) => {
                    if let Some(d) = diff(&old, &a.json, "") {
                        problems.push(format!("{}: {d}", a.file));
                    }
                }
            },
        }
    }
    let expected: Vec<&str> = arts.iter().map(|a| a.file.as_str()).collect();
    if let Ok(entries) = fs::read_dir(&dir) {
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            if name.ends_with(".json") && !expected.contains(&name.as_str()) {
                problems.push(format!("{name}: no longer generated"));
            }
        }
    }
    for (name, svg) in arts.iter().flat_map(|a| &a.figures) {
        if fs::read(root.join("docs/figures").join(name)).ok() != Some(figure_bytes(name, svg)?) {
            problems.push(format!("docs/figures/{name}: missing or differs from a fresh run"));
        }
    }
    let md = fs::read_to_string(root.join("docs/reproduction.md")).unwrap_or_default();
    if md != report(arts, Generator::Xtask) {
        problems.push("docs/reproduction.md: differs from a fresh run".to_string());
    }
    if problems.is_empty() {
        Ok(())
    } else {
        bail!(
            "reproduced fixtures are out of date (run `cargo xtask reproduce-tables`):\n  {}",
            problems.join("\n  ")
        )
    }
}
