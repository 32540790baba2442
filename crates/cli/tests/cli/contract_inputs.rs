//! Contract: bad or edge input on every subcommand exits 2 with one `error:` line naming the
//! flag, field or file (and a human-sized number), writes nothing, and never panics (not
//! even with stderr closed); valid input is never refused.

use std::process::{Command, Stdio};

use crate::common::*;

const SIM: &[&str] = &["simulate", "--plant", "quarter-car", "--road", "bump", "--duration", "0.1"];

/// (arguments, split at spaces; what the error line must name).
const CASES: &[(&str, &[&str])] = &[
    // simulate
    ("simulate --plant car --road bump --suspension passive", &["--plant", "car"]),
    ("simulate --plant quarter-car --road gravel --suspension passive", &["--road", "gravel"]),
    ("simulate --plant quarter-car --road bump --suspension magic", &["--suspension", "magic"]),
    ("simulate --plant quarter-car --road bump --suspension passive --duration -1", &["--duration"]),
    ("simulate --plant quarter-car --road bump --suspension passive --duration nan", &["--duration"]),
    ("simulate --plant quarter-car --road bump --suspension passive --dt 0", &["dt"]),
    ("simulate --plant quarter-car --road bump --suspension passive --substeps 0", &["substeps"]),
    ("simulate --plant quarter-car --road band-limited --suspension passive --speed 3", &["--speed"]),
    ("simulate --plant quarter-car --road bump --suspension passive --base passive", &["--base"]),
    ("simulate --plant quarter-car --road csv:missing.csv --suspension passive", &["missing.csv"]),
    (
        "simulate --plant quarter-car --road bump --suspension passive --network n.json",
        &["--network", "n.json"],
    ),
    (
        "simulate --plant quarter-car --road bump --suspension passive --damper-params p.json",
        &["--damper-params", "p.json"],
    ),
    // nonsense sizes: a vehicle speed and a sample interval name their flag and range
    (
        "simulate --plant quarter-car --road bump --suspension passive --speed 1e300",
        &["--speed", "1e300", "[0.01, 100] m/s"],
    ),
    (
        "simulate --plant quarter-car --road random --suspension passive --speed 1e300",
        &["--speed", "1e300", "[0.01, 100] m/s"],
    ),
    (
        "simulate --plant quarter-car --road iso8608:C --suspension passive --speed 1e300",
        &["--speed", "1e300", "[0.01, 100] m/s"],
    ),
    (
        "simulate --plant half-car --road band-limited --suspension passive --speed 1e300",
        &["--speed", "1e300", "[0.01, 100] m/s"],
    ),
    (
        "simulate --plant quarter-car --road bump --suspension passive --dt 1e-300",
        &["--dt", "1e-300", "[1e-6, 0.1]"],
    ),
    (
        "damper --model bingham --amplitude 0.01 --frequency 1 --voltage 1 --dt 1e-300",
        &["--dt", "1e-300", "[1e-6, 0.1]"],
    ),
    // a stroke beyond any damper's is refused with the physical range
    (
        "damper --model modified-bouc-wen --amplitude 1000 --frequency 2 --voltage 1",
        &["--amplitude = 1000", "physical range [-1, 1] m"],
    ),
    (
        "simulate --plant quarter-car --road bump --suspension skyhook+cs --controller-params gains.json",
        &["--controller-params gains.json", "skyhook.c_sky = -1", ">= 0"],
    ),
    // readers: one policy (physical ranges, extra columns, time order), file, line and column named
    (
        "evaluate --params p.json --data volts.csv",
        &["volts.csv", "line 5", "`voltage`", "-50 V", "[-1, 12] V"],
    ),
    ("evaluate --params p.json --data far.csv", &["far.csv", "line 7", "`x`", "1e300 m", "[-1, 1] m"]),
    ("identify --model bingham --data extra.csv --out i.json", &["extra.csv", "line 9", "an extra column"]),
    (
        "train --model direct-fnn --data order.csv --out n.json",
        &["order.csv", "line 12", "does not increase"],
    ),
    // decimation: a documented range, and enough samples left
    (
        "identify --model bingham --data rec.csv --out i.json --decimate 101",
        &["--decimate", "101", "[1, 100]"],
    ),
    ("evaluate --params p.json --data rec.csv --decimate 50", &["--decimate", "50", "leaves 40 samples"]),
    // damper
    ("damper --model maxwell --amplitude 0.01 --frequency 1 --voltage 1", &["--model", "maxwell"]),
    ("damper --model bingham --amplitude -0.01 --frequency 1 --voltage 1", &["amplitude"]),
    ("damper --model bingham --amplitude 0.01 --frequency 0 --voltage 1", &["frequency"]),
    (
        "damper --model bingham --amplitude 0.01 --frequency 1e300 --voltage 1",
        &["--frequency", "1e300", "samples per period"],
    ),
    ("damper --model bingham --amplitude 0.01 --frequency 1000 --voltage 1", &["--frequency", "1000"]),
    ("damper --model bingham --amplitude 0.01 --frequency 1 --voltage 50", &["voltage", "50"]),
    ("damper --model bingham --amplitude 0.01 --frequency 1 --voltage 1 --format xml", &["--format", "xml"]),
    (
        "damper --params missing.json --amplitude 0.01 --frequency 1 --voltage 1",
        &["--params", "missing.json"],
    ),
    // identify / evaluate
    ("identify --model bingham --data missing.csv --out p.json", &["--data", "missing.csv"]),
    (
        "identify --model bingham --data rec.csv --out p.json --population 1000000000",
        &["--population", "10000"],
    ),
    (
        "identify --model bingham --data rec.csv --out p.json --generations 18446744073709551615",
        &["--generations", "100000"],
    ),
    ("identify --model bingham --data rec.csv --out p.json --decimate 0", &["--decimate"]),
    ("identify --model bingham --data rec.csv --out p.json --columns t,x", &["--columns"]),
    ("identify --model bingham --data rec.csv --out p.json --columns t,x,volts,force", &["volts"]),
    ("evaluate --params missing.json --data rec.csv", &["--params"]),
    ("evaluate --params p.json --data rec.csv --columns a,b,c", &["--columns"]),
    // train / validate
    ("train --model direct-fnn --data missing.csv --out n.json", &["--data", "missing.csv"]),
    ("train --model direct-fnn --data rec.csv --out n.json --iterations 0", &["--iterations"]),
    ("train --model direct-fnn --data rec.csv --out n.json --columns ,,,", &["--columns"]),
    ("validate --network missing.json --set 1", &["--network", "missing.json"]),
    ("validate --network truncated.json --set 1", &["truncated.json"]),
    // rig
    ("rig --record validation-9 --out r.csv", &["--record", "validation-9"]),
    ("rig --record validation-1 --temperature 500 --out r.csv", &["temperature", "500"]),
    // track
    ("track --controller pid", &["--controller", "pid"]),
    ("track --controller cs --duration 0", &["duration"]),
    ("track --controller cs --duration 1 --network n.json", &["--network", "n.json", "applies only"]),
    ("track --controller inverse-rnn --duration 0.5 --network missing.json", &["--network", "missing.json"]),
    (
        "track --controller inverse-rnn --duration 0.5 --network direct.json",
        &["--network", "direct.json", "direct"],
    ),
    (
        "track --controller inverse-rnn --duration 0.5 --network nan.json",
        &["--network", "nan.json", "not a valid network file"],
    ),
    ("track --controller inverse-rnn --duration 0.5 --network slow.json", &["--network", "slow.json", "dt"]),
    // chebyshev
    ("chebyshev fit --set 7 --out c.json", &["--set", "7"]),
    ("chebyshev fit --set 1 --terms 0x5 --out c.json", &["--terms"]),
    ("chebyshev fit --set 2 --set2-amplitude 1 --out c.json", &["--set2-amplitude"]),
    ("chebyshev fit --set dyke --data missing.csv --out c.json", &["--data", "missing.csv"]),
    ("chebyshev validate --fit missing.json --set 1", &["--fit", "missing.json"]),
    (
        "identify --model bingham --data rec.csv --out i.json --warmup 1e9",
        &["--warmup", "1000000000", "half of the fitted part"],
    ),
    // reproduce, away from a checkout
    ("reproduce --out rep", &["--repository", "fixtures/networks/inverse-rnn.json"]),
    ("reproduce --out existing-file", &["--out", "not a directory"]),
];

