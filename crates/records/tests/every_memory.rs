//! `read_csv_every` holds only the rows it keeps: reading a 700 000-row Dyke-format file
//! (the shipped record repeated with increasing time) 3:1 raises this process's peak
//! resident memory by far less than the file's size, while `read_csv` — the whole text, then
//! every parsed row — raises it by more than the file. Its own test binary (one test, run
//! alone), and Linux only: the peak is the kernel's `VmHWM` of `/proc/self/status`.
#![cfg(target_os = "linux")]
#![allow(clippy::unwrap_used)]

use std::io::Write;
use std::path::Path;

use mrdamp_records::{ColumnMap, Units, read_csv, read_csv_every};

/// This process's peak resident set (bytes).
fn peak() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let line = status.lines().find(|l| l.starts_with("VmHWM:")).unwrap();
    line.split_whitespace().nth(1).unwrap().parse::<u64>().unwrap() * 1024
}

/// Writes `rows` data rows of the shipped Dyke record, repeated with increasing time, to
/// `path` (streamed: the text is never held); returns the file's size (bytes).
fn repeated(path: &Path, rows: usize) -> u64 {
    let shipped =
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/data/dyke-1996/ranran_50_converted.csv");
    let text = std::fs::read_to_string(shipped).unwrap();
    let mut lines = text.lines().filter(|l| !l.is_empty());
    let header = lines.next().unwrap();
    let data: Vec<(f64, &str)> = lines
        .map(|l| {
            let (t, rest) = l.split_once(',').unwrap();
            (t.parse().unwrap(), rest)
        })
        .collect();
    let period = data.last().unwrap().0 + 1.0 / 3004.8;
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    writeln!(w, "{header}").unwrap();
    for k in 0..rows {
        let (t, rest) = data[k % data.len()];
        writeln!(w, "{},{rest}", t + (k / data.len()) as f64 * period).unwrap();
    }
    w.flush().unwrap();
    std::fs::metadata(path).unwrap().len()
}

#[test]
fn the_streamed_reader_holds_what_it_keeps_not_the_file() {
    let path = std::env::temp_dir().join(format!("mrdamp-every-memory-{}.csv", std::process::id()));
    let size = repeated(&path, 700_000);
    let map = ColumnMap::of(Units::Dyke);
    const MB: u64 = 1 << 20;

    let before = peak();
    let streamed = read_csv_every(&path, &map, 3).unwrap();
    let grew = peak().saturating_sub(before);
    // What it keeps: 233 334 rows × 4 channels × 8 B ≈ 7 MB (up to twice that while the
    // columns grow); the file is ≈ 44 MB.
    assert_eq!(streamed.len(), 233_334);
    assert!(grew < size / 2, "streamed: peak grew {} MB for a {} MB file", grew / MB, size / MB);
    drop(streamed);

    // The whole-text reader, measured the same way, holds more than the file: the probe sees it.
    let before = peak();
    let whole = read_csv(&path, &map).unwrap().subsample(3);
    let whole_grew = peak().saturating_sub(before);
    std::fs::remove_file(&path).unwrap();
    assert_eq!(whole.len(), 233_334);
    assert!(whole_grew > size, "whole text: peak grew {} MB for a {} MB file", whole_grew / MB, size / MB);
    eprintln!(
        "peak RSS growth: streamed {} MB, whole text {} MB ({} MB file)",
        grew / MB,
        whole_grew / MB,
        size / MB
    );
}
