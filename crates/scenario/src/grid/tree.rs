//! One run's value tree: the base with the run's values set at their paths, `mrdamp
//! simulate`'s defaults filled in, deserialised into a [`Scenario`] and checked; errors
//! traced back to the grid key that caused them.

use serde_json::{Map, Value};

use mrdamp_core::Error;
use mrdamp_road::{RoadName, RoadSpec, SampledProfile};
use mrdamp_sim::SimConfig;

use super::{ExpandOptions, SweepGrid};
use crate::value_tree::{merge, to_object};
use crate::{NetworkSource, PlantKind, Scenario, Suspension, ValidScenario};

/// The fields a scenario must be given (in `[base]` or as an axis), as `simulate`'s flags.
const REQUIRED: [(&str, &str); 3] = [
    ("plant", "quarter-car, seat, half-car or full-car"),
    ("road", "a road's kind (bump, random, band-limited) or its table {kind = …}"),
    ("suspension", "passive, mr-passive or SYSTEM+DAMPER"),
];

/// The complete scenario of the run at `point`.
pub(super) fn scenario_at(
    grid: &SweepGrid,
    point: &[(String, Value)],
    options: &ExpandOptions,
) -> Result<Scenario, Error> {
    let mut tree = grid.base.clone();
    road_shorthand(&mut tree)?;
    // Whole tables first, so that `road.seed` lands inside a swept `road`.
    let mut sets: Vec<(&str, &Value)> =
        grid.axes.iter().zip(point).map(|(axis, (_, value))| (axis.path.as_str(), value)).collect();
    sets.sort_by_key(|(path, _)| path.matches('.').count());
    for (path, value) in sets {
        set(&mut tree, path, value.clone())?;
        if path == "road" {
            road_shorthand(&mut tree)?;
        }
    }
    fill_defaults(&mut tree)?;
    let complete = with_scenario_defaults(tree, options)?;
    let mut scenario: Scenario =
        serde_path_to_error::deserialize(Value::Object(complete.clone())).map_err(|e| {
            let path = e.path().to_string();
            let value = lookup(&complete, &path).map_or_else(|| "(missing)".into(), Value::to_string);
            Error::invalid(path, value, e.into_inner().to_string())
        })?;
    if let Some(NetworkSource::File(p)) = &scenario.network
        && let Some(known) = options.networks.iter().find(|n| n.name() == p.to_string_lossy())
    {
        scenario.network = Some(known.clone());
    }
    Ok(scenario)
}

/// Checks a scenario before any run: [`Scenario::validate`], then a dry run one sample long
/// (which builds the plant, the damper and the controllers and finds their equilibrium).
pub(super) fn check(scenario: Scenario) -> Result<ValidScenario, Error> {
    let valid = scenario.validate()?;
    crate::run(&valid.one_sample()).map(drop)?;
    Ok(valid)
}

/// A road given by its name alone (`"random"`, `"iso8608:C"`, `"csv:PATH"`, [`RoadName`]) as
/// its table, holding only what the name says (the defaults are filled in later).
fn road_shorthand(tree: &mut Map<String, Value>) -> Result<(), Error> {
    let Some(Value::String(text)) = tree.get("road") else { return Ok(()) };
    let name: RoadName = text.parse()?;
    let mut table = Map::new();
    table.insert("kind".into(), Value::from(name.kind()));
    match name {
        RoadName::Csv(path) => {
            table.insert("path".into(), Value::from(path.to_string_lossy().into_owned()));
        }
        RoadName::Iso8608(profile) => {
            table.insert("profile".into(), Value::from(profile.to_string()));
        }
        RoadName::Bump | RoadName::Random | RoadName::BandLimited => {}
    }
    tree.insert("road".into(), Value::Object(table));
    Ok(())
}

/// Sets the field at the dotted `path`, making the tables on the way.
fn set(tree: &mut Map<String, Value>, path: &str, value: Value) -> Result<(), Error> {
    let mut parts = path.split('.').peekable();
    let mut table = tree;
    let mut walked = String::new();
    while let Some(part) = parts.next() {
        if parts.peek().is_none() {
            table.insert(part.to_string(), value);
            return Ok(());
        }
        walked = if walked.is_empty() { part.to_string() } else { format!("{walked}.{part}") };
        let slot = table.entry(part.to_string()).or_insert_with(|| Value::Object(Map::new()));
        if slot.is_null() {
            *slot = Value::Object(Map::new());
        }
        table = match slot {
            Value::Object(t) => t,
            other => {
                return Err(Error::invalid(
                    &walked,
                    other.to_string(),
                    format!("is not a table, so `{path}` cannot be set inside it"),
                ));
            }
        };
    }
    Ok(())
}

/// The value at a dotted `path` (serde_path_to_error's form), if there is one.
fn lookup<'a>(tree: &'a Map<String, Value>, path: &str) -> Option<&'a Value> {
    let mut parts = path.split('.');
    let mut value = tree.get(parts.next()?)?;
    for part in parts {
        value = value.get(part)?;
    }
    Some(value)
}

