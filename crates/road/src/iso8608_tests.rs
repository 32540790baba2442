#![allow(clippy::unwrap_used)]
//! Tests of the ISO 8608 road; spatial frequency in cycles/m throughout.

use super::*;
use crate::{Iso8608Class, Iso8608Profile, Tracks};
use mrdamp_signal::{rms, std_dev, welch_psd};

/// Seeds averaged by the statistical tests.
const SEEDS: std::ops::Range<u64> = 1..9;

#[test]
fn class_values_follow_16_times_4_to_the_k() {
    let expected = [16.0, 64.0, 256.0, 1024.0, 4096.0, 16_384.0, 65_536.0, 262_144.0];
    for (c, e) in Iso8608Class::ALL.iter().zip(expected) {
        assert!((c.gd_n0() / (e * 1e-6) - 1.0).abs() < 1e-15, "{c:?}");
    }
    let c = Iso8608Profile::of_class(Iso8608Class::C);
    // G_d(n0) at n0, and the n^-2 slope: 4× smaller at 2·n0.
    assert!((c.psd(0.1) - 256e-6).abs() < 1e-18);
    assert!((c.psd(0.2) - 64e-6).abs() < 1e-18);
    // ∫ Gd n0² n^-2 dn = Gd n0² (1/a − 1/b).
    let v = 256e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83);
    assert!((c.band_variance() / v - 1.0).abs() < 1e-12);
    let w1 = Iso8608Profile::custom(1e-4, 1.0);
    assert!((w1.band_variance() - 1e-4 * 0.1 * (2.83f64 / 0.011).ln()).abs() < 1e-15);
}

