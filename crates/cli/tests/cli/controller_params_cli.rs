//! `mrdamp simulate --controller-params FILE.json`: the controllers' gains and the passive
//! damping are listed in the scenario JSON, a file sets any of them (the run follows, the
//! saved scenario reruns to the same bytes), and bad files exit 2 naming file, field, value
//! and range.

use crate::common::*;

const QC: &[&str] =
    &["simulate", "--plant", "quarter-car", "--road", "bump", "--duration", "1", "--format", "json"];

fn json(out: &std::process::Output) -> serde_json::Value {
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn the_scenario_lists_every_controller_setting_with_its_preset() {
    let tmp = tempdir();
    let v = json(&run_in(tmp.path(), &[QC, &["--suspension", "skyhook+cs"]].concat()));
    let c = &v["scenario"]["controllers"];
    assert_eq!(c["passive"], serde_json::json!({ "quarter_car": 980.0, "seat": 830.0 }));
    assert!((c["skyhook"]["c_sky"].as_f64().unwrap() - 2504.4).abs() < 0.1, "{c}");
    assert_eq!(c["skyhook"]["clipped"], true);
    assert_eq!(c["hybrid"]["alpha"], 0.5);
    assert_eq!(c["cs"], serde_json::json!({ "g": 0.0038, "h": 1.0, "v_max": 2.0 }));
    assert_eq!(c["sfm"]["n"], 6);
    for key in ["groundhook", "hsf", "inverse_rnn"] {
        assert!(c[key].is_object(), "{key}: {c}");
    }
}

#[test]
fn a_file_sets_the_gains_the_run_uses_and_the_scenario_keeps_them() {
    let tmp = tempdir();
    let dir = tmp.path();
    let preset = json(&run_in(dir, &[QC, &["--suspension", "skyhook+cs"]].concat()));
    write(dir, "gains.json", r#"{ "skyhook": { "c_sky": 5000 }, "cs": { "g": 0.001 } }"#);
    let args = [QC, &["--suspension", "skyhook+cs", "--controller-params", "gains.json"]].concat();
    let set = json(&run_in(dir, &[&args[..], &["--save-scenario", "run.toml"]].concat()));
    assert_eq!(set["scenario"]["controllers"]["skyhook"]["c_sky"], 5000.0);
    assert_eq!(set["scenario"]["controllers"]["cs"]["h"], 1.0);
    let peak = |v: &serde_json::Value| v["metrics"]["desired_force"]["max_abs"].as_f64().unwrap();
    assert!(peak(&set) > 1.5 * peak(&preset), "{} vs {}", peak(&set), peak(&preset));
    // Everything but the controllers is as before.
    let mut a = preset["scenario"].clone();
    let mut b = set["scenario"].clone();
    a.as_object_mut().unwrap().remove("controllers");
    b.as_object_mut().unwrap().remove("controllers");
    assert_eq!(a, b);
    // The saved scenario reruns to the same bytes.
    let again = run_in(dir, &[QC, &["--scenario", "run.toml"]].concat());
    let first = run_in(dir, &args);
    assert_eq!(again.stdout, first.stdout);
    // The passive damping reaches the passive run.
    write(dir, "soft.json", r#"{ "passive": { "quarter_car": 490 } }"#);
    let stiff = json(&run_in(dir, &[QC, &["--suspension", "passive"]].concat()));
    let soft =
        json(&run_in(dir, &[QC, &["--suspension", "passive", "--controller-params", "soft.json"]].concat()));
    let sws = |v: &serde_json::Value| v["metrics"]["sws"]["ptp"].as_f64().unwrap();
    assert!(sws(&soft) > sws(&stiff), "{} vs {}", sws(&soft), sws(&stiff));
}

#[test]
fn a_scenario_file_without_its_controllers_is_refused_not_run_with_presets() {
    let tmp = tempdir();
    let dir = tmp.path();
    let out = run_in(dir, &[QC, &["--suspension", "hybrid+sfm", "--save-scenario", "run.toml"]].concat());
    json(&out);
    let text = std::fs::read_to_string(dir.join("run.toml")).unwrap();
    // Drop every `[controllers…]` table: a file cut short, or written by hand in part.
    let mut partial = String::new();
    let mut skipping = false;
    for line in text.lines() {
        if line.starts_with('[') {
            skipping = line.starts_with("[controllers");
        }
        if !skipping {
            partial.push_str(line);
            partial.push('\n');
        }
    }
    assert!(!partial.contains("c_sky"), "{partial}");
    write(dir, "partial.toml", &partial);
    let out = run_in(dir, &[QC, &["--scenario", "partial.toml"]].concat());
    assert_usage(&out, &["partial.toml", "`controllers` is missing"]);
}

#[test]
fn bad_files_exit_2_naming_file_field_value_and_range() {
    let tmp = tempdir();
    let dir = tmp.path();
    for (name, text, needles) in [
        (
            "neg.json",
            r#"{"skyhook": {"c_sky": -1}}"#,
            &["--controller-params neg.json", "skyhook.c_sky = -1", ">= 0"][..],
        ),
        ("alpha.json", r#"{"hybrid": {"alpha": 1.5}}"#, &["alpha.json", "hybrid.alpha = 1.5", "[0, 1]"]),
        ("k.json", r#"{"sfm": {"k": 0.1}}"#, &["k.json", "sfm.k = 0.1"]),
        ("v.json", r#"{"cs": {"v_max": 0}}"#, &["v.json", "cs.v_max = 0", "> 0"]),
        (
            "smc.json",
            r#"{"sliding_mode": {"mu": 0.2}}"#,
            &["smc.json", "sliding_mode.mu = 0.2", "within [1, 1000]"],
        ),
        ("typo.json", r#"{"skyhok": {"c_sky": 1}}"#, &["typo.json", "skyhok", "unknown field"]),
        ("inner.json", r#"{"cs": {"gain": 1}}"#, &["inner.json", "cs.gain", "unknown field"]),
        ("type.json", r#"{"cs": {"g": "high"}}"#, &["type.json", "cs.g", "invalid type"]),
        ("bad.json", "{", &["bad.json", "not valid JSON"]),
    ] {
        write(dir, name, text);
        let out = run_in(dir, &[QC, &["--suspension", "skyhook+cs", "--controller-params", name]].concat());
        assert_usage(&out, needles);
    }
    let out =
        run_in(dir, &[QC, &["--suspension", "skyhook+cs", "--controller-params", "missing.json"]].concat());
    assert_usage(&out, &["--controller-params missing.json", "cannot read"]);
    // A car's corners scale their own system gains: a changed skyhook is refused, not ignored;
    // the damper controller's settings apply to every corner.
    write(dir, "sky.json", r#"{"skyhook": {"c_sky": 4000}}"#);
    write(dir, "cs.json", r#"{"cs": {"g": 0.002}}"#);
    let car = |file: &str| {
        let args = ["simulate", "--plant", "half-car", "--road", "bump", "--duration", "0.2"];
        run_in(
            dir,
            &[&args[..], &["--suspension", "skyhook+cs", "--format", "json", "--controller-params", file]]
                .concat(),
        )
    };
    assert_usage(&car("sky.json"), &["--controller-params skyhook", "half-car", "scaled preset"]);
    assert_eq!(json(&car("cs.json"))["scenario"]["controllers"]["cs"]["g"], 0.002);
}

#[test]
fn a_bom_is_accepted() {
    let tmp = tempdir();
    let dir = tmp.path();
    write(dir, "bom.json", "\u{feff}{\"cs\": {\"g\": 0.002}}");
    let out = run_in(dir, &[QC, &["--suspension", "smc+cs", "--controller-params", "bom.json"]].concat());
    assert_eq!(json(&out)["scenario"]["controllers"]["cs"]["g"], 0.002);
}
