//! Shared test fixtures: a local bump road (the road crate has its own, tested there).
#![allow(dead_code, missing_docs)]

use mrdamp_core::{Excitation, Road};

/// Eq 6.22 at speed `v` (m/s): a = 0.035 m, d = 0.8 m, from t = 0.5 s.
pub struct TestBump(pub f64);

impl Road for TestBump {
    fn excitation(&self, t: f64) -> Excitation {
        let (a, d, t0) = (0.035, 0.8, 0.5);
        let w = 2.0 * std::f64::consts::PI * self.0 / d;
        if t < t0 || t > t0 + d / self.0 {
            return Excitation::default();
        }
        let (s, c) = (w * (t - t0)).sin_cos();
        Excitation { displacement: a * (1.0 - c), velocity: a * w * s, acceleration: a * w * w * c }
    }
    fn name(&self) -> &str {
        "bump"
    }
}

pub fn ptp(x: &[f64]) -> f64 {
    let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    max - min
}
