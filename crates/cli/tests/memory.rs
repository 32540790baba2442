//! The peak memory of a long `mrdamp simulate`, `damper` or `sweep` does not grow with the
//! duration (they stream). Its own test binary, so that no other test's memory is in this process when it forks the
//! child: the kernel counts the parent's resident set at the fork in the child's peak, so the
//! figure is an upper bound of the child's own.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

// The CLI suites' helpers (crates/cli/tests/cli); this suite is a binary of its own, see above.
#[path = "cli/common.rs"]
mod common;

use std::path::Path;
use std::process::{Command, Stdio};

use common::{BIN, tempdir};

/// Peak resident memory (bytes) of `mrdamp args`, from the kernel's accounting of the
/// child (`wait4`'s `ru_maxrss`, in KiB on Linux), the first MiB of its standard output and
/// that output's length (B). Only a MiB is kept: what this process holds when it forks the
/// next child counts in that child's peak (tests run in parallel). `std` reaps a child
/// without its resource usage, hence the one `libc` call.
#[allow(unsafe_code, clippy::zombie_processes)] // reaped by `wait4` below
fn peak_rss(dir: &Path, args: &[&str]) -> (u64, Vec<u8>, usize) {
    use std::io::Read;
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let (mut stdout, mut len, mut chunk) = (Vec::new(), 0usize, vec![0u8; 1 << 16]);
    let mut pipe = child.stdout.take().unwrap();
    loop {
        let n = pipe.read(&mut chunk).unwrap();
        if n == 0 {
            break;
        }
        len += n;
        let room = (1usize << 20).saturating_sub(stdout.len()).min(n);
        stdout.extend_from_slice(&chunk[..room]);
    }
    let pid = libc::pid_t::try_from(child.id()).unwrap();
    let mut status = 0;
    // SAFETY: `wait4` on our own child, with valid pointers to a status word and a zeroed
    // `rusage` (plain integers), reaps it; `child` is not waited on again.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let reaped = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(reaped, pid);
    assert!(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0, "{args:?} failed: {status}");
    (u64::try_from(usage.ru_maxrss).unwrap() * 1024, stdout, len)
}

/// Peak RSS (bytes) of `mrdamp simulate --plant PLANT` on the bump with the passive
/// suspension for `duration` s, and with `--out long.csv --record-every 1000` when `out`.
fn rss(dir: &Path, plant: &str, duration: &str, out: bool) -> u64 {
    let mut a = vec!["simulate", "--plant", plant, "--road", "bump", "--suspension", "passive"];
    a.extend_from_slice(&["--duration", duration, "--format", "json"]);
    if out {
        a.extend_from_slice(&["--out", "long.csv", "--record-every", "1000"]);
    }
    let (bytes, stdout, _) = peak_rss(dir, &a);
    assert!(String::from_utf8(stdout).unwrap().contains("\"metrics\""));
    bytes
}

const MB: u64 = 1 << 20;

/// The peak of `plant` at 2000 s is under 100 MB and within 4 MB of its peak at 200 s, with
/// and without `--out`, whose rows are every 1000th.
fn bounded(plant: &str) {
    let dir = tempdir();
    let (short, long) = (rss(dir.path(), plant, "200", false), rss(dir.path(), plant, "2000", false));
    assert!(long < 100 * MB, "{plant}, 2000 s: peak RSS {} MB", long / MB);
    assert!(
        long < short + 4 * MB,
        "{plant}: peak RSS grew from {} MB (200 s) to {} MB (2000 s)",
        short / MB,
        long / MB
    );
    let streamed = rss(dir.path(), plant, "2000", true);
    assert!(streamed < short + 4 * MB, "{plant} with --out: {} MB against {} MB", streamed / MB, short / MB);
    let rows = std::fs::read_to_string(dir.path().join("long.csv")).unwrap().lines().count();
    assert_eq!(rows, 1 + 2001, "header and t = 0, 1, …, 2000 s");
}

#[test]
fn a_long_run_streams_in_bounded_memory() {
    // 200 s and 2000 s of the quarter car (2·10⁵ and 2·10⁶ samples): holding the record would
    // take ≈ 13 columns × 8 B × 2·10⁶ ≈ 200 MB more at 2000 s. Streamed, the peak is the
    // same within a few MB and far below 100 MB; the 10 000 s figure of the issue (< 100 MB)
    // is measured in the report (CI time).
    bounded("quarter-car");
}

#[test]
fn a_long_seat_run_streams_in_bounded_memory() {
    // The seat and the quarter car beneath it run in step: holding the body motion the seat
    // rides on would take 3 columns × 8 B × 2·10⁶ ≈ 46 MB more at 2000 s (and the whole
    // quarter-car record ≈ 200 MB), far beyond the 4 MB allowed.
    bounded("seat");
}

#[test]
fn a_long_damper_test_streams_in_bounded_memory() {
    // 200 s and 2000 s of the damper on the test machine, as JSON (metrics only) and as CSV
    // on stdout: holding the record would take 4 columns × 8 B × 2·10⁶ ≈ 61 MB more at 2000 s.
    let dir = tempdir();
    let rss = |duration: &str, format: &str| {
        let a = ["damper", "--model", "bingham", "--amplitude", "0.01", "--frequency", "1", "--voltage", "1"];
        let (bytes, _, len) =
            peak_rss(dir.path(), &[&a[..], &["--duration", duration, "--format", format]].concat());
        (bytes, len)
    };
    let ((short, _), (long, _)) = (rss("200", "json"), rss("2000", "json"));
    assert!(long < short + 4 * MB, "damper json: {} MB (200 s) → {} MB (2000 s)", short / MB, long / MB);
    let (csv, bytes) = rss("2000", "csv");
    assert!(bytes > 50 * MB as usize, "the CSV is the whole record ({bytes} B)");
    assert!(csv < short + 4 * MB, "damper csv: {} MB against {} MB", csv / MB, short / MB);
}

#[test]
fn a_sweep_of_long_runs_streams_in_bounded_memory() {
    // A sweep writes only each run's metrics: two 2000 s runs on one thread peak as one 200 s run does.
    let dir = tempdir();
    let rss = |duration: &str| {
        let grid = format!(
            "[base]\nplant = \"quarter-car\"\nroad = \"bump\"\nsim.duration = {duration}\n\
             [grid]\nsuspension = [\"passive\", \"skyhook+cs\"]\n"
        );
        std::fs::write(dir.path().join("grid.toml"), grid).unwrap();
        let _ = std::fs::remove_file(dir.path().join("runs.jsonl"));
        peak_rss(dir.path(), &["sweep", "grid.toml", "--out", "runs.jsonl", "--threads", "1"]).0
    };
    let (short, long) = (rss("200"), rss("2000"));
    assert!(long < short + 4 * MB, "sweep: {} MB (200 s) → {} MB (2000 s)", short / MB, long / MB);
    let lines = std::fs::read_to_string(dir.path().join("runs.jsonl")).unwrap();
    assert_eq!(lines.lines().filter(|l| l.contains("\"metrics\"")).count(), 2, "{lines}");
}
