//! Record files: CSV plus JSON sidecar, atomic writes, clear read errors.
#![allow(clippy::unwrap_used, missing_docs)]
mod common;

use mrdamp_rig::{
    Program, Rig, RigConfig, parse_csv, read_record, read_settings, sidecar_path, write_record,
};

#[test]
fn write_then_read_round_trips_exactly() {
    let dir = common::scratch_dir("round-trip");
    let csv = dir.join("set1.csv");
    let program = Program::validation(1, 0).unwrap();
    let rig = Rig::new(RigConfig::default().at_temperature(40.0)).unwrap();
    let rec = rig.run(&program).unwrap();
    let settings = rig.settings(&program);
    write_record(&csv, &rec, &settings).unwrap();
    assert_eq!(sidecar_path(&csv), dir.join("set1.json"));
    let back = read_record(&csv).unwrap();
    // Shortest round-trip formatting: every value comes back bit for bit.
    assert_eq!(
        (back.times(), &back.x, &back.voltage, &back.force),
        (rec.times(), &rec.x, &rec.voltage, &rec.force)
    );
    assert!(back.temperature.as_ref().unwrap().iter().all(|&t| t == 40.0));
    assert_eq!(back.record, rec.record, "the velocity is differentiated the same way on reading");
    assert!((back.dt - 1e-3).abs() < 1e-15 && back.truth.is_none());
    let s = read_settings(&csv).unwrap();
    assert_eq!(s, settings);
    assert_eq!(s.samples, 2000);
    assert_eq!(s.program.build(s.config.dt).unwrap(), program, "the sidecar regenerates the program");
    // Writing again gives the same bytes, and no temporary file is left behind.
    let first = std::fs::read(&csv).unwrap();
    write_record(&csv, &rec, &settings).unwrap();
    assert_eq!(first, std::fs::read(&csv).unwrap());
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["set1.csv", "set1.json"]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn failed_write_leaves_nothing() {
    let dir = common::scratch_dir("failed-write");
    let rec =
        Rig::new(RigConfig::ideal()).unwrap().run(&Program::sinusoid(0.01, 1.0, 1.0, 0.01).unwrap()).unwrap();
    let settings =
        Rig::new(RigConfig::ideal()).unwrap().settings(&Program::sinusoid(0.01, 1.0, 1.0, 0.01).unwrap());
    let missing = dir.join("no-such-dir").join("r.csv");
    let e = write_record(&missing, &rec, &settings).unwrap_err();
    assert!(e.to_string().contains("no-such-dir"), "{e}");
    let e = write_record(&dir.join("r.json"), &rec, &settings).unwrap_err();
    assert!(e.to_string().starts_with("out = "), "{e}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn malformed_csv_errors_name_file_line_and_column() {
    let header = "t,x,v,force,temperature\n";
    let err = |text: &str| parse_csv(text, "rec.csv").unwrap_err().to_string();
    let e = err(&format!("{header}0,0,0,1,20\n0.001,0,abc,1,20\n"));
    assert_eq!(e, "rec.csv: line 3: column 3 (`v`): `abc` is not a number");
    let e = err(&format!("{header}0,0,0,1\n"));
    assert_eq!(
        e,
        "rec.csv: line 2: 4 fields, expected 5 (a missing column; the header is `t,x,v,force,temperature`)"
    );
    let e = err(&format!("{header}0,0,0,1,20,7\n"));
    assert!(e.starts_with("rec.csv: line 2: 6 fields"), "{e}");
    let e = err("t,x,force\n0,0,0\n");
    assert!(e.starts_with("rec.csv: line 1: header is `t,x,force`"), "{e}");
    let e = err(&format!("{header}0,0,0,1,20\n0.001,0,0,NaN,20\n"));
    assert_eq!(e, "rec.csv: line 3: column 4 (`force`): NaN is not finite");
    let e = err(&format!("{header}0,0,0,1,20\n0.001,0,0,1,20\n0.0025,0,0,1,20\n"));
    assert!(e.starts_with("rec.csv: line 4: column 1 (`t`): 0.0025 breaks the uniform spacing"), "{e}");
    let e = err(&format!("{header}0,0,0,1,20\n"));
    assert_eq!(
        e,
        "rec.csv: 1 data rows, expected at least 100: a shorter record is too short to fit or score"
    );
    assert!(err("").contains("empty file"));
    // 100 rows (the fewest a record may have) whose x, voltage and force vary.
    let rows = |end: &str| -> String {
        (0..100)
            .map(|k| {
                format!(
                    "{},{},{},{},20{end}",
                    k as f64 * 1e-3,
                    0.5 * (k % 2) as f64,
                    1.5 + (k % 2) as f64,
                    1 + k
                )
            })
            .collect()
    };
    // CRLF line ends and blank lines are fine.
    let ok = parse_csv(&format!("{header}\r\n{}", rows("\r\n")), "crlf.csv").unwrap();
    assert_eq!(ok.x[..2], [0.0, 0.5]);
    // Files written with the old header name `v` for the voltage, and the new `voltage`.
    let new = parse_csv(&format!("t,x,voltage,force,temperature\n{}", rows("\n")), "new.csv").unwrap();
    assert_eq!(new.voltage[..2], [1.5, 2.5]);
    let e = read_record(std::path::Path::new("/no/such/file.csv")).unwrap_err().to_string();
    assert!(e.starts_with("/no/such/file.csv: cannot read"), "{e}");
}
