//! `chebyshev fit --set dyke` and `chebyshev validate --set dyke` report saturated samples
//! (`data_quality`), warn on stderr and leave them out of the least squares and the figures
//! unless `--keep-saturated`: on a slice of the shipped Dyke record with its force clipped.

use std::path::Path;

use serde_json::Value;

use crate::common::*;

/// Clipping level (N): the first 3000 rows swing between about −1700 and +1560 N.
const LIMIT: f64 = 500.0;

/// The first 3000 rows of the shipped record, the force `F` (column 7) clipped at
/// [`LIMIT`]; and the clipped force of the rows `chebyshev fit` keeps (every third).
fn clipped() -> (String, Vec<f64>) {
    let text =
        std::fs::read_to_string(repo().join("fixtures/data/dyke-1996/ranran_50_converted.csv")).unwrap();
    let mut lines = text.lines();
    let mut out = format!("{}\n", lines.next().unwrap());
    let mut kept = Vec::new();
    for (k, line) in lines.take(3000).enumerate() {
        let mut f: Vec<String> = line.split(',').map(String::from).collect();
        let force = f[6].parse::<f64>().unwrap().min(LIMIT);
        f[6] = format!("{force}");
        out.push_str(&f.join(","));
        out.push('\n');
        if k % 3 == 0 {
            kept.push(force);
        }
    }
    (out, kept)
}

/// The runs `(first sample, samples)` of at least 8 at [`LIMIT`] in `force` (the default
/// rule, written out).
fn runs(force: &[f64]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut k = 0;
    while k < force.len() {
        let run = force[k..].iter().take_while(|&&f| f == LIMIT).count();
        if run >= 8 {
            out.push((k, run));
        }
        k += run.max(1);
    }
    out
}

fn saturated(force: &[f64]) -> usize {
    runs(force).iter().map(|r| r.1).sum()
}

fn fit(dir: &Path, out: &str, extra: &[&str]) -> (Value, String) {
    let mut args = vec!["chebyshev", "fit", "--set", "dyke", "--data", "clip.csv", "--terms", "6x6x2"];
    args.extend_from_slice(&["--out", out]);
    args.extend_from_slice(extra);
    let o = run_in(dir, &args);
    stdout_ok(&o);
    let fit: Value = serde_json::from_str(&std::fs::read_to_string(dir.join(out)).unwrap()).unwrap();
    (fit, String::from_utf8(o.stderr).unwrap())
}

#[test]
fn a_clipped_force_is_reported_and_left_out_of_the_dyke_fit() {
    let dir = tempdir();
    let (text, kept) = clipped();
    write(dir.path(), "clip.csv", &text);
    let split = (kept.len() as f64 * 2.0 / 3.0).round() as usize;
    let (train, validation) = kept.split_at(split);
    let expected = saturated(train);
    assert!(expected > 100, "the slice clips {expected} training samples");

    let (excluded, err) = fit(dir.path(), "fit.json", &[]);
    let q = &excluded["data_quality"];
    assert_eq!(q["saturated_samples"], expected, "{q}");
    assert_eq!((q["samples"].as_u64(), q["saturated_excluded"].as_bool()), (Some(split as u64), Some(true)));
    // Every run, with its times on the decimated grid (t0 = 0, dt = 3/3004.8 s).
    let dt = 3.0 / 3004.8;
    let reported: Vec<(usize, usize)> = q["saturated"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            assert_eq!((r["channel"].as_str(), r["value"].as_f64()), (Some("force"), Some(LIMIT)), "{r}");
            let (start, end) = (r["start"].as_f64().unwrap(), r["end"].as_f64().unwrap());
            let n = r["samples"].as_u64().unwrap() as usize;
            assert!(((end - start) / dt - (n - 1) as f64).abs() < 1e-6, "{r}");
            ((start / dt).round() as usize, n)
        })
        .collect();
    assert_eq!(reported, runs(train));
    let first = &q["saturated"][1];
    let (start, end) = (first["start"].as_f64().unwrap(), first["end"].as_f64().unwrap());
    assert!(start > 0.0 && end > start);
    let interval = format!("({start:.4}–{end:.4} s)");
    let warned = err.lines().find(|l| l.contains("`force`") && l.contains(&interval));
    assert!(warned.is_some_and(|l| l.starts_with("warning:")), "no warning naming {interval}: {err}");
    assert!(err.contains(&format!("{expected} of {split} samples are saturated")), "{err}");

    let (kept_all, err) = fit(dir.path(), "kept.json", &["--keep-saturated"]);
    assert_eq!(kept_all["data_quality"]["saturated_samples"], expected);
    assert_eq!(kept_all["data_quality"]["saturated_excluded"], false);
    assert!(err.contains("they are kept"), "{err}");
    assert_ne!(excluded["series"], kept_all["series"], "leaving the clipped rows out changes the fit");

    // The validation split is assessed and scored on its own.
    let validate = |fit: &str, extra: &[&str]| {
        let mut args = vec!["chebyshev", "validate", "--fit", fit, "--set", "dyke"];
        args.extend_from_slice(extra);
        let o = run_in(dir.path(), &args);
        (json(&o), String::from_utf8(o.stderr).unwrap())
    };
    let (v, err) = validate("fit.json", &[]);
    let vq = &v["data_quality"];
    let expected = saturated(validation);
    assert!(expected > 0, "the validation split clips too");
    assert_eq!(vq["saturated_samples"], expected, "{v}");
    assert_eq!(
        (vq["samples"].as_u64(), vq["saturated_excluded"].as_bool()),
        (Some(validation.len() as u64), Some(true))
    );
    assert!(err.contains("(validation split)") && err.contains("`force`"), "{err}");
    let (all, _) = validate("fit.json", &["--keep-saturated"]);
    assert_eq!(all["data_quality"]["saturated_excluded"], false);
    assert_ne!(v["nrmse"], all["nrmse"], "the clipped samples are scored with --keep-saturated");
    assert!(v["reference_rms"].as_f64().unwrap() > 0.0);
}

