//! What the data cannot tell is said: a fit of a constant-voltage record warns that the
//! voltage terms are not identifiable, a record with a saturated channel is reported under
//! `data_quality` and warned about, and `chebyshev fit --set dyke` needs no file (the record
//! ships inside the binary) and its fit validates from another directory.

use crate::common::*;

/// A 2 s, 1 kHz SI record `t,x,v,force` at constant `voltage`, its force clipped at `clip` N.
fn record(dir: &std::path::Path, name: &str, voltage: impl Fn(f64) -> f64, clip: f64) -> std::path::PathBuf {
    let mut text = String::from("t,x,v,force\n");
    for k in 0..=2000 {
        let t = k as f64 * 1e-3;
        let phase = 2.0 * std::f64::consts::PI * 2.0 * t;
        let (x, xdot) = (0.01 * phase.sin(), 0.01 * 4.0 * std::f64::consts::PI * phase.cos());
        let force = (800.0 * xdot + 300.0 * xdot.signum() * (1.0 + voltage(t))).clamp(-clip, clip);
        text.push_str(&format!("{t},{x},{},{force}\n", voltage(t)));
    }
    write(dir, name, &text)
}

const FIT: &[&str] = &["--model", "bingham", "--generations", "5", "--population", "8", "--format", "json"];

#[test]
fn a_constant_voltage_fit_warns_that_the_voltage_terms_are_not_identifiable() {
    let tmp = tempdir();
    let dir = tmp.path();
    record(dir, "constant.csv", |_| 1.5, f64::INFINITY);
    record(dir, "varying.csv", |t| 2.0 + 2.0 * (2.0 * std::f64::consts::PI * t).sin(), f64::INFINITY);
    let warned = |data: &str| {
        let out = run_in(dir, &[&["identify", "--data", data, "--out", "p.json"], FIT].concat());
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8_lossy(&out.stderr).contains("cannot be identified from it")
    };
    assert!(warned("constant.csv"));
    assert!(!warned("varying.csv"));
}

#[test]
fn a_saturated_force_channel_is_reported_warned_and_left_out() {
    let tmp = tempdir();
    let dir = tmp.path();
    record(dir, "clipped.csv", |t| 2.0 + 2.0 * (2.0 * std::f64::consts::PI * t).sin(), 900.0);
    let out = run_in(dir, &[&["identify", "--data", "clipped.csv", "--out", "p.json"], FIT].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("saturated"));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let quality = &json["data_quality"];
    assert!(quality["saturated_samples"].as_u64().unwrap() > 0, "{quality}");
    assert_eq!(quality["saturated_excluded"], true);
    for (keep, excluded) in [(false, true), (true, false)] {
        let mut args = vec!["evaluate", "--params", "p.json", "--data", "clipped.csv"];
        if keep {
            args.push("--keep-saturated");
        }
        let out = run_in(dir, &args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(json["data_quality"]["saturated_excluded"], excluded, "{json}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("saturated"));
    }
}

#[test]
fn chebyshev_fit_on_the_shipped_dyke_record_validates_from_anywhere() {
    let tmp = tempdir();
    let dir = tmp.path();
    std::fs::create_dir(dir.join("fits")).unwrap();
    let out = run_in(dir, &["chebyshev", "fit", "--set", "dyke", "--out", "fits/dyke.json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let fit: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("fits/dyke.json")).unwrap()).unwrap();
    assert_eq!(fit["data"], "dyke-1996 (shipped)");
    let out = run_in(&dir.join("fits"), &["chebyshev", "validate", "--fit", "dyke.json", "--set", "dyke"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let merit: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(merit["nrmse"].as_f64().unwrap() > 0.0);
}
