//! Every CSV reader follows one policy (`mrdamp_records::table`): a BOM accepted by all, a
//! bad row anywhere reported with its line, an extra column refused, time out of order
//! refused, values beyond the physical ranges (−50 V, x = 1e300) refused naming the file,
//! line and column, control characters escaped. The readers: a damper record (`evaluate
//! --data`, `train --data`), the Dyke record (`chebyshev fit --set dyke --data`), a road
//! profile (`simulate --road csv:`), a signal column (`comfort --data`).

use std::path::Path;

use crate::common::*;

/// The arguments of a command reading the file named.
type Command = Box<dyn Fn(&str) -> Vec<String>>;

/// A reader under test: the file it reads, a valid text, and the command reading it.
struct Reader {
    name: &'static str,
    valid: String,
    args: Command,
}

fn strings(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| (*s).to_string()).collect()
}

/// A sine record `t,x,voltage,force` (SI), `n` rows at 1 kHz.
fn si_record(n: usize) -> String {
    let mut s = String::from("t,x,voltage,force\n");
    for k in 0..n {
        let t = k as f64 * 1e-3;
        let x = 0.01 * (std::f64::consts::TAU * 2.0 * t).sin();
        s.push_str(&format!("{t},{x},1,{}\n", 1e5 * x));
    }
    s
}

/// The first `n` rows of the shipped Dyke record.
fn dyke(n: usize) -> String {
    let text =
        std::fs::read_to_string(repo().join("fixtures/data/dyke-1996/ranran_50_converted.csv")).unwrap();
    text.lines().take(n + 1).map(|l| format!("{l}\n")).collect()
}

fn profile(n: usize) -> String {
    let mut s = String::from("t,x\n");
    for k in 0..n {
        s.push_str(&format!("{},{}\n", k as f64 * 1e-2, 0.001 * k as f64));
    }
    s
}

fn acceleration(n: usize) -> String {
    let mut s = String::from("t,body_acceleration\n");
    for k in 0..n {
        let t = k as f64 * 1e-3;
        s.push_str(&format!("{t},{}\n", (std::f64::consts::TAU * 4.0 * t).sin()));
    }
    s
}

fn readers() -> Vec<Reader> {
    let params = repo().join("fixtures/parameters/spencer-1997.json").to_str().unwrap().to_string();
    vec![
        Reader {
            name: "rec.csv",
            valid: si_record(1000),
            args: Box::new(move |f| strings(&["evaluate", "--params", &params, "--data", f])),
        },
        Reader {
            name: "dyke.csv",
            valid: dyke(3000),
            args: Box::new(|f| {
                strings(&["chebyshev", "fit", "--set", "dyke", "--data", f, "--out", "c.json"])
            }),
        },
        Reader {
            name: "road.csv",
            valid: profile(100),
            args: Box::new(|f| {
                let road = format!("csv:{f}");
                strings(&["simulate", "--plant", "quarter-car", "--suspension", "passive", "--road", &road])
            }),
        },
        Reader {
            name: "acc.csv",
            valid: acceleration(2000),
            args: Box::new(|f| strings(&["comfort", "--data", f, "--column", "body_acceleration"])),
        },
    ]
}

fn run(dir: &Path, r: &Reader, text: &str) -> std::process::Output {
    write(dir, r.name, text);
    let args = (r.args)(r.name);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    run_in(dir, &args)
}

/// `text` with its data line `line` (from 1, the header is line 1) replaced by `f(line)`.
fn with_line(text: &str, line: usize, f: impl Fn(&str) -> String) -> String {
    text.lines().enumerate().map(|(i, l)| if i + 1 == line { f(l) } else { l.to_string() } + "\n").collect()
}

#[test]
fn a_bom_and_crlf_are_accepted_by_every_reader() {
    let tmp = tempdir();
    for r in readers() {
        let out = run(tmp.path(), &r, &format!("\u{feff}{}", r.valid.replace('\n', "\r\n")));
        assert!(out.status.success(), "{}: {}", r.name, String::from_utf8_lossy(&out.stderr));
    }
}

