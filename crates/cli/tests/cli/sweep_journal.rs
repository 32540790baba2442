//! `mrdamp sweep --out FILE`, the results journal: only a journal of this grid is resumed
//! (anything else is refused byte for byte untouched), one sweep writes it at a time, and a
//! kept run's input files (a `csv:` road, a network file) are those it read.

use std::io::BufRead;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::common::*;

/// Two runs of 0.1 s, passive and skyhook, on the random road.
const TWO: &str = "[base]\nplant = \"quarter-car\"\nroad = \"random\"\nsim.duration = 0.1\n\n\
                   [grid]\nsuspension = [\"passive\", \"skyhook+cs\"]\n";

#[test]
fn a_sweep_refuses_a_file_that_is_not_a_journal_of_its_grid_and_leaves_it_byte_identical() {
    let dir = tempdir();
    stdout_ok(&sweep(dir.path(), TWO, "full.jsonl", &[]));
    let full = std::fs::read(dir.path().join("full.jsonl")).unwrap();
    let first_line = &full[..=full.iter().position(|&b| b == b'\n').unwrap()];
    let cases: [(&str, &[u8]); 7] = [
        ("no newline", b"abc"),
        ("random bytes", &[0xff, 0xfe, 0x00, 0x41, 0x7f, 0x80, 0x0d, 0x1b]),
        ("another tool's JSON", br#"{"name":"x","value":1}"#),
        ("blanks", b"   "),
        ("a torn line alone", br#"{"index":0,"scenario":{"plant":"quarter-car""#),
        ("a tail that is no journal line", &[first_line, b"abc"].concat()),
        ("a tail of another kind of object", &[first_line, br#"{"name":"x""#.as_slice()].concat()),
    ];
    for (name, bytes) in cases {
        let path = dir.path().join("r.jsonl");
        std::fs::write(&path, bytes).unwrap();
        let out = sweep(dir.path(), TWO, "r.jsonl", &[]);
        assert_usage_line(&out, &["--out", "r.jsonl", "not a results file"]);
        assert_eq!(std::fs::read(&path).unwrap(), bytes, "{name}: the file was changed");
    }
    // A journal line cut short after a whole one is a torn write: redone, however short.
    for tail in [&b"{"[..], b"{\"ind", b"{\"index\":1,\"scen"] {
        let path = dir.path().join("torn.jsonl");
        std::fs::write(&path, [first_line, tail].concat()).unwrap();
        let out = sweep(dir.path(), TWO, "torn.jsonl", &[]);
        assert!(stdout_ok(&out).contains("(1 run now, 1 kept"));
        assert_eq!(std::fs::read(&path).unwrap(), full);
    }
}

/// Two runs of 0.1 and 0.2 s, then one of 5000 s (≈ 5 s on an idle machine), which the
/// test stops: a sweep busy with its last run.
const BUSY: &str = "[base]\nplant = \"quarter-car\"\nroad = \"random\"\nsuspension = \"passive\"\n\n\
                    [grid]\nsim.duration = [0.1, 0.2, 5000]\n";

/// Waits for `child`'s next line on standard error.
fn next_note(child: &mut std::io::Lines<std::io::BufReader<std::process::ChildStderr>>) -> String {
    child.next().expect("a progress line").unwrap()
}

/// Waits until `path` has `n` complete lines.
fn wait_for_lines(path: &Path, n: usize) {
    let deadline = Instant::now() + Duration::from_secs(60);
    while std::fs::read(path).map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count()) < n {
        assert!(Instant::now() < deadline, "no progress");
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// A second sweep on the results file of `first` (running) exits 2 naming it, and leaves
/// the file as it was; `first` is then stopped.
fn assert_refused_while(dir: &Path, first: &mut std::process::Child) {
    let path = dir.join("r.jsonl");
    let before = std::fs::read(&path).unwrap();
    let second = sweep(dir, BUSY, "r.jsonl", &[]);
    let holder = format!("another mrdamp sweep (pid {}) is writing it", first.id());
    assert_usage_line(&second, &["--out", "r.jsonl", &holder]);
    assert_eq!(std::fs::read(&path).unwrap(), before, "the second sweep changed the file");
    let killed = Command::new("kill").args(["-TERM", &first.id().to_string()]).status().unwrap();
    assert!(killed.success());
    assert_eq!(first.wait().unwrap().code(), Some(143), "the 5000 s run finished?");
    assert_eq!(std::fs::read(&path).unwrap(), before, "no line was added");
    assert_eq!(listing(dir), ["grid.toml", "r.jsonl"]);
}

#[test]
fn a_second_sweep_on_a_results_file_being_written_exits_2_naming_the_first() {
    let dir = tempdir();
    // The first two runs' lines, as a sweep of them alone writes them.
    let two = BUSY.replace(", 5000]", "]");
    stdout_ok(&sweep(dir.path(), &two, "r.jsonl", &[]));
    std::fs::write(dir.path().join("grid.toml"), BUSY).unwrap();
    let path = dir.path().join("r.jsonl");
    let whole = std::fs::read_to_string(&path).unwrap();

    // Run 0 deleted: the first sweep reruns it, rewrites the file, then runs the last run.
    std::fs::write(&path, whole.split_inclusive('\n').nth(1).unwrap()).unwrap();
    let mut first = spawn_sweep(dir.path(), Stdio::null());
    wait_for_lines(&path, 2);
    assert_refused_while(dir.path(), &mut first);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), whole);

    // Both kept: the first sweep appends to the file it found.
    let mut first = spawn_sweep(dir.path(), Stdio::piped());
    let mut notes = std::io::BufReader::new(first.stderr.take().unwrap()).lines();
    assert!(next_note(&mut notes).contains("2 of 3 runs already in the results file"));
    assert_refused_while(dir.path(), &mut first);
}

/// A road profile of 1 s (`t,x`), a 3 Hz sine of `amplitude` m.
fn profile(amplitude: f64) -> String {
    let rows: String = (0..=1000)
        .map(|i| {
            let t = f64::from(i) * 1e-3;
            format!("{t},{}\n", amplitude * (2.0 * std::f64::consts::PI * 3.0 * t).sin())
        })
        .collect();
    format!("t,x\n{rows}")
}

/// 64-bit FNV-1a of `bytes`, written out here to pin the journal's format.
fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3))
}

