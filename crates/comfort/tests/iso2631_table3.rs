#![allow(clippy::unwrap_used)]
//! The weightings against ISO 2631-1:1997 Table 3 ("Principal frequency weightings in
//! one-third octaves"): the factors ×1000 at the one-third-octave bands. The printed values
//! are those of the Annex A functions at the *nominal* centre frequencies (0.125, 0.16, …
//! Hz; at the exact centres 10^(x/10) Hz the steep low-frequency flank differs by up to
//! 1.5 %, e.g. Wk 49.3 instead of 48.6 at 0.1259 Hz), so that is where they are compared.

use mrdamp_comfort::{Weighting, WeightingFilter};

/// Table 3, Wk, bands x = −10 (0.1 Hz) … 19 (80 Hz), factors ×1000 as printed.
const WK: [&str; 30] = [
    "31.2", "48.6", "79.0", "121", "182", "263", "352", "418", "459", "477", "482", "484", "494", "531",
    "631", "804", "967", "1039", "1054", "1036", "988", "902", "768", "636", "513", "405", "314", "246",
    "186", "132",
];
/// Table 3, Wd, bands x = −10 (0.1 Hz) … 19 (80 Hz), factors ×1000 as printed.
const WD: [&str; 30] = [
    "62.4", "97.3", "158", "243", "365", "530", "713", "853", "944", "992", "1011", "1008", "968", "890",
    "776", "642", "512", "409", "323", "253", "212", "161", "125", "100", "80.0", "63.2", "49.4", "38.8",
    "29.5", "21.1",
];
/// Table 3, Wf, bands x = −17 (0.02 Hz) … 6 (4 Hz), factors ×1000 as printed.
const WF: [&str; 24] = [
    "24.2", "37.7", "59.7", "97.1", "157", "267", "461", "695", "895", "1006", "992", "854", "619", "384",
    "224", "116", "53.0", "23.5", "9.98", "3.77", "1.55", "0.64", "0.25", "0.097",
];

/// The nominal one-third-octave centre frequencies (Hz) from 0.02 to 80 Hz.
const NOMINAL: [f64; 37] = [
    0.02, 0.025, 0.0315, 0.04, 0.05, 0.063, 0.08, 0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8,
    1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0,
    80.0,
];

/// `(nominal centre frequency (Hz), printed factor, one unit of its last printed digit)`.
fn table(weighting: Weighting) -> Vec<(f64, f64, f64)> {
    let (rows, first): (&[&str], usize) = match weighting {
        Weighting::Wk => (&WK, 7),
        Weighting::Wd => (&WD, 7),
        Weighting::Wf => (&WF, 0),
    };
    rows.iter()
        .zip(&NOMINAL[first..])
        .map(|(text, f)| {
            let decimals = text.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
            (*f, text.parse::<f64>().unwrap() / 1000.0, 10f64.powi(-decimals) / 1000.0)
        })
        .collect()
}

/// Wd at 10 Hz: Table 3 as we have it prints 212, but the Annex A function gives 201.7, and
/// so do its neighbours (253 at 8 Hz and 161 at 12.5 Hz are a 1/f slope, a factor 1.26 per
/// third octave: 253/1.26 = 201). Taken as a misprint and checked apart.
const WD_10_HZ_PRINTED: f64 = 0.212;

#[test]
fn analogue_weightings_round_to_every_printed_factor() {
    // Table 3 holds the Annex A functions to three significant figures: our |W| must agree
    // within one unit of the last printed digit (two values, Wk 484 at 1.25 Hz and 768 at
    // 16 Hz, are 0.55 and 0.70 units from ours, so "rounds to" would be too strict by a hair).
    for w in Weighting::ALL {
        let mut worst: (f64, f64) = (0.0, 0.0);
        for (f, printed, unit) in table(w) {
            let ours = w.magnitude(f);
            if w == Weighting::Wd && f == 10.0 {
                assert_eq!(printed, WD_10_HZ_PRINTED);
                assert!((ours - 0.2017).abs() < 1e-4 && (ours - 0.253 / 1.2589).abs() < 0.002, "{ours}");
                continue;
            }
            if (ours / printed - 1.0).abs() > worst.1.abs() {
                worst = (f, ours / printed - 1.0);
            }
            assert!((ours - printed).abs() <= unit * 1.0001, "{w} at {f} Hz: {ours} vs {printed}");
        }
        eprintln!(
            "{w}: analogue vs ISO 2631-1 Table 3, max deviation {:+.3} % at {} Hz",
            100.0 * worst.1,
            worst.0
        );
    }
}

