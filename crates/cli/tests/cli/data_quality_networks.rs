//! `train` and `validate --data` report a record's defects: a rig record whose force is
//! clipped (a saturated load cell) is warned about on stderr with its channel and interval,
//! counted under `data_quality` (in the network's provenance, in validate's JSON), and its
//! clipped samples are left out of the error figures unless `--keep-saturated`; rows missing
//! from the time column are gaps, reported as intervals and never scored.

use crate::common::*;

/// The rig record with its force (4th column, `t,x,voltage,force,temperature`) transformed
/// row by row by `force(f, peak)` (`peak` the record's largest force); returns the path and
/// the transformed forces.
fn rewrite(
    dir: &std::path::Path,
    name: &str,
    keep_row: impl Fn(f64) -> bool,
    force: impl Fn(f64, f64) -> f64,
) -> (std::path::PathBuf, Vec<f64>) {
    let text = std::fs::read_to_string(rig_record(dir, "v3.csv")).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("t,x,voltage,force"), "{header}");
    let mut out = format!("{header}\n");
    let mut forces = Vec::new();
    let cell = |line: &str, i: usize| -> f64 { line.split(',').nth(i).unwrap().parse().unwrap() };
    let peak = text.lines().skip(1).map(|l| cell(l, 3)).fold(f64::NEG_INFINITY, f64::max);
    for line in lines {
        let mut cells: Vec<String> = line.split(',').map(String::from).collect();
        let t: f64 = cells[0].parse().unwrap();
        if !keep_row(t) {
            continue;
        }
        let f = force(cells[3].parse().unwrap(), peak);
        forces.push(f);
        cells[3] = f.to_string();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    (write(dir, name, &out), forces)
}

/// Samples equal to `limit` in runs of at least 8 (the saturation rule of `data_quality`).
fn clipped_in_runs(forces: &[f64], limit: f64) -> usize {
    let mut total = 0;
    let mut run = 0;
    for f in forces.iter().chain([f64::NAN].iter()) {
        if *f == limit {
            run += 1;
        } else {
            if run >= 8 {
                total += run;
            }
            run = 0;
        }
    }
    total
}

fn ok_json(out: &std::process::Output) -> serde_json::Value {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn a_clipped_force_is_warned_counted_and_left_out_by_train_and_validate() {
    let tmp = tempdir();
    let dir = tmp.path();
    // Clipped at half the peak force: a load cell's range too small for the test.
    let (_, forces) = rewrite(dir, "clipped.csv", |_| true, |f, peak| f.min(0.5 * peak));
    let limit = forces.iter().fold(f64::NEG_INFINITY, |m, f| m.max(*f));
    let clipped = forces.iter().filter(|&&f| f == limit).count();
    let expected = clipped_in_runs(&forces, limit);
    assert!(expected > 100 && expected * 10 >= clipped * 9, "{expected} of {clipped}");

    let out = run_in(
        dir,
        &[
            "train",
            "--model",
            "direct-fnn",
            "--data",
            "clipped.csv",
            "--iterations",
            "2",
            "--out",
            "net.json",
        ],
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stderr = String::from_utf8_lossy(&out.stderr);
    let net: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("net.json")).unwrap()).unwrap();
    let q = &net["provenance"]["data_quality"];
    assert_eq!(q["saturated_samples"], expected, "{q}");
    assert_eq!(q["saturated_excluded"], true);
    let first = &q["saturated"][0];
    assert_eq!(first["channel"], "force");
    let interval =
        format!("({:.4}–{:.4} s)", first["start"].as_f64().unwrap(), first["end"].as_f64().unwrap());
    assert!(stderr.contains("warning: `force` holds its extreme") && stderr.contains(&interval), "{stderr}");
    assert!(
        stderr.contains(&format!("over {} of 1999 samples (saturated samples left out)", 1999 - expected)),
        "{stderr}"
    );

    let validate = |keep: bool| {
        let mut args = vec!["validate", "--network", "net.json", "--data", "clipped.csv", "--format", "json"];
        if keep {
            args.push("--keep-saturated");
        }
        let out = run_in(dir, &args);
        let stderr = String::from_utf8_lossy(&out.stderr).to_string();
        (ok_json(&out), stderr)
    };
    let (left_out, stderr) = validate(false);
    assert!(
        stderr.contains(&interval) && stderr.contains("left out of fitting and error figures"),
        "{stderr}"
    );
    assert_eq!(left_out["data_quality"]["saturated_samples"], expected);
    assert_eq!(left_out["samples"], 1999 - expected);
    let (kept, stderr) = validate(true);
    assert!(stderr.contains("they are kept"), "{stderr}");
    assert_eq!(kept["samples"], 1999);
    assert_eq!(kept["data_quality"]["saturated_excluded"], false);
    for key in ["nrmse", "one_step_nrmse"] {
        assert_ne!(left_out[key], kept[key], "{key} must change with --keep-saturated");
    }
}

#[test]
fn rows_missing_from_the_time_column_are_gaps_reported_and_never_scored() {
    let tmp = tempdir();
    let dir = tmp.path();
    // 50 ms of rows missing: t = 0.500 … 0.549 s.
    rewrite(dir, "gap.csv", |t| !(0.4995..0.5495).contains(&t), |f, _| f);
    let network = repo().join("fixtures/networks/direct-fnn.json");
    for keep in [false, true] {
        let mut args = vec!["validate", "--network", s(&network), "--data", "gap.csv", "--format", "json"];
        if keep {
            args.push("--keep-saturated");
        }
        let out = run_in(dir, &args);
        let json = ok_json(&out);
        let q = &json["data_quality"];
        assert_eq!(q["gap_samples"], 50, "{q}");
        let gap = &q["gaps"][0];
        assert_eq!((gap["start"].as_f64(), gap["end"].as_f64()), (Some(0.499), Some(0.55)), "{q}");
        assert!((gap["duration"].as_f64().unwrap() - 0.051).abs() < 1e-12);
        assert_eq!(json["samples"], 1999 - 50, "gap samples are not scored, --keep-saturated or not");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains("the time stamps jump from 0.4990 s to 0.5500 s"), "{stderr}");
    }
    let out = run_in(
        dir,
        &["train", "--model", "direct-fnn", "--data", "gap.csv", "--iterations", "1", "--out", "net.json"],
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let net: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("net.json")).unwrap()).unwrap();
    assert_eq!(net["provenance"]["data_quality"]["gaps"][0]["samples"], 50);
    assert!(String::from_utf8_lossy(&out.stderr).contains("(gap samples left out)"));
}

#[test]
fn keep_saturated_and_columns_are_documented_for_every_record_command() {
    for cmd in [&["identify"][..], &["evaluate"], &["train"], &["validate"], &["chebyshev", "fit"]] {
        let help = stdout_ok(&mrdamp(&[cmd, &["--help"]].concat()));
        assert!(help.contains("--keep-saturated") && help.contains("saturated samples"), "{cmd:?}: {help}");
        assert!(help.contains("--columns") && help.contains("--units"), "{cmd:?}: {help}");
    }
    // --set and --data exclude each other; --keep-saturated belongs to --data.
    let out = mrdamp(&["validate", "--network", "x.json", "--set", "1", "--keep-saturated"]);
    assert_eq!(out.status.code(), Some(2));
}
