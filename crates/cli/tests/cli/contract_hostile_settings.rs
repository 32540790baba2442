//! Property: a scenario with any one numeric setting set to a hostile value — huge, tiny,
//! negative, zero, NaN, infinite, or its default scaled by a power of ten — either runs to
//! exit 0 with every metric and comfort value a finite number, or exits 2 naming that
//! setting (its key, its flag, or the table a rule on the whole table refuses). Never NaN in
//! the output, never another exit code.
//!
//! The settings are every number of the scenarios `mrdamp simulate --save-scenario` writes
//! for a quarter car, a seat and a full car, except `sim.duration` (how long a run is, which
//! its range bounds, is a matter of time, not of meaning). 96 cases by default; set
//! PROPTEST_CASES for more.

use std::path::Path;

use mrdamp_scenario::setting_names::{FrontEnd, name_of};
use proptest::prelude::*;

use crate::common::*;

/// The runs whose settings are varied: their flags.
const BASES: &[&[&str]] = &[
    &["--plant", "quarter-car", "--road", "bump", "--suspension", "smc+cs"],
    &["--plant", "quarter-car", "--road", "iso8608:C", "--suspension", "hybrid+hsf"],
    &["--plant", "seat", "--road", "bump", "--suspension", "skyhook+sfm", "--base", "groundhook+cs"],
    &["--plant", "full-car", "--road", "iso8608:C", "--suspension", "modal-skyhook+cs"],
];

/// Settings left alone (see the module's comment).
const LEFT_ALONE: &[&str] = &["sim.duration"];

/// Each base's saved scenario and the paths of its numbers.
fn bases(dir: &Path) -> Vec<(toml::Table, Vec<String>)> {
    BASES
        .iter()
        .enumerate()
        .map(|(i, flags)| {
            let file = dir.join(format!("base{i}.toml"));
            let args = [&["simulate"], *flags, &["--duration", "0.5", "--save-scenario", s(&file)]].concat();
            let out = run_in(dir, &args);
            assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
            let table: toml::Table = std::fs::read_to_string(&file).unwrap().parse().unwrap();
            let mut paths = Vec::new();
            numbers(&table, "", &mut paths);
            paths.retain(|p| !LEFT_ALONE.contains(&p.as_str()));
            (table, paths)
        })
        .collect()
}

fn numbers(table: &toml::Table, prefix: &str, out: &mut Vec<String>) {
    for (key, value) in table {
        let path = if prefix.is_empty() { key.clone() } else { format!("{prefix}.{key}") };
        match value {
            toml::Value::Table(t) => numbers(t, &path, out),
            toml::Value::Integer(_) | toml::Value::Float(_) => out.push(path),
            _ => {}
        }
    }
}

/// The value at `path` of `table`, mutably.
fn at<'a>(table: &'a mut toml::Table, path: &str) -> &'a mut toml::Value {
    let (head, leaf) = path.rsplit_once('.').map_or(("", path), |(h, l)| (h, l));
    let mut t = table;
    for key in head.split('.').filter(|k| !k.is_empty()) {
        t = t.get_mut(key).and_then(toml::Value::as_table_mut).unwrap();
    }
    t.get_mut(leaf).unwrap()
}

/// A hostile value for a setting: an absolute value, or (`None`) its default scaled by
/// `10^k`.
#[derive(Clone, Copy, Debug)]
struct Hostile {
    absolute: Option<f64>,
    k: i32,
}

impl Hostile {
    fn of(self, default: f64) -> f64 {
        self.absolute
            .unwrap_or_else(|| if default == 0.0 { 10f64.powi(self.k) } else { default * 10f64.powi(self.k) })
    }
}

fn hostile() -> impl Strategy<Value = Hostile> {
    let absolute = prop_oneof![
        Just(1e308),
        Just(-1e308),
        Just(1e-320),
        Just(-1e-320),
        Just(0.0),
        Just(-1.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        any::<f64>(),
    ];
    prop_oneof![
        absolute.prop_map(|v| Hostile { absolute: Some(v), k: 0 }),
        (-12i32..=12).prop_map(|k| Hostile { absolute: None, k }),
    ]
}

/// Every number of a JSON value, with its path; `null` (how NaN is written) counts as not a
/// number.
fn non_numbers(v: &serde_json::Value, path: &str, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Object(m) => {
            m.iter().for_each(|(k, v)| non_numbers(v, &format!("{path}.{k}"), out))
        }
        serde_json::Value::Null => out.push(path.to_string()),
        serde_json::Value::Number(n) if !n.as_f64().is_some_and(f64::is_finite) => out.push(path.to_string()),
        _ => {}
    }
}

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(96);
    ProptestConfig { cases, ..ProptestConfig::default() }
}

#[test]
fn a_hostile_number_in_any_setting_runs_finite_or_is_refused_by_name() {
    let tmp = tempdir();
    let dir = tmp.path();
    let bases = bases(dir);
    let case = (0..bases.len()).prop_flat_map(|b| (Just(b), 0..bases[b].1.len(), hostile()));
    let mut runner = proptest::test_runner::TestRunner::new(config());
    let result = runner.run(&case, |(b, f, h)| {
        let (base, paths) = &bases[b];
        let path = &paths[f];
        let mut table = base.clone();
        let slot = at(&mut table, path);
        let value = match &*slot {
            toml::Value::Integer(i) => {
                let v = h.of(*i as f64);
                // An integer setting takes the nearest integer TOML can hold.
                toml::Value::Integer(if v.is_nan() {
                    0
                } else {
                    v.clamp(i64::MIN as f64, i64::MAX as f64) as i64
                })
            }
            toml::Value::Float(x) => toml::Value::Float(h.of(*x)),
            other => other.clone(),
        };
        let shown = value.to_string();
        *slot = value;
        let file = dir.join("hostile.toml");
        std::fs::write(&file, toml::to_string(&table).unwrap()).unwrap();
        let out = run_in(dir, &["simulate", "--scenario", s(&file), "--format", "json"]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let leaf = path.rsplit('.').next().unwrap();
        let flag = name_of(path, FrontEnd::Cli);
        match out.status.code() {
            Some(0) => {
                let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
                let mut bad = Vec::new();
                non_numbers(&json["metrics"], "metrics", &mut bad);
                non_numbers(&json["comfort"], "comfort", &mut bad);
                prop_assert!(bad.is_empty(), "{path} = {shown}: exit 0 with non-numbers at {bad:?}");
            }
            Some(2) => {
                // A rule on a whole table (a car keeps its controllers' presets) names the table.
                // A value the file's reader refuses names the line and the table it is in.
                let prefixes: Vec<&str> = path.match_indices('.').map(|(i, _)| &path[..i]).collect();
                let names_table = prefixes.iter().any(|t| {
                    stderr.contains(&format!("{t} = "))
                        || (stderr.contains("line ") && stderr.contains(&format!("`{t}`")))
                });
                prop_assert!(
                    stderr.contains(leaf) || stderr.contains(&flag) || names_table,
                    "{path} = {shown}: exit 2 without naming {leaf}, {flag} or its table: {stderr}"
                );
            }
            code => prop_assert!(false, "{path} = {shown}: exit {code:?}: {stderr}"),
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}
