//! `mrdamp plot` draws a CSV that mrdamp wrote, as SVG and PNG, the same bytes every time,
//! and refuses bad input (exit 2, naming the flag or column) without writing anything.

use crate::common::*;

#[test]
fn plots_a_damper_record_as_svg_and_png_deterministically() {
    let tmp = tempdir();
    let dir = tmp.path();
    let csv = run_in(
        dir,
        &[
            "damper",
            "--model",
            "modified-bouc-wen",
            "--amplitude",
            "0.01",
            "--frequency",
            "2",
            "--voltage",
            "1",
            "--format",
            "csv",
        ],
    );
    assert!(csv.status.success());
    write(dir, "d.csv", &String::from_utf8(csv.stdout).unwrap());
    for (kind, out) in [("time", "t.svg"), ("psd", "p.png"), ("loop", "l.png"), ("loop", "l.svg")] {
        let run = || {
            let r = run_in(dir, &["plot", "--data", "d.csv", "--kind", kind, "--out", out]);
            assert!(r.status.success(), "{kind}: {}", String::from_utf8_lossy(&r.stderr));
            std::fs::read(dir.join(out)).unwrap()
        };
        let first = run();
        if out.ends_with(".png") {
            assert_eq!(&first[1..4], b"PNG");
        } else {
            assert!(String::from_utf8(first.clone()).unwrap().contains("force"));
        }
        assert_eq!(first, run(), "{kind} {out}");
    }
    assert_no_temporaries(dir);
}

#[test]
fn bad_input_exits_2_naming_it_and_writes_nothing() {
    let tmp = tempdir();
    let dir = tmp.path();
    write(dir, "d.csv", "t,x,force\n0,0,1\n0.001,1,2\n0.002,0,3\n");
    let before = listing(dir);
    let cases: &[(&[&str], &[&str])] = &[
        (&["--data", "d.csv", "--out", "f.jpg"], &["--out", ".svg or .png"]),
        (&["--data", "d.csv", "--columns", "nope", "--out", "f.svg"], &["d.csv", "nope"]),
        (&["--data", "d.csv", "--kind", "loop", "--columns", "x", "--out", "f.svg"], &["--columns", "two"]),
        (&["--data", "d.csv", "--kind", "psd", "--columns", "x", "--out", "f.svg"], &["x", "16"]),
        (&["--data", "missing.csv", "--out", "f.svg"], &["missing.csv"]),
        (&["--data", "d.csv", "--kind", "bars", "--out", "f.svg"], &["--kind", "bars"]),
    ];
    for (args, needles) in cases {
        let mut all = vec!["plot"];
        all.extend_from_slice(args);
        assert_usage(&run_in(dir, &all), needles);
        assert_eq!(listing(dir), before, "{args:?}");
    }
}
