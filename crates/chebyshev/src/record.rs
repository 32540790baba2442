//! The ideal prescribed-motion test of a damper model (records are
//! [`mrdamp_records::DamperRecord`]s).

use mrdamp_core::{Damper, Error, Result, ensure_positive};
use mrdamp_records::DamperRecord;
use mrdamp_sim::Sine;
use mrdamp_sim::integrate::stable_substeps;
use mrdamp_sim::prescribed::{Analytic, DriveSettings, PrescribedMotion, Trajectory, drive};
use serde::{Deserialize, Serialize};

/// A prescribed sinusoidal test at constant voltage (a row of Table 4.2 or 4.3):
/// `x(t) = A·sin(2π f t)`, `v = const`, over `duration`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SineTest {
    /// Displacement amplitude `A` (m).
    pub amplitude: f64,
    /// Displacement frequency `f` (Hz).
    pub frequency: f64,
    /// Constant command voltage (V).
    pub voltage: f64,
    /// Test length (s).
    pub duration: f64,
}

impl SineTest {
    /// Checks `A > 0`, `f > 0`, `duration > 0` and a finite voltage ≥ 0.
    pub fn validate(&self) -> Result<()> {
        ensure_positive("amplitude", self.amplitude, "m")?;
        ensure_positive("frequency", self.frequency, "Hz")?;
        ensure_positive("duration", self.duration, "s")?;
        mrdamp_core::ensure_non_negative("voltage", self.voltage, "V")
    }

    /// The prescribed displacement `A·sin(2π f t)`.
    pub fn sine(&self) -> Sine {
        Sine { amplitude: self.amplitude, frequency: self.frequency }
    }

    /// Displacement (m) and velocity (m/s) at time `t` (s).
    #[inline]
    pub fn motion(&self, t: f64) -> (f64, f64) {
        self.sine().at(t)
    }

    /// Peak velocity `2π f A` (m/s).
    pub fn peak_velocity(&self) -> f64 {
        self.sine().peak_velocity()
    }

    /// Number of samples at interval `dt` (s): `round(duration/dt) + 1`, both ends included.
    pub fn samples(&self, dt: f64) -> usize {
        (self.duration / dt).round() as usize + 1
    }

    /// The ideal (noise-free) test of `damper` at sample interval `dt` (s); see
    /// [`run_prescribed`].
    pub fn run<D: Damper>(&self, damper: &D, dt: f64) -> Result<DamperRecord> {
        self.validate()?;
        ensure_positive("dt", dt, "s")?;
        let voltage = vec![self.voltage; self.samples(dt)];
        run_prescribed(damper, self.sine(), &voltage, dt, self.peak_velocity())
    }
}

/// The ideal prescribed-motion test: the damper's ends follow `motion(t) = (x, ẋ)` exactly
/// (m, m/s), the command voltage `voltage[k]` (V) is held over `[t_k, t_{k+1})` (zero-order
/// hold, as the rig's driver), and the force is sampled without noise at `t_k = k·dt`
/// ([`mrdamp_sim::prescribed::drive`]).
///
/// The damper starts at rest at `x(0)` with its voltage filter settled at `voltage[0]`
/// (the coil is energised before the motion starts). States are integrated by classical RK4
/// with the stability rule [`mrdamp_sim::integrate::stable_substeps`] (at least 10 sub-steps
/// per sample) for the damper's [`Damper::max_rate`] at `max_speed` (m/s).
///
/// # Errors
/// When `dt` or `max_speed` is not positive, `voltage` has fewer than 2 samples or is not
/// finite, or the force or a state becomes non-finite.
pub fn run_prescribed<D: Damper>(
    damper: &D,
    motion: impl Trajectory,
    voltage: &[f64],
    dt: f64,
    max_speed: f64,
) -> Result<DamperRecord> {
    ensure_positive("dt", dt, "s")?;
    ensure_positive("max_speed", max_speed, "m/s")?;
    if voltage.is_empty() {
        return Err(Error::invalid("voltage.len", 0, "must be >= 1 (samples)"));
    }
    if let Some(i) = voltage.iter().position(|v| !v.is_finite()) {
        return Err(Error::invalid(format!("voltage[{i}]"), voltage[i], "must be finite (V)"));
    }
    let substeps = stable_substeps(dt, damper.max_rate(max_speed), 10, 100_000);
    let motion = Analytic { trajectory: motion, t0: 0.0, dt };
    let s0 = damper.rest_state(motion.sample(0).x, voltage[0]);
    let settings = DriveSettings { t0: 0.0, dt, substeps, divergence_limit: f64::INFINITY };
    let force = drive(damper, &motion, voltage, settings, s0)?.force;
    let (x, xdot) = (0..voltage.len()).map(|k| motion.sample(k)).map(|q| (q.x, q.xdot)).unzip();
    DamperRecord::new(dt, 0.0, x, Some(xdot), voltage.to_vec(), force)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use mrdamp_bouc_wen::ModifiedBoucWen;

    #[test]
    fn sine_test_samples_and_motion() {
        let t = SineTest { amplitude: 0.007, frequency: 2.0, voltage: 1.5, duration: 2.0 };
        assert_eq!(t.samples(1e-3), 2001);
        let (x, v) = t.motion(0.125);
        assert!((x - 0.007).abs() < 1e-15 && v.abs() < 1e-15);
        assert!(SineTest { amplitude: 0.0, ..t }.validate().is_err());
    }

    #[test]
    fn integration_is_converged() {
        // Halving dt (so doubling the sub-steps per unit time) changes the force of the
        // Table 4.1 model by far less than a newton; the RK4 error at h = 0.1 ms is O(h⁴).
        let d = ModifiedBoucWen::table_4_1();
        let test = SineTest { amplitude: 0.01, frequency: 10.0, voltage: 2.5, duration: 0.5 };
        let a = test.run(&d, 1e-3).unwrap();
        let b = test.run(&d, 5e-4).unwrap();
        let worst = (0..a.len()).map(|k| (a.force[k] - b.force[2 * k]).abs()).fold(0.0, f64::max);
        let peak = a.force.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        assert!(worst < 1e-4 * peak, "worst {worst} N of peak {peak} N");
    }

    #[test]
    fn preload_at_rest() {
        // A tiny motion starts from the static preload −k1·x0; the initial velocity
        // 2π·1e-9 m/s adds at most c0·ẋ ≈ 5e-6 N, hence the 1e-4 N tolerance.
        let d = ModifiedBoucWen::table_4_1();
        let r =
            SineTest { amplitude: 1e-9, frequency: 1.0, voltage: 0.0, duration: 0.01 }.run(&d, 1e-3).unwrap();
        assert!((r.force[0] + 840.0 * 0.0245).abs() < 1e-4, "{}", r.force[0]);
        r.validate().unwrap();
    }
}