#[test]
fn a_bad_row_anywhere_is_reported_with_its_line() {
    let tmp = tempdir();
    for r in readers() {
        // Text in the second data row (a row the Dyke reader once dropped by decimation).
        let text = with_line(&r.valid, 3, |l| l.replacen(|c: char| c.is_ascii_digit(), "z", 1));
        assert_usage(&run(tmp.path(), &r, &text), &[r.name, "line 3", "is not a number"]);
        // A truncated last line.
        let mut text = r.valid.clone();
        text.truncate(text.trim_end().rfind(',').unwrap());
        let last = text.lines().count();
        assert_usage(&run(tmp.path(), &r, &text), &[r.name, &format!("line {last}"), "a missing column"]);
    }
}

#[test]
fn an_extra_column_is_refused_by_every_reader() {
    let tmp = tempdir();
    for r in readers() {
        let text = with_line(&r.valid, 5, |l| format!("{l},7"));
        assert_usage(&run(tmp.path(), &r, &text), &[r.name, "line 5", "an extra column"]);
    }
}

#[test]
fn time_out_of_order_is_refused_by_every_reader() {
    let tmp = tempdir();
    for r in readers() {
        let lines: Vec<&str> = r.valid.lines().collect();
        let mut swapped: Vec<&str> = lines.clone();
        swapped.swap(10, 11);
        let text: String = swapped.iter().map(|l| format!("{l}\n")).collect();
        let out = run(tmp.path(), &r, &text);
        assert_usage(&out, &[r.name]);
        // Line 11 breaks a uniform spacing; where time need only increase, line 12 goes back.
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("line 11") || err.contains("line 12"), "{}: {err}", r.name);
    }
}

#[test]
fn values_beyond_the_physical_ranges_are_refused_naming_file_line_and_column() {
    let tmp = tempdir();
    let dir = tmp.path();
    let all = readers();
    let (rec, dyke, road) = (&all[0], &all[1], &all[2]);
    let volts = with_line(&rec.valid, 4, |l| {
        let f: Vec<&str> = l.split(',').collect();
        format!("{},{},-50,{}", f[0], f[1], f[3])
    });
    assert_usage(
        &run(dir, rec, &volts),
        &["rec.csv", "line 4", "column 3 (`voltage`)", "-50 V", "[-1, 12] V"],
    );
    let far = with_line(&rec.valid, 6, |l| {
        let f: Vec<&str> = l.split(',').collect();
        format!("{},1e300,{},{}", f[0], f[2], f[3])
    });
    assert_usage(&run(dir, rec, &far), &["rec.csv", "line 6", "column 2 (`x`)", "1e300 m", "[-1, 1] m"]);
    // The Dyke record's voltage `Y` is column 4, its displacement `D` (cm) column 3.
    let volts = with_line(&dyke.valid, 7, |l| {
        let mut f: Vec<String> = l.split(',').map(String::from).collect();
        f[3] = "-50".into();
        f.join(",")
    });
    assert_usage(&run(dir, dyke, &volts), &["dyke.csv", "line 7", "column 4 (`Y`)", "[-1, 12] V"]);
    let far = with_line(&road.valid, 8, |l| format!("{},1e300", l.split(',').next().unwrap()));
    assert_usage(&run(dir, road, &far), &["road.csv", "line 8", "column 2 (`x`)", "[-1, 1] m"]);
}

#[test]
fn control_characters_in_a_header_are_escaped() {
    let tmp = tempdir();
    for r in readers() {
        let text = r.valid.replacen('\n', "\u{1b}[2J\n", 1).replacen(',', "\u{7},", 1);
        let out = run(tmp.path(), &r, &text);
        assert_eq!(out.status.code(), Some(2), "{}: {}", r.name, String::from_utf8_lossy(&out.stderr));
        assert!(
            !out.stderr.iter().any(|b| *b == 0x1b || *b == 0x07),
            "{}: raw control character echoed",
            r.name
        );
    }
}
