//! The shipped networks and their figures as files: what `cargo xtask train-networks`
//! writes under `fixtures/networks/`.

use std::path::{Path, PathBuf};

use mrdamp_core::{Error, Result};
use mrdamp_experiments::networks::{NetworksConfig, target, temperature, train_all};
use mrdamp_nn::NetworkKind;

use crate::network_figures;

/// Everything `cargo xtask train-networks` writes, as `(path under the repository root,
/// contents)`: `fixtures/networks/NAME.json` for every network of [`train_all`], the
/// scheduled set's manifest `scheduled-inverse-rnn.json`, `summary.json` (every validation
/// error and the temperature study) and the SVG figures under `fixtures/networks/figures/`.
///
/// # Errors
/// As [`train_all`], the validations and the figures.
pub fn artifacts(cfg: &NetworksConfig, dyke_csv: Option<&Path>) -> Result<Vec<(PathBuf, String)>> {
    let nets = train_all(cfg, dyke_csv)?;
    let get = |name: &str| {
        nets.iter()
            .find(|n| n.name == name)
            .map(|n| &n.net)
            .ok_or_else(|| Error::data("train_all", format!("no {name}")))
    };
    let dir = PathBuf::from("fixtures").join("networks");
    let json = |v: &serde_json::Value| {
        serde_json::to_string_pretty(v).map_err(|e| Error::data("json", e.to_string()))
    };
    let mut out = Vec::new();
    for n in &nets {
        out.push((dir.join(format!("{}.json", n.name)), n.net.to_json()? + "\n"));
    }
    let schedule = serde_json::json!({
        "generated_by": "cargo xtask train-networks",
        "switching": "nearest training temperature (thesis section 5.6: cold / room / hot)",
        "networks": [
            {"name": "inverse-rnn-cold", "temperature": cfg.schedule[0]},
            {"name": "inverse-rnn", "temperature": cfg.schedule[1]},
            {"name": "inverse-rnn-hot", "temperature": cfg.schedule[2]},
        ],
    });
    out.push((dir.join("scheduled-inverse-rnn.json"), json(&schedule)? + "\n"));
    let sched = temperature::Scheduled::new(vec![
        (cfg.schedule[0], get("inverse-rnn-cold")?.clone()),
        (cfg.schedule[1], get("inverse-rnn")?.clone()),
        (cfg.schedule[2], get("inverse-rnn-hot")?.clone()),
    ])?;
    let study = temperature::study(cfg, get("inverse-rnn")?, &sched, &[0.0, 20.0, 40.0, 60.0])?;
    let errors: serde_json::Map<String, serde_json::Value> =
        nets.iter().map(|n| (n.name.clone(), serde_json::json!(n.net.provenance.errors))).collect();
    let targets: serde_json::Map<String, serde_json::Value> = NetworkKind::ALL
        .into_iter()
        .filter_map(|k| target(k).map(|t| (k.name().to_string(), serde_json::json!(t))))
        .collect();
    let rows = serde_json::to_value(&study.rows).map_err(|e| Error::data("json", e.to_string()))?;
    let summary = serde_json::json!({
        "generated_by": "cargo xtask train-networks",
        "note": "virtual rig (modified Bouc-Wen + load-cell noise, LVDT quantisation, actuator lag), not the thesis's damper; NRMSE fractions",
        "seed": cfg.seed,
        "targets": targets,
        "errors": errors,
        "temperature_study_set_3": rows,
    });
    out.push((dir.join("summary.json"), json(&summary)? + "\n"));
    let figs = dir.join("figures");
    out.push((figs.join("fig-5.7.svg"), network_figures::direct_figure(cfg, get("direct-fnn")?, "5.7")?));
    out.push((
        figs.join("fig-5.9.svg"),
        network_figures::inverse_figure(cfg, get("inverse-fnn")?, 2, "5.9")?,
    ));
    out.push((figs.join("fig-5.12.svg"), network_figures::direct_figure(cfg, get("direct-rnn")?, "5.12")?));
    for (set, fig) in [(1, "5.14"), (2, "5.15"), (3, "5.16")] {
        out.push((
            figs.join(format!("fig-{fig}.svg")),
            network_figures::inverse_figure(cfg, get("inverse-rnn")?, set, fig)?,
        ));
    }
    out.push((figs.join("fig-5.18.svg"), network_figures::fig_5_18(&study.cold_room_network)?));
    Ok(out)
}
