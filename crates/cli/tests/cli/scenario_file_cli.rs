//! `mrdamp simulate --save-scenario FILE.toml` and `--scenario FILE.toml`: a saved scenario
//! reruns to the same bytes, flags override it, a bad field exits 2 naming file and field.

use crate::common::*;

#[test]
fn a_saved_scenario_reruns_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let saved = dir.path().join("run.toml");
    let saved = saved.to_str().unwrap();
    for flags in [
        &[
            "--plant",
            "seat",
            "--road",
            "iso8608:D",
            "--suspension",
            "smc+inverse-rnn",
            "--base",
            "skyhook+cs",
        ][..],
        &["--plant", "half-car", "--road", "band-limited", "--suspension", "groundhook+cs", "--speed", "12"]
            [..],
        &["--plant", "quarter-car", "--road", "random", "--suspension", "smc+cs", "--smc-mu", "1.5"][..],
    ] {
        let mut args = vec!["simulate", "--duration", "0.5", "--format", "json", "--save-scenario", saved];
        args.extend_from_slice(flags);
        let first = stdout_ok(&mrdamp(&args));
        let again = stdout_ok(&mrdamp(&["simulate", "--scenario", saved, "--format", "json"]));
        assert_eq!(first, again, "{flags:?}");
        // A flag given overrides the file.
        let other =
            stdout_ok(&mrdamp(&["simulate", "--scenario", saved, "--format", "json", "--duration", "0.4"]));
        let v: serde_json::Value = serde_json::from_str(&other).unwrap();
        assert_eq!(v["scenario"]["sim"]["duration"], 0.4);
    }
}

#[test]
fn a_bad_field_exits_2_naming_the_file_and_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let saved = dir.path().join("run.toml");
    let s = saved.to_str().unwrap();
    stdout_ok(&mrdamp(&[
        "simulate",
        "--plant",
        "quarter-car",
        "--road",
        "bump",
        "--suspension",
        "passive",
        "--save-scenario",
        s,
    ]));
    let text = std::fs::read_to_string(&saved).unwrap();
    for (from, to, field) in [
        ("substeps = 10", "substeps = \"ten\"", "sim.substeps"),
        ("dt = 0.001", "dt = -1.0", "sim.dt = -1"),
        ("m_b = 240.0", "m_b = 0.0", "quarter_car.m_b"),
        ("kind = \"bump\"", "kind = \"gravel\"", "road.kind"),
    ] {
        std::fs::write(&saved, text.replace(from, to)).unwrap();
        let out = mrdamp(&["simulate", "--scenario", s]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(err.starts_with(&format!("error: --scenario {s}: ")) && err.contains(field), "{err}");
    }
}
