//! `mrdamp plot`: figures of any CSV file mrdamp writes (simulate, damper, rig, road): time
//! series, power spectral densities and loops, as SVG or PNG.

use std::path::PathBuf;

use mrdamp_records::read_columns;
use mrdamp_report::png::svg_to_png;
use mrdamp_report::user_plot::{PlotKind, plot};

use crate::error::CliError;
use crate::output::OutFile;

/// Arguments of `mrdamp plot`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The CSV file (a file, a named pipe or /dev/stdin): a `t` column (s), uniformly spaced at
    /// an interval within [1e-7, 1e4] s, and named columns (no two of one name), as mrdamp's
    /// commands write; at least 2 rows.
    #[arg(long)]
    pub data: PathBuf,
    /// What to draw: `time` (each column against t), `psd` (each column's Welch PSD, log–log)
    /// or `loop` (the second column against the first, e.g. `--columns xdot,force`).
    #[arg(long, default_value = "time", value_parser = ["time", "psd", "loop"])]
    pub kind: String,
    /// Columns, comma-separated [default: every column but t; for `loop`: xdot,force].
    #[arg(long, value_delimiter = ',')]
    pub columns: Vec<String>,
    /// The figure: a file ending in `.svg` or `.png`.
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `mrdamp plot`.
pub fn run(a: Args) -> Result<(), CliError> {
    let png = match a.out.extension().and_then(|e| e.to_str()) {
        Some("svg") => false,
        Some("png") => true,
        _ => return Err(CliError::usage("--out", a.out.display(), "must end in .svg or .png")),
    };
    let out = OutFile::check("--out", &a.out)?;
    let kind: PlotKind = a.kind.parse().map_err(|e| CliError::from_core(e, &["kind"]))?;
    let mut names: Vec<&str> = a.columns.iter().map(String::as_str).collect();
    if kind == PlotKind::Loop && names.is_empty() {
        names = vec!["xdot", "force"];
    }
    if kind == PlotKind::Loop && names.len() != 2 {
        return Err(CliError::usage(
            "--columns",
            a.columns.join(","),
            "`loop` takes exactly two columns: x,y",
        ));
    }
    crate::output::reads("--data", &a.data)?;
    let columns = read_columns(&a.data, &names).map_err(|e| CliError::from_core(e, &[]))?;
    let title = format!("{}", a.data.display());
    let svg = plot(kind, &columns, &title).map_err(|e| CliError::from_core(e, &["columns"]))?;
    let bytes = if png { svg_to_png(&svg).map_err(|e| CliError::Other(e.into()))? } else { svg.into_bytes() };
    out.write(|w| w.write_all(&bytes))
}
