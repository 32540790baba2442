//! `mrdamp reproduce`: every thesis study on the built-in defaults.
//!
//! The studies read the repository's data files (the shipped networks of `fixtures/networks/`
//! and the Dyke 1996 record of `fixtures/data/dyke-1996/`), so this one command needs a
//! checkout of the mrdamp repository (`--repository`, default the current directory); every
//! other command works from an installed binary anywhere. The files are checked before any
//! work and a missing one is named (exit 2).

use std::path::{Path, PathBuf};

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use mrdamp_report::reproduce::{Generator, Sources, all, report, stamp};

use crate::error::CliError;
use crate::output::{OutDir, Staging};

/// Arguments of `mrdamp reproduce`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Directory for the report (`reproduction.md`), the fixtures (`*.json`) and the plots;
    /// written as a whole at the end (an interrupted run leaves nothing).
    #[arg(long, default_value = "mrdamp-reproduction")]
    pub out: PathBuf,
    /// A checkout of the mrdamp repository, whose data files the studies read
    /// (fixtures/networks/*.json, fixtures/data/dyke-1996/ranran_50_converted.csv).
    #[arg(long, default_value = ".")]
    pub repository: PathBuf,
}

/// The repository files the studies read, relative to its root.
pub const NEEDED: [&str; 5] = [
    "fixtures/networks/inverse-rnn.json",
    "fixtures/networks/direct-rnn.json",
    "fixtures/networks/direct-fnn.json",
    "fixtures/networks/inverse-fnn.json",
    "fixtures/data/dyke-1996/ranran_50_converted.csv",
];

/// The studies' sources in the checkout `root`, every needed file present and each network
/// readable (before any study runs).
fn sources(root: &Path) -> Result<Sources, CliError> {
    for rel in NEEDED {
        let path = root.join(rel);
        if path.is_file() && rel.ends_with(".json") {
            mrdamp_nn::Narx::load(&path)
                .map_err(|e| CliError::usage("--repository", root.display(), format!("{rel}: {e}")))?;
        }
        if !path.is_file() {
            return Err(CliError::usage(
                "--repository",
                root.display(),
                format!(
                    "must be a checkout of the mrdamp repository: {rel} is missing there \
                     (`mrdamp reproduce` reads the repository's data; run it in the checkout or pass \
                     --repository DIR)"
                ),
            ));
        }
    }
    let root = root.canonicalize().with_context(|| format!("resolving {}", root.display()))?;
    Ok(Sources {
        networks_dir: root.join("fixtures/networks"),
        dyke_record: Some(root.join("fixtures/data/dyke-1996/ranran_50_converted.csv")),
        root,
    })
}

/// Runs `mrdamp reproduce`.
pub fn run(a: Args) -> Result<(), CliError> {
    let out = OutDir::check("--out", &a.out, true)?;
    let sources = sources(&a.repository)?;
    let mut staging = Staging::default();
    staging.dir(&out)?;
    let bar = ProgressBar::new_spinner().with_style(
        ProgressStyle::with_template("{spinner} [{elapsed_precise}] {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    // The spinner shows only on a terminal; elsewhere (a log, CI) each study is a line.
    let lines = !std::io::IsTerminal::is_terminal(&std::io::stderr());
    let started = std::time::Instant::now();
    let mut artifacts = all(&sources, &mut |study| {
        if lines {
            note!("[{:6.1} s] {study}", started.elapsed().as_secs_f64());
        }
        bar.set_message(study.to_string());
    })
    // A malformed data file under --repository is the user's input (exit 2, naming it).
    .map_err(|e| match e {
        mrdamp_core::Error::Data { .. } => CliError::usage("--repository", a.repository.display(), e),
        other => CliError::Other(other.into()),
    })?;
    stamp(&mut artifacts, Generator::Cli);
    bar.set_message("figures 6.8-6.11, 7.9, 7.10");
    let figs = mrdamp_report::figures::figures(&sources.vehicle(), &sources.seat())
        .map_err(|e| CliError::Other(e.into()))?;
    bar.finish_and_clear();
    for art in &artifacts {
        let text = serde_json::to_string_pretty(&art.json).context("serialising")? + "\n";
        staging.file(&out.file(&art.file)?, |w| w.write_all(text.as_bytes()))?;
        outln!("{}", art.markdown);
    }
    let study_figures = artifacts.iter().flat_map(|art| art.figures.iter().cloned());
    let figs: Vec<(String, String)> = figs.into_iter().chain(study_figures).collect();
    for (name, svg) in &figs {
        staging.file(&out.file(&format!("figures/{name}"))?, |w| w.write_all(svg.as_bytes()))?;
    }
    let md = report(&artifacts, Generator::Cli);
    staging.file(&out.file("reproduction.md")?, |w| w.write_all(md.as_bytes()))?;
    staging.commit()?;
    outln!(
        "wrote {} fixtures, {} figures (figures/) and reproduction.md to {}",
        artifacts.len(),
        figs.len(),
        a.out.display()
    );
    Ok(())
}
