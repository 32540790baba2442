//! CSV reading and writing: layouts, units, validation and error messages.
#![allow(clippy::unwrap_used, missing_docs)]

use mrdamp_records::{
    Channel, ColumnMap, DamperRecord, Units, parse_csv, parse_csv_resampled, read_csv, to_csv,
};

fn si() -> ColumnMap {
    ColumnMap::of(Units::Si)
}

/// `header` and the rows `row(k)`, `k < n`, each ended by `end`.
fn table(header: &str, n: usize, end: &str, row: impl Fn(usize) -> String) -> String {
    std::iter::once(header.to_string()).chain((0..n).map(row)).map(|l| l + end).collect()
}

/// The Dyke layout, 100 rows at 1 ms (but the second, 0.3 ms late) with the rate `fs` on
/// the first row, D = 0.5, 0.6, … cm, V = 10 or 11 cm/s, F = 900, 901, … N.
fn dyke(fs: &str) -> String {
    table("\"t\",\"A\",\"D\",\"Y\",\"fs\",\"V\",\"F\",", 100, "\n", |k| {
        let t = k as f64 * 1e-3 + if k == 1 { 3e-4 } else { 0.0 };
        format!(
            "{t},1,{:.1},2.25,{},{},{},",
            0.5 + 0.1 * k as f64,
            if k == 0 { fs } else { "" },
            10 + k % 2,
            900 + k
        )
    })
}

#[test]
fn si_and_dyke_layouts() {
    let text = table("t,x,v,force", 100, "\n", |k| {
        format!("{},{},1.0,{}", k as f64 * 1e-3, k as f64 * 1e-3, 10 + k)
    });
    let r = parse_csv(&text, "si.csv", &si()).unwrap();
    assert!((r.dt - 1e-3).abs() < 1e-15 && r.len() == 100 && r.temperature.is_none());
    assert!((r.xdot[1] - 1.0).abs() < 1e-9, "differentiated velocity {:?}", r.xdot);
    let r = parse_csv(&dyke("1000"), "d.csv", &ColumnMap::of(Units::Dyke)).unwrap();
    assert!((r.x[0] - 0.005).abs() < 1e-15 && (r.xdot[0] - 0.1).abs() < 1e-15 && r.force[2] == 902.0);
    assert!((r.dt - 1e-3).abs() < 1e-15, "dt from fs, the time column need not be uniform");
    let e = parse_csv(&dyke(""), "d.csv", &ColumnMap::of(Units::Dyke)).unwrap_err();
    assert!(e.to_string().starts_with("d.csv: line 4: column 1 (`t`): 0.002 breaks the uniform"), "{e}");
    // The rate sets the interval, within its physical range.
    let e = parse_csv(&dyke("1e300"), "d.csv", &ColumnMap::of(Units::Dyke)).unwrap_err().to_string();
    assert!(
        e.starts_with(
            "d.csv: line 2: column 5 (`fs`): a rate of 1e300 Hz: the sample interval: 1e-300 s is outside"
        ),
        "{e}"
    );
}

#[test]
fn bom_crlf_comments_and_temperature() {
    let rows = table("\u{feff}t,x,voltage,force,temperature\r\n# a comment", 100, "\r\n", |k| {
        format!("{}{},{},1,{},{}", if k == 1 { "\r\n" } else { "" }, k as f64 * 0.5, k % 2, 2 + k % 3, 20 + k)
    });
    let r = parse_csv(&rows, "bom.csv", &si()).unwrap();
    assert_eq!((r.dt, r.x[1], r.temperature.as_ref().map(|t| t[1])), (0.5, 1.0, Some(21.0)));
}

