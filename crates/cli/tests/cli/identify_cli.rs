//! The built `mrdamp` binary on the parametric-model commands: `identify`, `evaluate`,
//! `damper --params` and `simulate --damper-params`. Bad input must give exit code 2, one
//! line on stderr naming the flag or field, and no output file; a small identification's
//! JSON must be accepted by every command that takes a damper model.

use crate::common::*;

use std::path::{Path, PathBuf};

/// Nothing at `out`, and no temporary file beside it.
fn assert_not_written(out: &Path) {
    assert!(!out.exists(), "{} was written", out.display());
    let dir = out.parent().unwrap();
    let stray: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(stray.is_empty(), "temporary files left: {stray:?}");
}

/// A short SI record (the first 0.5 s of Table 5.2 set 3 on the default rig: 500 samples,
/// a random voltage so that the voltage parameters are identifiable).
fn short_record(dir: &Path) -> PathBuf {
    let full = dir.join("v3.csv");
    let out = mrdamp(&["rig", "--record", "validation-3", "--seed", "1", "--out", s(&full)]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&full).unwrap();
    let short: Vec<&str> = text.lines().take(501).collect();
    let p = dir.join("short.csv");
    std::fs::write(&p, short.join("\n") + "\n").unwrap();
    p
}

#[test]
fn identify_rejects_bad_input_without_writing() {
    let tmp = tempdir();
    let dir = tmp.path().to_path_buf();
    let rec = short_record(&dir);
    let out = dir.join("p.json");
    let base = ["identify", "--model", "bingham", "--data", s(&rec), "--out", s(&out)];
    let run = |extra: &[&str]| mrdamp(&[&base[..], extra].concat());

    assert_usage_line(&run(&["--holdout", "1.5"]), &["--holdout", "1.5", "[0, 1)"]);
    assert_usage_line(&run(&["--population", "2"]), &["--population", "2", "[4, 10000]"]);
    assert_usage_line(&run(&["--warmup", "-1"]), &["--warmup", "-1"]);
    assert_usage_line(&run(&["--decimate", "0"]), &["--decimate", "0"]);
    assert_usage_line(&run(&["--format", "xml"]), &["xml", "--format"]);
    // A parameter file of the wrong shape for --compare (a field missing, not JSON at all).
    let bad = write(&dir, "bad.json", r#"{"model": "bingham", "parameters": {"c0a": 1.0}}"#);
    assert_usage_line(&run(&["--compare", s(&bad)]), &["--compare", "missing field"]);
    let not_json = write(&dir, "not.json", "c0a = 1");
    assert_usage_line(&run(&["--compare", s(&not_json)]), &["--compare", "not valid JSON"]);
    assert_not_written(&out);

    // A missing data file, and a data file with a bad cell.
    let missing = dir.join("nope.csv");
    let out2 = mrdamp(&["identify", "--model", "bingham", "--data", s(&missing), "--out", s(&out)]);
    assert_usage_line(&out2, &["--data", "nope.csv", "cannot be read"]);
    let cells = write(&dir, "cells.csv", "t,x,v,force\n0,0,1,1\n0.001,abc,1,1\n0.002,0,1,1\n");
    let out3 = mrdamp(&["identify", "--model", "bingham", "--data", s(&cells), "--out", s(&out)]);
    assert_usage_line(&out3, &["line 3", "`x`"]);
    // An unknown model.
    let out4 = mrdamp(&["identify", "--model", "spring", "--data", s(&rec), "--out", s(&out)]);
    assert_usage_line(&out4, &["spring", "--model"]);
    assert_not_written(&out);
}

#[test]
fn parameter_file_consumers_reject_bad_files() {
    let tmp = tempdir();
    let dir = tmp.path().to_path_buf();
    let rec = short_record(&dir);
    let missing = dir.join("missing.json");
    let shape = write(&dir, "shape.json", r#"{"model": "bouc-wen", "parameters": {"c0a": 1.0}}"#);
    let array = write(&dir, "array.json", "[1, 2]");
    let unknown = write(&dir, "unknown.json", r#"{"model": "spring", "parameters": {}}"#);
    let mut sign: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(fixture("spencer-1997.json")).unwrap()).unwrap();
    sign["parameters"]["eta"] = serde_json::json!(-3.0);
    let sign = write(&dir, "sign.json", &sign.to_string());

    let evaluate = |p: &Path| mrdamp(&["evaluate", "--params", s(p), "--data", s(&rec)]);
    assert_usage_line(&evaluate(&missing), &["--params", "missing.json", "cannot read"]);
    assert_usage_line(&evaluate(&shape), &["--params", "missing field"]);
    assert_usage_line(&evaluate(&array), &["--params", "JSON object"]);
    assert_usage_line(&evaluate(&unknown), &["--params", "model = spring"]);
    assert_usage_line(&evaluate(&sign), &["--params", "eta", "-3"]);
    let good = fixture("spencer-1997.json");
    let e = mrdamp(&["evaluate", "--params", s(&good), "--data", s(&rec), "--warmup", "9"]);
    assert_usage_line(&e, &["--warmup", "9"]);
    let e = mrdamp(&["evaluate", "--params", s(&good), "--data", s(&dir.join("no.csv"))]);
    assert_usage_line(&e, &["--data", "no.csv"]);

    let damper = |p: &Path| {
        mrdamp(&[
            "damper",
            "--params",
            s(p),
            "--amplitude",
            "0.01",
            "--frequency",
            "2",
            "--voltage",
            "1",
            "--format",
            "json",
        ])
    };
    assert_usage_line(&damper(&missing), &["--params", "missing.json"]);
    assert_usage_line(&damper(&shape), &["--params", "missing field"]);
    assert_usage_line(&damper(&sign), &["--params", "eta = -3"]);
    let d = mrdamp(&[
        "damper",
        "--params",
        s(&good),
        "--amplitude",
        "0.01",
        "--frequency",
        "-2",
        "--voltage",
        "1",
        "--format",
        "json",
    ]);
    assert_usage_line(&d, &["--frequency", "-2"]);

    let out = dir.join("series.csv");
    let simulate = |p: &Path, suspension: &str| {
        mrdamp(&[
            "simulate",
            "--plant",
            "quarter-car",
            "--road",
            "bump",
            "--suspension",
            suspension,
            "--damper-params",
            s(p),
            "--duration",
            "0.5",
            "--out",
            s(&out),
        ])
    };
    assert_usage_line(&simulate(&missing, "mr-passive"), &["--damper-params", "missing.json"]);
    assert_usage_line(&simulate(&shape, "mr-passive"), &["--damper-params", "missing field"]);
    assert_usage_line(&simulate(&unknown, "mr-passive"), &["--damper-params", "model = spring"]);
    assert_usage_line(&simulate(&sign, "mr-passive"), &["--damper-params", "eta = -3"]);
    // The passive suspension has no MR damper to take the file.
    assert_usage_line(&simulate(&good, "passive"), &["--damper-params", "passive"]);
    // The published damper is stiff: 10 sub-steps are too few, and the message says so.
    assert_usage_line(&simulate(&good, "mr-passive"), &["--substeps", "10", "substeps >="]);
    assert_not_written(&out);
}

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/parameters").join(name)
}

/// Identifies `model` on the short record with a small global stage (its progress shown on
/// stderr), then feeds the file to `damper --params`, `simulate --damper-params` and `evaluate`.
fn round_trip(model: &str) {
    let tmp = tempdir();
    let dir = tmp.path().to_path_buf();
    let rec = short_record(&dir);
    let params = dir.join("params.json");
    let run = mrdamp(&[
        "identify",
        "--model",
        model,
        "--data",
        s(&rec),
        "--out",
        s(&params),
        "--generations",
        "3",
        "--population",
        "8",
        "--format",
        "json",
    ]);
    // progress on stderr: the global search's last generation, then the local stages.
    let progress = String::from_utf8_lossy(&run.stderr);
    assert!(progress.contains("global generation    3/3 best NRMSE"), "{progress}");
    assert!(progress.lines().any(|l| l.starts_with("local ") && l.contains(" it ")), "{progress}");
    let fit = json(&run);
    // stdout and the file hold the same object, in the issue's shape.
    let file: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&params).unwrap()).unwrap();
    assert_eq!(file, fit);
    assert_eq!(fit["model"], model);
    for key in ["parameters", "standard_errors"] {
        assert!(fit[key].is_object(), "{key}: {fit}");
    }
    let nrmse_fit = fit["nrmse_fit"].as_f64().unwrap();
    assert!(nrmse_fit.is_finite() && nrmse_fit < 1.0, "{nrmse_fit}");
    assert!(fit["nrmse_holdout"].as_f64().unwrap().is_finite());
    assert!(fit.get("reference").is_none(), "no --compare, no reference");

    // evaluate: the model replayed from rest over the whole record.
    let ev = json(&mrdamp(&["evaluate", "--params", s(&params), "--data", s(&rec), "--format", "json"]));
    assert_eq!(ev["samples"], 500);
    let nrmse = ev["nrmse"].as_f64().unwrap();
    assert!(nrmse.is_finite() && nrmse < 1.0, "{ev}");

    let damper = json(&mrdamp(&[
        "damper",
        "--params",
        s(&params),
        "--amplitude",
        "0.005",
        "--frequency",
        "2",
        "--voltage",
        "1",
        "--substeps",
        "100",
        "--duration",
        "0.5",
        "--format",
        "json",
    ]));
    let fmax = damper["metrics"]["force"]["max_abs"].as_f64().unwrap();
    assert!(fmax.is_finite() && fmax > 0.0, "{damper}");

    let sim = json(&mrdamp(&[
        "simulate",
        "--plant",
        "quarter-car",
        "--road",
        "bump",
        "--suspension",
        "mr-passive",
        "--damper-params",
        s(&params),
        "--duration",
        "0.5",
        "--substeps",
        "100",
        "--format",
        "json",
    ]));
    let mr = &sim["scenario"]["mr_damper"];
    if model == "modified-bouc-wen" {
        // The thesis's model keeps the bare parameter object it always had.
        assert_eq!(mr, &fit["parameters"], "{mr}");
    } else {
        assert_eq!(mr["model"], model, "{mr}");
        assert_eq!(mr["parameters"], fit["parameters"], "{mr}");
    }
    assert!(sim["metrics"]["body_acceleration"]["rms"].as_f64().unwrap().is_finite());
}

