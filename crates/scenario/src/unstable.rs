//! A run of valid settings that diverged, blamed on the settings that caused it: those the
//! user changed from their defaults ([`Error::Unstable`]), by field path.

use mrdamp_core::{Changed, Error, short_number};
use serde_json::Value;

use crate::{RunSummary, Scenario, ScenarioPatch};

/// Settings never blamed for a divergence: how long the run is and which random road it
/// drives change when it diverges, not whether.
const NEVER_BLAMED: [&str; 3] = ["sim.duration", "road.seed", "road.duration"];

/// `e` of a run of `scenario`: a divergence becomes [`Error::Unstable`] naming the settings
/// changed from their defaults, and a sub-step too coarse for the run's fastest rate names
/// them too (the rate is theirs); any other error as it is.
pub(crate) fn blamed(scenario: &Scenario, e: Error) -> Error {
    match e {
        Error::Diverged { time, state, value } => {
            Error::Unstable { time, state, value, changed: changed_settings(scenario) }
        }
        Error::InvalidParameter { field, value, expected } if field == "substeps" => {
            let changed = changed_settings(scenario);
            let expected = if changed.is_empty() || changed.iter().any(|c| c.field == "sim.substeps") {
                expected
            } else {
                let list: Vec<String> = changed
                    .iter()
                    .map(|c| format!("{} = {} (default {})", c.field, c.value, c.default))
                    .collect();
                format!("{expected}; the settings changed from their defaults: {}", list.join(", "))
            };
            Error::InvalidParameter { field, value, expected }
        }
        other => other,
    }
}

/// `summary` when every metric of it is a number; else [`Error::Unstable`] for the first
/// metric that is not (at the run's end). A desired force that became NaN or infinite at any
/// sample makes its metrics so: a controller whose settings broke it is caught here, though
/// its damper controller held a voltage. A run with faults is exempt: a fault that makes a
/// reading NaN makes the demand computed from it NaN, which the fault report explains.
pub(crate) fn finite(scenario: &Scenario, summary: RunSummary) -> Result<RunSummary, Error> {
    if !scenario.faults.is_empty() {
        return Ok(summary);
    }
    for (signal, m) in &summary.metrics {
        for (what, value) in [("ptp", m.ptp), ("rms", m.rms), ("max_abs", m.max_abs)] {
            if !value.is_finite() {
                let time = scenario.sim.duration;
                let state = format!("{signal} {what}");
                return Err(Error::Unstable { time, state, value, changed: changed_settings(scenario) });
            }
        }
    }
    Ok(summary)
}

/// The numeric settings of `scenario` that differ from those of the same plant, suspension,
/// road and network with every other setting left at its default, by field path.
pub(crate) fn changed_settings(scenario: &Scenario) -> Vec<Changed> {
    let network = match &scenario.network {
        Some(crate::NetworkSource::File(p)) => Some(p.clone()),
        _ => None,
    };
    let patch = ScenarioPatch {
        plant: Some(scenario.plant),
        road: Some(scenario.road.name()),
        suspension: Some(scenario.suspension),
        base: scenario.base,
        network,
        ..ScenarioPatch::default()
    };
    let Ok(defaults) = Scenario::default().apply(&patch) else { return Vec::new() };
    let (Ok(ours), Ok(theirs)) = (serde_json::to_value(scenario), serde_json::to_value(&defaults)) else {
        return Vec::new();
    };
    let mut changed = Vec::new();
    differing_numbers(&ours, &theirs, String::new(), &mut changed);
    changed.retain(|c| !NEVER_BLAMED.contains(&c.field.as_str()));
    changed
}

/// Appends to `out` every number of `ours` that differs from the one at its path in
/// `theirs` (or that `theirs` does not have), under `path`.
fn differing_numbers(ours: &Value, theirs: &Value, path: String, out: &mut Vec<Changed>) {
    let join = |key: &str| if path.is_empty() { key.to_string() } else { format!("{path}.{key}") };
    match ours {
        Value::Object(map) => {
            for (key, value) in map {
                let other = theirs.get(key).unwrap_or(&Value::Null);
                differing_numbers(value, other, join(key), out);
            }
        }
        Value::Number(n) if theirs.as_number() != Some(n) => {
            let text = |v: &Value| v.as_f64().map_or_else(|| "(none)".to_string(), short_number);
            out.push(Changed { field: path, value: text(ours), default: text(theirs) });
        }
        _ => {}
    }
}
