//! The built `mrdamp` binary on `road` (ISO 8608), `comfort` (ISO 2631-1) and the ISO road
//! and `comfort` object of `simulate`. Bad input must give exit code 2 and one line on stderr
//! naming the flag and the valid range.

use crate::common::*;

#[test]
fn road_writes_the_csv_simulate_reads_and_the_same_bytes_twice() {
    let tmp = tempdir();
    let dir = tmp.path().to_path_buf();
    let (a, b) = (dir.join("a.csv"), dir.join("b.csv"));
    for p in [&a, &b] {
        let args = ["road", "--profile", "iso8608:C", "--speed", "20", "--duration", "2", "--seed", "1"];
        let out = mrdamp(&[&args[..], &["--out", p.to_str().unwrap()]].concat());
        assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    }
    let text = std::fs::read_to_string(&a).unwrap();
    assert_eq!(text, std::fs::read_to_string(&b).unwrap());
    assert!(text.starts_with("t,x\n0,"));
    assert_eq!(text.lines().count(), 2002);
    // Without --out the same CSV goes to stdout.
    let stdout = mrdamp(&["road", "--profile", "iso8608:C", "--duration", "2"]);
    assert_eq!(String::from_utf8(stdout.stdout).unwrap(), text);
    // The CSV road and the ISO road give the same run, up to the CSV's linear interpolation.
    let csv_road = format!("csv:{}", a.display());
    let sim = |road: &[&str]| {
        let base = ["simulate", "--plant", "quarter-car", "--suspension", "passive", "--duration", "2"];
        json(&mrdamp(&[&base[..], road, &["--format", "json"]].concat()))
    };
    let from_csv = sim(&["--road", &csv_road]);
    let direct = sim(&["--road", "iso8608:C", "--speed", "20"]);
    assert_eq!(direct["scenario"]["road"]["profile"], "C");
    let rms = |v: &serde_json::Value| v["metrics"]["body_acceleration"]["rms"].as_f64().unwrap();
    assert!((rms(&from_csv) / rms(&direct) - 1.0).abs() < 0.01, "{} vs {}", rms(&from_csv), rms(&direct));
    let a_w = direct["comfort"]["body"]["a_w"].as_f64().unwrap();
    assert!(a_w > 0.0 && a_w < rms(&direct), "Wk attenuates the wheel-hop band: {a_w}");
    assert!(direct["comfort"]["body"]["vdv"].as_f64().unwrap() > 0.0);
    assert!(direct["comfort"].get("seat").is_none());
}

#[test]
fn simulate_reports_seat_comfort_under_a_seat() {
    let v = json(&mrdamp(&[
        "simulate",
        "--plant",
        "seat",
        "--road",
        "iso8608:D",
        "--suspension",
        "passive",
        "--duration",
        "2",
        "--format",
        "json",
    ]));
    for part in ["body", "seat"] {
        assert!(v["comfort"][part]["a_w"].as_f64().unwrap() > 0.0, "{part}: {v}");
    }
}

#[test]
fn comfort_of_a_sine_column() {
    // 20 s of 2·sin(2π·4t) at 1 ms: a_w = |Wk(4 Hz)|·2/√2 = 0.967·√2 (ISO 2631-1 Table 3),
    // within the 1.5 % of the digital filter plus the start-up transient.
    let tmp = tempdir();
    let dir = tmp.path().to_path_buf();
    let path = dir.join("a.csv");
    let mut text = String::from("t,seat_acceleration\n");
    for k in 0..20_000 {
        let t = k as f64 * 1e-3;
        text.push_str(&format!("{t},{}\n", 2.0 * (2.0 * std::f64::consts::PI * 4.0 * t).sin()));
    }
    std::fs::write(&path, text).unwrap();
    let p = path.to_str().unwrap();
    let v = json(&mrdamp(&["comfort", "--data", p, "--column", "seat_acceleration", "--format", "json"]));
    let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
    assert_eq!(keys, ["a_w", "crest_factor", "mtvv", "rms", "vdv"]);
    let a_w = v["a_w"].as_f64().unwrap();
    assert!((a_w / (0.967 * 2f64.sqrt()) - 1.0).abs() < 0.015, "{a_w}");
    assert!((v["rms"].as_f64().unwrap() - 2f64.sqrt()).abs() < 1e-6);
    let wd = json(&mrdamp(&[
        "comfort",
        "--data",
        p,
        "--column",
        "seat_acceleration",
        "--weighting",
        "wd",
        "--format",
        "json",
    ]));
    assert!((wd["a_w"].as_f64().unwrap() / (0.512 * 2f64.sqrt()) - 1.0).abs() < 0.015, "{wd}");
    assert_usage_line(
        &mrdamp(&["comfort", "--data", p, "--column", "x"]),
        &["--column x", "missing column `x`"],
    );
    assert_usage_line(
        &mrdamp(&["comfort", "--data", p, "--column", "seat_acceleration", "--weighting", "wb"]),
        &["--weighting", "wk, wd, wf"],
    );
    assert_usage_line(
        &mrdamp(&["comfort", "--data", "/nonexistent.csv", "--column", "a"]),
        &["--data", "cannot read"],
    );
    let coarse = dir.join("coarse.csv");
    std::fs::write(&coarse, "t,a\n0,0\n0.01,1\n0.02,0\n").unwrap();
    assert_usage_line(
        &mrdamp(&["comfort", "--data", coarse.to_str().unwrap(), "--column", "a"]),
        &["dt = 0.01", "(0, 0.0025]"],
    );
}

#[test]
fn bad_road_input_names_the_flag_and_range() {
    assert_usage_line(
        &mrdamp(&["road", "--profile", "iso8608:Z"]),
        &["--profile", "must be one of A, B, C, D, E, F, G, H"],
    );
    assert_usage_line(
        &mrdamp(&["road", "--profile", "iso8608:C", "--speed", "0"]),
        &["--speed = 0", "[0.01, 100] m/s"],
    );
    assert_usage_line(
        &mrdamp(&["road", "--profile", "iso8608:C,n_min=0.0001"]),
        &["n_min = 0.0001", "[0.001, 10)"],
    );
    assert_usage_line(&mrdamp(&["road", "--profile", "iso8608:C,n_max=50"]), &["n_max = 50", "(0.011, 10]"]);
    assert_usage_line(
        &mrdamp(&["road", "--profile", "iso8608:C", "--speed", "30", "--duration", "600"]),
        &["--duration = 600", "8192 m"],
    );
    assert_usage_line(&mrdamp(&["road", "--profile", "bump"]), &["--profile = bump", "iso8608:CLASS"]);
    let sim = |road: &str, speed: &str| {
        mrdamp(&[
            "simulate",
            "--plant",
            "quarter-car",
            "--suspension",
            "passive",
            "--road",
            road,
            "--speed",
            speed,
        ])
    };
    assert_usage_line(&sim("iso8608:Q", "20"), &["--road = iso8608:Q", "A, B, C"]);
    assert_usage_line(&sim("iso8608:C", "-1"), &["--speed = -1", "[0.01, 100] m/s"]);
    assert_usage_line(&sim("iso8608:gd=1e-4,w=7", "20"), &["w = 7", "[0.5, 4]"]);
}
