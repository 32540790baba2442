//! Test programs: the commanded displacement and voltage, sampled at `dt`.

use std::f64::consts::PI;

use mrdamp_core::{Error, Result, ensure_non_negative, ensure_positive, ensure_range};
use mrdamp_signal::{band_limited_noise, max_abs, stream};
use serde::{Deserialize, Serialize};

use crate::config::VOLTAGE_RANGE;

/// The thesis's sample interval Δ = 1 ms (§5.3.1), used by the convenience constructors.
pub const THESIS_DT: f64 = 1e-3;

/// Largest number of samples a program may hold (10⁸, ≈ 28 h at 1 ms).
pub const MAX_SAMPLES: usize = 100_000_000;

/// What a [`Program`] was generated from: enough to regenerate it, recorded in the JSON
/// sidecar of every record file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum ProgramSpec {
    /// Table 5.1, the 50 s training record (see [`Program::table_5_1`]).
    #[serde(rename = "table-5.1")]
    Table51 {
        /// Seed of the displacement and voltage noise streams.
        seed: u64,
    },
    /// Table 5.2 validation set 1: `x = A·sin(4πt)`, constant voltage `V`, 2 s.
    #[serde(rename = "validation-1")]
    ValidationSet1 {
        /// Displacement amplitude `A` (m); thesis 0.008 m.
        amplitude: f64,
        /// Voltage `V` (V); thesis 3 V.
        voltage: f64,
    },
    /// Table 5.2 validation set 2: `x = A·sin(4πt)`, `v = 2 + 2·sin(2πft)`, 2 s.
    #[serde(rename = "validation-2")]
    ValidationSet2 {
        /// Displacement amplitude `A` (m); thesis 0.003 m.
        amplitude: f64,
        /// Voltage frequency `f` (Hz); thesis 2 Hz.
        frequency: f64,
    },
    /// Table 5.2 validation set 3: `x = A·sin(4πt)`, `v = GWN(0–2 Hz, ±2.5 V) + E`, 2 s.
    #[serde(rename = "validation-3")]
    ValidationSet3 {
        /// Displacement amplitude `A` (m); thesis 0.0025 m.
        amplitude: f64,
        /// Voltage offset `E` (V); thesis 2 V.
        offset: f64,
        /// Seed of the voltage noise stream.
        seed: u64,
    },
    /// `x = A·sin(2πft)` at a constant voltage.
    Sinusoid {
        /// Amplitude `A` (m).
        amplitude: f64,
        /// Frequency `f` (Hz).
        frequency: f64,
        /// Constant voltage (V).
        voltage: f64,
        /// Duration (s).
        duration: f64,
    },
    /// Samples given by the caller (not regenerable from the spec).
    Custom {
        /// Number of samples.
        samples: usize,
    },
}

impl ProgramSpec {
    /// Table 5.2 validation set `set` (1, 2 or 3) with the thesis's values: set 1
    /// A = 0.008 m, V = 3 V; set 2 A = 0.003 m, f = 2 Hz; set 3 A = 0.0025 m, E = 2 V.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a set other than 1, 2, 3.
    pub fn validation(set: u8, seed: u64) -> Result<Self> {
        match set {
            1 => Ok(Self::ValidationSet1 { amplitude: 0.008, voltage: 3.0 }),
            2 => Ok(Self::ValidationSet2 { amplitude: 0.003, frequency: 2.0 }),
            3 => Ok(Self::ValidationSet3 { amplitude: 0.0025, offset: 2.0, seed }),
            _ => Err(Error::invalid("set", set, "must be 1, 2 or 3 (Table 5.2)")),
        }
    }