#[test]
fn bingham_identification_feeds_every_command() {
    round_trip("bingham");
}

#[test]
fn bouc_wen_identification_feeds_every_command() {
    round_trip("bouc-wen");
}

#[test]
fn modified_bouc_wen_identification_feeds_every_command() {
    round_trip("modified-bouc-wen");
}

#[test]
fn identify_compare_sets_a_reference_beside_the_fit() {
    let tmp = tempdir();
    let dir = tmp.path().to_path_buf();
    let rec = short_record(&dir);
    let params = dir.join("params.json");
    let reference = fixture("spencer-1997.json");
    let args = [
        "identify",
        "--model",
        "modified-bouc-wen",
        "--data",
        s(&rec),
        "--out",
        s(&params),
        "--generations",
        "3",
        "--population",
        "8",
        "--a-gauge",
        "301",
        "--compare",
        s(&reference),
    ];
    // One run (a fit at A = 301 is stiff): the table on stdout, the JSON in the file.
    let table = mrdamp(&[&args[..], &["--format", "table"]].concat());
    assert!(table.status.success(), "{}", String::from_utf8_lossy(&table.stderr));
    let text = String::from_utf8_lossy(&table.stdout);
    assert!(text.contains("reference (SI)") && text.contains("6.950000e4"), "{text}");
    assert!(text.contains("replayed: NRMSE fit"), "{text}");
    let fit: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&params).unwrap()).unwrap();
    let r = &fit["reference"];
    assert_eq!(r["model"]["model"], "modified-bouc-wen", "{r}");
    assert_eq!(r["model"]["parameters"]["alpha_b"], 69500.0, "{r}");
    // The reference is scored on the same parts as the fit.
    assert_eq!(r["samples_holdout"], fit["samples_holdout"], "{r}");
    assert!(r["nrmse_fit"].as_f64().unwrap().is_finite() && r["nrmse_holdout"].as_f64().unwrap().is_finite());
    // The file with its extra key still loads as a parameter file.
    let ev = json(&mrdamp(&["evaluate", "--params", s(&params), "--data", s(&rec)]));
    assert!(ev["nrmse"].as_f64().unwrap().is_finite());
}
