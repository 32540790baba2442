//! CSV reading and writing: layouts, units, validation and error messages.
#![allow(clippy::unwrap_used, missing_docs)]

use mrdamp_records::{
    Channel, ColumnMap, DamperRecord, Units, parse_csv, parse_csv_resampled, read_csv, to_csv,
};

fn si() -> ColumnMap {
    ColumnMap::of(Units::Si)
}

#[test]
fn si_and_dyke_layouts() {
    let text = "t,x,v,force\n0,0.0,1.0,10\n0.001,0.001,1.0,11\n0.002,0.002,1.0,12\n0.003,0.003,1,13\n";
    let r = parse_csv(text, "si.csv", &si()).unwrap();
    assert!((r.dt - 1e-3).abs() < 1e-15 && r.len() == 4 && r.temperature.is_none());
    assert!((r.xdot[1] - 1.0).abs() < 1e-9, "differentiated velocity {:?}", r.xdot);
    let dyke = "\"t\",\"A\",\"D\",\"Y\",\"fs\",\"V\",\"F\",\n0,1,0.5,2.25,1000,10,900,\n\
                0.0013,1,0.6,2.25,,10,901,\n0.002,1,0.7,2.25,,10,902,\n";
    let r = parse_csv(dyke, "d.csv", &ColumnMap::of(Units::Dyke)).unwrap();
    assert!((r.x[0] - 0.005).abs() < 1e-15 && (r.xdot[0] - 0.1).abs() < 1e-15 && r.force[2] == 902.0);
    assert!((r.dt - 1e-3).abs() < 1e-15, "dt from fs, the time column need not be uniform");
    let e = parse_csv(&dyke.replace("1000", ""), "d.csv", &ColumnMap::of(Units::Dyke)).unwrap_err();
    assert!(e.to_string().starts_with("d.csv: line 4: column 1 (`t`): 0.002 breaks the uniform"), "{e}");
}

#[test]
fn bom_crlf_comments_and_temperature() {
    let text = "\u{feff}t,x,voltage,force,temperature\r\n# a comment\r\n0,0,1,2,20\r\n\r\n0.5,1,1,2,21\r\n";
    let r = parse_csv(text, "bom.csv", &si()).unwrap();
    assert_eq!((r.dt, r.x.clone(), r.temperature.clone()), (0.5, vec![0.0, 1.0], Some(vec![20.0, 21.0])));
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
    assert_eq!(err("t,x,v,force\n0,0,1,1\n"), "b.csv: 1 data rows, expected at least 2");
    assert!(err("\n\n").starts_with("b.csv: empty file"));
    let e = read_csv(std::path::Path::new("/no/such/file.csv"), &si()).unwrap_err().to_string();
    assert!(e.starts_with("/no/such/file.csv: cannot read"), "{e}");
}

#[test]
fn user_column_map_and_resampling() {
    let text = "time,pos,u,f\n0,1.0,2.25,5\n0.0005,1.5,2.25,6\n0.001,2.0,2.25,7\n";
    let map = ColumnMap::with_names(Units::Dyke, ["time", "pos", "u", "f"]);
    let r = parse_csv_resampled(text, "u.csv", &map, 1e-3).unwrap();
    assert_eq!(r.len(), 2);
    assert!((r.x[1] - 0.02).abs() < 1e-15 && (r.force[1] - 7.0).abs() < 1e-12);
    assert!((r.xdot[0] - 10.0).abs() < 1e-9, "velocity differentiated after resampling");
    let e = parse_csv_resampled(text, "u.csv", &ColumnMap::of(Units::Si), 1e-3).unwrap_err();
    assert!(e.to_string().contains("missing column `t`"), "{e}");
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
