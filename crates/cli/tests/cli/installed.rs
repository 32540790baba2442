//! An installed `mrdamp` works from any directory with the source tree out of reach: the
//! binary, copied alone into an empty temporary directory, runs `simulate … smc+inverse-rnn`
//! with the network built into it, and names it by name, not by the build machine's path.

use std::process::{Command, Stdio};

use crate::common::*;

#[test]
fn the_binary_copied_alone_runs_the_shipped_network() {
    let tmp = tempdir();
    let dir = tmp.path();
    let bin = dir.join("mrdamp");
    std::fs::copy(BIN, &bin).unwrap();
    let run = |args: &[&str]| {
        Command::new(&bin)
            .args(args)
            .current_dir(dir)
            .env_remove("CARGO_MANIFEST_DIR")
            .stdin(Stdio::null())
            .output()
            .unwrap()
    };
    let out = run(&[
        "simulate",
        "--plant",
        "quarter-car",
        "--road",
        "bump",
        "--suspension",
        "smc+inverse-rnn",
        "--duration",
        "1.5",
        "--format",
        "json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["scenario"]["network"], "inverse-rnn (shipped)");
    assert!(v["metrics"]["sws"]["ptp"].as_f64().unwrap() > 0.0, "the bump was driven");
    let root = repo();
    assert!(!text.contains(root.to_str().unwrap()), "the build machine's path leaked: {text}");
    // The seat with the network under the quarter car too.
    let out = run(&[
        "simulate",
        "--plant",
        "seat",
        "--road",
        "bump",
        "--suspension",
        "smc+cs",
        "--base",
        "smc+inverse-rnn",
        "--duration",
        "0.5",
        "--format",
        "json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // `reproduce` names what it needs from a checkout and exits 2.
    let out = run(&["reproduce", "--out", "rep"]);
    assert_usage(&out, &["--repository", "fixtures/networks/inverse-rnn.json"]);
    assert!(!dir.join("rep").exists());
    assert_eq!(listing(dir), ["mrdamp"]);
}
