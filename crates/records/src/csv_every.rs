//! Reading a record file row by row and keeping every n-th row: the memory a reader needs
//! grows with the record it returns, not with the file (a 2-million-row test decimated 3:1).

use std::io::BufRead;
use std::path::Path;

use mrdamp_core::Error;

use crate::bounds::{self, MIN_RECORD_SAMPLES};
use crate::csv::{Layout, check_time_at, constant_channel, file_rate, interval, layout};
use crate::record::DamperRecord;
use crate::table::{CsvLines, CsvText};
use crate::units::ColumnMap;

/// [`crate::parse_csv`]`(text, source, map)`[`.subsample(step)`](DamperRecord::subsample),
/// bit for bit, reading `reader` line by line and holding only the rows kept (every
/// `step`-th from the first; `step ≤ 1` keeps all).
///
/// Every row is checked as [`crate::parse_csv`] checks it (the policy of [`crate::table`]:
/// field count, finite numbers within the physical ranges, time increasing — uniformly
/// unless the file gives its rate), with the same errors. The sample interval needs only
/// the first two times, the last and the count. Without a velocity column the velocity is
/// the central difference of the full-rate displacement (as [`crate::differentiate`] of
/// every row, one-sided at the file's ends), from a window of the last two rows.
///
/// # Errors
/// As [`crate::parse_csv`]; [`Error::Data`] naming the line when `reader` fails or the text
/// is not UTF-8.
pub fn parse_csv_every(
    reader: impl BufRead,
    source: &str,
    map: &ColumnMap,
    step: usize,
) -> Result<DamperRecord, Error> {
    let step = step.max(1);
    let mut lines = CsvLines::new(reader, source);
    let header = lines.next_line()?.map(|(line, text)| (line, text.to_string()));
    let csv = CsvText::with_header(
        header.as_ref().map(|(line, text)| (*line, text.as_str())),
        source,
        &map.required_names().join(","),
    )?;
    let Layout { it, ixd, itemp, irate, columns, varying } = layout(&csv, map)?;
    // The kept rows' channels but time (`t0 + k·dt` on the record).
    let mut kept: Vec<Vec<f64>> = vec![Vec::new(); columns.len() - 1];
    // Full-rate state: the row count, the first two times and the last, the rate, and the
    // displacement of the last two rows (for the velocity of a kept row, once its successor
    // is read).
    let (mut n, mut first, mut last, mut rate) = (0usize, [0.0; 2], 0.0, None);
    let mut x_window = [0.0f64; 2];
    let mut dx: Vec<f64> = Vec::new();
    let mut value = vec![0.0; columns.len()];
    // Per column, the first row's value and whether a later row differed (the channels that
    // must vary are checked on every row, as the whole-text reader checks them).
    let (mut first_value, mut varies) = (vec![0.0; columns.len()], vec![false; columns.len()]);
    while let Some((line, text)) = lines.next_line()? {
        let row = csv.row(line, text)?;
        for (v, (j, s, range)) in value.iter_mut().zip(&columns) {
            *v = csv.scaled(&row, *j, *s, range.as_ref())?;
        }
        if let (Some(j), 0) = (irate, n) {
            rate = file_rate(&csv, &row, j)?;
        }
        if n == 0 {
            first_value.copy_from_slice(&value);
        }
        varies.iter_mut().zip(value.iter().zip(&first_value)).for_each(|(d, (v, f))| *d |= v != f);
        let (t, x) = (value[0], value[1]);
        if n > 0 {
            if n == 1 {
                first[1] = t;
            }
            check_time_at(first, last, t, n, rate.is_none()).map_err(|m| {
                csv.at(row.line, format!("column {} (`{}`): {m}", it + 1, mrdamp_core::shown(csv.header[it])))
            })?;
        } else {
            first = [t, t];
        }
        // The kept row before this one gets its difference: central, or forward at row 0.
        if ixd.is_none() && n > 0 && (n - 1) % step == 0 {
            dx.push(if n == 1 { x - x_window[1] } else { x - x_window[0] });
        }
        if n % step == 0 {
            kept.iter_mut().zip(&value[1..]).for_each(|(c, v)| c.push(*v));
        }
        x_window = [x_window[1], x];
        last = t;
        n += 1;
    }
    if n < MIN_RECORD_SAMPLES {
        return Err(csv.error(bounds::too_short(n)));
    }
    constant_channel(&csv, &columns, &varying, |k| first_value[k], |k| varies[k], n)?;
    let dt = interval(rate, first[0], first[1] - first[0], last, n);
    if ixd.is_none() && (n - 1) % step == 0 {
        dx.push(x_window[1] - x_window[0]); // backward at the last row
    }
    // The columns grew by doubling; what follows (a fit) should not carry their slack.
    kept.iter_mut().for_each(Vec::shrink_to_fit);
    let mut cols = kept.into_iter();
    let mut next = || cols.next().unwrap_or_default();
    let x = next();
    let xdot = match ixd {
        Some(_) => next(),
        None => {
            let last_kept = dx.len() - 1;
            let one_sided = |i: usize| i == 0 || (i == last_kept && (n - 1) % step == 0);
            dx.iter().enumerate().map(|(i, d)| if one_sided(i) { d / dt } else { d / (2.0 * dt) }).collect()
        }
    };
    let (voltage, force) = (next(), next());
    let temperature = itemp.map(|_| next());
    let (t0, dt) = (first[0], dt * step as f64);
    let rec = DamperRecord { dt, t0, x, xdot, voltage, force, temperature, ..Default::default() };
    // The rows were checked; what is left is the differentiated velocity's finiteness. A
    // `step` beyond the rows keeps one row, as `subsample` does.
    if rec.len() >= 2 {
        rec.validate().map_err(|e| Error::data(source, e.to_string()))?;
    }
    Ok(rec)
}

