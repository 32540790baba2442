//! `mrdamp simulate` streams: its `--out` CSV and its JSON are those of the run recorded
//! whole (the library's `mrdamp_scenario::run`, metrics and comfort recomputed from the kept
//! record's columns), and `--record-every N` thins the written rows only. (Its memory:
//! `memory.rs`.)

use std::collections::BTreeMap;
use std::path::Path;

use crate::common::{assert_error, run_in, s, tempdir};
use mrdamp_comfort::{WeightedSummary, Weighting};
use mrdamp_signal::Metrics;

/// The scenarios compared: every plant (the seat on a controlled base, on a passive one over
/// more than two of its base's chunks, and with faults; the half and the full car), controlled
/// and passive suspensions, a random road and faults.
const CASES: &[&[&str]] = &[
    &["--plant", "quarter-car", "--road", "bump", "--suspension", "smc+cs", "--duration", "2"],
    &["--plant", "quarter-car", "--road", "random", "--suspension", "passive", "--duration", "1.5"],
    &[
        "--plant",
        "seat",
        "--road",
        "bump",
        "--base",
        "skyhook+cs",
        "--suspension",
        "groundhook+hsf",
        "--duration",
        "1.5",
    ],
    &["--plant", "seat", "--road", "random", "--suspension", "passive", "--duration", "9.5"],
    &[
        "--plant",
        "seat",
        "--road",
        "bump",
        "--base",
        "smc+cs",
        "--suspension",
        "smc+cs",
        "--duration",
        "2",
        "--fault",
        "sws:stuck@0.5",
        "--fault",
        "power:loss@1-1.2",
    ],
    &["--plant", "half-car", "--road", "bump", "--suspension", "skyhook+cs", "--duration", "1"],
    &["--plant", "full-car", "--road", "iso8608:C", "--suspension", "modal-skyhook+sfm", "--duration", "0.8"],
    &[
        "--plant",
        "quarter-car",
        "--road",
        "bump",
        "--suspension",
        "smc+cs",
        "--duration",
        "1.5",
        "--fault",
        "sws:stuck@0.5",
    ],
];

fn run_ok(dir: &Path, args: &[&str]) -> Vec<u8> {
    let out = run_in(dir, args);
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    out.stdout
}

#[test]
fn streamed_output_is_the_recorded_runs_and_record_every_thins_only_the_rows() {
    let dir = tempdir();
    for (i, case) in CASES.iter().enumerate() {
        let (csv, toml, thin) = (format!("run{i}.csv"), format!("run{i}.toml"), format!("thin{i}.csv"));
        let mut args: Vec<&str> = vec!["simulate"];
        args.extend_from_slice(case);
        args.extend_from_slice(&["--format", "json", "--out", &csv, "--save-scenario", &toml]);
        let json = run_ok(dir.path(), &args);

        // The same scenario run by the library with its records kept.
        let scenario = mrdamp_scenario::read_scenario(&dir.path().join(&toml)).unwrap();
        let batch = mrdamp_scenario::run(&scenario).unwrap();
        let cols: Vec<&str> = batch.signals.iter().map(String::as_str).collect();
        let mut expected_csv = Vec::new();
        batch.record.write_csv(&mut expected_csv, &cols).unwrap();
        let written = std::fs::read(dir.path().join(&csv)).unwrap();
        assert!(written == expected_csv, "{case:?}: the streamed CSV differs from the recorded run's");

        // Metrics and comfort from the kept record's columns, as a whole.
        let metrics: BTreeMap<String, Metrics> = batch
            .signals
            .iter()
            .filter_map(|n| batch.record.column(n).map(|c| (n.clone(), Metrics::of(c))))
            .collect();
        let whole = |record: &mrdamp_sim::Record, name: &str| {
            record.column(name).map(|c| WeightedSummary::of(c, record.dt, Weighting::Wk).unwrap())
        };
        let body_record = batch.vehicle_record.as_ref().unwrap_or(&batch.record);
        let comfort = serde_json::json!({
            "body": whole(body_record, "body_acceleration"),
            "seat": whole(&batch.record, "seat_acceleration"),
            "weighting": "wk",
        });
        let mut comfort = comfort;
        if comfort["seat"].is_null() {
            comfort.as_object_mut().unwrap().remove("seat");
        }
        let mut expected =
            serde_json::json!({ "scenario": batch.scenario, "metrics": metrics, "comfort": comfort });
        if let Some(faults) = &batch.faults {
            expected["faults"] = serde_json::json!(faults);
        }
        let expected = format!("{}\n", serde_json::to_string_pretty(&expected).unwrap());
        assert_eq!(String::from_utf8(json.clone()).unwrap(), expected, "{case:?}");

        // --record-every 7: every 7th row (from t = 0) of the full CSV, and the same JSON.
        let mut args: Vec<&str> = vec!["simulate"];
        args.extend_from_slice(case);
        args.extend_from_slice(&["--format", "json", "--out", &thin, "--record-every", "7"]);
        assert_eq!(run_ok(dir.path(), &args), json, "{case:?}: --record-every changed the JSON");
        let full = String::from_utf8(written).unwrap();
        let mut lines = full.lines();
        let header = lines.next().unwrap();
        let kept: Vec<&str> = std::iter::once(header).chain(lines.step_by(7)).collect();
        let thinned = std::fs::read_to_string(dir.path().join(&thin)).unwrap();
        assert_eq!(thinned, format!("{}\n", kept.join("\n")), "{case:?}");
    }
}

#[test]
fn record_every_out_of_range_or_without_out_is_refused_by_name() {
    let dir = tempdir();
    let base = ["simulate", "--plant", "quarter-car", "--road", "bump", "--suspension", "passive"];
    let with = |extra: &[&str]| {
        let mut a: Vec<&str> = base.to_vec();
        a.extend_from_slice(extra);
        run_in(dir.path(), &a)
    };
    let out = dir.path().join("x.csv");
    for bad in ["0", "1000000001"] {
        let o = with(&["--out", s(&out), "--record-every", bad]);
        assert_error(&o, 2, &["--record-every", bad, "[1, 1000000000]"]);
    }
    let o = with(&["--record-every", "10"]);
    assert_error(&o, 2, &["--record-every", "needs --out"]);
    let o = with(&["--out", s(&out), "--record-every", "ten"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--record-every"));
    assert!(std::fs::read_dir(dir.path()).unwrap().next().is_none(), "something was left behind");
}
