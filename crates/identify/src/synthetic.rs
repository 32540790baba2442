//! Reference records made by simulating a model under an analytic prescribed motion, for
//! self-checks that do not need the virtual rig.
//!
//! The displacement is a sum of five sinusoids between 0.3 and 3 Hz with seeded phases,
//! scaled to a peak of `amplitude`; the voltage is piecewise constant with seeded levels in
//! [0, 5] V held 0.2–0.8 s each. The model is driven by [`mrdamp_sim::prescribed::drive`]
//! (RK4 with `substeps` steps per sample) at the *exact* `x(t)`, `ẋ(t)` (not the Hermite interpolant the fit
//! uses), so a fit to these records is not an inverse crime. Optional white Gaussian force
//! noise of standard deviation `noise` (N) comes from the stream `identify/synthetic-noise`.

use std::f64::consts::PI;

use mrdamp_core::{Damper, DamperKinematics, Error};
use mrdamp_records::DamperRecord;
use mrdamp_sim::prescribed::{Analytic, DriveSettings, PrescribedMotion, drive};
use rand::Rng;

fn uniform<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Settings of a synthetic record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SyntheticConfig {
    /// Duration (s).
    pub duration: f64,
    /// Sample interval (s).
    pub dt: f64,
    /// Peak displacement (m).
    pub amplitude: f64,
    /// RK4 steps per sample.
    pub substeps: usize,
    /// Force noise standard deviation (N).
    pub noise: f64,
    /// Seed of the motion, voltage and noise streams.
    pub seed: u64,
}

impl Default for SyntheticConfig {
    fn default() -> Self {
        Self { duration: 4.0, dt: 1e-3, amplitude: 0.015, substeps: 40, noise: 0.0, seed: 1 }
    }
}

/// The record of damper `d` under the synthetic program `cfg`.
///
/// # Errors
/// [`Error::InvalidParameter`] for a non-positive duration, interval, amplitude or sub-step
/// count; [`Error::Diverged`] if the model diverges.
pub fn synthetic_record<D: Damper>(d: &D, cfg: &SyntheticConfig) -> Result<DamperRecord, Error> {
    mrdamp_core::ensure_positive("duration", cfg.duration, "s")?;
    mrdamp_core::ensure_positive("dt", cfg.dt, "s")?;
    mrdamp_core::ensure_positive("amplitude", cfg.amplitude, "m")?;
    mrdamp_core::ensure_non_negative("noise", cfg.noise, "N")?;
    if cfg.substeps == 0 {
        return Err(Error::invalid("substeps", 0, "must be >= 1"));
    }
    let mut rng = mrdamp_signal::stream(cfg.seed, "identify/synthetic-motion");
    let freqs = [0.3, 0.7, 1.3, 2.1, 3.0];
    let phases: Vec<f64> = freqs.iter().map(|_| 2.0 * PI * uniform(&mut rng)).collect();
    let n = (cfg.duration / cfg.dt).round() as usize + 1;
    let raw = |t: f64| -> (f64, f64) {
        freqs.iter().zip(&phases).fold((0.0, 0.0), |(x, v), (f, p)| {
            let w = 2.0 * PI * f;
            (x + (w * t + p).sin() - p.sin(), v + w * (w * t + p).cos())
        })
    };
    let peak = (0..n).map(|k| raw(k as f64 * cfg.dt).0.abs()).fold(0.0f64, f64::max).max(1e-12);
    let g = cfg.amplitude / peak;
    let kin = |t: f64| {
        let (x, v) = raw(t);
        DamperKinematics { x: g * x, xdot: g * v }
    };
    let mut vr = mrdamp_signal::stream(cfg.seed, "identify/synthetic-voltage");
    let mut voltage = Vec::with_capacity(n);
    while voltage.len() < n {
        let level = (5.0 * uniform(&mut vr) * 4.0).round() / 4.0;
        let hold = ((0.2 + 0.6 * uniform(&mut vr)) / cfg.dt).round() as usize;
        voltage.extend(std::iter::repeat_n(level, hold.max(1)));
    }
    voltage.truncate(n);
    let mut noise = mrdamp_signal::stream(cfg.seed, "identify/synthetic-noise");
    let motion = Analytic {
        trajectory: |t: f64| {
            let q = kin(t);
            (q.x, q.xdot)
        },
        t0: 0.0,
        dt: cfg.dt,
    };
    let s0 = d.rest_state(kin(0.0).x, voltage[0]);
    let settings =
        DriveSettings { t0: 0.0, dt: cfg.dt, substeps: cfg.substeps, divergence_limit: f64::INFINITY };
    let mut force = drive(d, &motion, &voltage, settings, s0)?.force;
    for f in &mut force {
        *f += cfg.noise * mrdamp_signal::standard_normal(&mut noise);
    }
    let (x, xdot) = (0..n).map(|k| motion.sample(k)).map(|q| (q.x, q.xdot)).unzip();
    DamperRecord::new(cfg.dt, 0.0, x, Some(xdot), voltage, force)
}
