//! The networks artifact (thesis chapter 5): the shipped networks' validation and the
//! force-tracking study with every damper controller (`chapter-5.json`).

use mrdamp_core::Error;
use mrdamp_experiments::networks::{self, NetworksConfig, ROOM_TEMPERATURE, target, validate_sets};
use mrdamp_experiments::tracking::{TrackController, TrackingConfig, TrackingMetrics, study};
use mrdamp_nn::Narx;
use serde_json::json;

use crate::artifact::{Artifact, GENERATED};
use crate::sources::Sources;

const NETWORKS: [&str; 4] = ["direct-fnn", "direct-rnn", "inverse-fnn", "inverse-rnn"];

/// `chapter-5.json`: the shipped networks of `sources` on the Table 5.2 sets (free run, one step, two-step force)
/// against the targets, and the §5.7.5 tracking study with every damper controller.
pub fn artifact(sources: &Sources, progress: &mut dyn FnMut(&str)) -> Result<Artifact, Error> {
    let cfg = NetworksConfig::default();
    let mut rows = Vec::new();
    let mut md = String::from(
        "## Chapter 5: neural networks and damper controllers\n\n### Table 5.2 validation of the shipped networks (virtual rig, 20 °C)\n\n\
         | network | set | free-run NRMSE | one-step NRMSE | two-step force NRMSE | target | met |\n|---|---|---:|---:|---:|---:|---|\n",
    );
    let mut direct = Vec::new();
    for name in NETWORKS {
        progress(&format!("chapter 5: validating {name}"));
        let net = Narx::load(&sources.network(name))?;
        let kind = net.spec.kind();
        let vals = validate_sets(&cfg, &net, ROOM_TEMPERATURE)?;
        for (i, v) in vals.iter().enumerate() {
            let headline = networks::headline(kind, v);
            let tgt = target(kind);
            let met = tgt.map(|t| headline <= t);
            md.push_str(&format!(
                "| {name} | {} | {:.2} % | {:.2} % | {} | {} | {} |\n",
                i + 1,
                100.0 * v.nrmse,
                100.0 * v.one_step_nrmse,
                v.force_nrmse.map_or("—".to_string(), |f| format!("{:.2} %", 100.0 * f)),
                tgt.map_or("—".to_string(), |t| format!("{:.0} %", 100.0 * t)),
                met.map_or("—", |m| if m { "yes" } else { "**no**" }),
            ));
            rows.push(json!({ "network": name, "set": i + 1, "validation": v, "target": tgt, "headline": headline, "met": met }));
        }
        if net.spec.direction == mrdamp_nn::Direction::Direct {
            direct.push((name, net));
        }
    }
    md.push_str(
        "\nThe targets are the issue's (direct FNN one-step, direct RNN free-run, inverse RNN two-step force); \
         the thesis prints no numbers for them (`fixtures/thesis/chapter-5.json`).\n\n\
         Against the rig's noise-free force (the direct networks are still fed the measured force), beside the \
         floor that the load-cell noise alone sets for any error against the measured force:\n\n\
         | network | set | noise floor | one-step NRMSE, noise-free | free-run NRMSE, noise-free |\n|---|---|---:|---:|---:|\n",
    );
    let mut noise_free = Vec::new();
    for (name, net) in &direct {
        for set in 1..=3u8 {
            let e = networks::noise_free_errors(&cfg, net, set, ROOM_TEMPERATURE)?;
            md.push_str(&format!(
                "| {name} | {set} | {:.2} % | {:.2} % | {:.2} % |\n",
                100.0 * e.noise_floor,
                100.0 * e.one_step_nrmse,
                100.0 * e.free_run_nrmse
            ));
            noise_free.push(json!({ "network": name, "errors": e }));
        }
    }
    progress("chapter 5: force tracking (§5.7.5)");
    let inverse = Narx::load(&sources.network("inverse-rnn"))?;
    let tcfg = TrackingConfig::default();
    let t = study(&tcfg, &TrackController::ALL, Some(&inverse))?;
    md.push_str("\n### §5.7.5 force tracking on the virtual rig (SMC desired force, random road)\n\n");
    let metrics: Vec<_> = t.runs.iter().map(|r| r.metrics.clone()).collect();
    md.push_str(&tracking_table(&metrics));
    md.push_str(
        "\nThe sliding-mode desired force is several times what a semi-active damper can deliver and is \
         uncorrelated with the stroke velocity, so no controller tracks it (NRMSE ≈ 1): the thesis's tracking \
         ranking cannot be tested meaningfully on these signals.\n",
    );
    Ok(Artifact {
        file: "chapter-5.json".to_string(),
        json: json!({
            "_generated": GENERATED,
            "validation": rows,
            "noise_free": noise_free,
            "tracking": { "config": tcfg, "metrics": metrics }
        }),
        markdown: md,
        figures: Vec::new(),
    })
}

/// The Markdown table of tracking runs: force NRMSE, peak error, voltage statistics, power
/// and switching of each controller (the columns of the thesis's §5.7.5 comparison).
pub(crate) fn tracking_table(metrics: &[TrackingMetrics]) -> String {
    let mut md = String::from(
        "| controller | force NRMSE | peak error (N) | mean V | RMS V | TV (V/s) | power (W) | switches/s |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for m in metrics {
        md.push_str(&format!(
            "| {} | {:.3} | {:.0} | {:.3} | {:.3} | {:.1} | {:.3} | {:.1} |\n",
            m.controller,
            m.force_nrmse,
            m.peak_error,
            m.mean_voltage,
            m.rms_voltage,
            m.voltage_total_variation_per_s,
            m.mean_power_w,
            m.switches_per_s
        ));
    }
    md
}
