//! `mrdamp simulate --fault`: faults reach the scenario and the run's JSON reports their
//! detection and fallback; bad values exit 2 naming the flag, the text and the valid choices.

use crate::common::*;

use std::process::Command;

#[test]
fn faults_are_listed_and_their_detection_reported() {
    let out = simulate_bump(&[
        "--suspension",
        "smc+cs",
        "--fault",
        "force:nan@1.0",
        "--fault",
        "power:loss@0.6-0.7",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["scenario"]["faults"], serde_json::json!(["force:nan@1", "power:loss@0.6-0.7"]));
    let faults = &v["faults"]["faults"];
    assert_eq!(faults[0]["detected_at"], 1.0);
    assert_eq!(faults[0]["check"], "non-finite");
    assert_eq!(faults[0]["fallback_latency"], 0.0);
    assert_eq!(faults[1]["detected_at"], 0.6);
    assert_eq!(faults[1]["check"], "power-loss");
    assert!(v["metrics"]["voltage"]["max_abs"].as_f64().unwrap() <= 2.0);
    // Without --fault the JSON has neither key.
    let plain = simulate_bump(&["--suspension", "smc+cs", "--format", "json"]);
    let p: serde_json::Value = serde_json::from_slice(&plain.stdout).unwrap();
    assert!(p["scenario"].get("faults").is_none() && p.get("faults").is_none());
}

#[test]
fn bad_faults_exit_2_naming_the_flag_the_text_and_the_choices() {
    for (text, needle) in [
        ("sws", "TARGET[_CORNER]:KIND[=VALUE]@START[-END]"),
        ("wheel:nan@1", "upper-displacement, upper-velocity"),
        ("sws:melt@1", "nan, dropout[=hold|zero], stuck[=VALUE]"),
        ("sws:bias@1", "bias=VALUE"),
        ("sws:delay=5@1", "[0, 1] (s)"),
        ("sws:nan@2-1", "greater than the start"),
        ("sws:nan@-1", "≥ 0"),
        ("power:stuck@1", "power:loss"),
        ("sws:loss@1", "only to `power`"),
        ("sws:noise=-1@1", "> 0"),
    ] {
        let out = simulate_bump(&["--suspension", "smc+cs", "--fault", text]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{text}: {err}");
        assert!(err.contains(&format!("--fault = {text}:")), "{text}: {err}");
        assert!(err.contains(needle), "{text}: {err}");
        assert_eq!(err.lines().count(), 1, "{text}: {err}");
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn faults_on_a_suspension_without_sensors_or_at_a_missing_corner_exit_2() {
    for (plant, suspension, fault, needle) in [
        ("quarter-car", "passive", "sws:nan@0.1", "not passive"),
        ("quarter-car", "smc+cs", "sws_fl:nan@0.1", "one damper has no corners"),
        ("half-car", "skyhook+cs", "sws_rr:nan@0.1", "not one of this plant's: f, r"),
        ("full-car", "passive", "power_fl:loss@0.1", "not passive"),
    ] {
        let out = Command::new(BIN)
            .args(["simulate", "--plant", plant, "--road", "bump", "--duration", "0.5"])
            .args(["--suspension", suspension, "--fault", fault])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{plant}: {err}");
        assert!(err.contains("--fault") && err.contains(needle), "{plant}: {err}");
        assert_eq!(err.lines().count(), 1, "{plant}: {err}");
        assert!(out.stdout.is_empty(), "{plant}: no half-written output");
    }
}

#[test]
fn a_fault_at_one_corner_of_the_full_car_is_found_there_and_reported() {
    let out = Command::new(BIN)
        .args(["simulate", "--plant", "full-car", "--road", "iso8608:C", "--duration", "2"])
        .args(["--suspension", "skyhook+cs", "--fault", "sws_fl:stuck@1", "--format", "json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f = &v["faults"]["faults"][0];
    assert_eq!(f["fault"], "sws_fl:stuck@1");
    assert_eq!(f["corner"], "fl");
    assert_eq!((f["detected_at"].as_f64(), f["fallback_at"].as_f64()), (Some(1.02), Some(1.02)), "{f}");
    assert_eq!(v["scenario"]["faults"][0], "sws_fl:stuck@1");
}
