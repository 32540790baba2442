//! The fault-study artifact: every controlled suspension × every fault kind on the bump and
//! the random road — loss against the fault-free run, detection and fallback latency, and the
//! invariants.

use mrdamp_core::Error;
use mrdamp_experiments::fault_study::{BODY_BOUND, FaultRun, FaultStudy, FaultStudyConfig, fault_study};
use mrdamp_scenario::Suspension;
use serde_json::json;

use crate::artifact::{Artifact, GENERATED};
use crate::sources::Sources;

fn percent(x: f64) -> String {
    if x.is_finite() { format!("{:+.1} %", 100.0 * x) } else { "—".to_string() }
}

fn ms(x: Option<f64>) -> String {
    x.map_or("—".to_string(), |t| format!("{:.0}", 1e3 * t))
}

/// The summary table: one row per fault kind and road of `plant`.
fn summary(s: &FaultStudy, dt: f64, plant: &str, roads: &[&str]) -> String {
    let mut md = String::from(
        "| fault | `--fault` | road | detected | detection latency (ms): median, max | fallback latency \
         (control steps), max | ΔRMS BA: mean, worst | ΔRMS DTL: mean, worst | invariants hold |\n\
         |---|---|---|---:|---:|---:|---:|---:|---:|\n",
    );
    for (name, _) in &s.config.faults {
        for road in roads {
            let runs: Vec<&FaultRun> =
                s.runs.iter().filter(|r| &r.fault == name && r.plant == plant && r.road == *road).collect();
            let Some(fault) = runs.iter().map(|r| r.spec.as_str()).find(|f| !f.is_empty()) else { continue };
            let mut latencies: Vec<f64> = runs.iter().filter_map(|r| r.detection_latency).collect();
            latencies.sort_by(f64::total_cmp);
            let median = latencies.get(latencies.len() / 2).copied();
            let max = latencies.last().copied();
            let steps = runs
                .iter()
                .filter_map(|r| r.fallback_latency)
                .map(|t| (t / dt).round())
                .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))));
            let stat = |f: fn(&FaultRun) -> f64| {
                let v: Vec<f64> = runs.iter().map(|r| f(r)).collect();
                let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
                let worst = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                format!("{}, {}", percent(mean), percent(worst))
            };
            md.push_str(&format!(
                "| {name} | `{fault}` | {road} | {}/{} | {}, {} | {} | {} | {} | {}/{} |\n",
                latencies.len(),
                runs.len(),
                ms(median),
                ms(max),
                steps.map_or("—".to_string(), |s| format!("{s:.0}")),
                stat(|r| r.body_acceleration_change),
                stat(|r| r.tyre_load_change),
                runs.iter().filter(|r| r.invariants_hold).count(),
                runs.len(),
            ));
        }
    }
    md
}

/// The full table of one plant on one road: ΔRMS BA / ΔRMS DTL per suspension and fault.
fn full(s: &FaultStudy, plant: &str, road: &str, suspensions: &[Suspension]) -> String {
    let mut md = String::from("| suspension | RMS BA, DTL fault-free |");
    let mut rule = String::from("|---|---:|");
    for (name, _) in &s.config.faults {
        md.push_str(&format!(" {name} |"));
        rule.push_str("---:|");
    }
    md.push('\n');
    md.push_str(&rule);
    md.push('\n');
    for suspension in suspensions {
        let name = suspension.to_string();
        let runs: Vec<&FaultRun> =
            s.runs.iter().filter(|r| r.suspension == name && r.plant == plant && r.road == road).collect();
        let Some(base) = runs.iter().find(|r| r.fault == "none") else { continue };
        md.push_str(&format!(
            "| {name} | {:.4} m/s², {:.1} N |",
            base.rms_body_acceleration, base.rms_dynamic_tyre_load
        ));
        for (fault, _) in &s.config.faults {
            match runs.iter().find(|r| &r.fault == fault) {
                Some(r) => md.push_str(&format!(
                    " {} / {}{} |",
                    percent(r.body_acceleration_change),
                    percent(r.tyre_load_change),
                    if r.invariants_hold { "" } else { " **✗**" }
                )),
                None => md.push_str(" — |"),
            }
        }
        md.push('\n');
    }
    md
}

