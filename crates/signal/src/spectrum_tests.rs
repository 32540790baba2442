#![allow(clippy::unwrap_used)]

use super::*;
use crate::{rng::standard_normal, std_dev, stream};
use std::f64::consts::PI;

fn sine(n: usize, dt: f64, amp: f64, f: f64, offset: f64) -> Vec<f64> {
    (0..n).map(|i| offset + amp * (2.0 * PI * f * i as f64 * dt).sin()).collect()
}

#[test]
fn unit_sine_gives_its_amplitude_at_its_bin() {
    // 1000 samples at 1 ms: 1 Hz bins; a 7 Hz sine of amplitude 0.3 on a 0.1 offset.
    let (n, dt) = (1000, 1e-3);
    let x = sine(n, dt, 0.3, 7.0, 0.1);
    let (f, m) = fft_magnitude(&x, dt).unwrap();
    assert_eq!(f.len(), n / 2 + 1);
    assert!((f[7] - 7.0).abs() < 1e-12 && (f[500] - 500.0).abs() < 1e-9);
    // Exact up to FFT round-off (~1e-15 · N).
    assert!((m[7] - 0.3).abs() < 1e-12, "{}", m[7]);
    assert!((m[0] - 0.1).abs() < 1e-12, "{}", m[0]);
    let others = m.iter().enumerate().filter(|(k, _)| *k != 0 && *k != 7).map(|(_, v)| *v);
    assert!(others.fold(0.0, f64::max) < 1e-12);
}

#[test]
fn nyquist_cosine_is_not_doubled() {
    // x = A cos(π i) alternates ±A: all its energy is in the single Nyquist bin.
    let x: Vec<f64> = (0..64).map(|i| if i % 2 == 0 { 0.5 } else { -0.5 }).collect();
    let (_, m) = fft_magnitude(&x, 0.01).unwrap();
    assert!((m[32] - 0.5).abs() < 1e-12, "{}", m[32]);
}

#[test]
fn fft_rejects_bad_input() {
    assert!(fft_magnitude(&[], 1e-3).is_err());
    assert!(fft_magnitude(&[1.0, 2.0], 0.0).is_err());
    assert!(fft_magnitude(&[1.0, 2.0], f64::NAN).is_err());
}

#[test]
fn welch_integral_equals_windowed_mean_square_exactly() {
    // The Parseval identity behind the density scaling, exact up to round-off for any data:
    // Σ P_k Δf = mean over segments of Σ w²(x − x̄)² / Σ w².
    let mut r = stream(11, "welch-identity");
    let x: Vec<f64> = (0..1000).map(|_| standard_normal(&mut r) + 3.0).collect();
    let (seg, ov, dt) = (256, 128, 2e-3);
    let (f, p) = welch_psd(&x, dt, seg, ov).unwrap();
    let df = f[1] - f[0];
    assert!((df - 1.0 / (seg as f64 * dt)).abs() < 1e-12);
    let integral: f64 = p.iter().sum::<f64>() * df;
    let w = hann(seg);
    let w2: f64 = w.iter().map(|v| v * v).sum();
    let mut expect = 0.0;
    let mut count = 0;
    let mut s = 0;
    while s + seg <= x.len() {
        let part = &x[s..s + seg];
        let m = part.iter().sum::<f64>() / seg as f64;
        expect += part.iter().zip(&w).map(|(v, wi)| (wi * (v - m)).powi(2)).sum::<f64>() / w2;
        count += 1;
        s += seg - ov;
    }
    expect /= count as f64;
    assert_eq!(count, 6); // starts 0, 128, …, 640 (640 + 256 ≤ 1000 < 768 + 256)
    assert!((integral - expect).abs() < 1e-12 * expect, "{integral} vs {expect}");
}

#[test]
fn welch_integral_approximates_variance_of_white_noise() {
    // White noise of standard deviation 2 (variance 4), N = 2¹⁶ samples at 1 ms.
    // The estimate is an average of ~N squared samples (the 50 % overlapped Hann segments
    // recover most of the independent information): its relative standard error is about
    // sqrt(2/N)·1.1 ≈ 0.006, so 3 % is ≈ 5 standard errors, and a scaling slip (factor 2 in
    // the one-sided fold, a missing dt, a window normalised by Σw instead of Σw²) fails.
    let mut r = stream(12, "welch-white");
    let n = 1 << 16;
    let x: Vec<f64> = (0..n).map(|_| 2.0 * standard_normal(&mut r)).collect();
    let dt = 1e-3;
    let (f, p) = welch_psd(&x, dt, 1024, 512).unwrap();
    let integral: f64 = p.iter().sum::<f64>() * (f[1] - f[0]);
    let var = std_dev(&x).powi(2);
    assert!((integral / var - 1.0).abs() < 0.03, "integral {integral}, variance {var}");
    // White noise: one-sided level 2σ²·dt = 8e-3 units²/Hz, away from DC (mean removed).
    let level = p[10..500].iter().sum::<f64>() / 490.0;
    assert!((level / 8e-3 - 1.0).abs() < 0.03, "level {level}");
}

#[test]
fn welch_finds_a_sine_and_its_power() {
    // A 50 Hz sine of amplitude 1 (power 1/2) at 1 ms, segments of 500 samples (2 Hz bins):
    // the Hann main lobe spans bins 24..=26 and holds essentially all of the power
    // (a periodic Hann's power outside ±1 bin of an on-bin tone is zero).
    let (n, dt) = (10_000, 1e-3);
    let x = sine(n, dt, 1.0, 50.0, 0.0);
    let (f, p) = welch_psd(&x, dt, 500, 250).unwrap();
    let kmax = (0..p.len()).max_by(|&a, &b| p[a].total_cmp(&p[b])).unwrap();
    assert!((f[kmax] - 50.0).abs() < 1e-9);
    let lobe: f64 = p[24..=26].iter().sum::<f64>() * (f[1] - f[0]);
    assert!((lobe - 0.5).abs() < 1e-9, "lobe power {lobe}");
}

#[test]
fn welch_rejects_bad_segments() {
    let x = vec![0.0; 100];
    assert!(welch_psd(&x, 1e-3, 1, 0).is_err());
    assert!(welch_psd(&x, 1e-3, 101, 0).is_err());
    assert!(welch_psd(&x, 1e-3, 50, 50).is_err());
    assert!(welch_psd(&x, -1.0, 50, 0).is_err());
    assert!(welch_psd(&x, 1e-3, 100, 0).is_ok());
}

#[test]
fn cosine_series_matches_the_direct_sum() {
    // Three harmonics (DC included) against the sum written out; round-off only (1e-12).
    let (amps, phases, n) = ([0.3, 1.0, 0.25, 0.5], [0.4, -1.2, 2.0, 0.7], 64);
    let x = cosine_series(&amps, &phases, n).unwrap();
    for (j, xj) in x.iter().enumerate() {
        let direct: f64 = (0..4)
            .map(|k| amps[k] * (2.0 * std::f64::consts::PI * (k * j) as f64 / n as f64 + phases[k]).cos())
            .sum();
        assert!((xj - direct).abs() < 1e-12, "j = {j}: {xj} vs {direct}");
    }
    assert!(cosine_series(&[1.0; 33], &[0.0; 33], 64).is_err());
    assert!(cosine_series(&[1.0; 32], &[0.0; 31], 64).is_err());
    assert!(cosine_series(&[f64::NAN], &[0.0], 64).is_err());
    assert!(cosine_series(&[1.0], &[0.0], 1).is_err());
}
