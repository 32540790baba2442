//! Scenario files: a [`Scenario`] written as TOML (the form of the `scenario` object of
//! `mrdamp simulate --format json`) and read back, checked, as the base of a run
//! (`mrdamp simulate --scenario FILE`). A file whose text starts with `{` is read as JSON:
//! the scenario object itself or a whole `simulate --format json` output.

use std::path::Path;

use mrdamp_core::Error;
use serde_json::Value;

use crate::Scenario;

/// The scenario as TOML text (rerun by [`scenario_from_toml`] to the same scenario).
///
/// # Errors
/// [`Error::Data`] when a value has no TOML form (a seed above `i64::MAX`).
pub fn scenario_to_toml(scenario: &Scenario) -> Result<String, Error> {
    toml::to_string(scenario).map_err(|e| Error::data("scenario", format!("cannot be written as TOML: {e}")))
}

/// The scenario of TOML (or JSON) `text`, checked; `name` (the file) names it in errors.
///
/// # Errors
/// [`Error::Data`] from `name` with the line and the field (`sim.dt`, `road.seed`) of a
/// malformed or out-of-range value.
pub fn scenario_from_toml(name: &str, text: &str) -> Result<Scenario, Error> {
    let text = mrdamp_core::strip_bom(text);
    let (scenario, keys) = if text.trim_start().starts_with('{') {
        from_json(name, text)?
    } else {
        let scenario: Scenario = toml::from_str(text).map_err(|e| toml_error(name, text, &e))?;
        let table: toml::Table = toml::from_str(text).map_err(|e| toml_error(name, text, &e))?;
        (scenario, serde_json::to_value(table).unwrap_or_default())
    };
    check_every_key(name, text, &keys, &scenario)?;
    scenario.check().map_err(|e| match e {
        Error::InvalidParameter { field, value, expected } => {
            Error::data(name, format!("{field} = {value}: {expected}"))
        }
        Error::Data { source_name, message } => Error::data(name, format!("{source_name}: {message}")),
        other => other,
    })?;
    Ok(scenario)
}

/// The scenario file at `path` (TOML, or JSON), checked.
///
/// # Errors
/// [`Error::Data`] from the path when it cannot be read, and as [`scenario_from_toml`].
pub fn read_scenario(path: &Path) -> Result<Scenario, Error> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| mrdamp_core::read_failure(&name, &e))?;
    scenario_from_toml(&name, &text)
}

/// The scenario of a JSON text and the file's own keys.
fn from_json(name: &str, text: &str) -> Result<(Scenario, Value), Error> {
    let value: Value =
        serde_json::from_str(text).map_err(|e| Error::data(name, format!("not valid JSON: {e}")))?;
    let object = value.get("scenario").cloned().unwrap_or(value);
    let scenario =
        serde_json::from_value(object.clone()).map_err(|e| Error::data(name, format!("scenario: {e}")))?;
    Ok((scenario, object))
}

/// A TOML error of `name` at its line and field.
fn toml_error(name: &str, text: &str, e: &toml::de::Error) -> Error {
    let (line, field) = e.span().map_or((0, String::new()), |s| locate(text, s.start));
    let at = if field.is_empty() { format!("line {line}") } else { format!("line {line}, field `{field}`") };
    Error::data(name, format!("{at}: {}", e.message().trim()))
}

/// Checks that the file's keys (`keys`) are exactly those of the scenario it describes, as
/// [`scenario_to_toml`] writes it: a key of no setting is refused (in every table), and so
/// is a file without one of the scenario's settings (cut short, or written by hand in part),
/// which would otherwise run with defaults it never stated.
fn check_every_key(name: &str, text: &str, keys: &Value, scenario: &Scenario) -> Result<(), Error> {
    let canonical = serde_json::to_value(scenario).unwrap_or_default();
    let (mut unknown, mut missing) = (Vec::new(), Vec::new());
    compare_keys(keys, &canonical, "", &mut unknown);
    compare_keys(&canonical, keys, "", &mut missing);
    if let Some(key) = unknown.first() {
        let at = line_of(text, key).map_or(String::new(), |l| format!("line {l}, "));
        return Err(Error::data(name, format!("{at}field `{key}`: unknown field: no setting has this name")));
    }
    if let Some(key) = missing.first() {
        return Err(Error::data(
            name,
            format!(
                "`{key}` is missing: a scenario file states every setting of its run, as \
                 --save-scenario writes it (is the file cut short?)"
            ),
        ));
    }
    Ok(())
}

