//! Contract: every subcommand that writes files refuses an unsafe destination before any
//! work (exit 2, naming the flag and why), never leaves a temporary file behind, never
//! replaces a link, directory, FIFO or read-only file, and cleans up on SIGINT/SIGTERM/SIGHUP.

use std::os::unix::fs::PermissionsExt;
use std::path::Path;
use std::time::{Duration, Instant};

use crate::common::*;

/// Each command with one output file: its arguments with `DEST` where the file goes, and
/// the flag that names it.
const FILE_COMMANDS: &[(&[&str], &str)] = &[
    (
        &[
            "simulate",
            "--plant",
            "quarter-car",
            "--road",
            "bump",
            "--suspension",
            "passive",
            "--duration",
            "0.1",
            "--out",
            "DEST",
        ],
        "--out",
    ),
    (&["rig", "--record", "validation-1", "--out", "DEST"], "--out"),
    (&["identify", "--model", "bingham", "--data", "missing.csv", "--out", "DEST"], "--out"),
    (&["train", "--model", "direct-fnn", "--data", "missing.csv", "--out", "DEST"], "--out"),
    (&["chebyshev", "fit", "--set", "1", "--out", "DEST"], "--out"),
    (&["track", "--controller", "cs", "--duration", "10", "--plot", "DEST"], "--plot"),
    (&["rig", "--figure", "5.4", "--out", "DEST"], "--out"),
];

fn with_dest<'a>(args: &[&'a str], dest: &'a str) -> Vec<&'a str> {
    args.iter().map(|a| if *a == "DEST" { dest } else { a }).collect()
}

/// The unsafe destinations, made inside `dir`: (name, why the message must say).
fn unsafe_destinations(dir: &Path) -> Vec<(String, &'static str)> {
    std::fs::create_dir(dir.join("a-dir")).unwrap();
    std::fs::write(dir.join("target.txt"), "precious").unwrap();
    std::os::unix::fs::symlink(dir.join("target.txt"), dir.join("link.csv")).unwrap();
    std::os::unix::fs::symlink(dir.join("nowhere.txt"), dir.join("dangling.csv")).unwrap();
    let status = std::process::Command::new("mkfifo").arg(dir.join("fifo.csv")).status().unwrap();
    assert!(status.success());
    std::fs::write(dir.join("ro.csv"), "read-only").unwrap();
    std::fs::set_permissions(dir.join("ro.csv"), std::fs::Permissions::from_mode(0o444)).unwrap();
    vec![
        ("a-dir".into(), "is a directory"),
        ("link.csv".into(), "symbolic link"),
        ("dangling.csv".into(), "symbolic link"),
        ("fifo.csv".into(), "not a regular file"),
        ("ro.csv".into(), "read-only"),
        ("no-such-dir/out.csv".into(), "does not exist"),
        ("target.txt/out.csv".into(), "not a directory"),
        ("a-dir/".into(), "must name a file"),
    ]
}

/// 7 commands × 8 destinations: exit 2 naming the flag and the reason, nothing created,
/// nothing replaced, no temporary left.
#[test]
fn unsafe_file_destinations_are_refused_before_any_work() {
    let tmp = tempdir();
    let dir = tmp.path();
    let dests = unsafe_destinations(dir);
    let before = listing(dir);
    for (args, flag) in FILE_COMMANDS {
        for (dest, why) in &dests {
            let start = Instant::now();
            let out = run_in(dir, &with_dest(args, dest));
            assert_usage(&out, &[flag, why]);
            assert!(start.elapsed() < Duration::from_secs(5), "{args:?} {dest}: checked after the work?");
            assert_eq!(listing(dir), before, "{args:?} {dest}");
            assert_no_temporaries(dir);
        }
    }
    assert_eq!(std::fs::read_to_string(dir.join("target.txt")).unwrap(), "precious");
    assert_eq!(std::fs::read_to_string(dir.join("ro.csv")).unwrap(), "read-only");
    assert!(std::fs::symlink_metadata(dir.join("link.csv")).unwrap().file_type().is_symlink());
    assert!(!dir.join("nowhere.txt").exists(), "a dangling link's target was created");
}

/// Directory outputs: `reproduce --out`, `identify --plots`, `chebyshev validate --plot`.
#[test]
fn unsafe_directory_destinations_are_refused() {
    let tmp = tempdir();
    let dir = tmp.path();
    std::fs::write(dir.join("file"), "x").unwrap();
    std::os::unix::fs::symlink(dir, dir.join("link")).unwrap();
    let repo = repo();
    let before = listing(dir);
    for (dest, why) in
        [("file", "not a directory"), ("link", "symbolic link"), ("none/sub", "does not exist")]
    {
        let out = run_in(dir, &["reproduce", "--repository", s(&repo), "--out", dest]);
        assert_usage(&out, &["--out", why]);
        let out =
            run_in(dir, &["chebyshev", "validate", "--fit", "missing.json", "--set", "1", "--plot", dest]);
        assert_usage(&out, &["--plot", why]);
    }
    // identify --plots needs an existing directory.
    let out = run_in(
        dir,
        &["identify", "--model", "bingham", "--data", "x.csv", "--out", "p.json", "--plots", "absent"],
    );
    assert_usage(&out, &["--plots", "absent", "existing directory"]);
    assert_eq!(listing(dir), before);
    assert_no_temporaries(dir);
}

