//! Where chapter-4 test records come from (the ideal Bouc-Wen test or the virtual rig) and
//! the validation programs of Table 4.3.

use std::f64::consts::PI;

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_chebyshev::{SineTest, run_prescribed};
use mrdamp_core::{Error, Result, ensure_positive, ensure_range};
use mrdamp_records::DamperRecord;
use mrdamp_rig::{Program, Rig, RigConfig};
use mrdamp_signal::{band_limited_noise, fnv1a_64, stream};
pub use mrdamp_sim::Sine;
use mrdamp_sim::prescribed::Trajectory;
use serde::{Deserialize, Serialize};

/// The source of the "measured" records.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum Source {
    /// §4.5: the Table 4.1 modified Bouc-Wen model, ideal prescribed motion, no noise.
    BoucWen,
    /// §4.6: the virtual rig (stand-in for the ESH machine) with its load-cell noise, LVDT
    /// quantisation and actuator lag; velocity from the measured displacement by central
    /// differences (the rig has no velocity sensor).
    Rig,
}

impl Source {
    /// `bouc-wen` or `rig`.
    pub fn name(&self) -> &'static str {
        match self {
            Self::BoucWen => "bouc-wen",
            Self::Rig => "rig",
        }
    }
}

/// How to acquire records: the sample interval and the rig's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Acquisition {
    /// Sample interval Δ (s); the rig's `dt` is set to it.
    pub dt: f64,
    /// The virtual rig (used for [`Source::Rig`]); its seed is combined with each test's
    /// name, so every test has its own load-cell noise stream.
    pub rig: RigConfig,
}

impl Default for Acquisition {
    fn default() -> Self {
        Self { dt: 1e-3, rig: RigConfig::default() }
    }
}

impl Acquisition {
    /// One test: displacement `A·sin(2π f t)` (m), command voltage `voltage[k]` (V) held over
    /// each sample. `name` seeds the rig's noise stream for this test.
    pub fn record(&self, source: Source, motion: Sine, voltage: &[f64], name: &str) -> Result<DamperRecord> {
        match source {
            Source::BoucWen => run_prescribed(
                &ModifiedBoucWen::table_4_1(),
                motion,
                voltage,
                self.dt,
                motion.peak_velocity().max(1e-6),
            ),
            Source::Rig => {
                let cfg = RigConfig { dt: self.dt, ..self.rig }.with_seed(self.rig.seed ^ fnv1a_64(name));
                let x: Vec<f64> = (0..voltage.len()).map(|k| motion.at(k as f64 * self.dt).0).collect();
                let rec = Rig::new(cfg)?.run(&Program::new(self.dt, x, voltage.to_vec())?)?;
                // The rig's record carries the velocity differentiated from the measured x.
                Ok(rec.into_record())
            }
        }
    }

    /// A constant-voltage sine test (a Table 4.2 test).
    pub fn sine_test(&self, source: Source, t: &SineTest, name: &str) -> Result<DamperRecord> {
        t.validate()?;
        let motion = Sine { amplitude: t.amplitude, frequency: t.frequency };
        self.record(source, motion, &vec![t.voltage; t.samples(self.dt)], name)
    }
}

/// Velocity (m/s) from displacement samples by central differences (one-sided at the ends).
pub fn central_difference(x: &[f64], dt: f64) -> Vec<f64> {
    mrdamp_records::differentiate(x, dt)
}

/// Amplitude of the GWN in Table 4.3's footnote d (V): ± 2 V.
pub const SET_5_NOISE_PEAK: f64 = 2.0;
/// Band of the GWN in Table 4.3's footnote d (Hz): 0–2 Hz.
pub const SET_5_NOISE_BAND: (f64, f64) = (0.0, 2.0);

/// A validation program of Table 4.3; each lasts [`mrdamp_chebyshev::TIME_SPAN`] = 2 s.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "set")]
pub enum ValidationProgram {
    /// Set 1: `A sin(4πt)` at 1.5 V (2-D).
    #[serde(rename = "1")]
    Set1 {
        /// `A` (m).
        amplitude: f64,
    },
    /// Set 2: `A sin(2kπt)` at 1.5 V (2-D); the thesis prints no amplitude.
    #[serde(rename = "2")]
    Set2 {
        /// `A` (m), our choice (see the chapter's notes).
        amplitude: f64,
        /// `k` (Hz).
        frequency: f64,
    },
    /// Set 3: `A sin(4πt)` at a constant `V` (3-D).
    #[serde(rename = "3")]
    Set3 {
        /// `A` (m).
        amplitude: f64,
        /// `V` (V).
        voltage: f64,
    },
    /// Set 4: `A sin(4πt)`, `v = 2 + 2 sin(2kπt)` (3-D).
    #[serde(rename = "4")]
    Set4 {
        /// `A` (m).
        amplitude: f64,
        /// `k` (Hz).
        frequency: f64,
    },
    /// Set 5: `A sin(4πt)`, `v = GWN(0–2 Hz, ± 2 V) + E`, clamped to [0, 5] V (3-D).
    #[serde(rename = "5")]
    Set5 {
        /// `A` (m).
        amplitude: f64,
        /// `E` (V).
        offset: f64,
        /// Seed of the noise stream `chapter-4/set-5/voltage`.
        seed: u64,
    },
}

