//! Helpers of the CLI contract tests: run the built binary, assert exit codes and messages,
//! and check that nothing was left behind.
#![allow(dead_code)] // each suite uses some of them

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// The built binary.
pub const BIN: &str = env!("CARGO_BIN_EXE_mrdamp");

/// Runs `mrdamp args` in `dir` (no standard input).
pub fn run_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(BIN).args(args).current_dir(dir).stdin(Stdio::null()).output().unwrap()
}

/// The subcommands `mrdamp --help` lists (without `help`).
pub fn subcommands() -> Vec<String> {
    let out = Command::new(BIN).arg("--help").output().unwrap();
    let help = String::from_utf8(out.stdout).unwrap();
    let list = help.split("Commands:\n").nth(1).expect("a Commands: list in mrdamp --help");
    list.lines()
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next().map(String::from))
        .filter(|c| c != "help")
        .collect()
}

/// Runs `mrdamp args` in the current directory (no standard input).
pub fn mrdamp(args: &[&str]) -> Output {
    Command::new(BIN).args(args).stdin(Stdio::null()).output().unwrap()
}

/// `mrdamp simulate` of the quarter car over the thesis bump for 1.5 s, with `extra` flags.
pub fn simulate_bump(extra: &[&str]) -> Output {
    let mut args = vec!["simulate", "--plant", "quarter-car", "--road", "bump", "--duration", "1.5"];
    args.extend_from_slice(extra);
    mrdamp(&args)
}

/// Asserts exit code 0 and returns stdout as text.
pub fn stdout_ok(out: &Output) -> String {
    assert_eq!(out.status.code(), Some(0), "stderr: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// Asserts exit code 0 and parses stdout as JSON.
pub fn json(out: &Output) -> serde_json::Value {
    serde_json::from_str(&stdout_ok(out)).unwrap()
}

/// A fresh temporary directory, removed when dropped.
pub fn tempdir() -> tempfile::TempDir {
    tempfile::Builder::new().prefix("mrdamp-contract.").tempdir().unwrap()
}

/// The path as `&str`.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Asserts exit code `code`, no panic, and a stderr line starting with `error:` holding
/// every one of `needles` (flag, field, file) in a human-sized message.
pub fn assert_error(out: &Output, code: i32, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(code), "stderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
    let line =
        err.lines().find(|l| l.starts_with("error: ")).unwrap_or_else(|| panic!("no error line: {err}"));
    for n in needles {
        assert!(line.contains(n), "`{n}` missing from: {line}");
    }
    // Human-sized: no number of more than 20 digits.
    let longest = line.split(|c: char| !c.is_ascii_digit()).map(str::len).max().unwrap_or(0);
    assert!(longest <= 20, "a {longest}-digit number in: {line}");
}

/// Asserts a usage error (exit 2) naming every one of `needles`.
pub fn assert_usage(out: &Output, needles: &[&str]) {
    assert_error(out, 2, needles);
}

/// Asserts a usage error and nothing else: exit 2, stderr exactly one `error:` line naming
/// every one of `needles`, stdout empty.
pub fn assert_usage_line(out: &Output, needles: &[&str]) {
    assert_usage(out, needles);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "one line expected: {err}");
    assert!(out.stdout.is_empty(), "stdout: {}", String::from_utf8_lossy(&out.stdout));
}

/// The names in `dir`, sorted (to compare before and after a refused command).
pub fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    names
}

/// No temporary file or directory (`.NAME.….tmp`, `.mrdamp-probe.…`) anywhere under `dir`.
pub fn assert_no_temporaries(dir: &Path) {
    for entry in walk(dir) {
        let name = entry.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        assert!(
            !(name.starts_with('.') && (name.ends_with(".tmp") || name.contains("mrdamp-probe"))),
            "temporary left behind: {}",
            entry.display()
        );
    }
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let p = e.path();
            if e.file_type().is_ok_and(|t| t.is_dir()) {
                out.extend(walk(&p));
            }
            out.push(p);
        }
    }
    out
}

