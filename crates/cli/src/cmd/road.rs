//! `mrdamp road`: an ISO 8608 road profile as the `t,x` time series a vehicle at a speed sees
//! (spatial frequencies in cycles/m).

use std::io::Write;
use std::path::PathBuf;

use mrdamp_core::{Error, Road};
use mrdamp_road::{Iso8608Profile, Iso8608Road, MAX_SAMPLES, RoadName, RoadSpec, Side};

use mrdamp_scenario::setting_names::{FrontEnd, in_words};

use crate::error::CliError;
use crate::output::{OutFile, print_json};

/// Arguments of `mrdamp road`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The road: iso8608:CLASS (A–H, w = 2) or iso8608:gd=G,w=W (G in m³ at n0 = 0.1
    /// cycles/m), each optionally with ,n_min=…,n_max=… (band, cycles/m; default
    /// 0.011–2.83), ,length=… (m, default 8192) and ,tracks=identical|independent.
    #[arg(long)]
    pub profile: String,
    /// Vehicle speed (m/s), > 0.
    #[arg(long, default_value_t = RoadSpec::DEFAULT_SPEED)]
    pub speed: f64,
    /// Duration (s), > 0; speed·duration must not exceed the road length.
    #[arg(long, default_value_t = RoadSpec::DEFAULT_DURATION)]
    pub duration: f64,
    /// Seed of the road's random phases.
    #[arg(long, default_value_t = RoadSpec::DEFAULT_SEED)]
    pub seed: u64,
    /// Sample interval (s).
    #[arg(long, default_value_t = 1e-3)]
    pub dt: f64,
    /// Write the `t,x` CSV (s, m) here (read back by `simulate --road csv:FILE`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// What goes to stdout: csv, the `t,x` samples (only without --out); json, the settings,
    /// the RMS and the analytic RMS (m), with the samples when there is no --out.
    #[arg(long, default_value = "csv", value_parser = ["csv", "json"])]
    pub format: String,
}

/// The ISO 8608 profile of `--profile` (a road name, [`RoadName`], of the `iso8608:…` kind).
fn profile(text: &str) -> Result<Iso8608Profile, CliError> {
    let not_iso8608 = || {
        CliError::usage(
            "--profile",
            text,
            "must be iso8608:CLASS (A–H) or iso8608:gd=G,w=W[,n_min=…,n_max=…,length=…,tracks=…]",
        )
    };
    if RoadName::kind_of(text) != Some("iso8608") {
        return Err(not_iso8608());
    }
    // An `iso8608:…` name whose profile is wrong says what is wrong with the profile.
    match text.parse::<RoadName>() {
        Ok(RoadName::Iso8608(p)) => Ok(p),
        Err(Error::InvalidParameter { expected, .. }) => Err(CliError::usage("--profile", text, expected)),
        _ => Err(not_iso8608()),
    }
}

/// Runs `mrdamp road`.
pub fn run(a: Args) -> Result<(), CliError> {
    let out = a.out.as_deref().map(|p| OutFile::check("--out", p)).transpose()?;
    let p = profile(&a.profile)?;
    mrdamp_scenario::check_iso8608_drive(&p, a.speed, a.duration)
        .map_err(|e| CliError::from_core(in_words(e, FrontEnd::Cli), &[]))?;
    if !(a.dt.is_finite() && a.dt > 0.0) {
        return Err(CliError::usage("--dt", a.dt, "must be finite and > 0 (s)"));
    }
    let steps = (a.duration / a.dt).round();
    if steps >= MAX_SAMPLES as f64 {
        return Err(CliError::usage("--dt", a.dt, format!("gives {steps} samples, more than {MAX_SAMPLES}")));
    }
    let wheel = Iso8608Road::new(p, a.seed)
        .and_then(|r| r.wheel(Side::Left, a.speed, 0.0))
        .map_err(|e| CliError::from_core(e, &["speed", "seed"]))?;
    let n = steps as usize + 1;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * a.dt).collect();
    let x: Vec<f64> = t.iter().map(|&tk| wheel.excitation(tk).displacement + 0.0).collect();
    let write_csv = |w: &mut dyn Write| -> std::io::Result<()> {
        writeln!(w, "t,x")?;
        for (tk, xk) in t.iter().zip(&x) {
            writeln!(w, "{tk},{xk}")?;
        }
        Ok(())
    };
    if let Some(out) = &out {
        out.write(write_csv)?;
    }
    match (a.format.as_str(), &a.out) {
        ("json", out) => {
            let mut v = serde_json::json!({
                "profile": format!("iso8608:{p}"),
                "seed": a.seed,
                "speed": a.speed,
                "duration": a.duration,
                "dt": a.dt,
                "samples": n,
                "rms": mrdamp_signal::rms(&x),
                "analytic_rms": p.band_variance().sqrt(),
            });
            if out.is_none() {
                v["t"] = serde_json::json!(t);
                v["x"] = serde_json::json!(x);
            }
            print_json(&v)
        }
        (_, None) => {
            let mut w = std::io::BufWriter::new(std::io::stdout().lock());
            write_csv(&mut w).map_err(CliError::stdout)?;
            w.flush().map_err(CliError::stdout)?;
            Ok(())
        }
        (_, Some(_)) => Ok(()),
    }
}
