//! A damper model on an ideal test machine: `x = A·sin(2πft)` at a constant voltage.

use std::collections::BTreeMap;

use mrdamp_bouc_wen::{BinghamParams, BoucWenParams, MODEL_NAMES, ModifiedBoucWenParams, ParametricModel};
use mrdamp_core::{Damper, Error, PhysicalRange, ensure_non_negative, ensure_positive};
use mrdamp_signal::{Metrics, RunningMetrics};
pub use mrdamp_sim::Sine;
use mrdamp_sim::integrate;
use mrdamp_sim::prescribed::{Analytic, DriveSettings, PrescribedMotion, drive_streamed};
use mrdamp_sim::{SimConfig, Sink};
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

/// Its outcome: the test and the metrics (the time series went to the run's sink).
#[derive(Clone, Debug, Serialize)]
pub struct DamperTestResult {
    /// The resolved test.
    pub scenario: DamperTest,
    /// Metrics of `x`, `xdot` and `force`.
    pub metrics: BTreeMap<String, Metrics>,
}

/// The columns a test pushes into its sink, after `t` (s): displacement (m), velocity (m/s),
/// voltage (V), force (N) — the names of `mrdamp_records::Channel`.
pub const COLUMNS: [&str; 4] = ["x", "xdot", "voltage", "force"];

/// Runs the test: drives the damper along the sine ([`mrdamp_sim::prescribed::drive_streamed`])
/// from rest at `x(0)` with the coil unpowered, the voltage applied from `t = 0`, sub-stepped
/// by the stability rule at twice the peak speed (at least `test.sim.substeps`). Each sample
/// goes to `rows` as it is computed (`t` and [`COLUMNS`]) and into the running metrics, so
/// the memory does not grow with the duration. Amplitude within [0, 1] m, frequency > 0 Hz,
/// the peak stroke speed 2πAf within the physical range of velocities ([`PhysicalRange`]),
/// voltage within [0, 10] V.
///
/// # Errors
/// [`Error::InvalidParameter`] for a parameter out of range, [`Error::Diverged`] when the
/// model diverges, and the first error of `rows`.
pub fn run(test: &DamperTest, rows: &mut dyn Sink) -> Result<DamperTestResult, Error> {
    ensure_non_negative("amplitude", test.motion.amplitude, "m")?;
    PhysicalRange::DISPLACEMENT.of("amplitude", test.motion.amplitude)?;
    ensure_positive("frequency", test.motion.frequency, "Hz")?;
    let peak = test.motion.peak_velocity();
    PhysicalRange::VELOCITY.check(peak).map_err(|why| {
        Error::invalid(
            "amplitude",
            test.motion.amplitude,
            format!("at {} Hz, the peak stroke speed 2πAf: {why}", test.motion.frequency),
        )
    })?;
    mrdamp_core::ensure_range("voltage", test.voltage, 0.0, 10.0, "V")?;
    test.sim.validate()?;
    let damper = test.damper.damper()?;
    let dt = test.sim.dt;
    let n = test.sim.samples() + 1;
    let motion = Analytic { trajectory: test.motion, t0: 0.0, dt };
    // The closed loop's rule at the motion's peak speed, for every sample of the test.
    let damper_rate = damper.max_rate(integrate::loop_speed(test.motion.peak_velocity()));
    let substeps = integrate::sample_substeps(dt, 0.0, damper_rate, test.sim.substeps);
    let settings = DriveSettings { t0: 0.0, dt, substeps, divergence_limit: test.sim.divergence_limit };
    let names: Vec<String> = std::iter::once("t").chain(COLUMNS).map(String::from).collect();
    rows.begin(dt, &names, n)?;
    let mut running = [RunningMetrics::default(); 3];
    let s0 = damper.rest_state(motion.sample(0).x, 0.0);
    drive_streamed(
        &damper,
        &motion,
        n,
        |_| test.voltage,
        settings,
        s0,
        |k, force| {
            let q = motion.sample(k);
            for (m, v) in running.iter_mut().zip([q.x, q.xdot, force]) {
                m.push(v);
            }
            rows.push(&[k as f64 * dt, q.x, q.xdot, test.voltage, force])
        },
    )?;
    let metrics =
        ["x", "xdot", "force"].iter().zip(&running).map(|(n, m)| (n.to_string(), m.metrics())).collect();
    Ok(DamperTestResult { scenario: test.clone(), metrics })
}
