//! `mrdamp reproduce`: every thesis study on the built-in defaults.

use std::path::PathBuf;

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use mrdamp_report::reproduce::{Sources, all, report};

use crate::error::CliError;
use crate::output::write_atomic;

/// Arguments of `mrdamp reproduce`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Directory for the report (`reproduction.md`), the fixtures (`*.json`) and the plots.
    #[arg(long, default_value = "mrdamp-reproduction")]
    pub out: PathBuf,
}

/// Runs `mrdamp reproduce`.
pub fn run(a: Args) -> Result<(), CliError> {
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    let bar = ProgressBar::new_spinner().with_style(
        ProgressStyle::with_template("{spinner} [{elapsed_precise}] {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    let sources = Sources {
        root: super::repository_root(),
        networks_dir: super::shipped_networks_dir(),
        dyke_record: super::shipped_dyke_record(),
    };
    let artifacts = all(&sources, &mut |study| bar.set_message(study.to_string()))
        .map_err(|e| CliError::Other(e.into()))?;
    bar.set_message("figures 6.8-6.11, 7.9, 7.10");
    let figs = mrdamp_report::figures::figures(&sources.vehicle(), &sources.seat())
        .map_err(|e| CliError::Other(e.into()))?;
    bar.finish_and_clear();
    for art in &artifacts {
        let text = serde_json::to_string_pretty(&art.json).context("serialising")? + "\n";
        write_atomic(&a.out.join(&art.file), |w| w.write_all(text.as_bytes()))?;
        outln!("{}", art.markdown);
    }
    let fig_dir = a.out.join("figures");
    std::fs::create_dir_all(&fig_dir).with_context(|| format!("creating {}", fig_dir.display()))?;
    for (name, svg) in &figs {
        write_atomic(&fig_dir.join(name), |w| w.write_all(svg.as_bytes()))?;
    }
    let md = report(&artifacts);
    write_atomic(&a.out.join("reproduction.md"), |w| w.write_all(md.as_bytes()))?;
    outln!(
        "wrote {} fixtures, {} figures (figures/) and reproduction.md to {}",
        artifacts.len(),
        figs.len(),
        a.out.display()
    );
    Ok(())
}