#[test]
fn text_forms_parse_validate_and_round_trip() {
    let c: Iso8608Profile = "C".parse().unwrap();
    assert_eq!(c, Iso8608Profile::of_class(Iso8608Class::C));
    assert_eq!("c".parse::<Iso8608Profile>().unwrap(), c);
    let u: Iso8608Profile = "gd=2.56e-4,w=2.5,n_min=0.02,tracks=independent".parse().unwrap();
    assert_eq!((u.class, u.gd_n0, u.waviness, u.n_min), (None, 2.56e-4, 2.5, 0.02));
    assert_eq!(u.tracks, Tracks::Independent);
    for p in [c, u, "D,length=4096,n_max=5".parse().unwrap()] {
        assert_eq!(p.to_string().parse::<Iso8608Profile>().unwrap(), p, "{p}");
        let json = serde_json::to_string(&p).unwrap();
        assert_eq!(serde_json::from_str::<Iso8608Profile>(&json).unwrap(), p);
    }
    assert_eq!(serde_json::to_string(&c).unwrap(), r#""C""#);
    let err = |s: &str| s.parse::<Iso8608Profile>().unwrap_err().to_string();
    assert!(err("Z").starts_with("iso8608 class = Z: must be one of A, B"), "{}", err("Z"));
    assert!(err("C,gd=1e-4").contains("applies only to a user profile"), "{}", err("C,gd=1e-4"));
    assert!(err("w=2").starts_with("gd = missing"), "{}", err("w=2"));
    assert!(err("gd=-1").starts_with("gd = -1: must be finite and > 0"), "{}", err("gd=-1"));
    assert!(err("C,n_min=0").starts_with("n_min = 0: must be within [0.001, 10)"), "{}", err("C,n_min=0"));
    assert!(err("C,n_max=20").starts_with("n_max = 20: must be within (0.011, 10]"), "{}", err("C,n_max=20"));
    assert!(err("C,n_min=3").starts_with("n_max = 2.83"), "{}", err("C,n_min=3"));
    assert!(err("C,length=10").starts_with("length = 10"), "{}", err("C,length=10"));
    assert!(err("C,speed=3").starts_with("iso8608 key = speed"), "{}", err("C,speed=3"));
    assert!(err("C,tracks=coherent").starts_with("tracks = coherent"), "{}", err("C,tracks=coherent"));
    assert!(c.check_distance(4000.0).is_ok());
    assert!(c.check_distance(9000.0).unwrap_err().to_string().contains("road length 8192 m"));
}

/// Welch PSD of one period of the left track of class C, 2048 m segments, 50 % overlap.
fn welch_of(seed: u64) -> (Vec<f64>, Vec<f64>) {
    let road = Iso8608Road::new(Iso8608Profile::of_class(Iso8608Class::C), seed).unwrap();
    let track = road.track(Side::Left);
    let seg = (2048.0 / track.spacing()).round() as usize;
    welch_psd(&track.samples(), track.spacing(), seg, seg / 2).unwrap()
}

#[test]
fn welch_psd_over_seeds_is_within_1_db_of_gd_across_the_band() {
    // Welch estimates (cycles/m bins of 1/2048 m⁻¹) averaged over 8 seeds, then averaged in
    // one-third-octave bands n_c·2^(±1/6), n_c = 0.0125·2^(i/3), against the mean of G_d over
    // the same bins. Bands reach to within 3 Welch bins of the band edges (the Hann main lobe
    // is ±2 bins wide, so the estimate there mixes in the empty outside of the band).
    let mut mean = Vec::new();
    let mut freqs = Vec::new();
    for seed in SEEDS {
        let (f, p) = welch_of(seed);
        if mean.is_empty() {
            mean = vec![0.0; p.len()];
            freqs = f;
        }
        mean.iter_mut().zip(&p).for_each(|(m, x)| *m += x / SEEDS.count() as f64);
    }
    let profile = Iso8608Profile::of_class(Iso8608Class::C);
    let dn = freqs[1] - freqs[0];
    let (lo, hi) = (profile.n_min + 3.0 * dn, profile.n_max - 3.0 * dn);
    let mut worst: f64 = 0.0;
    let mut bands = 0;
    for i in 0.. {
        let centre = 0.0125 * 2f64.powf(i as f64 / 3.0);
        let (a, b) = (centre * 2f64.powf(-1.0 / 6.0), centre * 2f64.powf(1.0 / 6.0));
        if b > hi {
            break;
        }
        if a < lo {
            continue;
        }
        let bins: Vec<usize> = (0..freqs.len()).filter(|&k| freqs[k] >= a && freqs[k] < b).collect();
        let est = bins.iter().map(|&k| mean[k]).sum::<f64>() / bins.len() as f64;
        let exact = bins.iter().map(|&k| profile.psd(freqs[k])).sum::<f64>() / bins.len() as f64;
        let db = 10.0 * (est / exact).log10();
        worst = worst.max(db.abs());
        bands += 1;
    }
    eprintln!("ISO 8608 class C: {bands} third-octave bands, max |Welch − Gd| = {worst:.3} dB");
    assert!(bands >= 20, "{bands} bands");
    assert!(worst < 1.0, "max deviation {worst} dB");
}

#[test]
fn rms_matches_the_analytic_band_integral() {
    let profile = Iso8608Profile::of_class(Iso8608Class::C);
    let sigma = profile.band_variance().sqrt();
    // One full period: the lines are orthogonal on the grid, so the variance is Σ A_k²/2,
    // which the per-line integrals make equal to the band integral (round-off only).
    let road = Iso8608Road::new(profile, 1).unwrap();
    let full = std_dev(&road.track(Side::Left).samples());
    assert!((full / sigma - 1.0).abs() < 1e-9, "full period {full} vs {sigma}");
    // What a vehicle sees: 200 s at 20 m/s (4000 m, half a period) sampled at 1 ms through
    // the Hermite interpolation, the mean square pooled over 8 seeds, within 2 %.
    let mut square = 0.0;
    for seed in SEEDS {
        let wheel = Iso8608Road::new(profile, seed).unwrap().wheel(Side::Left, 20.0, 0.0).unwrap();
        let x: Vec<f64> = (0..200_000).map(|k| wheel.excitation(k as f64 * 1e-3).displacement).collect();
        square += rms(&x).powi(2) / SEEDS.count() as f64;
    }
    let error = square.sqrt() / sigma - 1.0;
    eprintln!(
        "ISO 8608 class C: RMS over 8 × 4000 m = {:.5} m vs analytic {sigma:.5} m ({:+.2} %)",
        square.sqrt(),
        100.0 * error
    );
    assert!(error.abs() < 0.02, "RMS error {error}");
}

#[test]
fn one_road_serves_every_speed_and_the_rear_follows_the_front() {
    let road = Iso8608Road::new("B,length=1024".parse().unwrap(), 5).unwrap();
    let slow = road.wheel(Side::Left, 10.0, 0.0).unwrap();
    let fast = road.wheel(Side::Left, 20.0, 0.0).unwrap();
    for t in [0.013, 0.7, 3.3] {
        let (a, b) = (slow.excitation(2.0 * t), fast.excitation(t));
        assert_eq!(a.displacement, b.displacement);
        assert!((b.velocity - 2.0 * a.velocity).abs() < 1e-15 * (1.0 + a.velocity.abs()));
        assert_eq!(a.displacement, road.elevation_at(Side::Left, 20.0 * t));
    }
    let delay = rear_delay(2.5, 20.0).unwrap();
    assert_eq!(delay, 0.125);
    let rear = road.wheel(Side::Left, 20.0, delay).unwrap();
    assert_eq!(rear.excitation(1.125), fast.excitation(1.0));
    // Before the rear wheel reaches the origin it is on the end of the (periodic) road.
    assert_eq!(rear.excitation(0.0).displacement, road.elevation_at(Side::Left, 1024.0 - 2.5));
    assert!(rear_delay(0.0, 20.0).is_err() && rear_delay(2.5, -1.0).is_err());
    assert!(road.wheel(Side::Left, 0.0, 0.0).is_err() && road.wheel(Side::Left, 1.0, -1.0).is_err());
}

#[test]
fn derivatives_are_consistent_with_the_elevation() {
    // Central differences of the interpolated elevation at 1 mm against the slope; the
    // difference error is h²/6·z''' and the Hermite slope error O(spacing³): 1 % of the RMS
    // slope is far above both and far below a wrong factor (2π, V).
    let road = Iso8608Road::new("C,length=512".parse().unwrap(), 2).unwrap();
    let track = road.track(Side::Left);
    let h = 1e-3;
    let s: Vec<f64> = (0..2000).map(|k| 0.2537 * k as f64).collect();
    let slope_rms = rms(&s.iter().map(|&x| track.at(x).slope).collect::<Vec<_>>());
    let curv_rms = rms(&s.iter().map(|&x| track.at(x).curvature).collect::<Vec<_>>());
    for &x in &s {
        let p = track.at(x);
        let fd = (track.elevation_at(x + h) - track.elevation_at(x - h)) / (2.0 * h);
        assert!((fd - p.slope).abs() < 0.01 * slope_rms, "slope at {x}: {fd} vs {}", p.slope);
        let fd2 = (track.at(x + h).slope - track.at(x - h).slope) / (2.0 * h);
        assert!((fd2 - p.curvature).abs() < 0.05 * curv_rms, "curvature at {x}: {fd2} vs {}", p.curvature);
    }
}

#[test]
fn tracks_identical_or_independent_and_seeded() {
    let same = Iso8608Road::new("C,length=1024".parse().unwrap(), 3).unwrap();
    assert_eq!(same.track(Side::Left), same.track(Side::Right));
    let indep = Iso8608Road::new("C,length=1024,tracks=independent".parse().unwrap(), 3).unwrap();
    assert_eq!(indep.track(Side::Left), same.track(Side::Left));
    let (l, r) = (indep.track(Side::Left).samples(), indep.track(Side::Right).samples());
    let corr = l.iter().zip(&r).map(|(a, b)| a * b).sum::<f64>() / (rms(&l) * rms(&r) * l.len() as f64);
    // ≈ 8·1024·2.8 lines with random phases: |correlation| is O(0.1) at most for the
    // low-frequency-dominated profile; identical tracks would give 1.
    assert!(corr.abs() < 0.3, "correlation {corr}");
    assert_eq!(Iso8608Road::new(*same.profile(), 3).unwrap(), same);
    assert_ne!(Iso8608Road::new(*same.profile(), 4).unwrap().track(Side::Left), same.track(Side::Left));
}
