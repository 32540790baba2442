//! Contract: the record readers of every command are bounded and strict, alike.
//!
//! - No number in a file sizes a reader's memory: run under a 1 GiB address space, a time
//!   stamp far beyond the record (train, validate resample it onto 1 ms), rows seconds apart
//!   (resampled 1000 to a row), a time step of 1e-320 s and a rate of 1e300 Hz (plot's
//!   spectrum, comfort, identify, evaluate, chebyshev) are each refused with exit 2 naming
//!   the file, the line and the bound, never a signal.
//! - Every record is read strictly: a column name repeated, a record too short to score, a
//!   constant displacement or force are refused naming the file and what is wrong.
//! - Every record command reads what the others read: a pipe (`/dev/stdin`, a named pipe as
//!   a shell's `<(cat file)`).
//! - The bounds are stated in each command's `--help`.

use std::path::Path;

use mrdamp_records::{MAX_RESAMPLED_PER_ROW, MAX_RESAMPLED_SAMPLES, MIN_RECORD_SAMPLES, PhysicalRange};

use crate::common::*;

/// The shipped direct network (trained at 1 ms), for `validate --data`.
fn network() -> String {
    s(&repo().join("fixtures/networks/direct-fnn.json")).to_string()
}

/// The shipped published Dyke parameters, for `evaluate --params`.
fn params() -> String {
    s(&repo().join("fixtures/parameters/spencer-1997.json")).to_string()
}

/// The commands reading the damper record `file` (SI): identify and evaluate at its own
/// time base, train and validate resampled onto 1 ms. Short settings: a refusal comes first.
fn record_commands(file: &str) -> Vec<Vec<String>> {
    let (net, params) = (network(), params());
    let identify = ["identify", "--model", "bingham", "--data", file, "--out", "i.json"];
    [
        &[&identify[..], &["--generations", "1", "--population", "4"]].concat()[..],
        &["evaluate", "--params", &params, "--data", file],
        &["train", "--model", "direct-fnn", "--data", file, "--out", "n.json", "--iterations", "1"],
        &["validate", "--network", &net, "--data", file],
    ]
    .iter()
    .map(|a| a.iter().map(|s| (*s).to_string()).collect())
    .collect()
}

/// The commands reading the signal file `file`'s column `column`: plot's spectrum, comfort.
fn column_commands(file: &str, column: &str) -> Vec<Vec<String>> {
    [
        &["plot", "--data", file, "--kind", "psd", "--columns", column, "--out", "p.svg"][..],
        &["comfort", "--data", file, "--column", column],
    ]
    .iter()
    .map(|a| a.iter().map(|s| (*s).to_string()).collect())
    .collect()
}

/// `chebyshev fit --set dyke` of the Dyke-format file `file`.
fn chebyshev(file: &str) -> Vec<String> {
    ["chebyshev", "fit", "--set", "dyke", "--data", file, "--out", "c.json"].map(String::from).to_vec()
}

fn strs(args: &[String]) -> Vec<&str> {
    args.iter().map(String::as_str).collect()
}

/// The text of `dir/name`.
fn read(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap()
}

/// `text` with every data row's cells passed through `edit(k, cells)` (`k` from 0).
fn edit_rows(text: &str, edit: impl Fn(usize, &mut Vec<String>)) -> String {
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    std::iter::once(header.to_string())
        .chain(lines.enumerate().map(|(k, l)| {
            let mut cells: Vec<String> = l.split(',').map(String::from).collect();
            edit(k, &mut cells);
            cells.join(",")
        }))
        .map(|l| l + "\n")
        .collect()
}

/// The first `n` rows of the shipped Dyke record (≈ 1 s at 3 kHz for 3000).
fn dyke(n: usize) -> String {
    let text =
        std::fs::read_to_string(repo().join("fixtures/data/dyke-1996/ranran_50_converted.csv")).unwrap();
    text.lines().take(n + 1).map(|l| format!("{l}\n")).collect()
}

/// A signal file `t,a`: `n` rows at `dt`.
fn signal(n: usize, dt: f64) -> String {
    let rows = (0..n).map(|k| format!("{:?},{}\n", k as f64 * dt, (k % 7) as f64 * 0.1));
    std::iter::once("t,a\n".to_string()).chain(rows).collect()
}

