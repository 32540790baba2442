//! Contract: no run computes with numbers that mean nothing. A setting outside its physical
//! range is refused with the range (flags, scenario files and parameter files alike); a run
//! that its settings make diverge exits 2 naming them and their defaults; every file is read
//! strictly (an unknown key or a file cut short is refused); the message names the flag at
//! fault.

use std::path::Path;

use crate::common::*;

/// The scenario `simulate` saves for `flags` (with a short run), as text.
fn saved_scenario(dir: &Path, flags: &[&str]) -> String {
    let file = dir.join("saved.toml");
    let out = run_in(dir, &[&["simulate", "--duration", "0.2", "--save-scenario", s(&file)], flags].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    std::fs::read_to_string(file).unwrap()
}

const SMC: &[&str] = &["--plant", "quarter-car", "--road", "bump", "--suspension", "smc+cs"];

#[test]
fn a_setting_outside_its_physical_range_is_refused_with_the_range() {
    let tmp = tempdir();
    let dir = tmp.path();
    let cases: &[(&[&str], &[&str])] = &[
        (&["--smc-lambda", "1e308"], &["--smc-lambda = 1e308", "physical range [0, 10000] 1/s"]),
        (&["--smc-mu", "1e308"], &["--smc-mu", "within [1, 1000]"]),
        (&["--smc-c-ref", "1e308"], &["--smc-c-ref", "physical range [0, 10000000] N·s/m"]),
        (&["--speed", "1e-320"], &["--speed = 1e-320", "[0.01, 100] m/s"]),
    ];
    for (flags, needles) in cases {
        assert_usage(&run_in(dir, &[&["simulate"], SMC, *flags].concat()), needles);
    }
    let text = saved_scenario(dir, SMC).replace("m_b = 240.0", "m_b = 1e308");
    write(dir, "heavy.toml", &text);
    assert_usage(
        &run_in(dir, &["simulate", "--scenario", "heavy.toml"]),
        &["m_b", "physical range [0.1, 100000] kg"],
    );
    let damper = ["damper", "--model", "modified-bouc-wen", "--voltage", "1"];
    let stroke = run_in(dir, &[&damper[..], &["--amplitude", "0.5", "--frequency", "5"]].concat());
    assert_usage(&stroke, &["--amplitude = 0.5", "2πAf", "[-10, 10] m/s"]);
    let params = repo().join("fixtures/parameters/spencer-1997.json");
    let text = std::fs::read_to_string(params).unwrap().replace("\"n\": 2.0", "\"n\": 1e6");
    write(dir, "n.json", &text);
    let sine = ["--amplitude", "0.01", "--frequency", "1", "--voltage", "1"];
    assert_usage(
        &run_in(dir, &[&["damper", "--params", "n.json"], &sine[..]].concat()),
        &["n.json", "n = 1000000"],
    );
    rig_record(dir, "d.csv");
    assert_usage(
        &run_in(dir, &["evaluate", "--params", "n.json", "--data", "d.csv"]),
        &["n.json", "n = 1000000"],
    );
}

#[test]
fn a_run_its_settings_make_diverge_exits_2_naming_them_and_their_defaults() {
    let tmp = tempdir();
    let dir = tmp.path();
    let one = run_in(dir, &[&["simulate"], SMC, &["--smc-c-ref", "1e7"]].concat());
    assert_usage(&one, &["--smc-c-ref = 1e7", "diverged", "its default is 128625"]);
    let two = run_in(dir, &[&["simulate"], SMC, &["--smc-c-ref", "1e7", "--smc-k-ref", "1e8"]].concat());
    assert_usage(&two, &["--smc-c-ref = 1e7, --smc-k-ref = 1e8", "their defaults are 128625, 50000"]);
    let stiff = run_in(dir, &[&["simulate"], SMC, &["--substeps", "1"]].concat());
    assert_usage(&stiff, &["--substeps = 1", "use substeps >= 10"]);
}

#[test]
fn every_table_of_a_scenario_file_and_a_parameter_file_is_read_strictly() {
    let tmp = tempdir();
    let dir = tmp.path();
    let text = saved_scenario(dir, SMC);
    for table in ["sim", "quarter_car", "mr_damper", "sliding_mode", "controllers.cs"] {
        let bad = text.replace(&format!("[{table}]\n"), &format!("[{table}]\nwarp = 9\n"));
        write(dir, "warp.toml", &bad);
        assert_usage(
            &run_in(dir, &["simulate", "--scenario", "warp.toml"]),
            &["warp.toml", "warp", "unknown field"],
        );
    }
    let lines: Vec<&str> = text.lines().collect();
    for keep in [lines.len() / 2, lines.len() - 3] {
        write(dir, "cut.toml", &(lines[..keep].join("\n") + "\n"));
        let out = run_in(dir, &["simulate", "--scenario", "cut.toml"]);
        assert_usage(&out, &["cut.toml", "missing"]);
    }
    let params = repo().join("fixtures/parameters/spencer-1997.json");
    let text = std::fs::read_to_string(params).unwrap().replace("\"n\": 2.0", "\"n\": 2.0, \"warp\": 9");
    write(dir, "warp.json", &text);
    let mr = ["simulate", "--plant", "quarter-car", "--road", "bump", "--suspension", "mr-passive"];
    let out = run_in(dir, &[&mr[..], &["--damper-params", "warp.json"]].concat());
    assert_usage(&out, &["--damper-params warp.json", "unknown field `warp`"]);
}

#[test]
fn the_message_blames_the_flag_at_fault() {
    let out = mrdamp(&[
        "damper",
        "--model",
        "bingham",
        "--dt",
        "1",
        "--amplitude",
        "0.01",
        "--frequency",
        "1",
        "--voltage",
        "1",
    ]);
    assert_usage(&out, &["--dt = 1", "[1e-6, 0.1]"]);
}

#[test]
fn a_long_value_is_echoed_as_an_excerpt_with_its_length() {
    let long = "a".repeat(100_000);
    for args in [
        vec!["simulate", "--plant", long.as_str(), "--road", "bump", "--suspension", "passive"],
        vec!["simulate", "--plant", "quarter-car", "--road", "bump", "--suspension", long.as_str()],
    ] {
        let out = mrdamp(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        let start: String = err.chars().take(300).collect();
        assert_eq!(out.status.code(), Some(2), "{start}");
        assert!(err.len() < 600 && err.contains("(100000 characters)"), "{} bytes: {}", err.len(), start);
    }
}

#[test]
fn help_onto_a_full_stdout_is_a_failure_naming_the_stream() {
    for args in [&["--help"][..], &["simulate", "--help"]] {
        let full = std::fs::File::create("/dev/full").unwrap();
        let out = std::process::Command::new(BIN).args(args).stdout(full).output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("writing standard output"), "{args:?}");
    }
}

#[test]
fn bad_data_under_the_repository_exits_2_naming_the_file_before_any_study() {
    let tmp = tempdir();
    let dir = tmp.path();
    for rel in ["fixtures/networks", "fixtures/data/dyke-1996"] {
        std::fs::create_dir_all(dir.join(rel)).unwrap();
    }
    for rel in [
        "fixtures/networks/inverse-rnn.json",
        "fixtures/networks/direct-rnn.json",
        "fixtures/networks/direct-fnn.json",
        "fixtures/data/dyke-1996/ranran_50_converted.csv",
    ] {
        std::fs::copy(repo().join(rel), dir.join(rel)).unwrap();
    }
    write(dir, "fixtures/networks/inverse-fnn.json", "{\"not\": \"a network\"}");
    let started = std::time::Instant::now();
    let out = run_in(dir, &["reproduce", "--repository", ".", "--out", "r"]);
    assert_usage(&out, &["--repository", "fixtures/networks/inverse-fnn.json"]);
    assert!(!dir.join("r").exists());
    assert!(started.elapsed().as_secs() < 5, "refused only after {:?}", started.elapsed());
}