/// The artifact `fault-study.json` and its section.
///
/// # Errors
/// As [`fault_study`].
pub fn artifact(sources: &Sources) -> Result<Artifact, Error> {
    let cfg = FaultStudyConfig::standard(sources.network("inverse-rnn"))?;
    let s = fault_study(&cfg)?;
    let dt = cfg.sim.dt;
    let false_alarms: usize = s.runs.iter().map(|r| r.false_alarms).sum();
    let mut md = String::from(
        "## Fault injection: every controller under every sensor fault\n\n\
         Each controlled quarter-car suspension of `mrdamp simulate` (4 system × 4 damper controllers) runs \
         on the thesis bump (5 s) and the random road (10 s, seed 1) fault-free and with one fault of each \
         kind (`mrdamp simulate --fault`, grammar in the README) on every sensor at once, from 0.7 s to the \
         end. The controllers see the plant through the faulty sensor stage (`mrdamp_sim::fault::FaultySensors`); \
         the damper controller runs under the fail-safe supervisor (`FailSafe`), which validates every sensed \
         sample — non-finite, beyond the sensor's full scale, or frozen (bit-identical for 20 samples while a \
         velocity sensor reports motion) — and commands \
         0 V (passive, flagged) from the sample of detection on, latched: the thesis's fail-safe argument \
         (§2.2: the damper \"can fail-safe to passive damping mode\"; §2.4.1: \"if any fault happened in the \
         system, the MR damper still works as a passive damper\"). Power loss forces 0 V in the coil and is \
         flagged by the supply monitor at once. Bias, noise and delay within the full scale pass every check \
         (they need a model-based observer), so they show what an undetected fault costs.\n\n\
         Δ is the change of the RMS against the same suspension's fault-free run. Invariants: the commanded \
         voltage is within `[0, V_max]` at every sample and the run ends with `max |x_b|` ≤ ",
    );
    md.push_str(&format!(
        "{BODY_BOUND} m (no divergence). Over all {} runs the invariants hold in {}; false alarms (detections \
         before a fault began or on an unfaulted sensor): {false_alarms}.\n\n",
        s.runs.len(),
        s.runs.iter().filter(|r| r.invariants_hold).count()
    ));
    md.push_str(&summary(&s, dt, "quarter-car", &["bump", "random"]));
    for (road, title) in [("bump", "the bump"), ("random", "the random road")] {
        md.push_str(&format!(
            "\nOn {title}: ΔRMS body acceleration / ΔRMS dynamic tyre load per suspension and fault \
             (**✗**: an invariant failed).\n\n"
        ));
        md.push_str(&full(&s, "quarter-car", road, &s.config.suspensions));
    }
    let car = &cfg.car;
    md.push_str(&format!(
        "\n### The full car: a fault at one corner\n\n\
         The full car (the sedan, `fixtures/vehicles/sedan.json`) on `{}` for {} s, each suspension with CS at \
         every corner (the per-corner controllers take the quarter-car presets scaled to their corner; the \
         modal skyhook acts on the body's heave, pitch and roll), with each fault above at the `{}` corner \
         only (`all_{}:…`: every sensor of that corner; `power_{}:loss`: its coil). Every corner has its own \
         sensors and its own supervisor: the faulted corner falls back to passive, the other three keep \
         their controller. The modal skyhook reads the body's modal motion, which the sensor faults do not \
         touch; the faulted corner's supervisor still checks that corner's sensors. Δ RMS dynamic tyre load is the faulted corner's; the voltage invariant holds at every \
         corner.\n\n",
        car.road_name, car.duration, car.corner, car.corner, car.corner
    ));
    md.push_str(&summary(&s, dt, "full-car", &[car.road_name.as_str()]));
    md.push_str(&format!(
        "\nOn the full car: ΔRMS body acceleration / ΔRMS dynamic tyre load (`{}`) per suspension and fault \
         (**✗**: an invariant failed).\n\n",
        car.corner
    ));
    md.push_str(&full(&s, "full-car", &car.road_name, &car.suspensions));
    Ok(Artifact {
        file: "fault-study.json".to_string(),
        json: json!({
            "_generated": GENERATED,
            "title": "fault injection study",
            "all_invariants_hold": s.all_invariants_hold(),
            "false_alarms": false_alarms,
            "study": s,
        }),
        markdown: md,
        figures: Vec::new(),
    })
}