/// Asserts that `out` (of `args`) is a refusal: exit 2, not a signal, naming every needle.
fn refused(out: &std::process::Output, args: &[&str], needles: &[&str]) {
    use std::os::unix::process::ExitStatusExt;
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.signal(), None, "{args:?} died of a signal: {err}");
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    let line = err.lines().find(|l| l.starts_with("error: ")).unwrap_or_else(|| panic!("{args:?}: {err}"));
    for n in needles {
        assert!(line.contains(n), "{args:?}: `{n}` missing from: {line}");
    }
}

/// A time stamp far beyond the record, or rows seconds apart, would size the grid `train`
/// and `validate` resample onto: refused before it is allocated, under a memory limit that a
/// valid record is well within.
#[test]
fn no_time_stamp_sizes_the_resampled_record() {
    let tmp = tempdir();
    let dir = tmp.path();
    rig_record(dir, "rec.csv");
    let rec = read(dir, "rec.csv");
    // 2000 rows (lines 2–2001), then t = 10⁷ s at line 2002.
    write(dir, "far.csv", &format!("{rec}10000000,0,1,1,20\n"));
    // The same rows 1 s apart: 1000 samples of 1 ms per row.
    let sparse = edit_rows(&rec, |k, c| c[0] = k.to_string());
    write(dir, "sparse.csv", &sparse);
    let per_row = format!("at most {MAX_RESAMPLED_PER_ROW} per data row");
    let all = format!("{MAX_RESAMPLED_SAMPLES} in all");
    for (file, line, why) in [
        ("far.csv", "line 2002", "beyond the 200100 allowed"),
        ("sparse.csv", "line 2001", "beyond the 200000 allowed"),
    ] {
        for args in record_commands(file).iter().filter(|a| a[0] == "train" || a[0] == "validate") {
            let args = strs(args);
            let out = run_limited(dir, &args);
            refused(&out, &args, &[file, line, "column 1 (`t`)", why, &per_row, &all]);
        }
    }
    // The limit leaves room for the real thing.
    let out =
        run_limited(dir, &["validate", "--network", &network(), "--data", "rec.csv", "--format", "json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// A time step of 1e-320 s (a spectrum's frequencies would overflow) or a rate of 1e300 Hz
/// is outside the physical range of a sample interval: refused at the line that sets it by
/// every reader of a uniform time base, under the memory limit.
#[test]
fn a_sample_interval_outside_its_physical_range_is_refused_by_every_reader() {
    let tmp = tempdir();
    let dir = tmp.path();
    let range = PhysicalRange::SAMPLE_INTERVAL;
    let range = format!("[{}, {}] s", range.lo, range.hi);
    write(dir, "tiny.csv", &signal(4000, 1e-320));
    rig_record(dir, "rec.csv");
    let tiny_rec = edit_rows(&read(dir, "rec.csv"), |k, c| c[0] = format!("{:?}", k as f64 * 1e-320));
    write(dir, "tiny-rec.csv", &tiny_rec);
    let mut cases: Vec<(Vec<String>, &str, &str)> = Vec::new();
    for args in column_commands("tiny.csv", "a") {
        cases.push((args, "tiny.csv", "line 3"));
    }
    for args in
        record_commands("tiny-rec.csv").into_iter().filter(|a| a[0] == "identify" || a[0] == "evaluate")
    {
        cases.push((args, "tiny-rec.csv", "line 3"));
    }
    // The Dyke record gives its rate (`fs`, column 5) on its first row, line 2.
    let fast = edit_rows(&dyke(3000), |k, c| {
        if k == 0 {
            c[4] = "1e300".into();
        }
    });
    write(dir, "fast.csv", &fast);
    let identify =
        ["identify", "--model", "bingham", "--data", "fast.csv", "--units", "dyke", "--out", "i.json"];
    cases.push((identify.map(String::from).to_vec(), "fast.csv", "line 2"));
    cases.push((chebyshev("fast.csv"), "fast.csv", "line 2"));
    for (args, file, line) in &cases {
        let args = strs(args);
        let out = run_limited(dir, &args);
        let needles: &[&str] = if *file == "fast.csv" {
            &[file, line, "column 5 (`fs`)", "1e300 Hz", "1e-300 s", &range]
        } else {
            &[file, line, "column 1 (`t`)", "1e-320 s", &range]
        };
        refused(&out, &args, needles);
    }
    let out = run_limited(
        dir,
        &["plot", "--data", "rec.csv", "--kind", "psd", "--columns", "force", "--out", "p.svg"],
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// A column name repeated (or a channel under two of its names) is refused by every reader,
/// naming both columns, instead of reading the first.
#[test]
fn a_repeated_column_name_is_refused_by_every_reader() {
    let tmp = tempdir();
    let dir = tmp.path();
    rig_record(dir, "rec.csv");
    // `t,x,voltage,force,temperature` and a sixth column `force`.
    let twice = edit_rows(&read(dir, "rec.csv"), |_, c| c.push("0".into()));
    let twice = twice.replacen("temperature\n", "temperature,force\n", 1);
    write(dir, "twice.csv", &twice);
    // `v` beside `voltage`: two names of the voltage.
    write(dir, "aliases.csv", &twice.replacen("temperature,force\n", "temperature,v\n", 1));
    let repeated = "column 6 (`force`) repeats the name of column 4";
    let mut cases: Vec<(Vec<String>, &str, &str)> = Vec::new();
    for args in record_commands("twice.csv") {
        cases.push((args, "twice.csv", repeated));
    }
    for args in column_commands("twice.csv", "force") {
        cases.push((args, "twice.csv", repeated));
    }
    for args in record_commands("aliases.csv") {
        cases.push((args, "aliases.csv", "columns 3 (`voltage`) and 6 (`v`) both name one channel"));
    }
    // The Dyke record `"t","A","D","Y","fs","V","F",` with `D` as the name of its `A` too.
    write(dir, "dyke.csv", &dyke(3000).replacen("\"A\"", "\"D\"", 1));
    cases.push((chebyshev("dyke.csv"), "dyke.csv", "column 3 (`D`) repeats the name of column 2"));
    for (args, file, why) in &cases {
        let args = strs(args);
        refused(&run_in(dir, &args), &args, &[file, "line 1", why]);
    }
}

/// A record too short to fit or score (2 rows) is refused by every record reader with the
/// minimum, naming the file.
#[test]
fn a_record_too_short_to_score_is_refused_with_the_minimum() {
    let tmp = tempdir();
    let dir = tmp.path();
    rig_record(dir, "rec.csv");
    let rec = read(dir, "rec.csv");
    write(dir, "short.csv", &rec.lines().take(3).map(|l| format!("{l}\n")).collect::<String>());
    write(dir, "short-dyke.csv", &dyke(2));
    let minimum = format!("2 data rows, expected at least {MIN_RECORD_SAMPLES}");
    let mut cases: Vec<(Vec<String>, &str)> =
        record_commands("short.csv").into_iter().map(|a| (a, "short.csv")).collect();
    cases.push((chebyshev("short-dyke.csv"), "short-dyke.csv"));
    for (args, file) in &cases {
        let args = strs(args);
        refused(&run_in(dir, &args), &args, &[file, &minimum]);
    }
    // Resampled onto 1 ms, 150 rows at 0.1 ms leave 15 samples.
    let fine = edit_rows(&rec, |k, c| c[0] = format!("{:?}", k as f64 * 1e-4));
    write(dir, "fine.csv", &fine.lines().take(151).map(|l| format!("{l}\n")).collect::<String>());
    for args in record_commands("fine.csv").iter().filter(|a| a[0] == "train" || a[0] == "validate") {
        let args = strs(args);
        let needle = format!("the record holds 15 samples, expected at least {MIN_RECORD_SAMPLES}");
        refused(&run_in(dir, &args), &args, &["fine.csv", &needle]);
    }
    // 150 samples are a record, but fewer than a network's training needs: said of the file.
    write(dir, "brief.csv", &rec.lines().take(151).map(|l| format!("{l}\n")).collect::<String>());
    let args = ["train", "--model", "direct-fnn", "--data", "brief.csv", "--out", "n.json"];
    refused(&run_in(dir, &args), &args, &["--data brief.csv", "record.len = 150", "must be >= 400 samples"]);
}

/// A record whose displacement or force never varies has nothing to fit or score: refused
/// before any fit by every record reader, naming the file, the column and the value.
#[test]
fn a_constant_record_is_refused_before_fitting() {
    let tmp = tempdir();
    let dir = tmp.path();
    rig_record(dir, "rec.csv");
    let rec = read(dir, "rec.csv");
    // x, voltage and force all constant; then only the force.
    let still = edit_rows(&rec, |_, c| {
        c[1] = "0.01".into();
        c[2] = "1".into();
        c[3] = "5".into();
    });
    write(dir, "still.csv", &still);
    write(dir, "no-force.csv", &edit_rows(&rec, |_, c| c[3] = "5".into()));
    let mut cases: Vec<(Vec<String>, &str, &str)> = Vec::new();
    for args in record_commands("still.csv") {
        cases.push((args, "still.csv", "column 2 (`x`): the displacement is 0.01 m on all 2000 rows"));
    }
    for args in record_commands("no-force.csv") {
        cases.push((args, "no-force.csv", "column 4 (`force`): the force is 5 N on all 2000 rows"));
    }
    // The Dyke record's force `F` (column 7) held.
    write(dir, "held.csv", &edit_rows(&dyke(3000), |_, c| c[6] = "900".into()));
    cases.push((chebyshev("held.csv"), "held.csv", "column 7 (`F`): the force is 900 N on all 3000 rows"));
    for (args, file, why) in &cases {
        let args = strs(args);
        let out = run_in(dir, &args);
        refused(&out, &args, &[file, why]);
        assert!(!String::from_utf8_lossy(&out.stderr).contains("global generation"), "{args:?} fitted");
    }
    assert!(!dir.join("i.json").exists() && !dir.join("n.json").exists() && !dir.join("c.json").exists());
}

/// Every record command reads a pipe — its standard input (`cat rec.csv | … --data
/// /dev/stdin`) and a named pipe (a shell's `<(cat rec.csv)`) — as it reads the file.
#[test]
fn every_record_command_reads_a_pipe() {
    let tmp = tempdir();
    let dir = tmp.path();
    rig_record(dir, "rec.csv");
    let rec = read(dir, "rec.csv");
    let dyke = dyke(3000);
    for pipe in ["/dev/stdin", "fifo.csv"] {
        let mut cases: Vec<(Vec<String>, &str)> =
            record_commands(pipe).into_iter().map(|a| (a, rec.as_str())).collect();
        cases.extend(column_commands(pipe, "force").into_iter().map(|a| (a, rec.as_str())));
        cases.push((chebyshev(pipe), dyke.as_str()));
        for (args, text) in cases {
            let args = strs(&args);
            let out = if pipe == "/dev/stdin" {
                run_piped(dir, &args, text.as_bytes())
            } else {
                run_fifo(dir, pipe, &args, text.as_bytes())
            };
            assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
        }
    }
}

/// Each reading command's `--help` states the bounds its reader holds a file to.
#[test]
fn the_bounds_are_stated_in_every_reading_commands_help() {
    let range = PhysicalRange::SAMPLE_INTERVAL;
    let interval = format!("[{:e}, {:e}] s", range.lo, range.hi);
    let minimum = format!("at least {MIN_RECORD_SAMPLES}");
    let resampled =
        format!("{MAX_RESAMPLED_PER_ROW} samples per row of the file and {MAX_RESAMPLED_SAMPLES} in all");
    let commands: [(&[&str], &[&str]); 7] = [
        (&["identify"], &[&interval, &minimum, "no two columns share a name", "/dev/stdin"]),
        (&["evaluate"], &[&interval, &minimum, "no two columns share a name", "/dev/stdin"]),
        (&["train"], &[&resampled, &minimum, "no two columns share a name", "/dev/stdin"]),
        (&["validate"], &[&resampled, &minimum, "no two columns share a name", "/dev/stdin"]),
        (&["chebyshev", "fit"], &[&interval, &minimum, "no two columns of one name", "/dev/stdin"]),
        (&["plot"], &[&interval, "no two of one name", "/dev/stdin"]),
        (&["comfort"], &[&interval, "no two columns of one name", "/dev/stdin"]),
    ];
    for (command, needles) in commands {
        let out = mrdamp(&[command, &["--help"]].concat());
        let help = stdout_ok(&out).split_whitespace().collect::<Vec<_>>().join(" ");
        for n in needles {
            assert!(help.contains(n), "`mrdamp {} --help` does not say `{n}`: {help}", command.join(" "));
        }
    }
}
