//! `mrdamp track`: the force-tracking study of thesis §5.7.5 (Fig 5.22) on the virtual rig.

use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_experiments::tracking::{
    self, TrackController, TrackingConfig, TrackingMetrics, TrackingRoad, TrackingStudy,
};
use mrdamp_report::tracking_plot::{PlotWindow, fig_5_22_svg};

use crate::error::CliError;
use crate::output::{OutputFormat, print_json, write_atomic};

/// The `--format json` help.
const TRACK_JSON_HELP: &str = "JSON: one object per controller with the keys `controller`, `force_nrmse`, \
     `peak_error`, `mean_voltage`, `rms_voltage`, `voltage_total_variation_per_s`, `mean_power_w`, \
     `switches_per_s` (an array of them for `--controller all`)";

/// Arguments of `mrdamp track`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The damper controller, or `all` for the comparison.
    #[arg(long, value_parser = controller_names())]
    pub controller: String,
    /// The trained inverse network (JSON) for inverse-rnn; default the shipped
    /// fixtures/networks/inverse-rnn.json.
    #[arg(long)]
    pub network: Option<PathBuf>,
    /// The road under the vehicle that generates x and F_d: random (eq 6.23, the thesis's)
    /// or band-limited (the §6.5.2 HILS road, 0–3 Hz, ±0.02 m).
    #[arg(long, value_parser = TrackingRoad::NAMES.to_vec(), default_value = "random")]
    pub road: String,
    /// Seed of the road and of the rig's load-cell noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Duration of the tracking run (s).
    #[arg(long, default_value_t = 10.0)]
    pub duration: f64,
    /// Output format.
    #[arg(long, value_parser = OutputFormat::parser(TRACK_JSON_HELP, "A comparison table"))]
    pub format: OutputFormat,
    /// Also write Fig 5.22 (displacement, voltages, forces) as SVG.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Start and end (s) of the plotted window.
    #[arg(long, num_args = 2, value_names = ["START", "END"], default_values_t = [2.0, 5.0])]
    pub window: Vec<f64>,
}

/// The controllers' own names ([`TrackController::NAMES`]) and `all`.
fn controller_names() -> clap::builder::PossibleValuesParser {
    clap::builder::PossibleValuesParser::new(TrackController::NAMES.iter().copied().chain(["all"]))
}

const FLAGS: &[&str] = &["seed", "duration", "network", "window", "road"];

/// Runs `mrdamp track`.
pub fn run(a: Args) -> Result<(), CliError> {
    let road: TrackingRoad = a.road.parse().map_err(|e| CliError::from_core(e, FLAGS))?;
    let cfg = TrackingConfig { seed: a.seed, duration: a.duration, road, ..TrackingConfig::default() };
    cfg.validate().map_err(|e| CliError::from_core(e, FLAGS))?;
    let all = a.controller == "all";
    let wanted: Vec<TrackController> = if all {
        TrackController::ALL.to_vec()
    } else {
        vec![a.controller.parse().map_err(|e| CliError::from_core(e, FLAGS))?]
    };
    let window = PlotWindow {
        start: a.window.first().copied().unwrap_or(2.0),
        end: a.window.get(1).copied().unwrap_or(5.0),
    };
    if a.plot.is_some() && !(window.start >= 0.0 && window.end > window.start && window.start < a.duration) {
        return Err(CliError::usage(
            "--window",
            format!("{} {}", window.start, window.end),
            format!("must satisfy 0 <= START < END and START < --duration = {}", a.duration),
        ));
    }

    // The network: explicit, or the shipped one; `all` skips inverse-rnn when none is shipped.
    let needs_net = wanted.contains(&TrackController::InverseRnn);
    let network = match (&a.network, needs_net) {
        (_, false) => None,
        (Some(p), true) => Some(
            tracking::load_network(p)
                .map_err(|e| CliError::usage("--network", p.display(), e.to_string()))?,
        ),
        (None, true) => {
            let p = super::shipped_networks_dir().join("inverse-rnn.json");
            if p.is_file() {
                Some(
                    tracking::load_network(&p)
                        .map_err(|e| CliError::usage("--network", p.display(), e.to_string()))?,
                )
            } else if all {
                eprintln!("note: inverse-rnn skipped: no network at {} (pass --network FILE)", p.display());
                None
            } else {
                return Err(CliError::usage(
                    "--network",
                    "(none)",
                    format!("inverse-rnn needs a trained inverse network; none at {}", p.display()),
                ));
            }
        }
    };
    let wanted: Vec<TrackController> =
        wanted.into_iter().filter(|&c| c != TrackController::InverseRnn || network.is_some()).collect();

    let study =
        tracking::study(&cfg, &wanted, network.as_ref()).map_err(|e| CliError::from_core(e, FLAGS))?;
    if let Some(path) = &a.plot {
        let svg = fig_5_22_svg(&study, window).map_err(|e| CliError::from_core(e, FLAGS))?;
        write_atomic(path, |w| w.write_all(svg.as_bytes()))?;
    }
    let metrics: Vec<&TrackingMetrics> = study.runs.iter().map(|r| &r.metrics).collect();
    match a.format {
        OutputFormat::Json if all => print_json(&metrics),
        OutputFormat::Json => print_json(&metrics[0]),
        OutputFormat::Table => print_table(&study),
    }
}

fn print_table(study: &TrackingStudy) -> Result<(), CliError> {
    let mut t = Table::new();
    t.set_header([
        "controller",
        "force NRMSE",
        "peak error (N)",
        "mean v (V)",
        "RMS v (V)",
        "TV (V/s)",
        "power (W)",
        "switches/s",
    ]);
    for r in &study.runs {
        let m = &r.metrics;
        t.add_row([
            m.controller.clone(),
            format!("{:.4}", m.force_nrmse),
            format!("{:.1}", m.peak_error),
            format!("{:.3}", m.mean_voltage),
            format!("{:.3}", m.rms_voltage),
            format!("{:.1}", m.voltage_total_variation_per_s),
            format!("{:.4}", m.mean_power_w),
            format!("{:.1}", m.switches_per_s),
        ]);
    }
    outln!("{t}");
    outln!(
        "rig: virtual (modified Bouc-Wen, load-cell noise, actuator lag), {} road, seed {}, {} s at {} s; \
         force NRMSE against the measured force",
        study.config.road.name(),
        study.config.seed,
        study.config.duration,
        study.config.rig.dt
    );
    Ok(())
}