    /// A short name (`table-5.1`, `validation-1`, …, `sinusoid`, `custom`).
    pub fn name(&self) -> &'static str {
        match self {
            Self::Table51 { .. } => "table-5.1",
            Self::ValidationSet1 { .. } => "validation-1",
            Self::ValidationSet2 { .. } => "validation-2",
            Self::ValidationSet3 { .. } => "validation-3",
            Self::Sinusoid { .. } => "sinusoid",
            Self::Custom { .. } => "custom",
        }
    }

    /// Generates the program at sample interval `dt` (s).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for an invalid field, or for [`ProgramSpec::Custom`],
    /// which cannot be regenerated.
    pub fn build(&self, dt: f64) -> Result<Program> {
        check_dt(dt)?;
        let p = match *self {
            Self::Table51 { seed } => table_5_1(seed, dt)?,
            Self::ValidationSet1 { amplitude, voltage } => {
                ensure_range("voltage", voltage, VOLTAGE_RANGE.0, VOLTAGE_RANGE.1, "V")?;
                let (t, x) = validation_displacement(amplitude, dt)?;
                Program::from_parts(self.clone(), dt, x, vec![voltage; t.len()])?
            }
            Self::ValidationSet2 { amplitude, frequency } => {
                ensure_positive("frequency", frequency, "Hz")?;
                let (t, x) = validation_displacement(amplitude, dt)?;
                let v = t.iter().map(|t| clamp_v(2.0 + 2.0 * (2.0 * PI * frequency * t).sin())).collect();
                Program::from_parts(self.clone(), dt, x, v)?
            }
            Self::ValidationSet3 { amplitude, offset, seed } => {
                ensure_range("offset", offset, VOLTAGE_RANGE.0, VOLTAGE_RANGE.1, "V")?;
                let (t, x) = validation_displacement(amplitude, dt)?;
                let noise = set_3_noise(t.len(), dt, seed)?;
                let v = noise.iter().map(|n| clamp_v(n + offset)).collect();
                Program::from_parts(self.clone(), dt, x, v)?
            }
            Self::Sinusoid { amplitude, frequency, voltage, duration } => {
                ensure_non_negative("amplitude", amplitude, "m")?;
                ensure_positive("frequency", frequency, "Hz")?;
                ensure_range("voltage", voltage, VOLTAGE_RANGE.0, VOLTAGE_RANGE.1, "V")?;
                let n = sample_count("duration", duration, dt)?;
                let x = (0..n).map(|k| amplitude * (2.0 * PI * frequency * k as f64 * dt).sin()).collect();
                Program::from_parts(self.clone(), dt, x, vec![voltage; n])?
            }
            Self::Custom { .. } => {
                return Err(Error::invalid(
                    "program.kind",
                    "custom",
                    "a custom program holds its own samples and cannot be regenerated",
                ));
            }
        };
        Ok(p)
    }
}

/// A test program: commanded displacement `x[k]` (m) and command voltage `v[k]` (V) at
/// `t_k = k·dt`, `k = 0 … len−1`.
///
/// The rig starts at rest at `x[0]` with the coil settled at `v[0]`; over the interval
/// `[t_k, t_{k+1}]` it ramps the command from `x[k]` to `x[k+1]` and holds `v[k]`.
/// Every program is validated on construction: equal lengths ≥ 2, finite samples, voltages
/// within [0, 5] V.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    spec: ProgramSpec,
    dt: f64,
    x: Vec<f64>,
    voltage: Vec<f64>,
}

impl Program {
    /// A program from samples at interval `dt` (s).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `dt` is outside (0, 0.1] s, the lengths differ or are
    /// below 2 or above [`MAX_SAMPLES`], or a sample is non-finite or a voltage outside
    /// [0, 5] V (the field names the index, e.g. `voltage[12]`).
    pub fn new(dt: f64, x: Vec<f64>, voltage: Vec<f64>) -> Result<Self> {
        let spec = ProgramSpec::Custom { samples: x.len() };
        Self::from_parts(spec, dt, x, voltage)
    }

    fn from_parts(spec: ProgramSpec, dt: f64, x: Vec<f64>, voltage: Vec<f64>) -> Result<Self> {
        check_dt(dt)?;
        let n = x.len();
        if !(2..=MAX_SAMPLES).contains(&n) {
            return Err(Error::invalid("x.len", n, format!("must be within [2, {MAX_SAMPLES}] (samples)")));
        }
        if voltage.len() != n {
            return Err(Error::invalid(
                "voltage.len",
                voltage.len(),
                format!("must equal x.len = {n} (samples)"),
            ));
        }
        if let Some(i) = x.iter().position(|x| !x.is_finite()) {
            return Err(Error::invalid(format!("x[{i}]"), x[i], "must be finite (m)"));
        }
        if let Some(i) =
            voltage.iter().position(|v| !(v.is_finite() && (VOLTAGE_RANGE.0..=VOLTAGE_RANGE.1).contains(v)))
        {
            return Err(Error::invalid(format!("voltage[{i}]"), voltage[i], "must be within [0, 5] (V)"));
        }
        Ok(Self { spec, dt, x, voltage })
    }

