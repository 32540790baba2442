//! `mrdamp track`: the force-tracking study of thesis §5.7.5 (Fig 5.22) on the virtual rig.

use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_experiments::tracking::{
    self, TrackController, TrackingConfig, TrackingMetrics, TrackingRoad, TrackingStudy,
};
use mrdamp_report::tracking_plot::{PlotWindow, fig_5_22_svg};

use crate::error::CliError;
use crate::output::{OutFile, OutputFormat, print_json};

/// The `--format json` help.
const TRACK_JSON_HELP: &str = "JSON: one object per controller with the keys `controller`, `force_nrmse`, \
     `peak_error`, `mean_voltage`, `rms_voltage`, `voltage_total_variation_per_s`, `mean_power_w`, \
     `switches_per_s`, `actuator_saturated_samples` (samples at which the rig's actuator ran at its \
     speed limit) (an array of them for `--controller all`)";

/// Arguments of `mrdamp track`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The damper controller, or `all` for the comparison.
    #[arg(long, value_parser = controller_names())]
    pub controller: String,
    /// The trained inverse network (JSON) for inverse-rnn, trained at the rig's 1 ms
    /// interval; default the shipped inverse-rnn, built into the binary.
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
    #[arg(long, default_value = "table", value_parser = OutputFormat::parser(TRACK_JSON_HELP, "A comparison table"))]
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

    let plot = a.plot.as_deref().map(|p| OutFile::check("--plot", p)).transpose()?;
    let network = if wanted.contains(&TrackController::InverseRnn) {
        let (_, net) =
            mrdamp_scenario::shipped::inverse_network("--network", a.network.as_deref(), cfg.rig.dt)
                .map_err(|e| CliError::from_core(e, &[]))?;
        Some(net)
    } else if let Some(p) = &a.network {
        crate::output::reads("--network", p)?;
        return Err(CliError::usage(
            "--network",
            p.display(),
            "applies only to --controller inverse-rnn|all",
        ));
    } else {
        None
    };

    let study =
        tracking::study(&cfg, &wanted, network.as_ref()).map_err(|e| CliError::from_core(e, FLAGS))?;
    if let Some(plot) = &plot {
        let svg = fig_5_22_svg(&study, window).map_err(|e| CliError::from_core(e, FLAGS))?;
        plot.write(|w| w.write_all(svg.as_bytes()))?;
    }
    /// A controller's metrics and how often the rig's actuator saturated under it.
    #[derive(serde::Serialize)]
    struct Row<'a> {
        #[serde(flatten)]
        metrics: &'a TrackingMetrics,
        actuator_saturated_samples: u64,
    }
    let metrics: Vec<Row<'_>> = study
        .runs
        .iter()
        .map(|r| Row { metrics: &r.metrics, actuator_saturated_samples: r.actuator_saturated_samples })
        .collect();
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
        "saturated",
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
            r.actuator_saturated_samples.to_string(),
        ]);
    }
    outln!("{t}");
    outln!(
        "rig: virtual (modified Bouc-Wen, load-cell noise, actuator lag), {} road, seed {}, {} s at {} s; \
         force NRMSE against the measured force; saturated: samples at the actuator's \
         speed limit ({} m/s)",
        study.config.road.name(),
        study.config.seed,
        study.config.duration,
        study.config.rig.dt,
        study.config.rig.max_speed
    );
    Ok(())
}
