//! Same command, same bytes: each fast subcommand runs twice (in two directories) and its
//! stdout and output files are compared byte for byte. No wall time reaches a file.
//! `reproduce` (minutes) is not here: its files are the report's artifacts, which `cargo
//! xtask reproduce-tables --check` regenerates and compares with the committed bytes.

use std::path::Path;

use crate::common::*;

/// Runs `args` in a fresh directory (with the record `rec.csv` when `record`) and returns
/// stdout and every file it wrote, by name.
fn outputs(args: &[&str], record: bool) -> (Vec<u8>, Vec<(String, Vec<u8>)>) {
    let tmp = tempdir();
    let dir = tmp.path();
    if record {
        rig_record(dir, "rec.csv");
    }
    let before = listing(dir);
    let out = run_in(dir, args);
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    let files = listing(dir)
        .into_iter()
        .filter(|n| !before.contains(n))
        .map(|n| {
            let bytes = read_tree(&dir.join(&n));
            (n, bytes)
        })
        .collect();
    (out.stdout, files)
}

fn read_tree(p: &Path) -> Vec<u8> {
    if p.is_dir() {
        listing(p).iter().flat_map(|n| read_tree(&p.join(n))).collect()
    } else {
        std::fs::read(p).unwrap()
    }
}

#[test]
fn every_fast_subcommand_gives_the_same_bytes_twice() {
    let params = repo().join("fixtures/parameters/spencer-1997.json");
    let network = repo().join("fixtures/networks/direct-fnn.json");
    // 27 runs of 10 s on two threads: the results file is in grid order, not completion order.
    let sweep = repo().join("examples/sweep.toml");
    let cases: Vec<(Vec<&str>, bool)> = vec![
        (
            vec![
                "simulate",
                "--plant",
                "quarter-car",
                "--road",
                "random",
                "--suspension",
                "smc+inverse-rnn",
                "--duration",
                "1",
                "--format",
                "json",
                "--out",
                "s.csv",
            ],
            false,
        ),
        (
            vec![
                "damper",
                "--model",
                "modified-bouc-wen",
                "--amplitude",
                "0.01",
                "--frequency",
                "2",
                "--voltage",
                "1",
                "--duration",
                "0.5",
                "--format",
                "csv",
            ],
            false,
        ),
        (vec!["rig", "--record", "validation-2", "--seed", "3", "--out", "r.csv"], false),
        (
            vec![
                "identify",
                "--model",
                "bingham",
                "--data",
                "rec.csv",
                "--generations",
                "3",
                "--population",
                "8",
                "--out",
                "p.json",
                "--format",
                "json",
            ],
            true,
        ),
        (vec!["evaluate", "--params", params.to_str().unwrap(), "--data", "rec.csv"], true),
        (vec!["track", "--controller", "all", "--duration", "0.5", "--format", "json"], false),
        (
            vec!["validate", "--network", network.to_str().unwrap(), "--data", "rec.csv", "--format", "json"],
            true,
        ),
        (
            vec![
                "train",
                "--model",
                "direct-fnn",
                "--data",
                "rec.csv",
                "--iterations",
                "1",
                "--out",
                "n.json",
            ],
            true,
        ),
        (vec!["chebyshev", "fit", "--set", "1", "--out", "fit.json"], false),
        (vec!["sweep", sweep.to_str().unwrap(), "--out", "results.jsonl"], false),
        (
            vec![
                "road",
                "--profile",
                "iso8608:C",
                "--speed",
                "20",
                "--duration",
                "2",
                "--seed",
                "1",
                "--out",
                "road.csv",
            ],
            false,
        ),
        (
            vec![
                "comfort",
                "--data",
                "rec.csv",
                "--column",
                "force",
                "--weighting",
                "wk",
                "--format",
                "json",
            ],
            true,
        ),
        (vec!["plot", "--data", "rec.csv", "--kind", "time", "--out", "t.svg"], true),
        (vec!["plot", "--data", "rec.csv", "--kind", "loop", "--columns", "x,force", "--out", "l.png"], true),
    ];
    let covered: std::collections::BTreeSet<&str> = cases.iter().map(|(args, _)| args[0]).collect();
    for command in subcommands() {
        assert!(command == "reproduce" || covered.contains(command.as_str()), "{command} is not run twice");
    }
    for (args, record) in cases {
        let first = outputs(&args, record);
        let second = outputs(&args, record);
        assert!(!first.0.is_empty() || !first.1.is_empty(), "{args:?} wrote nothing");
        assert_eq!(first.0, second.0, "{args:?}: stdout differs");
        assert_eq!(first.1, second.1, "{args:?}: files differ");
        for (name, bytes) in &first.1 {
            assert!(
                !String::from_utf8_lossy(bytes).contains("wall_time"),
                "{args:?}: {name} holds a wall time"
            );
        }
    }
}
