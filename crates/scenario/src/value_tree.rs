//! Serde value trees laid over one another: how a partial table (a sweep's `[base]`, a
//! `--controller-params` file) fills in a complete one.

use serde_json::{Map, Value};

/// `value` as a JSON object (empty when it is not one).
pub(crate) fn to_object<T: serde::Serialize>(value: &T) -> Map<String, Value> {
    match serde_json::to_value(value) {
        Ok(Value::Object(m)) => m,
        _ => Map::new(),
    }
}

/// Lays `over` onto `under`: tables merge key by key, anything else replaces.
pub(crate) fn merge(under: &mut Map<String, Value>, over: Map<String, Value>) {
    for (key, value) in over {
        match (under.get_mut(&key), value) {
            (Some(Value::Object(u)), Value::Object(o)) => merge(u, o),
            (_, value) => {
                under.insert(key, value);
            }
        }
    }
}

/// [`merge`] of a complete `under` (every field present), refusing a key of `over` that
/// `under` does not have: `Err` names it by its dotted path after `prefix`, with the fields
/// it could have been.
pub(crate) fn merge_known(
    under: &mut Map<String, Value>,
    over: Map<String, Value>,
    prefix: &str,
) -> Result<(), String> {
    for (key, value) in over {
        let path = format!("{prefix}{key}");
        match (under.get_mut(&key), value) {
            (None, _) => {
                let known: Vec<&str> = under.keys().map(String::as_str).collect();
                return Err(format!("{path}: unknown field, expected one of {}", known.join(", ")));
            }
            (Some(Value::Object(u)), Value::Object(o)) => merge_known(u, o, &format!("{path}."))?,
            (Some(slot), value) => *slot = value,
        }
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn known_keys_merge_and_unknown_ones_are_named() {
        let mut under = to_object(&serde_json::json!({ "a": { "b": 1, "c": 2 }, "d": 3 }));
        let over = to_object(&serde_json::json!({ "a": { "c": 5 } }));
        merge_known(&mut under, over, "").unwrap();
        assert_eq!(Value::Object(under.clone()), serde_json::json!({ "a": { "b": 1, "c": 5 }, "d": 3 }));
        let over = to_object(&serde_json::json!({ "a": { "x": 5 } }));
        let e = merge_known(&mut under, over, "p.").unwrap_err();
        assert!(e.starts_with("p.a.x: unknown field") && e.contains("b, c"), "{e}");
    }
}
