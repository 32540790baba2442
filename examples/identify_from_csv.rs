//! Identify a damper from a CSV record: the modified Bouc-Wen model fitted by global
//! differential evolution and Levenberg–Marquardt to a measured record, scored on a held-out
//! part. By default the record is the first 4 s of the real Dyke (1996) white-noise test
//! shipped in `fixtures/data/dyke-1996/` (cm and cm/s columns: `--units dyke` in the CLI),
//! decimated to ≈ 1 kHz, with a global stage cut down so that the program runs in seconds;
//! `mrdamp identify` runs the full settings.
//!
//! `cargo run -p mrdamp-examples --example identify_from_csv [FILE.csv [si|dyke]]`

use std::path::PathBuf;

use mrdamp_identify::{FitConfig, ModelKind, identify};
use mrdamp_records::{ColumnMap, Units, read_csv};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let shipped = concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/data/dyke-1996/ranran_50_converted.csv");
    let path = args.next().map_or_else(|| PathBuf::from(shipped), PathBuf::from);
    let units: Units = args.next().as_deref().unwrap_or("dyke").parse()?;

    // Columns are found by their header names; the units are declared once.
    let whole = read_csv(&path, &ColumnMap::of(units))?.decimate(3);
    let n = ((4.0 / whole.dt).round() as usize).min(whole.len());
    let record = whole.slice(0..n);
    println!("{}: {} samples at {:.3} ms", path.display(), record.len(), 1e3 * record.dt);

    let mut cfg = FitConfig::new(ModelKind::ModifiedBoucWen);
    cfg.holdout = 0.25; // the last quarter scores the fit
    cfg.de.population = 16;
    cfg.de.generations = 20;
    cfg.de_duration = 1.5;
    cfg.starts = 2;
    let fit = identify(&record, &cfg)?;

    println!("NRMSE fit part {:.4}, hold-out {:.4}", fit.nrmse_fit, fit.nrmse_holdout.unwrap_or(f64::NAN));
    println!("{}", serde_json::to_string_pretty(&fit.model)?);
    Ok(())
}