/// `rig` writes a record and its sidecar together: a sidecar destination that is unsafe
/// refuses both, `--out` naming a .json file is refused, and a user's `OUT.tmp` survives.
#[test]
fn rig_checks_its_sidecar_and_never_uses_a_fixed_temporary_name() {
    let tmp = tempdir();
    let dir = tmp.path();
    std::fs::create_dir(dir.join("rec.json")).unwrap();
    let out = run_in(dir, &["rig", "--record", "validation-1", "--out", "rec.csv"]);
    assert_usage(&out, &["--out", "rec.json", "is a directory"]);
    assert!(!dir.join("rec.csv").exists());
    let out = run_in(dir, &["rig", "--record", "validation-1", "--out", "r.json"]);
    assert_usage(&out, &["--out", ".json"]);
    std::fs::write(dir.join("good.csv.tmp"), "mine").unwrap();
    std::fs::write(dir.join("good.json.tmp"), "mine too").unwrap();
    let out = run_in(dir, &["rig", "--record", "validation-1", "--out", "good.csv"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(std::fs::read_to_string(dir.join("good.csv.tmp")).unwrap(), "mine");
    assert_eq!(std::fs::read_to_string(dir.join("good.json.tmp")).unwrap(), "mine too");
    assert!(dir.join("good.csv").is_file() && dir.join("good.json").is_file());
    assert_no_temporaries(dir);
}

/// A regular file is replaced whole, keeping no temporary; a fresh file gets the usual
/// permissions (not the temporary's owner-only ones).
#[test]
fn a_regular_file_is_replaced_atomically() {
    let tmp = tempdir();
    let dir = tmp.path();
    std::fs::write(dir.join("out.csv"), "old").unwrap();
    let args = [
        "simulate",
        "--plant",
        "quarter-car",
        "--road",
        "bump",
        "--suspension",
        "passive",
        "--duration",
        "0.05",
    ];
    let out = run_in(dir, &[&args[..], &["--out", "out.csv"]].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(std::fs::read_to_string(dir.join("out.csv")).unwrap().starts_with("t,"));
    let out = run_in(dir, &[&args[..], &["--out", "new.csv"]].concat());
    assert!(out.status.success());
    let mode = std::fs::metadata(dir.join("new.csv")).unwrap().permissions().mode();
    assert_ne!(mode & 0o044, 0, "mode {mode:o}: readable by the group/others as umask allows");
    assert_no_temporaries(dir);
}

/// A failing `identify` leaves neither its parameter file nor its plots.
#[test]
fn a_failed_identify_writes_none_of_its_outputs() {
    let tmp = tempdir();
    let dir = tmp.path();
    std::fs::create_dir(dir.join("plots")).unwrap();
    write(dir, "bad.csv", "t,x,v,force\n0,0,0,0\n0.001,0,0,nan\n");
    let out = run_in(
        dir,
        &["identify", "--model", "bingham", "--data", "bad.csv", "--out", "p.json", "--plots", "plots"],
    );
    assert_usage(&out, &["bad.csv"]);
    assert!(!dir.join("p.json").exists());
    assert!(listing(&dir.join("plots")).is_empty());
    assert_no_temporaries(dir);
}

/// SIGINT, SIGTERM and SIGHUP during `reproduce` (which stages its directory at the start):
/// exit 130, 143, 129 and nothing left, neither the directory nor its staging copy.
#[test]
fn signals_remove_staged_outputs() {
    let repo = repo();
    for (signal, code) in [("INT", 130), ("TERM", 143), ("HUP", 129)] {
        let tmp = tempdir();
        let dir = tmp.path();
        let mut child = std::process::Command::new(BIN)
            .args(["reproduce", "--repository", s(&repo), "--out", "rep"])
            .current_dir(dir)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let start = Instant::now();
        let staged_yet = || listing(dir).iter().any(|n| n.starts_with(".rep."));
        while !staged_yet() && start.elapsed() < Duration::from_secs(20) {
            std::thread::sleep(Duration::from_millis(20));
        }
        let staged = listing(dir);
        assert_eq!(staged.len(), 1, "{staged:?}");
        assert!(staged[0].starts_with(".rep.") && staged[0].ends_with(".tmp"), "{staged:?}");
        let pid = child.id().to_string();
        let status = std::process::Command::new("kill").args([&format!("-{signal}"), &pid]).status().unwrap();
        assert!(status.success());
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(code), "SIG{signal}");
        assert!(listing(dir).is_empty(), "SIG{signal} left {:?}", listing(dir));
    }
}

#[test]
fn a_temporary_left_by_a_killed_run_is_named_and_removed_and_no_other() {
    let tmp = tempdir();
    let dir = tmp.path();
    // pid 4000000000 is above any Linux pid_max: its run is gone.
    let stale = write(dir, ".out.csv.mrdamp-4000000000.AbC123.tmp", "t,x\n0,");
    let running = write(dir, &format!(".out.csv.mrdamp-{}.XyZ789.tmp", std::process::id()), "in use");
    let foreign = write(dir, ".out.csv.AbC123.tmp", "another tool's");
    let args = ["simulate", "--plant", "quarter-car", "--road", "bump", "--suspension", "passive"];
    let out = run_in(dir, &[&args[..], &["--duration", "0.1", "--out", "out.csv"]].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("removed") && err.contains(".out.csv.mrdamp-4000000000.AbC123.tmp"), "{err}");
    assert!(!stale.exists());
    assert!(running.exists() && foreign.exists());
}