/// Reads a record file keeping every `step`-th row; see [`parse_csv_every`].
///
/// # Errors
/// [`Error::Data`] naming the file when it cannot be read or is malformed.
pub fn read_csv_every(path: &Path, map: &ColumnMap, step: usize) -> Result<DamperRecord, Error> {
    let name = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|e| mrdamp_core::read_failure(&name, &e))?;
    parse_csv_every(std::io::BufReader::with_capacity(1 << 16, file), &name, map, step)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::{Units, parse_csv};

    /// The bits of every channel and of the time base.
    fn bits(r: &DamperRecord) -> Vec<u64> {
        let mut out = vec![r.dt.to_bits(), r.t0.to_bits(), r.len() as u64];
        for c in [&r.x, &r.xdot, &r.voltage, &r.force].into_iter().chain(r.temperature.as_ref()) {
            out.extend(c.iter().map(|v| v.to_bits()));
        }
        out
    }

    /// The streamed reader and the whole-text reader agree bit for bit (or on the error).
    fn agree(text: &str, map: &ColumnMap, step: usize) {
        let whole = parse_csv(text, "a.csv", map).map(|r| r.subsample(step));
        let streamed = parse_csv_every(text.as_bytes(), "a.csv", map, step);
        match (whole, streamed) {
            (Ok(a), Ok(b)) => {
                assert_eq!(bits(&a), bits(&b), "step {step}");
                assert_eq!(a.motion, b.motion);
            }
            (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "step {step}"),
            (a, b) => panic!("step {step}: whole {a:?}, streamed {b:?}"),
        }
    }

    #[test]
    fn the_shipped_dyke_record_reads_the_same_streamed() {
        let path =
            concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/data/dyke-1996/ranran_50_converted.csv");
        let text = std::fs::read_to_string(path).unwrap();
        let map = ColumnMap::of(Units::Dyke);
        for step in [1, 2, 3, 7] {
            agree(&text, &map, step);
        }
        // Without its velocity column (`V` renamed), the velocity is differentiated at the
        // full rate; 74 068 rows leave a last partial block for steps 3 and 7.
        let no_v = text.replacen("\"V\"", "\"W\"", 1);
        for step in [1, 2, 3, 7] {
            agree(&no_v, &map, step);
        }
        let r = read_csv_every(Path::new(path), &map, 3).unwrap();
        assert_eq!(bits(&r), bits(&parse_csv(&text, "a.csv", &map).unwrap().subsample(3)));
    }

    #[test]
    fn edge_cases_agree() {
        let si = ColumnMap::of(Units::Si);
        let rows = |n: usize, extra: &str| {
            let mut s = format!("t,x,voltage,force{extra}\n");
            for k in 0..n {
                let t = k as f64 * 1e-3;
                let x = 0.01 * (t * 37.0).sin() + 1e-4 * (k % 3) as f64;
                s.push_str(&format!("{t},{x},1,{}{}\n", 1e4 * x, if extra.is_empty() { "" } else { ",25" }));
            }
            s
        };
        // Around the fewest rows a record may have (`MIN_RECORD_SAMPLES`).
        for n in [2, 99, 100, 101, 102, 103, 104, 105, 106, 109, 110] {
            for step in [1, 2, 3, 4, 5, 9] {
                agree(&rows(n, ""), &si, step);
                agree(&rows(n, ",temperature"), &si, step);
            }
        }
        // A BOM, CRLF, comments and blank lines; a mean spacing unlike the first.
        let mut text = String::from("\u{feff}# note\r\nt,x,voltage,force\r\n\r\n");
        for k in 0..100 {
            let t = if k == 1 { 0.0010000005 } else { k as f64 * 1e-3 };
            let mid = if k == 50 { "# mid\r\n" } else { "" };
            text.push_str(&format!("{mid}{t},{},1,{}\r\n", 0.001 * (k % 4) as f64, k % 5));
        }
        for step in [1, 2, 3] {
            agree(&text, &si, step);
        }
        assert!(parse_csv(&rows(100, ""), "a.csv", &si).is_ok() && parse_csv(&text, "a.csv", &si).is_ok());
        // A constant channel is refused, and one that varies only on rows decimation drops
        // is not: every row is checked.
        let force = |f: &dyn Fn(usize) -> String| {
            let mut s = String::from("t,x,voltage,force\n");
            (0..100).for_each(|k| {
                s.push_str(&format!("{},{},1,{}\n", k as f64 * 1e-3, 0.001 * (k % 4) as f64, f(k)))
            });
            s
        };
        for step in [1, 2, 3] {
            agree(&force(&|_| "7".into()), &si, step);
            agree(&force(&|k| if k == 1 { "8".into() } else { "7".into() }), &si, step);
        }
        // Errors, also in rows that decimation drops.
        for bad in [
            "",
            "# only a comment\n",
            "t,x,voltage\n0,0,0\n",
            "t,x,voltage,force\n0,0,1,1\n",
            "t,x,voltage,force\n0,0,1,1\n0.001,z,1,1\n0.002,0,1,1\n",
            "t,x,voltage,force\n0,0,1,1\n0.001,0,1,1,5\n0.002,0,1,1\n",
            "t,x,voltage,force\n0,0,1,1\n0.001,0,1,1\n0.0035,0,1,1\n",
            "t,x,voltage,force\n0,0,1,1\n0.001,0,1,1\n0.0005,0,1,1\n",
            "t,x,voltage,force\n0,0,-50,1\n0.001,0,1,1\n",
            "t,x,voltage,force\n0,0,1,1\n0.001,1e300,1,1\n0.002,0,1,1\n",
            "t,x,voltage,force,x\n0,0,1,1,1\n0.001,0,1,1,1\n",
            "t,x,voltage,force\n0,0,1,1\n1e-320,0,1,1\n",
            "t,x,voltage,force\n0,0,1,1\n1e5,0,1,1\n",
        ] {
            for step in [1, 2, 3] {
                agree(bad, &si, step);
            }
        }
        let dyke = ColumnMap::of(Units::Dyke);
        // With its rate, `t` need only increase; the rate's interval is within its range.
        let rated = |fs: &str, last: &str| {
            let mut s = String::from("\"t\",\"D\",\"Y\",\"fs\",\"V\",\"F\",\n");
            for k in 0..100 {
                let t = k as f64 * 1e-3 + if k % 3 == 1 { 5e-4 } else { 0.0 };
                let fs = if k == 0 { fs } else { "" };
                s.push_str(&format!("{t},{},2,{fs},{},{},\n", k % 3, k % 2, 5 + k % 7));
            }
            s + last
        };
        for step in [1, 2] {
            agree(&rated("1000", "0.2,1,2,,1,5,\n"), &dyke, step);
            agree(&rated("1000", "0.0024,1,2,,1,5,\n"), &dyke, step);
            agree(&rated("1e300", ""), &dyke, step);
        }
        assert!(parse_csv(&rated("1000", "0.2,1,2,,1,5,\n"), "a.csv", &dyke).is_ok());
        assert!(parse_csv(&force(&|k| if k == 1 { "8".into() } else { "7".into() }), "a.csv", &si).is_ok());
    }

    #[test]
    fn a_read_error_names_the_file_and_line() {
        let bytes = b"t,x,voltage,force\n0,0,1,1\n0.001,\xff,1,1\n";
        let e = parse_csv_every(&bytes[..], "a.csv", &ColumnMap::of(Units::Si), 1).unwrap_err().to_string();
        assert!(e.contains("a.csv") && e.contains("line 3: cannot read"), "{e}");
        let e =
            read_csv_every(Path::new("/nonexistent/mrdamp.csv"), &ColumnMap::of(Units::Si), 1).unwrap_err();
        assert!(e.to_string().contains("cannot read"), "{e}");
    }
}