#[test]
fn the_shipped_record_has_no_saturated_samples() {
    let dir = tempdir();
    let out = run_in(dir.path(), &["chebyshev", "fit", "--set", "dyke", "--out", "fit.json"]);
    stdout_ok(&out);
    assert!(!String::from_utf8_lossy(&out.stderr).contains("saturated"));
    let fit: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("fit.json")).unwrap()).unwrap();
    assert_eq!(fit["data_quality"]["saturated_samples"], 0, "{}", fit["data_quality"]);
    assert_eq!(fit["data_quality"]["saturated_excluded"], false);
    let v = json(&run_in(dir.path(), &["chebyshev", "validate", "--fit", "fit.json", "--set", "dyke"]));
    assert_eq!(v["data_quality"]["saturated_samples"], 0);
}

#[test]
fn surface_fits_carry_no_data_quality() {
    let dir = tempdir();
    stdout_ok(&run_in(
        dir.path(),
        &["chebyshev", "fit", "--set", "1", "--terms", "6x6", "--out", "fit.json"],
    ));
    let fit = std::fs::read_to_string(dir.path().join("fit.json")).unwrap();
    assert!(!fit.contains("data_quality"));
    let v = json(&run_in(dir.path(), &["chebyshev", "validate", "--fit", "fit.json", "--set", "1"]));
    assert!(v.get("data_quality").is_none() && v.get("nrmse").is_some(), "{v}");
}

/// A copy of the Dyke record under other column names fits with `--columns` to the same
/// series as the record itself, and the fit remembers the layout, so `validate` reads the
/// copy alike and gives the same figures; without `--columns` the copy is refused naming the
/// missing column, and the flags are refused for the Table 4.2 sets.
#[test]
fn columns_name_a_dyke_copy_s_own_headers() {
    let tmp = tempdir();
    let dir = tmp.path();
    let shipped = repo().join("fixtures/data/dyke-1996/ranran_50_converted.csv");
    let text = std::fs::read_to_string(shipped).unwrap();
    let rows: Vec<&str> = text.lines().take(6001).collect();
    write(dir, "own.csv", &(rows.join("\n") + "\n"));
    let renamed = [r#""time","A","disp","volt","fs","V","load","#]
        .into_iter()
        .chain(rows[1..].iter().copied())
        .collect::<Vec<_>>()
        .join("\n");
    assert!(rows[0].starts_with(r#""t","A","D","Y","fs","V","F""#), "{}", rows[0]);
    write(dir, "renamed.csv", &(renamed + "\n"));
    let fit = |data: &str, out: &str, extra: &[&str]| {
        let mut args =
            vec!["chebyshev", "fit", "--set", "dyke", "--data", data, "--terms", "6x6x2", "--out", out];
        args.extend_from_slice(extra);
        run_in(dir, &args)
    };
    stdout_ok(&fit("own.csv", "own.json", &[]));
    stdout_ok(&fit("renamed.csv", "renamed.json", &["--columns", "time,disp,volt,load"]));
    let read = |name: &str| -> Value {
        serde_json::from_str(&std::fs::read_to_string(dir.join(name)).unwrap()).unwrap()
    };
    let (own, renamed) = (read("own.json"), read("renamed.json"));
    assert_eq!(own["series"], renamed["series"]);
    assert!(own.get("layout").is_none(), "the record's own layout is not written");
    assert_eq!(renamed["layout"]["columns"], serde_json::json!(["time", "disp", "volt", "load"]));
    let validate = |f: &str| stdout_ok(&run_in(dir, &["chebyshev", "validate", "--fit", f, "--set", "dyke"]));
    assert_eq!(validate("own.json"), validate("renamed.json"));

    assert_usage(&fit("renamed.csv", "x.json", &[]), &["renamed.csv", "`t`"]);
    let surface = run_in(dir, &["chebyshev", "fit", "--set", "1", "--columns", "a,b,c,d", "--out", "x.json"]);
    assert_usage(&surface, &["--columns", "--set dyke only"]);
    assert!(!dir.join("x.json").exists());
}
