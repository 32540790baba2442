//! The peak memory of a long `mrdamp simulate` does not grow with its duration (it streams).
//! Its own test binary, so that no other test's memory is in this process when it forks the
//! child: the kernel counts the parent's resident set at the fork in the child's peak, so the
//! figure is an upper bound of the child's own.
#![allow(clippy::unwrap_used, clippy::panic)]

// The CLI suites' helpers (crates/cli/tests/cli); this suite is a binary of its own, see above.
#[path = "cli/common.rs"]
mod common;

use std::path::Path;
use std::process::{Command, Stdio};

use common::{BIN, tempdir};

/// Peak resident memory (bytes) of `mrdamp args`, from the kernel's accounting of the
/// child (`wait4`'s `ru_maxrss`, in KiB on Linux), and its standard output. `std` reaps a
/// child without its resource usage, hence the one `libc` call.
#[allow(unsafe_code, clippy::zombie_processes)] // reaped by `wait4` below
fn peak_rss(dir: &Path, args: &[&str]) -> (u64, Vec<u8>) {
    use std::io::Read;
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = Vec::new();
    child.stdout.take().unwrap().read_to_end(&mut stdout).unwrap();
    let pid = libc::pid_t::try_from(child.id()).unwrap();
    let mut status = 0;
    // SAFETY: `wait4` on our own child, with valid pointers to a status word and a zeroed
    // `rusage` (plain integers), reaps it; `child` is not waited on again.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let reaped = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(reaped, pid);
    assert!(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0, "{args:?} failed: {status}");
    (u64::try_from(usage.ru_maxrss).unwrap() * 1024, stdout)
}

/// Peak RSS (bytes) of `mrdamp simulate --plant PLANT` on the bump with the passive
/// suspension for `duration` s, and with `--out long.csv --record-every 1000` when `out`.
fn rss(dir: &Path, plant: &str, duration: &str, out: bool) -> u64 {
    let mut a = vec!["simulate", "--plant", plant, "--road", "bump", "--suspension", "passive"];
    a.extend_from_slice(&["--duration", duration, "--format", "json"]);
    if out {
        a.extend_from_slice(&["--out", "long.csv", "--record-every", "1000"]);
    }
    let (bytes, stdout) = peak_rss(dir, &a);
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
