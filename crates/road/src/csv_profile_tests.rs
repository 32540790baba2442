#![allow(clippy::unwrap_used, clippy::panic)]

use super::*;
use mrdamp_core::Road;
use std::path::PathBuf;

/// Writes `content` to a file unique to this process and test, returning its path.
fn write(name: &str, content: &[u8]) -> PathBuf {
    let path = std::env::temp_dir().join(format!("mrdamp-road-{}-{name}.csv", std::process::id()));
    std::fs::write(&path, content).unwrap();
    path
}

/// The `Error::Data` message of reading `content`, checking it names the file.
fn data_error(name: &str, content: &[u8]) -> String {
    let path = write(name, content);
    let err = SampledProfile::from_csv(&path).unwrap_err();
    std::fs::remove_file(&path).unwrap();
    match err {
        Error::Data { source_name, message } => {
            assert_eq!(source_name, path.display().to_string());
            message
        }
        other => panic!("expected a data error, got {other:?}"),
    }
}

#[test]
fn reads_named_and_positional_columns() {
    let path = write("named", b"t, v, x_r\n0, 9, 0.0\n0.5, 9, 0.01\n\n2.0, 9, -0.02\n");
    let p = SampledProfile::from_csv(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_eq!(p.times(), &[0.0, 0.5, 2.0]);
    assert_eq!(p.displacements(), &[0.0, 0.01, -0.02]);
    assert!((p.excitation(0.25).displacement - 0.005).abs() < 1e-15);

    let path = write("positional", "\u{feff}T,height\n0,0.1\n1,0.2\n".as_bytes());
    let p = SampledProfile::from_csv(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_eq!(p.displacements(), &[0.1, 0.2]);
}

#[test]
fn missing_file() {
    let path = std::env::temp_dir().join("mrdamp-road-definitely-missing.csv");
    let e = SampledProfile::from_csv(&path).unwrap_err();
    assert!(matches!(&e, Error::Data { message, .. } if message.starts_with("cannot read")), "{e}");
}

#[test]
fn every_malformed_input_names_its_line() {
    let cases: [(&str, &[u8], &str); 14] = [
        ("empty", b"", "empty file: expected a header row such as `t,x`"),
        ("no-header", b"0,0\n1,1\n", "line 1: header is `0,0`: no header row"),
        ("wrong-first", b"time_ms,x\n0,0\n", "line 1: header is `time_ms,x`: the first column must be `t`"),
        ("one-column", b"t\n0\n1\n", "line 1: header is `t`: needs at least 2 columns"),
        ("not-number", b"t,x\n0,0\n1,abc\n", "line 3: column 2 (`x`): `abc` is not a number"),
        ("nan", b"t,x\n0,0\n1,NaN\n", "line 3: column 2 (`x`): NaN is not finite"),
        ("short-row", b"t,y,x\n0,0,0\n1,1\n", "line 3: 2 fields, expected 3 (a missing column"),
        ("extra-column", b"t,x\n0,0\n1,1,5\n", "line 3: 3 fields, expected 2 (an extra column"),
        (
            "huge",
            b"t,x\n0,0\n1,1e300\n",
            "line 3: column 2 (`x`): 1e300 m is outside the physical range [-1, 1] m",
        ),
        ("not-increasing", b"t,x\n0,0\n1,0.1\n1,0.2\n", "line 4: t = 1 s is not greater than the previous"),
        ("one-row", b"t,x\n0,0\n", "needs at least 2 data rows, found 1"),
        (
            "repeated",
            b"t,x,x\n0,0,0\n",
            "line 1: header is `t,x,x`: column 3 (`x`) repeats the name of column 2",
        ),
        (
            "two-displacements",
            b"t,X,x_r\n0,0,0\n",
            "line 1: header is `t,X,x_r`: columns 2 (`X`) and 3 (`x_r`) both name",
        ),
        ("bad-utf8", b"t,x\n0,0\n1,\xff\n", "cannot read"),
    ];
    for (name, content, expected) in cases {
        let msg = data_error(name, content);
        assert!(msg.starts_with(expected), "{name}: `{msg}` does not start with `{expected}`");
    }
}

#[test]
fn comments_and_crlf_follow_the_one_policy() {
    let path = write("comments", b"# a profile\r\nt,x\r\n0,0\r\n# mid\r\n1,0.01\r\n");
    let p = SampledProfile::from_csv(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_eq!(p.displacements(), &[0.0, 0.01]);
}