#[test]
fn errors_name_file_line_and_column() {
    let err = |text: &str| parse_csv(text, "b.csv", &si()).unwrap_err().to_string();
    let e = err("t,x,v,force\n0,0,1,10\n0.001,abc,1,11\n0.002,0,1,12\n");
    assert_eq!(e, "b.csv: line 3: column 2 (`x`): `abc` is not a number");
    let e = err("t,x,force\n0,0,1\n");
    assert_eq!(e, "b.csv: line 1: header is `t,x,force`: missing column `v` or `voltage`");
    let e = err("t,x,v,force\n0,0,1,1\n0,0,1,1\n1,0,1,1\n");
    assert_eq!(e, "b.csv: line 3: column 1 (`t`): 0 does not increase from 0");
    let e = err("t,x,v,force\n0,0,1,1\n0.001,0,1\n");
    assert_eq!(e, "b.csv: line 3: 3 fields, expected 4 (a missing column; the header is `t,x,v,force`)");
    let e = err("t,x,v,force\n0,0,1,1\n0.001,0,inf,1\n");
    assert_eq!(e, "b.csv: line 3: column 3 (`v`): inf is not finite");
    assert_eq!(
        err("t,x,v,force\n0,0,1,1\n"),
        "b.csv: 1 data rows, expected at least 100: a shorter record is too short to fit or score"
    );
    let e = err("t,x,v,force,x\n0,0,1,1,2\n");
    assert_eq!(
        e,
        "b.csv: line 1: header is `t,x,v,force,x`: column 5 (`x`) repeats the name of column 2: every \
         column needs a name of its own"
    );
    let e = err("t,x,v,voltage,force\n0,0,1,1,2\n");
    assert!(e.contains("columns 3 (`v`) and 4 (`voltage`) both name one channel"), "{e}");
    let e = err("t,x,v,force\n0,0,1,1\n1e-320,0,1,1\n");
    let interval = "the sample interval: 1e-320 s is outside the physical range";
    assert!(e.starts_with(&format!("b.csv: line 3: column 1 (`t`): 1e-320 s after 0 s: {interval}")), "{e}");
    // A record whose displacement, velocity column or force never varies.
    let varying = |k: usize| 0.001 * (k % 5) as f64;
    type Rows<'a> = &'a dyn Fn(usize) -> String;
    let cases: [(&str, Rows<'_>, &str); 3] = [
        (
            "t,x,v,force",
            &|k| format!("{},0.01,1,{}", k as f64 * 1e-3, varying(k)),
            "column 2 (`x`): the displacement is 0.01 m on all 100 rows",
        ),
        (
            "t,x,v,force,xdot",
            &|k| format!("{},{},1,{},0", k as f64 * 1e-3, varying(k), varying(k)),
            "column 5 (`xdot`): the velocity is 0 m/s on all 100 rows",
        ),
        (
            "t,x,v,force",
            &|k| format!("{},{},1,-5", k as f64 * 1e-3, varying(k)),
            "column 4 (`force`): the force is -5 N on all 100 rows",
        ),
    ];
    for (header, row, what) in cases {
        let e = err(&table(header, 100, "\n", row));
        assert!(e.starts_with(&format!("b.csv: {what}: a record whose")), "{e}");
    }
    assert!(err("\n\n").starts_with("b.csv: empty file"));
    let e = read_csv(std::path::Path::new("/no/such/file.csv"), &si()).unwrap_err().to_string();
    assert!(e.starts_with("/no/such/file.csv: cannot read"), "{e}");
}

#[test]
fn user_column_map_and_resampling() {
    let row = |k: usize| format!("{},{},2.25,{}", k as f64 * 5e-4, 1.0 + 0.5 * (k % 50) as f64, 5 + k);
    let text = table("time,pos,u,f", 200, "\n", row);
    let map = ColumnMap::with_names(Units::Dyke, ["time", "pos", "u", "f"]);
    let r = parse_csv_resampled(&text, "u.csv", &map, 1e-3).unwrap();
    assert_eq!(r.len(), 100);
    assert!((r.x[1] - 0.02).abs() < 1e-15 && (r.force[1] - 7.0).abs() < 1e-12);
    assert!((r.xdot[0] - 10.0).abs() < 1e-9, "velocity differentiated after resampling");
    let e = parse_csv_resampled(&text, "u.csv", &ColumnMap::of(Units::Si), 1e-3).unwrap_err();
    assert!(e.to_string().contains("missing column `t`"), "{e}");
    // Resampled onto a coarser grid, too few samples are left.
    let e = parse_csv_resampled(&text, "u.csv", &map, 2e-3).unwrap_err().to_string();
    assert_eq!(
        e,
        "u.csv: resampled at 0.002 s the record holds 50 samples, expected at least 100: a shorter record is too short to fit or score"
    );
    // A far time stamp would size the grid: refused before it is allocated, at its line.
    let far = format!("{text}10000000,2,2.25,5\n");
    let e = parse_csv_resampled(&far, "u.csv", &map, 1e-3).unwrap_err().to_string();
    assert!(
        e.starts_with("u.csv: line 202: column 1 (`time`): resampled at 0.001 s from t = 0 s to t = 1e7 s the record would hold 1.0000000001e10 samples, beyond the 20100 allowed"),
        "{e}"
    );
    assert!(e.ends_with("s, ends at line 202"), "{e}");
    assert!(parse_csv_resampled(&text, "u.csv", &map, 0.0).is_err());
}

#[test]
fn write_then_read_round_trips_exactly() {
    let n = 1000;
    let x: Vec<f64> = (0..n).map(|k| (k as f64 * 0.0123).sin() * 0.01).collect();
    let rec = DamperRecord::new(1e-3, 0.0, x, None, vec![1.5; n], (0..n).map(|k| k as f64 / 7.0).collect())
        .unwrap()
        .with_temperature(vec![40.0; n])
        .unwrap();
    let all = [
        Channel::Time,
        Channel::Displacement,
        Channel::Velocity,
        Channel::Voltage,
        Channel::Force,
        Channel::Temperature,
    ];
    let text = to_csv(&rec, &all).unwrap();
    assert!(text.starts_with("t,x,xdot,voltage,force,temperature\n0,0,"), "{}", &text[..40]);
    let back = parse_csv(&text, "rt.csv", &si()).unwrap();
    assert_eq!(back, rec);
    assert_eq!(back.times(), rec.times());
    let bare = DamperRecord { temperature: None, ..rec };
    assert!(to_csv(&bare, &all).is_err());
    assert_eq!(Channel::Temperature.unit(), "degC");
}
