//! `mrdamp sweep GRID.toml --out results.jsonl`: the README's example grid, the same bytes
//! for any thread count, resuming after lines are deleted or torn, refusing another grid's
//! file, exit 2 naming the grid key for bad input, SIGINT leaving only whole lines.

use std::path::Path;
use std::process::{Command, Stdio};

use crate::common::*;

/// A small grid: 2 suspensions × 2 speeds × 2 seeds of 0.3 s.
const SMALL: &str = r#"
[base]
plant = "quarter-car"
road = "random"
sim.duration = 0.3

[grid]
suspension = ["passive", "smc+inverse-rnn"]
road.speed = { start = 10, stop = 30, step = 10 }
seeds = [1, 2]
"#;

fn lines(path: &Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(path).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect()
}

#[test]
fn the_readme_example_runs_and_each_line_is_simulate_s_run() {
    let dir = tempdir();
    let grid = repo().join("examples/sweep.toml");
    let out = run_in(dir.path(), &["sweep", s(&grid), "--out", "results.jsonl"]);
    stdout_ok(&out);
    let results = lines(&dir.path().join("results.jsonl"));
    assert_eq!(results.len(), 27);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("27 runs") && stdout.contains("body_acceleration rms"), "{stdout}");
    assert_eq!(stdout.matches("smc+inverse-rnn").count(), 3, "{stdout}");
    // Run 23: smc+inverse-rnn (third suspension), 20 m/s (second speed), seed 3 (third).
    let run = &results[23];
    assert_eq!(run["index"], 23);
    assert_eq!(run["scenario"]["network"], "inverse-rnn (shipped)");
    let simulate = run_in(
        dir.path(),
        &[
            "simulate",
            "--plant",
            "quarter-car",
            "--road",
            "random",
            "--speed",
            "20",
            "--seed",
            "3",
            "--suspension",
            "smc+inverse-rnn",
            "--format",
            "json",
        ],
    );
    stdout_ok(&simulate);
    let simulate: serde_json::Value = serde_json::from_slice(&simulate.stdout).unwrap();
    assert_eq!(run["scenario"], simulate["scenario"]);
    assert_eq!(run["metrics"], simulate["metrics"]);
}

#[test]
fn the_file_is_the_same_bytes_for_one_and_two_threads() {
    let dir = tempdir();
    stdout_ok(&sweep(dir.path(), SMALL, "one.jsonl", &["--threads", "1"]));
    stdout_ok(&sweep(dir.path(), SMALL, "two.jsonl", &["--threads", "2"]));
    let one = std::fs::read(dir.path().join("one.jsonl")).unwrap();
    assert_eq!(one, std::fs::read(dir.path().join("two.jsonl")).unwrap());
    let results = lines(&dir.path().join("one.jsonl"));
    assert_eq!(results.len(), 8);
    for (i, r) in results.iter().enumerate() {
        assert_eq!(r["index"], i);
    }
    assert_eq!(results[5]["scenario"]["suspension"], "smc+inverse-rnn");
    assert_eq!(results[5]["scenario"]["road"]["speed"], 10.0);
    assert_eq!(results[5]["scenario"]["road"]["seed"], 2);
}

#[test]
fn a_resumed_sweep_redoes_only_what_is_missing_and_gives_the_same_bytes() {
    let dir = tempdir();
    stdout_ok(&sweep(dir.path(), SMALL, "full.jsonl", &[]));
    let full = std::fs::read_to_string(dir.path().join("full.jsonl")).unwrap();
    let all: Vec<&str> = full.split_inclusive('\n').collect();
    let cases: Vec<(&str, String, usize)> = vec![
        ("prefix", all[..3].concat(), 5),
        ("holes", [&all[..2], &all[3..5], &all[6..]].concat().concat(), 2),
        ("torn", full[..full.len() - 40].to_string(), 1),
        ("torn-and-holes", [all[0], all[2], &all[3][..50]].concat(), 6),
        ("complete", full.clone(), 0),
        ("empty", String::new(), 8),
    ];
    for (name, start, redone) in cases {
        let path = dir.path().join(format!("{name}.jsonl"));
        std::fs::write(&path, start).unwrap();
        let out = sweep(dir.path(), SMALL, &format!("{name}.jsonl"), &[]);
        stdout_ok(&out);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), full, "{name}");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(stdout.contains(&format!("({redone} run now, {} kept", 8 - redone)), "{name}: {stdout}");
    }
}

#[test]
fn a_results_file_of_another_grid_is_refused_and_left_alone() {
    let dir = tempdir();
    stdout_ok(&sweep(dir.path(), SMALL, "r.jsonl", &[]));
    let before = std::fs::read(dir.path().join("r.jsonl")).unwrap();
    for other in [SMALL.replace("seeds = [1, 2]", "seeds = [1, 3]"), SMALL.replace("0.3", "0.2")] {
        let out = sweep(dir.path(), &other, "r.jsonl", &[]);
        assert_usage(&out, &["--out", "r.jsonl", "another grid"]);
        assert_eq!(std::fs::read(dir.path().join("r.jsonl")).unwrap(), before);
    }
    // A file that is not a results file at all.
    std::fs::write(dir.path().join("notes.jsonl"), "my notes\n").unwrap();
    assert_usage(&sweep(dir.path(), SMALL, "notes.jsonl", &[]), &["--out", "notes.jsonl", "line 1"]);
    // A smaller grid: its run 1 is another scenario than the file's (seeds vary fastest).
    let fewer = SMALL.replace("seeds = [1, 2]", "seeds = [1]");
    assert_usage(&sweep(dir.path(), &fewer, "r.jsonl", &[]), &["--out", "r.jsonl", "another grid"]);
    assert_eq!(std::fs::read(dir.path().join("r.jsonl")).unwrap(), before);
}