    /// Table 5.1, the 50 s training record at Δ = 1 ms (50 000 samples):
    /// - displacement: band-limited Gaussian noise, 0–3 Hz, scaled to max |x| = 0.02 m
    ///   (stream `table-5.1/displacement`);
    /// - voltage: 0–30 s band-limited Gaussian noise, 0–4 Hz, scaled to ±2.5 V, plus 2.5 V
    ///   (stream `table-5.1/voltage`); 30–35 s 5 V; 35–40 s 2.5 V; 40–45 s 0 V; 45–50 s
    ///   `2.5 + 2.5·sin(4πt)`; clamped to [0, 5] V (the noise part reaches exactly 0 and 5 V).
    ///
    /// The noise records are built by [`mrdamp_signal::band_limited_noise`] over the whole
    /// segment they fill (50 s and 30 s), so they are periodic over it.
    ///
    /// # Errors
    /// None in practice (the constants are valid); the signature keeps the checks honest.
    pub fn table_5_1(seed: u64) -> Result<Self> {
        table_5_1(seed, THESIS_DT)
    }

    /// Table 5.2 validation set `set` (1, 2, 3) at Δ = 1 ms, 2 s (2000 samples); see
    /// [`ProgramSpec::validation`] for the values. `seed` matters only for set 3.
    ///
    /// Set 3's voltage is "a part of the training data set produced by Gaussian white noise
    /// but band-limited between 0–2 Hz" (§5.3.1): we draw 50 s of 0–2 Hz noise (stream
    /// `table-5.2/set-3/voltage`), take its first 2 s, scale that part to max |·| = 2.5 V,
    /// add E and clamp to [0, 5] V.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a set other than 1, 2, 3.
    pub fn validation(set: u8, seed: u64) -> Result<Self> {
        ProgramSpec::validation(set, seed)?.build(THESIS_DT)
    }

    /// `x = A·sin(2πft)` (m) at a constant `voltage` (V) for `duration` (s), at Δ = 1 ms.
    /// For woven Chebyshev surfaces and parametric identification.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `amplitude < 0`, `frequency ≤ 0`, the voltage is
    /// outside [0, 5] V, or the duration holds fewer than 2 samples.
    pub fn sinusoid(amplitude: f64, frequency: f64, voltage: f64, duration: f64) -> Result<Self> {
        ProgramSpec::Sinusoid { amplitude, frequency, voltage, duration }.build(THESIS_DT)
    }

    /// The same displacement with another voltage sequence (the second step of the inverse
    /// models' two-step validation, §5.4.2).
    ///
    /// # Errors
    /// As [`Program::new`].
    pub fn with_voltage(&self, voltage: Vec<f64>) -> Result<Self> {
        Self::new(self.dt, self.x.clone(), voltage)
    }

    /// What the program was generated from.
    pub fn spec(&self) -> &ProgramSpec {
        &self.spec
    }
    /// Sample interval (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// Commanded displacement (m).
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// Command voltage (V).
    pub fn voltage(&self) -> &[f64] {
        &self.voltage
    }
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.x.len()
    }
    /// Always false: a program holds at least 2 samples.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }
    /// Sample times `k·dt` (s).
    pub fn times(&self) -> Vec<f64> {
        (0..self.len()).map(|k| k as f64 * self.dt).collect()
    }
}

fn check_dt(dt: f64) -> Result<()> {
    ensure_positive("dt", dt, "s")?;
    ensure_range("dt", dt, 0.0, 0.1, "s")
}

fn clamp_v(v: f64) -> f64 {
    v.clamp(VOLTAGE_RANGE.0, VOLTAGE_RANGE.1)
}

/// Samples in `duration` (s) at `dt`: `round(duration/dt)`, at least 2.
fn sample_count(field: &str, duration: f64, dt: f64) -> Result<usize> {
    ensure_positive(field, duration, "s")?;
    let n = (duration / dt).round();
    if !(2.0..=MAX_SAMPLES as f64).contains(&n) {
        return Err(Error::invalid(
            field,
            duration,
            format!("must hold [2, {MAX_SAMPLES}] samples of dt = {dt} s"),
        ));
    }
    Ok(n as usize)
}