/// The repository root (the tests read its fixtures).
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

/// A short SI record (`mrdamp rig --record validation-3`, 2 s at 1 kHz) written into `dir`.
pub fn rig_record(dir: &Path, name: &str) -> PathBuf {
    let p = dir.join(name);
    let out = run_in(dir, &["rig", "--record", "validation-3", "--seed", "1", "--out", s(&p)]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    p
}

/// Writes `text` to `dir/name`.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// `mrdamp sweep grid.toml --out OUT extra…` in `dir`, with `grid` written to `grid.toml`.
pub fn sweep(dir: &Path, grid: &str, out: &str, extra: &[&str]) -> Output {
    std::fs::write(dir.join("grid.toml"), grid).unwrap();
    let mut args = vec!["sweep", "grid.toml", "--out", out];
    args.extend_from_slice(extra);
    run_in(dir, &args)
}

/// `mrdamp sweep grid.toml --out r.jsonl --threads 1 --progress` started in `dir`, its
/// standard error to `stderr` (the progress notes), to be signalled.
pub fn spawn_sweep(dir: &Path, stderr: Stdio) -> std::process::Child {
    Command::new(BIN)
        .args(["sweep", "grid.toml", "--out", "r.jsonl", "--threads", "1", "--progress"])
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn()
        .unwrap()
}

/// The address space (KiB) a command gets in [`run_limited`]: 1 GiB, ten times what a record
/// command on a 2 s record needs, far below what a number in a hostile file would have it ask.
pub const MEMORY_LIMIT_KIB: u64 = 1 << 20;

/// Runs `mrdamp args` in `dir` (no standard input) with its address space limited to
/// [`MEMORY_LIMIT_KIB`] (`ulimit -v`): an allocation beyond it fails, and a command that
/// attempts one dies of SIGABRT instead of exiting with an error.
pub fn run_limited(dir: &Path, args: &[&str]) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {MEMORY_LIMIT_KIB} && exec \"$0\" \"$@\""))
        .arg(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

/// Runs `mrdamp args` in `dir` with `input` written to its standard input through a pipe
/// (`cat file | mrdamp … --data /dev/stdin`).
pub fn run_piped(dir: &Path, args: &[&str], input: &[u8]) -> Output {
    use std::io::Write;
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_vec();
    // A command that stops reading closes the pipe: the writer's error is not the test's.
    let writer = std::thread::spawn(move || drop(stdin.write_all(&input)));
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

/// Runs `mrdamp args` in `dir` with `input` written into the named pipe `dir/name` (made by
/// `mkfifo`, as a shell's `<(cat file)` is a pipe), which `args` name.
pub fn run_fifo(dir: &Path, name: &str, args: &[&str], input: &[u8]) -> Output {
    use std::io::Write;
    let fifo = dir.join(name);
    let _ = std::fs::remove_file(&fifo);
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success(), "mkfifo");
    let (path, input) = (fifo.clone(), input.to_vec());
    // Opening a pipe to write waits for a reader.
    let writer = std::thread::spawn(move || {
        if let Ok(mut w) = std::fs::OpenOptions::new().write(true).open(&path) {
            let _ = w.write_all(&input);
        }
    });
    let out = run_in(dir, args);
    // A command that never opened the pipe, or stopped reading it, leaves the writer
    // waiting: a reader of our own (opened without waiting) lets it go, and drains the pipe.
    if !writer.is_finished() {
        use std::io::Read;
        use std::os::unix::fs::OpenOptionsExt;
        let mut reader =
            std::fs::OpenOptions::new().read(true).custom_flags(libc::O_NONBLOCK).open(&fifo).unwrap();
        let mut sink = [0u8; 1 << 16];
        while !writer.is_finished() {
            let _ = reader.read(&mut sink);
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
    }
    writer.join().unwrap();
    std::fs::remove_file(&fifo).unwrap();
    out
}