/// `mrdamp simulate`'s defaults that depend on the road: a generated road's seed; the random
/// and band-limited road's length from `sim.duration`, and `sim.duration` from the road
/// (5 s on the bump, 10 s on generated roads, a CSV profile's length).
fn fill_defaults(tree: &mut Map<String, Value>) -> Result<(), Error> {
    for (field, expected) in REQUIRED {
        if !tree.contains_key(field) {
            return Err(Error::invalid(
                field,
                "(missing)",
                format!("must be given in [base] or swept in [grid]: {expected}"),
            ));
        }
    }
    let sim_duration = match tree.get("sim") {
        None | Some(Value::Null) => None,
        Some(Value::Object(sim)) => sim.get("duration").cloned(),
        Some(other) => {
            return Err(Error::invalid("sim", other, "must be a table {dt, substeps, duration, …}"));
        }
    };
    let Some(Value::Object(road)) = tree.get_mut("road") else {
        let road = tree.get("road").map(Value::to_string).unwrap_or_default();
        return Err(Error::invalid("road", road, "must be a road's kind or its table {kind = …}"));
    };
    let kind = road.get("kind").and_then(Value::as_str).unwrap_or_default().to_string();
    if matches!(kind.as_str(), "random" | "band-limited" | "iso8608") && !road.contains_key("seed") {
        road.insert("seed".into(), Value::from(RoadSpec::DEFAULT_SEED));
    }
    if matches!(kind.as_str(), "random" | "band-limited") && !road.contains_key("duration") {
        road.insert(
            "duration".into(),
            sim_duration.clone().unwrap_or(Value::from(RoadSpec::DEFAULT_DURATION)),
        );
    }
    if sim_duration.is_some() {
        return Ok(());
    }
    let duration = match kind.as_str() {
        "random" | "band-limited" => road.get("duration").cloned(),
        "bump" => Some(Value::from(RoadSpec::BUMP_DURATION)),
        "iso8608" => Some(Value::from(RoadSpec::DEFAULT_DURATION)),
        "csv" => match road.get("path").and_then(Value::as_str) {
            Some(path) => {
                let profile =
                    SampledProfile::from_csv(path).map_err(|e| crate::setting_names::under("road", e))?;
                profile.times().last().copied().map(Value::from)
            }
            None => None,
        },
        _ => None,
    };
    if let Some(d) = duration {
        let sim = tree.entry("sim").or_insert_with(|| Value::Object(Map::new()));
        if let Value::Object(sim) = sim {
            sim.insert("duration".into(), d);
        } else {
            *sim = serde_json::json!({ "duration": d });
        }
    }
    Ok(())
}

/// The tree laid over the scenario [`Scenario::new`] makes of its plant, road, suspension,
/// base and engine settings, so that every field `simulate` would fill is filled. A field
/// that scenario leaves empty for this plant and suspension (a seat's parameters on the
/// quarter car, an MR damper on the passive one, a network nothing uses) stays empty.
fn with_scenario_defaults(
    tree: Map<String, Value>,
    options: &ExpandOptions,
) -> Result<Map<String, Value>, Error> {
    let plant: PlantKind = typed("plant", tree.get("plant"))?;
    let road: RoadSpec = typed("road", tree.get("road"))?;
    let suspension: Suspension = typed("suspension", tree.get("suspension"))?;
    let base: Option<Suspension> = typed("base", tree.get("base"))?;
    let mut sim = to_object(&SimConfig::default());
    if let Some(Value::Object(given)) = tree.get("sim") {
        merge(&mut sim, given.clone());
    }
    let sim: SimConfig = typed("sim", Some(&Value::Object(sim)))?;
    let default = Scenario::new(plant, road, suspension, base, sim);
    let given_network = tree.get("network").filter(|v| !v.is_null()).cloned();
    let mut complete = to_object(&default);
    let empty: Vec<String> = complete.iter().filter(|(_, v)| v.is_null()).map(|(k, _)| k.clone()).collect();
    merge(&mut complete, tree);
    for key in empty {
        complete.insert(key, Value::Null);
    }
    if default.vehicle.is_none() {
        complete.remove("vehicle");
    }
    // `Scenario::new` names no network; a run whose suspension needs one and names none
    // takes the default (`with_network`'s rule: only such runs list one).
    if default.uses_network() {
        match (given_network, &options.default_network) {
            (None, Some(net)) => {
                complete.insert("network".into(), Value::from(net.name()));
            }
            (given, _) => {
                complete.insert("network".into(), given.unwrap_or(Value::Null));
            }
        }
    }
    Ok(complete)
}

/// Deserialises the field `name` of a tree (`None`: absent), naming the path of an error.
fn typed<T: serde::de::DeserializeOwned>(name: &str, value: Option<&Value>) -> Result<T, Error> {
    let value = value.cloned().unwrap_or(Value::Null);
    serde_path_to_error::deserialize(value.clone()).map_err(|e| {
        let inner = e.path().to_string();
        let (path, shown) = if inner == "." || inner.is_empty() {
            (name.to_string(), Some(&value))
        } else {
            (format!("{name}.{inner}"), value.pointer(&format!("/{}", inner.replace('.', "/"))))
        };
        Error::invalid(
            path,
            shown.map_or_else(|| "(missing)".into(), Value::to_string),
            e.into_inner().to_string(),
        )
    })
}