/// The programme as the report's tables show it, e.g. `x = 7.0 mm sin(4πt), v = 1.5 V`.
impl std::fmt::Display for ValidationProgram {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let stroke = self.motion();
        let mm = 1e3 * stroke.amplitude;
        let x = if stroke.frequency == 2.0 {
            format!("x = {mm:.1} mm sin(4πt)")
        } else {
            format!("x = {mm:.1} mm sin(2π·{}t)", stroke.frequency)
        };
        match *self {
            Self::Set1 { .. } | Self::Set2 { .. } => {
                write!(f, "{x}, v = {} V", mrdamp_chebyshev::SET_2D_VOLTAGE)
            }
            Self::Set3 { voltage, .. } => write!(f, "{x}, v = {voltage} V"),
            Self::Set4 { frequency, .. } => write!(f, "{x}, v = 2 + 2 sin(2π·{frequency}t) V"),
            Self::Set5 { offset, seed, .. } => {
                let (lo, hi) = SET_5_NOISE_BAND;
                write!(f, "{x}, v = GWN({lo}–{hi} Hz, ± {SET_5_NOISE_PEAK} V) + {offset} V (seed {seed})")
            }
        }
    }
}

impl ValidationProgram {
    /// The Table 4.3 set number.
    pub fn set(&self) -> u8 {
        match self {
            Self::Set1 { .. } => 1,
            Self::Set2 { .. } => 2,
            Self::Set3 { .. } => 3,
            Self::Set4 { .. } => 4,
            Self::Set5 { .. } => 5,
        }
    }

    /// 2 for sets 1–2, 3 for sets 3–5.
    pub fn dim(&self) -> usize {
        if self.set() <= 2 { 2 } else { 3 }
    }

    /// The displacement.
    pub fn motion(&self) -> Sine {
        match *self {
            Self::Set2 { amplitude, frequency } => Sine { amplitude, frequency },
            Self::Set1 { amplitude }
            | Self::Set3 { amplitude, .. }
            | Self::Set4 { amplitude, .. }
            | Self::Set5 { amplitude, .. } => Sine { amplitude, frequency: 2.0 },
        }
    }

    /// Checks the parameters: amplitudes in (0, 0.05] m (the damper's stroke is ± 52 mm),
    /// frequencies in (0, 20] Hz, voltages in [0, 5] V.
    pub fn validate(&self) -> Result<()> {
        let m = self.motion();
        ensure_range("amplitude", m.amplitude, 1e-9, 0.05, "m")?;
        ensure_positive("frequency", m.frequency, "Hz")?;
        ensure_range("frequency", m.frequency, 0.0, 20.0, "Hz")?;
        match *self {
            Self::Set3 { voltage, .. } => ensure_range("voltage", voltage, 0.0, 5.0, "V"),
            Self::Set5 { offset, .. } => ensure_range("offset", offset, 0.0, 5.0, "V"),
            _ => Ok(()),
        }
    }

    /// The command voltage at every sample (V), `round(2 s/dt) + 1` samples.
    pub fn voltage(&self, dt: f64) -> Result<Vec<f64>> {
        self.validate()?;
        let n = (mrdamp_chebyshev::TIME_SPAN / dt).round() as usize + 1;
        let t = |k: usize| k as f64 * dt;
        Ok(match *self {
            Self::Set1 { .. } | Self::Set2 { .. } => vec![mrdamp_chebyshev::SET_2D_VOLTAGE; n],
            Self::Set3 { voltage, .. } => vec![voltage; n],
            Self::Set4 { frequency, .. } => {
                (0..n).map(|k| (2.0 + 2.0 * (2.0 * PI * frequency * t(k)).sin()).clamp(0.0, 5.0)).collect()
            }
            Self::Set5 { offset, seed, .. } => {
                let (lo, hi) = SET_5_NOISE_BAND;
                let mut rng = stream(seed, "chapter-4/set-5/voltage");
                let noise = band_limited_noise(n, dt, lo, hi, SET_5_NOISE_PEAK, &mut rng)?;
                noise.into_iter().map(|e| (e + offset).clamp(0.0, 5.0)).collect()
            }
        })
    }

    /// The reference record of this program from `source`.
    pub fn record(&self, acq: &Acquisition, source: Source) -> Result<DamperRecord> {
        let v = self.voltage(acq.dt)?;
        acq.record(source, self.motion(), &v, &format!("chapter-4/validation/{self:?}"))
    }
}

/// `Ok` when `set` is 1–5.
pub fn check_set(set: u8) -> Result<()> {
    if (1..=5).contains(&set) { Ok(()) } else { Err(Error::invalid("set", set, "must be 1..5 (Table 4.3)")) }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn voltages_follow_table_4_3() {
        let v4 = ValidationProgram::Set4 { amplitude: 0.01, frequency: 2.0 }.voltage(1e-3).unwrap();
        assert_eq!(v4.len(), 2001);
        assert!((v4[125] - 4.0).abs() < 1e-12, "2 + 2 sin(π/2) at t = 0.125 s");
        let v5 = ValidationProgram::Set5 { amplitude: 0.008, offset: 2.5, seed: 1 }.voltage(1e-3).unwrap();
        let (lo, hi) = v5.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        // ± 2 V of noise around 2.5 V: the extreme sample reaches 0.5 or 4.5 V exactly.
        assert!(lo >= 0.5 - 1e-12 && hi <= 4.5 + 1e-12 && (lo - 0.5).abs().min((hi - 4.5).abs()) < 1e-12);
        assert!(ValidationProgram::Set3 { amplitude: 0.008, voltage: 7.0 }.voltage(1e-3).is_err());
    }

    #[test]
    fn central_difference_of_a_sine() {
        let dt = 1e-3;
        let x: Vec<f64> = (0..1000).map(|k| (k as f64 * dt * 4.0 * PI).sin()).collect();
        let v = central_difference(&x, dt);
        // Truncation error ω³dt²/6 ≈ 3.3e-4 relative to ω = 4π.
        for (k, vk) in v.iter().enumerate().take(999).skip(1) {
            let want = 4.0 * PI * (k as f64 * dt * 4.0 * PI).cos();
            assert!((vk - want).abs() < 1e-3 * 4.0 * PI);
        }
    }
}