/// Appends to `out` the dotted path of every key of `ours` that `theirs` lacks (tables
/// compared key by key; `null`, an absent value, is no key).
fn compare_keys(ours: &Value, theirs: &Value, path: &str, out: &mut Vec<String>) {
    let Value::Object(map) = ours else { return };
    for (key, value) in map {
        if value.is_null() {
            continue;
        }
        let at = if path.is_empty() { key.clone() } else { format!("{path}.{key}") };
        match theirs.get(key).filter(|v| !v.is_null()) {
            Some(other) => compare_keys(value, other, &at, out),
            None => out.push(at),
        }
    }
}

/// The line (from 1) of the dotted `key` in a TOML `text`: its last part's line under its
/// table's header (or at the top).
fn line_of(text: &str, key: &str) -> Option<usize> {
    let (table, leaf) = key.rsplit_once('.').unwrap_or(("", key));
    let mut in_table = table.is_empty();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.starts_with('[') {
            in_table = line.trim_matches(|c| c == '[' || c == ']').trim() == table;
        } else if in_table && line.split('=').next().is_some_and(|k| k.trim().trim_matches('"') == leaf) {
            return Some(i + 1);
        }
    }
    None
}

/// The line (from 1) of byte `offset` of `text` and the dotted field it is in: the key on
/// that line under the last `[table]` header above it.
fn locate(text: &str, offset: usize) -> (usize, String) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let above: Vec<&str> = text.lines().take(line).collect();
    let current = above.last().copied().unwrap_or_default();
    let table = above
        .iter()
        .rev()
        .map(|l| l.trim())
        .find(|l| l.starts_with('['))
        .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_string());
    let key = current.split_once('=').map(|(k, _)| k.trim().trim_matches('"').to_string());
    let field = match (table, key) {
        (Some(t), Some(k)) => format!("{t}.{k}"),
        (None, Some(k)) => k,
        (Some(t), None) => t,
        (None, None) => String::new(),
    };
    (line, field)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::patch::named;
    use crate::resolve;

    #[test]
    fn a_scenario_goes_through_toml_unchanged() {
        for (plant, road, suspension) in [
            ("quarter-car", "random", "skyhook+cs"),
            ("seat", "bump", "smc+inverse-rnn"),
            ("full-car", "iso8608:C", "groundhook+hsf"),
            ("half-car", "band-limited", "passive"),
        ] {
            let s = resolve(&named(plant, road, suspension)).unwrap();
            let text = scenario_to_toml(&s).unwrap();
            assert_eq!(scenario_from_toml("s.toml", &text).unwrap(), s, "{text}");
            let json = serde_json::json!({ "scenario": s, "metrics": {} }).to_string();
            assert_eq!(scenario_from_toml("s.json", &json).unwrap(), s);
        }
    }

    #[test]
    fn a_bad_field_is_named_with_its_file_and_line() {
        let s = resolve(&named("quarter-car", "random", "passive")).unwrap();
        let text = scenario_to_toml(&s).unwrap();
        let bad = text.replace("substeps = 10", "substeps = \"ten\"");
        let e = scenario_from_toml("s.toml", &bad).unwrap_err().to_string();
        assert!(e.starts_with("s.toml: line ") && e.contains("field `sim.substeps`"), "{e}");
        let bad = text.replace("dt = 0.001", "dt = -1.0");
        let e = scenario_from_toml("s.toml", &bad).unwrap_err().to_string();
        assert!(e.starts_with("s.toml: sim.dt = -1:"), "{e}");
        let bad = format!("sedd = 3\n{text}");
        let e = scenario_from_toml("s.toml", &bad).unwrap_err().to_string();
        assert!(e.contains("sedd"), "{e}");
    }
}