#[test]
fn a_sweep_reruns_the_kept_runs_whose_input_file_changed_and_keeps_the_others() {
    let dir = tempdir();
    // Runs 0 and 2 read profile.csv, runs 1 and 3 read no file.
    let grid = "[base]\nplant = \"quarter-car\"\nsim.duration = 0.3\n\n[grid]\n\
                suspension = [\"passive\", \"skyhook+cs\"]\nroad = [\"csv:profile.csv\", \"bump\"]\n";
    write(dir.path(), "profile.csv", &profile(0.01));
    stdout_ok(&sweep(dir.path(), grid, "r.jsonl", &[]));
    let path = dir.path().join("r.jsonl");
    let before = std::fs::read_to_string(&path).unwrap();
    assert!(stdout_ok(&sweep(dir.path(), grid, "r.jsonl", &[])).contains("(0 run now, 4 kept"));

    write(dir.path(), "profile.csv", &profile(0.02));
    let out = sweep(dir.path(), grid, "r.jsonl", &[]);
    assert!(stdout_ok(&out).contains("(2 run now, 2 kept"), "{}", String::from_utf8_lossy(&out.stdout));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("road") && err.contains("profile.csv") && err.contains("changed"), "{err}");
    let after = std::fs::read_to_string(&path).unwrap();
    stdout_ok(&sweep(dir.path(), grid, "fresh.jsonl", &[]));
    assert_eq!(after, std::fs::read_to_string(dir.path().join("fresh.jsonl")).unwrap());

    let old: Vec<&str> = before.lines().collect();
    let new: Vec<&str> = after.lines().collect();
    let hash = format!("fnv1a64:{:016x}", fnv1a_64(profile(0.02).as_bytes()));
    for i in [0, 2] {
        let line: serde_json::Value = serde_json::from_str(new[i]).unwrap();
        assert_eq!(line["inputs"], serde_json::json!({ "road": hash }), "run {i}");
        assert!(new[i].contains(r#"},"inputs":{"road":"fnv1a64:"#), "after the scenario: {}", new[i]);
        assert_ne!(old[i], new[i]);
    }
    for i in [1, 3] {
        assert_eq!(old[i], new[i], "run {i} reads no file");
        assert!(!new[i].contains("inputs"));
    }
}