/// The files the cases read, made in `dir`: a short record, bad networks, a file.
fn fixtures(dir: &std::path::Path) {
    rig_record(dir, "rec.csv");
    let net = std::fs::read_to_string(repo().join("fixtures/networks/inverse-rnn.json")).unwrap();
    write(dir, "truncated.json", &net[..net.len() / 2]);
    let direct = std::fs::read_to_string(repo().join("fixtures/networks/direct-rnn.json")).unwrap();
    write(dir, "direct.json", &direct);
    let mut v: serde_json::Value = serde_json::from_str(&net).unwrap();
    v["mlp"]["weights"][3] = serde_json::Value::Null;
    // A NaN weight is saved by serde_json as null.
    write(dir, "nan.json", &serde_json::to_string(&v).unwrap());
    let mut v: serde_json::Value = serde_json::from_str(&net).unwrap();
    v["spec"]["dt"] = serde_json::json!(0.002);
    write(dir, "slow.json", &serde_json::to_string(&v).unwrap());
    let params = repo().join("fixtures/parameters/spencer-1997.json");
    std::fs::copy(params, dir.join("p.json")).unwrap();
    write(dir, "existing-file", "x");
    write(dir, "n.json", "{}");
    write(dir, "gains.json", r#"{"skyhook": {"c_sky": -1}}"#);
    // The record with one bad value or row each (line numbers from 1, the header line 1).
    let rec = std::fs::read_to_string(dir.join("rec.csv")).unwrap();
    let header: Vec<&str> = rec.lines().next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let edited = |line: usize, edit: &dyn Fn(&mut Vec<String>)| -> String {
        rec.lines()
            .enumerate()
            .map(|(i, l)| {
                let mut f: Vec<String> = l.split(',').map(String::from).collect();
                if i + 1 == line {
                    edit(&mut f);
                }
                f.join(",") + "\n"
            })
            .collect()
    };
    write(dir, "volts.csv", &edited(5, &|f| f[column("voltage")] = "-50".into()));
    write(dir, "far.csv", &edited(7, &|f| f[column("x")] = "1e300".into()));
    write(dir, "extra.csv", &edited(9, &|f| f.push("7".into())));
    let t12 = rec.lines().nth(10).unwrap().split(',').next().unwrap().to_string();
    write(dir, "order.csv", &edited(12, &|f| f[0] = t12.clone()));
}

#[test]
fn bad_input_exits_2_naming_the_flag_and_writes_nothing() {
    let tmp = tempdir();
    let dir = tmp.path();
    fixtures(dir);
    let before = listing(dir);
    for (args, needles) in CASES {
        let out = run_in(dir, &args.split(' ').collect::<Vec<_>>());
        assert_usage(&out, needles);
        assert_eq!(listing(dir), before, "{args:?} wrote something");
    }
    assert_no_temporaries(dir);
    assert!(CASES.len() >= 60, "{} cases", CASES.len());
}

/// `--network` is honoured: a bad network is refused on simulate (not silently replaced by
/// the shipped one), and the user's network is the one named in the scenario.
#[test]
fn simulate_network_is_read_validated_and_named() {
    let tmp = tempdir();
    let dir = tmp.path();
    fixtures(dir);
    let args = |net: &'static str| {
        [SIM, &["--suspension", "smc+inverse-rnn", "--format", "json", "--network", net]].concat()
    };
    for (net, why) in [
        ("missing.json", "cannot be read"),
        ("truncated.json", "not a valid network file"),
        ("nan.json", "not a valid network file"),
        ("direct.json", "direct"),
        ("slow.json", "trained at dt = 0.002 s"),
    ] {
        assert_usage(&run_in(dir, &args(net)), &["--network", net, why]);
    }
    let copy = repo().join("fixtures/networks/inverse-rnn.json");
    std::fs::copy(copy, dir.join("mine.json")).unwrap();
    let out = run_in(dir, &args("mine.json"));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["scenario"]["network"], "mine.json");
}

