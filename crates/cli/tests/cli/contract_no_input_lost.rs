//! Contract: no command replaces one of its own inputs, and no two outputs of one command
//! are one file. Files are compared by identity: the same path spelt another way, a hard
//! link and a symbolic link all count. Each case exits 2 naming both flags, and every file
//! keeps its bytes.

use std::path::Path;

use crate::common::*;

/// The files of `dir` with their bytes, to compare before and after a refused run.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    listing(dir)
        .into_iter()
        .map(|name| (name.clone(), std::fs::read(dir.join(&name)).unwrap_or_default()))
        .collect()
}

/// Runs `args` in `dir` and asserts exit 2 with every needle in stderr, and `dir` unchanged.
fn assert_refused_untouched(dir: &Path, args: &[&str], needles: &[&str]) {
    let before = contents(dir);
    let out = run_in(dir, args);
    assert_usage(&out, needles);
    assert_eq!(contents(dir), before, "`mrdamp {}` changed a file", args.join(" "));
    assert_no_temporaries(dir);
}

#[test]
fn an_input_named_as_an_output_is_refused_before_any_work() {
    let tmp = tempdir();
    let dir = tmp.path();
    rig_record(dir, "d.csv");
    std::fs::hard_link(dir.join("d.csv"), dir.join("hard.csv")).unwrap();
    std::fs::hard_link(dir.join("d.csv"), dir.join("hard.svg")).unwrap();
    std::os::unix::fs::symlink("d.csv", dir.join("soft.csv")).unwrap();
    write(dir, "road.csv", "t,x\n0,0\n0.5,0.01\n1,0\n");
    let params = repo().join("fixtures/parameters/spencer-1997.json");
    std::fs::copy(params, dir.join("p.json")).unwrap();
    let never = "never replaces an input";
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["identify", "--model", "bingham", "--data", "d.csv", "--out", "d.csv"],
            &["--out = d.csv", "--data"],
        ),
        (
            &["identify", "--model", "bingham", "--data", "d.csv", "--out", "./d.csv"],
            &["--out = ./d.csv", "--data"],
        ),
        (
            &["identify", "--model", "bingham", "--data", "soft.csv", "--out", "d.csv"],
            &["--out = d.csv", "--data"],
        ),
        (
            &["identify", "--model", "bingham", "--data", "d.csv", "--out", "hard.csv"],
            &["--out = hard.csv", "--data"],
        ),
        (
            &["identify", "--model", "bingham", "--data", "d.csv", "--compare", "p.json", "--out", "p.json"],
            &["--out = p.json", "--compare"],
        ),
        (
            &["train", "--model", "direct-fnn", "--data", "d.csv", "--out", "d.csv"],
            &["--out = d.csv", "--data"],
        ),
        (
            &["plot", "--data", "d.csv", "--kind", "time", "--out", "hard.svg"],
            &["--out = hard.svg", "--data"],
        ),
        (
            &[
                "simulate",
                "--plant",
                "quarter-car",
                "--suspension",
                "passive",
                "--road",
                "csv:road.csv",
                "--out",
                "road.csv",
            ],
            &["--out = road.csv", "--road"],
        ),
        (
            &[
                "simulate",
                "--plant",
                "quarter-car",
                "--suspension",
                "mr-passive",
                "--road",
                "bump",
                "--damper-params",
                "p.json",
                "--save-scenario",
                "p.json",
            ],
            &["--save-scenario = p.json", "--damper-params"],
        ),
    ];
    for (args, needles) in cases {
        assert_refused_untouched(dir, args, &[needles, &[never][..]].concat());
    }
}

#[test]
fn two_outputs_of_one_command_cannot_be_one_file() {
    let tmp = tempdir();
    let dir = tmp.path();
    let bump = [
        "simulate",
        "--plant",
        "quarter-car",
        "--suspension",
        "passive",
        "--road",
        "bump",
        "--duration",
        "0.1",
    ];
    for (out, save) in [("f.csv", "f.csv"), ("f.csv", "./f.csv")] {
        let args = [&bump[..], &["--out", out, "--save-scenario", save]].concat();
        assert_refused_untouched(dir, &args, &["--save-scenario", "--out writes", "cannot take both"]);
        assert!(listing(dir).is_empty(), "{:?}", listing(dir));
    }
    write(dir, "f.csv", "mine");
    let args = [&bump[..], &["--out", "f.csv", "--save-scenario", "f.csv"]].concat();
    assert_refused_untouched(dir, &args, &["--save-scenario", "--out writes"]);
}

#[test]
fn one_input_named_twice_is_read_and_a_distinct_output_written() {
    let tmp = tempdir();
    let dir = tmp.path();
    rig_record(dir, "d.csv");
    let out = run_in(dir, &["plot", "--data", "d.csv", "--kind", "time", "--out", "d.svg"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(dir.join("d.svg").is_file());
}
