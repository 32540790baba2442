//! `mrdamp simulate --plant half-car|full-car`: per-corner signals in the CSV and JSON, the
//! vehicle in the scenario JSON, and exit 2 naming the flag or field for a bad parameter
//! file and for flags or suspensions that do not apply.

use crate::common::*;

#[test]
fn full_car_writes_per_corner_signals_and_lists_the_vehicle() {
    let tmp = tempdir();
    let dir = tmp.path().to_path_buf();
    let csv = dir.join("car.csv");
    let out = mrdamp(&[
        "simulate",
        "--plant",
        "full-car",
        "--road",
        "bump",
        "--suspension",
        "modal-skyhook+cs",
        "--duration",
        "0.5",
        "--format",
        "json",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["scenario"]["vehicle"]["params"]["i_roll"], 460.0);
    for signal in ["sws_fl", "dynamic_tyre_load_rr", "voltage_rl", "roll_acceleration", "seat_acceleration"] {
        assert!(json["metrics"][signal]["rms"].is_number(), "{signal}");
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("t,sws_fl,sws_fr,sws_rl,sws_rr,dynamic_tyre_load_fl"), "{header}");
    assert!(header.contains("pitch_acceleration") && header.contains("desired_force_rr"), "{header}");
    assert_eq!(text.lines().count(), 502);
}

#[test]
fn bad_vehicle_files_and_misplaced_flags_exit_2() {
    let tmp = tempdir();
    let dir = tmp.path().to_path_buf();
    let sedan = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/vehicles/sedan.json");
    let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(sedan).unwrap()).unwrap();
    v["front"]["k_t"] = serde_json::json!(-1.0);
    let bad = dir.join("bad.json");
    std::fs::write(&bad, v.to_string()).unwrap();
    let car = |extra: &[&str]| {
        let mut args = vec!["simulate", "--plant", "half-car", "--road", "bump", "--suspension", "passive"];
        args.extend_from_slice(extra);
        mrdamp(&args)
    };
    assert_usage_line(
        &car(&["--vehicle-params", bad.to_str().unwrap()]),
        &["--vehicle-params", "front.k_t = -1", "> 0"],
    );
    assert_usage_line(&car(&["--base", "passive"]), &["--base", "the seat plant"]);
    let smc = mrdamp(&[
        "simulate",
        "--plant",
        "full-car",
        "--road",
        "bump",
        "--suspension",
        "smc+cs",
        "--smc-lambda",
        "3",
    ]);
    assert_usage_line(&smc, &["--smc-*", "full-car", "the quarter-car and seat plants"]);
    let qc =
        mrdamp(&["simulate", "--plant", "quarter-car", "--road", "bump", "--suspension", "modal-skyhook+cs"]);
    assert_usage_line(&qc, &["--suspension", "modal-skyhook+cs", "the half-car and full-car plants"]);
    let qc = mrdamp(&[
        "simulate",
        "--plant",
        "quarter-car",
        "--road",
        "bump",
        "--suspension",
        "passive",
        "--vehicle-params",
        sedan,
    ]);
    assert_usage_line(&qc, &["--vehicle-params", "the half-car and full-car plants"]);
    let modal =
        mrdamp(&["simulate", "--plant", "full-car", "--road", "bump", "--suspension", "modal-skyhook+x"]);
    assert_usage_line(&modal, &["--suspension", "modal-skyhook+x"]);
    let band = mrdamp(&[
        "simulate",
        "--plant",
        "full-car",
        "--road",
        "band-limited",
        "--suspension",
        "passive",
        "--speed",
        "0",
    ]);
    assert_usage_line(&band, &["--speed = 0", "[0.01, 100] m/s"]);
}