/// An error of the run at `point`, named by the grid key that caused it: the axis whose
/// path is the error's field (or holds it, or lies inside it), else the base's field, else
/// the whole point.
pub(super) fn attribute(e: Error, grid: &SweepGrid, point: &[(String, Value)]) -> Error {
    let (field, value, expected) = match e {
        Error::InvalidParameter { field, value, expected } => (field, value, expected),
        Error::Data { source_name, message } => (String::new(), source_name, message),
        other => (String::new(), String::new(), other.to_string()),
    };
    let blames = |path: &str| {
        !field.is_empty()
            && (field == path
                || field.starts_with(&format!("{path}."))
                || path.starts_with(&format!("{field}."))
                || path.ends_with(&format!(".{field}")))
    };
    let detail = if field.is_empty() {
        format!("{value}: {expected}")
    } else {
        format!("{field} = {value}: {expected}")
    };
    if let Some((axis, (_, v))) = grid.axes.iter().zip(point).find(|(a, _)| blames(&a.path)) {
        // The key's own value at fault: say only what is expected of it.
        let rendered = v.to_string();
        let own = rendered == value || v.as_str() == Some(value.as_str());
        if !own {
            return Error::invalid(&axis.key, v, detail);
        }
        // A message that repeats the value (`suspension = x: must be …`) says it once.
        let plain = v.as_str().map_or_else(|| v.to_string(), String::from);
        let leaf = field.rsplit('.').next().unwrap_or_default();
        let expected =
            expected.strip_prefix(&format!("{leaf} = {plain}: ")).map_or(expected.clone(), String::from);
        return Error::invalid(&axis.key, v, expected);
    }
    let top = field.split('.').next().unwrap_or_default();
    if !top.is_empty() && grid.base.contains_key(top) {
        return Error::invalid(format!("[base] {field}"), value, expected);
    }
    let at: Vec<String> = point.iter().map(|(k, v)| format!("{k} = {v}")).collect();
    if at.is_empty() {
        return Error::invalid(if field.is_empty() { "[base]".to_string() } else { field }, value, expected);
    }
    let run = format!("the run at {}", at.join(", "));
    if field.is_empty() {
        Error::invalid(run, value, expected)
    } else {
        Error::invalid(format!("{field} (in {run})"), value, expected)
    }
}

/// Checks that every path the grid sets (its axes and the base's fields) names a field of
/// the scenario: `Scenario` takes unknown keys silently, a sweep must not. A path through a
/// field the run leaves empty (`seat.*` on the quarter car) is fine.
pub(super) fn known_fields(
    grid: &SweepGrid,
    point: &[(String, Value)],
    scenario: &Scenario,
) -> Result<(), Error> {
    let tree = Value::Object(to_object(scenario));
    let mut paths: Vec<(String, String, String)> = grid
        .axes
        .iter()
        .zip(point)
        .map(|(a, (_, v))| (a.path.clone(), a.key.clone(), v.to_string()))
        .collect();
    let mut base = Vec::new();
    leaf_paths("", &grid.base, &mut base);
    paths.extend(base.into_iter().map(|p| {
        let value = lookup(&grid.base, &p).map(Value::to_string).unwrap_or_default();
        (p.clone(), format!("[base] {p}"), value)
    }));
    for (path, key, value) in paths {
        let mut at = &tree;
        let mut walked = String::new();
        for part in path.split('.') {
            match at {
                Value::Object(fields) => match fields.get(part) {
                    Some(next) => at = next,
                    None => {
                        let names: Vec<&str> = fields.keys().map(String::as_str).collect();
                        let owner = if walked.is_empty() {
                            "the scenario".to_string()
                        } else {
                            format!("`{walked}`")
                        };
                        return Err(Error::invalid(
                            key,
                            value,
                            format!(
                                "`{part}` is not a field of {owner}, whose fields are {}",
                                names.join(", ")
                            ),
                        ));
                    }
                },
                Value::Null => break,
                other => {
                    let why = format!("`{walked}` is the value {other}, not a table with fields");
                    return Err(Error::invalid(key, value, why));
                }
            }
            walked = if walked.is_empty() { part.to_string() } else { format!("{walked}.{part}") };
        }
    }
    Ok(())
}

/// The dotted paths of the leaves of `table` (a road given whole is one leaf: its table
/// depends on its kind).
fn leaf_paths(prefix: &str, table: &Map<String, Value>, out: &mut Vec<String>) {
    for (key, value) in table {
        let path = if prefix.is_empty() { key.clone() } else { format!("{prefix}.{key}") };
        match value {
            Value::Object(inner) if path != "road" => leaf_paths(&path, inner, out),
            _ => out.push(path),
        }
    }
}