/// Table 5.2 displacement `A·sin(4πt)` over 2 s; returns the times and the samples.
fn validation_displacement(amplitude: f64, dt: f64) -> Result<(Vec<f64>, Vec<f64>)> {
    ensure_non_negative("amplitude", amplitude, "m")?;
    let n = sample_count("duration", 2.0, dt)?;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let x = t.iter().map(|t| amplitude * (4.0 * PI * t).sin()).collect();
    Ok((t, x))
}

/// The zero-mean part of set 3's voltage, max |·| = 2.5 V over its `n` samples.
fn set_3_noise(n: usize, dt: f64, seed: u64) -> Result<Vec<f64>> {
    let long = sample_count("duration", 50.0, dt)?.max(n);
    let mut rng = stream(seed, "table-5.2/set-3/voltage");
    let mut noise = band_limited_noise(long, dt, 0.0, 2.0, 2.5, &mut rng)?;
    noise.truncate(n);
    let peak = max_abs(&noise);
    if !(peak.is_finite() && peak > 0.0) {
        return Err(Error::data("table-5.2/set-3/voltage", format!("noise segment has max |v| = {peak}")));
    }
    noise.iter_mut().for_each(|v| *v *= 2.5 / peak);
    Ok(noise)
}

fn table_5_1(seed: u64, dt: f64) -> Result<Program> {
    let n = sample_count("duration", 50.0, dt)?;
    let x = band_limited_noise(n, dt, 0.0, 3.0, 0.02, &mut stream(seed, "table-5.1/displacement"))?;
    let n_noise = sample_count("duration", 30.0, dt)?;
    let noise = band_limited_noise(n_noise, dt, 0.0, 4.0, 2.5, &mut stream(seed, "table-5.1/voltage"))?;
    let v = (0..n)
        .map(|k| {
            let t = k as f64 * dt;
            let v = match k {
                _ if k < n_noise => noise[k] + 2.5,
                _ if t < 35.0 => 5.0,
                _ if t < 40.0 => 2.5,
                _ if t < 45.0 => 0.0,
                _ => 2.5 + 2.5 * (4.0 * PI * t).sin(),
            };
            clamp_v(v)
        })
        .collect();
    Program::from_parts(ProgramSpec::Table51 { seed }, dt, x, v)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn new_names_the_bad_sample() {
        let e = Program::new(1e-3, vec![0.0, 0.0], vec![0.0, 5.5]).unwrap_err();
        assert!(e.to_string().starts_with("voltage[1] = 5.5"), "{e}");
        let e = Program::new(1e-3, vec![0.0, f64::NAN], vec![0.0, 1.0]).unwrap_err();
        assert!(e.to_string().starts_with("x[1] = NaN"), "{e}");
        assert!(Program::new(1e-3, vec![0.0], vec![0.0]).is_err());
        assert!(Program::new(1e-3, vec![0.0; 3], vec![0.0; 2]).is_err());
        let e = Program::validation(4, 0).unwrap_err();
        assert!(e.to_string().starts_with("set = 4"), "{e}");
    }

    #[test]
    fn validation_sets_follow_table_5_2() {
        let s1 = Program::validation(1, 0).unwrap();
        assert_eq!(s1.len(), 2000);
        assert!(s1.voltage().iter().all(|&v| v == 3.0));
        assert!((max_abs(s1.x()) - 0.008).abs() < 1e-6);
        let s2 = Program::validation(2, 0).unwrap();
        assert!((s2.voltage()[125] - 4.0).abs() < 1e-12, "2 + 2 sin(2π·2·0.125) = 4");
        assert!((max_abs(s2.x()) - 0.003).abs() < 1e-6);
        let s3 = Program::validation(3, 7).unwrap();
        assert!(s3.voltage().iter().all(|v| (0.0..=4.5).contains(v)));
        let mean = s3.voltage().iter().sum::<f64>() / 2000.0;
        assert!((mean - 2.0).abs() < 2.5, "mean {mean}");
        assert_ne!(s3.voltage(), Program::validation(3, 8).unwrap().voltage());
        // The spec regenerates the same program.
        assert_eq!(s3.spec().build(1e-3).unwrap(), s3);
    }

    #[test]
    fn spec_json_round_trip() {
        let spec = ProgramSpec::validation(3, 5).unwrap();
        let s = serde_json::to_string(&spec).unwrap();
        assert_eq!(s, r#"{"kind":"validation-3","amplitude":0.0025,"offset":2.0,"seed":5}"#);
        assert_eq!(serde_json::from_str::<ProgramSpec>(&s).unwrap(), spec);
    }
}