#[test]
fn digital_weightings_at_1_ms_match_the_table_within_2_percent() {
    // dt = 1 ms, the engine's controller interval. The deviation is the bilinear warping
    // (largest at 80 Hz, where the 12.5 Hz transition and the 100 Hz band limit are read at
    // warped frequencies) plus the table's rounding: within 2 % (0.17 dB) up to 80 Hz and
    // 0.5 % (0.04 dB) beyond the printed rounding up to 31.5 Hz, where a body and seat respond.
    for w in Weighting::ALL {
        let filter = WeightingFilter::new(w, 1e-3).unwrap();
        let mut worst: (f64, f64) = (0.0, 0.0);
        for (f, printed, _) in table(w) {
            if w == Weighting::Wd && f == 10.0 {
                continue;
            }
            let d = filter.magnitude(f) / printed - 1.0;
            if d.abs() > worst.1.abs() {
                worst = (f, d);
            }
        }
        eprintln!(
            "{w}: digital (dt = 1 ms) vs ISO 2631-1 Table 3, max deviation {:+.3} % ({:+.4} dB) at {:.3} Hz",
            100.0 * worst.1,
            20.0 * (1.0 + worst.1).log10(),
            worst.0
        );
        assert!(worst.1.abs() < 0.02, "{w}: {worst:?}");
        for (f, printed, unit) in table(w) {
            if f <= 31.5 && !(w == Weighting::Wd && f == 10.0) {
                // 0.5 % beyond the printed rounding (Wf's smallest entries have 2 digits).
                assert!((filter.magnitude(f) - printed).abs() < unit + 0.005 * printed, "{w} at {f} Hz");
            }
        }
    }
}

#[test]
fn digital_matches_analogue_and_converges_with_the_sample_interval() {
    // The warping error is O((π f dt)²): halving dt divides it by ≈ 4. At 1 ms: ≤ 1.5 % up
    // to 80 Hz and ≤ 0.3 % up to 31.5 Hz, for every weighting.
    let error = |w: Weighting, dt: f64, f_max: f64| {
        let filter = WeightingFilter::new(w, dt).unwrap();
        table(w)
            .iter()
            .filter(|(f, _, _)| *f <= f_max)
            .map(|(f, _, _)| (filter.magnitude(*f) / w.magnitude(*f) - 1.0).abs())
            .fold(0.0, f64::max)
    };
    for w in Weighting::ALL {
        let (e1, e2, low) = (error(w, 1e-3, 80.0), error(w, 5e-4, 80.0), error(w, 1e-3, 31.5));
        eprintln!(
            "{w} digital vs analogue: {:.4} % (0.02/0.1-80 Hz) at 1 ms, {:.4} % at 0.5 ms; {:.4} % up to 31.5 Hz at 1 ms",
            100.0 * e1,
            100.0 * e2,
            100.0 * low
        );
        assert!(e1 < 0.015 && low < 0.003, "{w}: {e1} {low}");
        if w != Weighting::Wf {
            assert!((3.0..5.0).contains(&(e1 / e2)), "{w}: {e1} {e2}");
        }
    }
}

#[test]
fn sines_give_the_weighting_times_amplitude_over_root_2() {
    // a_w of A·sin(2πft) in steady state is |W(f)|·A/√2. The filter starts from rest, so the
    // first half of the record (≥ 20 slowest time constants) is discarded; the rest holds a
    // whole number of periods. Tolerance 1.5 % (the digital-vs-analogue bound above).
    let cases = [
        (Weighting::Wk, 1e-3, [0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 31.5, 63.0]),
        (Weighting::Wd, 1e-3, [0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 31.5, 63.0]),
        (Weighting::Wf, 1e-2, [0.05, 0.1, 0.16, 0.25, 0.4, 0.63, 1.0, 2.0]),
    ];
    let amplitude = 1.7;
    for (w, dt, freqs) in cases {
        let filter = WeightingFilter::new(w, dt).unwrap();
        for f in freqs {
            let settle: f64 = if w == Weighting::Wf { 200.0 } else { 20.0 };
            let periods = (settle * f).ceil();
            let n = (2.0 * periods / f / dt).round() as usize;
            let x: Vec<f64> =
                (0..n).map(|k| amplitude * (2.0 * std::f64::consts::PI * f * k as f64 * dt).sin()).collect();
            let y = filter.apply(&x);
            let tail = &y[n / 2..];
            let a_w = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt();
            let expected = w.magnitude(f) * amplitude / 2f64.sqrt();
            assert!((a_w / expected - 1.0).abs() < 0.015, "{w} at {f} Hz: {a_w} vs {expected}");
            // Against the digital response the steady state is exact up to the finite record.
            assert!(
                (a_w / (filter.magnitude(f) * amplitude / 2f64.sqrt()) - 1.0).abs() < 1e-4,
                "{w} at {f} Hz"
            );
        }
    }
}

#[test]
fn sample_interval_is_checked() {
    let e = WeightingFilter::new(Weighting::Wk, 0.01).unwrap_err().to_string();
    assert!(e.starts_with("dt = 0.01: must be within (0, 0.0025] s for wk"), "{e}");
    assert!(WeightingFilter::new(Weighting::Wk, 0.0).is_err());
    assert!(WeightingFilter::new(Weighting::Wf, 0.01).is_ok());
    assert_eq!("WK".parse::<Weighting>().unwrap(), Weighting::Wk);
    assert!("wb".parse::<Weighting>().unwrap_err().to_string().contains("must be one of wk, wd, wf"));
}
