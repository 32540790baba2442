//! A damper model on an ideal test machine: `x = A·sin(2πft)` at a constant voltage.

use std::collections::BTreeMap;

use mrdamp_bouc_wen::{BinghamParams, BoucWenParams, MODEL_NAMES, ModifiedBoucWenParams, ParametricModel};
use mrdamp_core::{Damper, Error, ensure_non_negative, ensure_positive};
use mrdamp_records::DamperRecord;
use mrdamp_signal::Metrics;
use mrdamp_sim::SimConfig;
pub use mrdamp_sim::Sine;
use mrdamp_sim::integrate::stable_substeps;
use mrdamp_sim::prescribed::{Analytic, DriveSettings, PrescribedMotion, drive};
use serde::{Deserialize, Serialize};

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
    pub record: DamperRecord,
}

/// The most sub-steps one sample is cut into.
const MAX_SUBSTEPS: usize = 10_000;

/// Drives the damper along the sine ([`mrdamp_sim::prescribed::drive`]) from rest at
/// `x(0)` with the coil unpowered, the voltage applied from `t = 0`; sub-steps by the
/// stability rule at twice the peak speed, at least `test.sim.substeps`.
fn run_with<D: Damper>(damper: D, test: &DamperTest) -> Result<DamperRecord, Error> {
    test.sim.validate()?;
    let dt = test.sim.dt;
    let n = test.sim.samples() + 1;
    let motion = Analytic { trajectory: test.motion, t0: 0.0, dt };
    let rate = damper.max_rate(2.0 * test.motion.peak_velocity() + 0.1);
    let substeps = stable_substeps(dt, rate, test.sim.substeps, MAX_SUBSTEPS);
    let settings = DriveSettings { t0: 0.0, dt, substeps, divergence_limit: test.sim.divergence_limit };
    let voltage = vec![test.voltage; n];
    let s0 = damper.rest_state(motion.sample(0).x, 0.0);
    let force = drive(&damper, &motion, &voltage, settings, s0)?.force;
    let (x, xdot) = (0..n).map(|k| motion.sample(k)).map(|q| (q.x, q.xdot)).unzip();
    DamperRecord::new(dt, 0.0, x, Some(xdot), voltage, force)
}

/// Runs the test. Amplitude ≥ 0 m, frequency > 0 Hz, voltage within [0, 10] V.
pub fn run(test: &DamperTest) -> Result<DamperTestResult, Error> {
    ensure_non_negative("amplitude", test.motion.amplitude, "m")?;
    ensure_positive("frequency", test.motion.frequency, "Hz")?;
    mrdamp_core::ensure_range("voltage", test.voltage, 0.0, 10.0, "V")?;
    let record = run_with(test.damper.damper()?, test)?;
    let mut metrics = BTreeMap::new();
    for (name, c) in [("x", &record.x), ("xdot", &record.xdot), ("force", &record.force)] {
        metrics.insert(name.to_string(), Metrics::of(c));
    }
    Ok(DamperTestResult { scenario: test.clone(), metrics, record })
}