/// Huge numbers in messages are shown short, and control characters escaped.
#[test]
fn messages_are_human_sized() {
    let tmp = tempdir();
    let dir = tmp.path();
    let out = run_in(dir, &[SIM, &["--suspension", "passive", "--duration", "1e300"]].concat());
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.len() < 400, "{err}");
    write(dir, "bin.csv", "t,x\u{1b}[2J,v,force\n0,0,0,0\n");
    let out = run_in(
        dir,
        &[
            "evaluate",
            "--params",
            s(&repo().join("fixtures/parameters/spencer-1997.json")),
            "--data",
            "bin.csv",
        ],
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(!out.stderr.contains(&0x1b), "raw escape echoed: {}", String::from_utf8_lossy(&out.stderr));
    // A header of 200 columns is quoted cut, with its length.
    let header: Vec<String> = (0..200).map(|i| format!("col{i}")).collect();
    write(dir, "wide.csv", &format!("{}\n{}\n", header.join(","), vec!["1"; 200].join(",")));
    let out = run_in(dir, &["plot", "--data", "wide.csv", "--out", "w.svg"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.len() < 400 && err.contains("… (1289 characters)`"), "{err}");
}

/// With stderr closed (a pipe nobody reads, as `2>/dev/full`), errors keep their exit code
/// and never become a panic (101).
#[test]
fn an_unwritable_stderr_never_turns_an_error_into_a_panic() {
    for (args, code) in [
        (&["simulate", "--plant", "car", "--road", "bump", "--suspension", "passive"][..], 2),
        (
            &["damper", "--model", "bingham", "--amplitude", "0.01", "--frequency", "0", "--voltage", "1"][..],
            2,
        ),
        (&["reproduce", "--out", "rep", "--repository", "/nonexistent-checkout"][..], 2),
        (&["nonsense"][..], 2),
    ] {
        let tmp = tempdir();
        let mut child = Command::new(BIN)
            .args(args)
            .current_dir(tmp.path())
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stderr.take()); // every write to stderr now fails (EPIPE)
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(code), "{args:?}");
    }
}

