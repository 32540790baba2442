//! The chapter-4 and chapter-5 artifacts: Chebyshev fits (chapter-4.json) and the shipped
//! networks' validation with the force-tracking study (chapter-5.json).

use std::path::{Path, PathBuf};

use mrdamp_core::Error;
use mrdamp_nn::Narx;
use serde_json::json;

use crate::chapter4::{Chapter4Config, chapter_4, markdown as ch4_markdown};
use crate::controllers::networks_dir;
use crate::networks::{NetworksConfig, ROOM_TEMPERATURE, target, validate_sets};
use crate::reproduce::{Artifact, GENERATED};
use crate::tracking::{TrackController, TrackingConfig, study};

/// The Dyke 1996 record shipped in this repository (`fixtures/data/dyke-1996/`), when present.
pub fn dyke_record() -> Option<PathBuf> {
    let p =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/data/dyke-1996/ranran_50_converted.csv");
    p.exists().then_some(p)
}

/// Chapter 4: every Chebyshev fit and validation case, and the Dyke least-squares fit.
pub fn chapter_4_artifact(dyke: Option<PathBuf>, progress: &mut dyn FnMut(&str)) -> Result<Artifact, Error> {
    let cfg = Chapter4Config { dyke_path: dyke, ..Chapter4Config::default() };
    let r = chapter_4(&cfg, progress)?;
    let mut json = serde_json::to_value(&r).map_err(|e| Error::data("chapter 4", e.to_string()))?;
    if let Some(o) = json.as_object_mut() {
        o.insert("_generated".to_string(), json!(GENERATED));
    }
    Ok(Artifact {
        file: "chapter-4.json".to_string(),
        json,
        markdown: format!("## Chapter 4: Chebyshev restoring-force surfaces\n\n{}\n", ch4_markdown(&r)),
    })
}

const NETWORKS: [&str; 4] = ["direct-fnn", "direct-rnn", "inverse-fnn", "inverse-rnn"];

/// Chapter 5: the shipped networks on the Table 5.2 sets (free run, one step, two-step force)
/// against the targets, and the §5.7.5 tracking study with every damper controller.
pub fn chapter_5_artifact(progress: &mut dyn FnMut(&str)) -> Result<Artifact, Error> {
    let cfg = NetworksConfig::default();
    let mut rows = Vec::new();
    let mut md = String::from(
        "## Chapter 5: neural networks and damper controllers\n\n### Table 5.2 validation of the shipped networks (virtual rig, 20 °C)\n\n\
         | network | set | free-run NRMSE | one-step NRMSE | two-step force NRMSE | target | met |\n|---|---|---:|---:|---:|---:|---|\n",
    );
    let mut direct = Vec::new();
    for name in NETWORKS {
        progress(&format!("chapter 5: validating {name}"));
        let net = Narx::load(&networks_dir().join(format!("{name}.json")))?;
        let kind = net.spec.kind();
        let vals = validate_sets(&cfg, &net, ROOM_TEMPERATURE)?;
        for (i, v) in vals.iter().enumerate() {
            let headline = crate::networks::headline(kind, v);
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
            let e = crate::networks::noise_free_errors(&cfg, net, set, ROOM_TEMPERATURE)?;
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
    let inverse = Narx::load(&networks_dir().join("inverse-rnn.json"))?;
    let tcfg = TrackingConfig::default();
    let t = study(&tcfg, &TrackController::ALL, Some(&inverse))?;
    md.push_str("\n### §5.7.5 force tracking on the virtual rig (SMC desired force, random road)\n\n\
                 | controller | force NRMSE | peak error (N) | mean V | RMS V | TV (V/s) | power (W) | switches/s |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
    let metrics: Vec<_> = t.runs.iter().map(|r| r.metrics.clone()).collect();
    for m in &metrics {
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
    })
}
