//! A damper model on an ideal test machine: `x = A·sin(2πft)` at a constant voltage.

use std::collections::BTreeMap;

use mrdamp_bouc_wen::{BinghamParams, BoucWenParams, MODEL_NAMES, ModifiedBoucWenParams, ParametricModel};
use mrdamp_core::{
    ConstantVoltage, Damper, Error, Excitation, NoController, Road, ensure_non_negative, ensure_positive,
};
use mrdamp_plants::Actuator;
use mrdamp_signal::Metrics;
use mrdamp_sim::{ClosedLoop, Record, SimConfig, simulate};
use serde::{Deserialize, Serialize};

/// A sinusoidal displacement `x = A·sin(2πft)` (m), from rest at `x = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sine {
    /// Amplitude `A` (m).
    pub amplitude: f64,
    /// Frequency `f` (Hz).
    pub frequency: f64,
}

impl Road for Sine {
    #[inline]
    fn excitation(&self, t: f64) -> Excitation {
        let w = 2.0 * std::f64::consts::PI * self.frequency;
        let (s, c) = (w * t).sin_cos();
        Excitation {
            displacement: self.amplitude * s,
            velocity: self.amplitude * w * c,
            acceleration: -self.amplitude * w * w * s,
        }
    }
    fn name(&self) -> &str {
        "sine"
    }
}

/// The preset of a model by name: Table 4.1 for the modified Bouc-Wen model, derived from
/// it for the others (see `mrdamp-bouc-wen`).
pub fn preset(model: &str) -> Result<ParametricModel, Error> {
    match model {
        "modified-bouc-wen" => Ok(ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::table_4_1())),
        "bouc-wen" => Ok(ParametricModel::BoucWen(BoucWenParams::equivalent_to_table_4_1())),
        "bingham" => Ok(ParametricModel::Bingham(BinghamParams::equivalent_to_table_4_1())),
        _ => Err(Error::invalid("model", model, format!("must be one of {}", MODEL_NAMES.join(", ")))),
    }
}

/// A sinusoidal test of a damper model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DamperTest {
    /// The model and its parameters.
    pub damper: ParametricModel,
    /// The prescribed displacement.
    pub motion: Sine,
    /// The constant command voltage (V).
    pub voltage: f64,
    /// Engine settings (sample interval, sub-steps, duration).
    pub sim: SimConfig,
}

/// Its outcome: the test, the force metrics, and the record (`x`, `xdot`, `force`, `voltage`).
#[derive(Clone, Debug, Serialize)]
pub struct DamperTestResult {
    /// The resolved test.
    pub scenario: DamperTest,
    /// Metrics of `x`, `xdot` and `force`.
    pub metrics: BTreeMap<String, Metrics>,
    /// The time series.
    #[serde(skip)]
    pub record: Record,
}

fn run_with<D: Damper>(damper: D, test: &DamperTest) -> Result<Record, Error> {
    let mut lp = ClosedLoop {
        plant: Actuator,
        damper,
        road: test.motion,
        sensors: mrdamp_core::IdealSensors,
        system: NoController,
        controller: ConstantVoltage(test.voltage),
    };
    simulate(&mut lp, &test.sim)
}

/// Runs the test. Amplitude ≥ 0 m, frequency > 0 Hz, voltage within [0, 10] V.
pub fn run(test: &DamperTest) -> Result<DamperTestResult, Error> {
    ensure_non_negative("amplitude", test.motion.amplitude, "m")?;
    ensure_positive("frequency", test.motion.frequency, "Hz")?;
    mrdamp_core::ensure_range("voltage", test.voltage, 0.0, 10.0, "V")?;
    let record = run_with(test.damper.damper()?, test)?;
    let mut metrics = BTreeMap::new();
    for name in ["x", "xdot", "force"] {
        if let Some(c) = record.column(name) {
            metrics.insert(name.to_string(), Metrics::of(c));
        }
    }
    Ok(DamperTestResult { scenario: test.clone(), metrics, record })
}
