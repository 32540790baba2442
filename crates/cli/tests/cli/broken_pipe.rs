//! A reader that closes the pipe early (`mrdamp … | head -1`) is not an error: the command
//! stops quietly with exit code 0, without a panic message.

use std::process::{Command, Stdio};

fn closed_pipe(args: &[&str]) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_mrdamp"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Close the read end before the command writes anything.
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{args:?}: {:?}, stderr: {stderr}", out.status);
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
}

#[test]
fn simulate_table_on_a_closed_pipe_exits_0() {
    closed_pipe(&[
        "simulate",
        "--plant",
        "quarter-car",
        "--road",
        "bump",
        "--suspension",
        "passive",
        "--format",
        "table",
    ]);
}

#[test]
fn simulate_json_on_a_closed_pipe_exits_0() {
    closed_pipe(&[
        "simulate",
        "--plant",
        "quarter-car",
        "--road",
        "bump",
        "--suspension",
        "passive",
        "--format",
        "json",
    ]);
}