#[test]
fn bad_keys_and_values_exit_2_naming_the_key_value_and_range_before_any_run() {
    let dir = tempdir();
    let base = "[base]\nplant = \"quarter-car\"\nroad = \"random\"\nsuspension = \"passive\"\n[grid]\n";
    let cases: [(&str, &[&str]); 8] = [
        ("suspension = [\"passive\", \"skyhok+cs\"]", &["suspension = \"skyhok+cs\"", "SYSTEM+DAMPER"]),
        ("sim.dt = [0.001, -0.001]", &["sim.dt = -0.001", "[1e-6, 0.1] (s)"]),
        ("sim.seed = [1, 2]", &["sim.seed", "not a field of `sim`", "substeps"]),
        ("road.speed = [20, 0]", &["road.speed = 0", "[0.01, 100] m/s"]),
        ("plant = [\"quarter-car\", \"bus\"]", &["plant = \"bus\"", "quarter-car"]),
        ("seeds = { start = 1, step = 1 }", &["seeds", "stop", "through"]),
        ("seeds = []", &["seeds", "at least one value"]),
        ("network = [\"no-such.json\"]\nsuspension = [\"smc+inverse-rnn\"]", &["network", "no-such.json"]),
    ];
    for (grid, needles) in cases {
        let out = sweep(dir.path(), &format!("{base}{grid}\n"), "r.jsonl", &[]);
        assert_usage(&out, needles);
        assert!(!dir.path().join("r.jsonl").exists(), "{grid}: nothing is written");
    }
    let huge = "[base]\nplant = \"quarter-car\"\nsuspension = \"passive\"\nroad = \"random\"\n[grid]\n\
                road.speed = { start = 1, through = 100, step = 0.1 }\nseeds = { start = 1, through = 1000, step = 1 }\n";
    assert_usage(&sweep(dir.path(), huge, "r.jsonl", &[]), &["grid", "at most 100000 runs"]);
    assert!(!dir.path().join("r.jsonl").exists());
    for threads in ["0", "257", "18446744073709551615"] {
        let out = sweep(dir.path(), SMALL, "r.jsonl", &["--threads", threads]);
        assert_usage(&out, &["--threads", threads, "[1, 256]"]);
    }
    let out = run_in(dir.path(), &["sweep", "missing.toml", "--out", "r.jsonl"]);
    assert_usage(&out, &["missing.toml", "cannot be read"]);
}

#[test]
fn progress_goes_to_stderr_only_on_a_terminal_or_when_asked() {
    let dir = tempdir();
    let quiet = sweep(dir.path(), SMALL, "a.jsonl", &[]);
    stdout_ok(&quiet);
    assert!(quiet.stderr.is_empty(), "{}", String::from_utf8_lossy(&quiet.stderr));
    let asked = sweep(dir.path(), SMALL, "b.jsonl", &["--progress"]);
    stdout_ok(&asked);
    let err = String::from_utf8_lossy(&asked.stderr);
    assert!(err.contains("sweep: 8/8 runs") && err.contains("runs/s") && err.contains("ETA"), "{err}");
}

#[test]
fn sigint_leaves_whole_lines_that_a_rerun_completes_to_the_same_bytes() {
    let dir = tempdir();
    let grid = SMALL.replace("0.3", "1.0").replace("seeds = [1, 2]", "seeds = [1, 2, 3, 4, 5, 6]");
    stdout_ok(&sweep(dir.path(), &grid, "reference.jsonl", &[]));
    let path = dir.path().join("r.jsonl");
    let mut child = spawn_sweep(dir.path(), Stdio::null());
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while std::fs::read(&path).map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count()) < 2 {
        assert!(std::time::Instant::now() < deadline, "no progress");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    let killed = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    let partial = std::fs::read_to_string(&path).unwrap();
    let reference = std::fs::read_to_string(dir.path().join("reference.jsonl")).unwrap();
    if status.code() == Some(130) {
        // Interrupted: whole lines only, each the reference's.
        assert!(partial.ends_with('\n'));
        assert!(reference.starts_with(&partial));
        assert!(partial.len() < reference.len());
    } else {
        assert_eq!(status.code(), Some(0), "finished before the signal");
    }
    stdout_ok(&run_in(dir.path(), &["sweep", "grid.toml", "--out", "r.jsonl"]));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), reference);
}

/// SIGTERM before the first run has finished leaves no results file (the file is opened at
/// its first line): nothing half-made where there was nothing. The one run takes ≈ 5 s on
/// an idle machine and the signal comes after 1 s; a file opened at the start would be
/// there by then.
#[test]
fn a_signal_before_the_first_result_leaves_no_file() {
    let dir = tempdir();
    let grid = "[base]\nplant = \"quarter-car\"\nroad = \"random\"\nsim.duration = 5000\n\n\
                [grid]\nsuspension = [\"passive\"]\nseeds = [1]\n";
    std::fs::write(dir.path().join("grid.toml"), grid).unwrap();
    let mut child = spawn_sweep(dir.path(), Stdio::null());
    std::thread::sleep(std::time::Duration::from_secs(1));
    let killed = Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    assert_eq!(child.wait().unwrap().code(), Some(143), "the 5000 s run finished within 1 s?");
    assert!(listing(dir.path()) == ["grid.toml"], "left {:?}", listing(dir.path()));
}