/// Valid input is never refused: a tracking run that drives the rig's actuator to its
/// speed limit saturates it and says how often (it exited 2 before).
#[test]
fn track_saturates_the_actuator_and_reports_it() {
    let tmp = tempdir();
    let out = run_in(
        tmp.path(),
        &["track", "--controller", "cs", "--duration", "60", "--seed", "8", "--format", "json"],
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["actuator_saturated_samples"].as_u64().unwrap() > 0, "{v}");
    let out = run_in(tmp.path(), &["track", "--controller", "cs", "--duration", "1"]);
    assert!(out.status.success(), "table is the default format");
    assert!(String::from_utf8_lossy(&out.stdout).contains("saturated"));
}

/// A failed write to stdout (a full disk: `/dev/full`) is an I/O failure: exit 1, one line
/// naming standard output (a closed pipe is the reader's choice, exit 0: broken_pipe.rs).
#[test]
fn a_full_stdout_exits_1_naming_it() {
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").expect("/dev/full (Linux)");
    for args in [
        &[
            "simulate",
            "--plant",
            "quarter-car",
            "--road",
            "bump",
            "--suspension",
            "passive",
            "--format",
            "json",
        ][..],
        &[
            "damper",
            "--model",
            "bingham",
            "--amplitude",
            "0.01",
            "--frequency",
            "1",
            "--voltage",
            "1",
            "--format",
            "csv",
        ],
        &["road", "--profile", "iso8608:C", "--speed", "20", "--duration", "2", "--seed", "1"],
    ] {
        let out = Command::new(BIN)
            .args(args)
            .stdin(Stdio::null())
            .stdout(full.try_clone().unwrap())
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error: writing standard output: "), "{args:?}: {err}");
    }
}

/// A file that exists but cannot be read (EIO: `/proc/self/mem` at offset 0 is unmapped) is
/// an I/O failure, not bad input: exit 1, one line naming the path, nothing written. A path
/// naming no file stays the user's input (exit 2, the cases above).
#[test]
fn an_unreadable_file_is_an_io_failure() {
    let tmp = tempdir();
    let dir = tmp.path();
    fixtures(dir);
    let m = "/proc/self/mem";
    let sim = "simulate --plant quarter-car --road bump --suspension";
    for args in [
        format!("comfort --data {m} --column a"),
        format!("plot --data {m} --out p.svg"),
        format!("evaluate --params {m} --data rec.csv"),
        format!("evaluate --params p.json --data {m}"),
        format!("identify --model bingham --data {m} --out i.json"),
        format!("train --model direct-fnn --data {m} --out n.json"),
        format!("{sim} passive --scenario {m}"),
        format!("{sim} mr-passive --damper-params {m}"),
        format!("{sim} smc+inverse-rnn --network {m}"),
        format!("{sim} skyhook+cs --controller-params {m}"),
        format!("simulate --plant half-car --road bump --suspension passive --vehicle-params {m}"),
        format!("simulate --plant quarter-car --road csv:{m} --suspension passive"),
        format!("sweep {m} --out r.jsonl"),
        format!("chebyshev validate --fit {m} --set 1"),
        format!("chebyshev fit --set dyke --data {m} --out f.json"),
    ] {
        let before = listing(dir);
        let out = run_in(dir, &args.split(' ').collect::<Vec<_>>());
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args}: {err}");
        assert_eq!(err.lines().count(), 1, "{args}: {err}");
        assert!(err.contains(m) && err.contains("os error 5"), "{args}: {err}");
        assert_eq!(listing(dir), before, "{args} wrote something");
    }
}
