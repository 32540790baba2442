//! `mrdamp rig`: generate a test record on the virtual rig (thesis Tables 5.1, 5.2).

use std::path::PathBuf;

use clap::ValueEnum;
use mrdamp_report::rig_figures::{RigFiguresConfig, fig_5_4, fig_5_17};
use mrdamp_rig::{Program, Rig, RigConfig, sidecar_path, to_csv};
use mrdamp_signal::{max_abs, rms};

use crate::error::CliError;
use crate::output::{OutFile, Staging, print_json};

/// The records `mrdamp rig` generates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RecordKind {
    /// Table 5.1: the 50 s training record.
    Training,
    /// Table 5.2 set 1: A = 0.008 m, V = 3 V, 2 s.
    #[value(name = "validation-1")]
    Validation1,
    /// Table 5.2 set 2: A = 0.003 m, v = 2 + 2 sin(2π·2t), 2 s.
    #[value(name = "validation-2")]
    Validation2,
    /// Table 5.2 set 3: A = 0.0025 m, v = GWN(0–2 Hz, ±2.5 V) + 2 V, 2 s.
    #[value(name = "validation-3")]
    Validation3,
}

/// The thesis figures `mrdamp rig --figure` draws from rig records.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FigureKind {
    /// Fig 5.4: time histories of the Table 5.1 training record.
    #[value(name = "5.4")]
    Fig54,
    /// Fig 5.17: validation set 1 at 0, 20, 40, 60 °C (history, zoom, F–x and F–ẋ loops).
    #[value(name = "5.17")]
    Fig517,
}

/// Arguments of `mrdamp rig`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Which record.
    #[arg(long, value_enum, required_unless_present = "figure", conflicts_with = "figure")]
    pub record: Option<RecordKind>,
    /// Draw a thesis figure from rig records instead (SVG to --out; --temperature is
    /// ignored by 5.17, which uses 0, 20, 40 and 60 °C).
    #[arg(long, value_enum)]
    pub figure: Option<FigureKind>,
    /// Damper surface temperature (°C), within [-40, 150]; the temperature law is
    /// calibrated on 0–60 °C.
    #[arg(long, default_value_t = 20.0, allow_negative_numbers = true)]
    pub temperature: f64,
    /// Seed of the program's noise signals and of the load-cell noise.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Switch load-cell noise, displacement quantisation and actuator lag off.
    #[arg(long)]
    pub ideal: bool,
    /// Output CSV (`t,x,voltage,force,temperature`); the generator settings go to the same path
    /// with the extension `.json`. With --figure, the SVG file.
    #[arg(long)]
    pub out: PathBuf,
}

const FLAGS: &[&str] = &["temperature", "seed", "out"];

/// Runs `mrdamp rig`.
pub fn run(a: Args) -> Result<(), CliError> {
    let core = |e| CliError::from_core(e, FLAGS);
    let out = OutFile::check("--out", &a.out)?;
    let base = if a.ideal { RigConfig::ideal() } else { RigConfig::default() };
    let config = base.at_temperature(a.temperature).with_seed(a.seed);
    let record = match (a.record, a.figure) {
        (_, Some(figure)) => return draw(figure, config, &a, &out),
        (Some(r), None) => r,
        (None, None) => return Err(CliError::usage("--record", "(none)", "give --record or --figure")),
    };
    let program = match record {
        RecordKind::Training => Program::table_5_1(a.seed),
        RecordKind::Validation1 => Program::validation(1, a.seed),
        RecordKind::Validation2 => Program::validation(2, a.seed),
        RecordKind::Validation3 => Program::validation(3, a.seed),
    }
    .map_err(core)?;
    let sidecar = sidecar_path(&a.out);
    if sidecar == a.out {
        return Err(CliError::usage(
            "--out",
            a.out.display(),
            "must not end in .json: the settings go to FILE.json",
        ));
    }
    let sidecar = out.sibling(&sidecar)?;
    let rig = Rig::new(config).map_err(core)?;
    let record = rig.run(&program).map_err(core)?;
    // The record and its settings are staged together and renamed into place at the end.
    let csv = to_csv(&record).map_err(core)?;
    let settings = serde_json::to_string_pretty(&rig.settings(&program)).map_err(anyhow::Error::from)?;
    let mut staging = Staging::default();
    staging.file(&out, |w| w.write_all(csv.as_bytes()))?;
    staging.file(&sidecar, |w| writeln!(w, "{settings}"))?;
    staging.commit()?;
    print_json(&serde_json::json!({
        "record": program.spec().name(),
        "out": a.out.display().to_string(),
        "settings": sidecar_path(&a.out).display().to_string(),
        "samples": record.len(),
        "temperature": a.temperature,
        "seed": a.seed,
        "ideal": a.ideal,
        "force_rms": rms(&record.force),
        "force_max_abs": max_abs(&record.force),
    }))
}

/// Draws a figure to `--out` and prints its summary as JSON.
fn draw(figure: FigureKind, rig: RigConfig, a: &Args, out: &OutFile) -> Result<(), CliError> {
    let core = |e| CliError::from_core(e, FLAGS);
    let cfg = RigFiguresConfig { rig, seed: a.seed, ..RigFiguresConfig::default() };
    let (svg, summary) = match figure {
        FigureKind::Fig54 => {
            let f = fig_5_4(&cfg).map_err(core)?;
            let json = serde_json::json!({ "figure": "5.4", "summary": &f });
            (f.svg, json)
        }
        FigureKind::Fig517 => {
            let f = fig_5_17(&cfg).map_err(core)?;
            let json = serde_json::json!({ "figure": "5.17", "rows": &f.rows });
            (f.svg, json)
        }
    };
    out.write(|w| w.write_all(svg.as_bytes()))?;
    print_json(&summary)
}
