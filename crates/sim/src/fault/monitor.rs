//! Sensor validation: the checks a damper controller's supervisor runs on every sensed
//! observation, using nothing but what the sensors report.

use mrdamp_core::Observation;
use serde::{Deserialize, Serialize};

use super::spec::Sensor;

/// The full scale of each sensor (SI, symmetric: a reading must lie within `±full_scale`).
/// Used for the range check and to resolve `N%` fault values.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorRanges {
    /// Full scale of each sensor, in the order of [`Sensor::ALL`] (m, m/s, m/s², m, m/s, m,
    /// m/s, N).
    pub full_scale: [f64; 8],
}

impl SensorRanges {
    /// Full scales for the quarter car of Table 6.1 with the Table 4.1 damper, and the seat,
    /// each the range the quantity can physically reach on that plant, not a margin over the
    /// runs seen:
    /// - displacements ±0.2 m, velocities ±3 m/s (body) and ±5 m/s (wheel), a ±5 g
    ///   (±49 m/s²) accelerometer (the standard automotive body-accelerometer range);
    /// - the stroke ±0.15 m: the suspension's travel to top-out, the spring's static
    ///   deflection `m_b·g/k_s` = 240 · 9.81 / 16 000 = 0.147 m (Table 6.1: a seated coil
    ///   spring reaches its free length there), rounded up; the quarter car has no bump stop, so
    ///   compression is given the same travel. (The RD-1005-3's own ±52 mm stroke, §5.2, is not
    ///   the limit: the thesis's simulations take the vehicle's working space, which HILS "could
    ///   not achieve", §6.1);
    /// - the stroke velocity ±3 m/s;
    /// - the load cell ±15 kN: the force the Table 4.1 damper exerts at the stroke-velocity
    ///   full scale (3 m/s) at the vehicle's `V_max` (2 V), 13.5 kN, rounded up. The modelled
    ///   damper exceeds the RD-1005-3's rated 3 kN (§4.2) at these speeds, and the sensor must
    ///   read what the damper in the loop exerts.
    ///
    /// `mrdamp-scenario`'s test `monitor_ranges` checks that the fault-free runs of every
    /// controlled suspension on the thesis bump and the random road of the fault study raise
    /// no alarm, and that the load cell covers the damper's force at that velocity and voltage.
    pub const fn quarter_car() -> Self {
        Self { full_scale: [0.2, 3.0, 49.0, 0.2, 5.0, 0.15, 3.0, 15_000.0] }
    }

    /// The full scale of `sensor` (SI).
    pub fn of(&self, sensor: Sensor) -> f64 {
        self.full_scale[sensor.index()]
    }
}

impl Default for SensorRanges {
    fn default() -> Self {
        Self::quarter_car()
    }
}

/// Which check found a fault.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Check {
    /// The reading is NaN or infinite.
    NonFinite,
    /// The reading is beyond the sensor's full scale.
    OutOfRange,
    /// The reading is bit-identical over [`MonitorSettings::frozen_samples`] samples while a
    /// velocity sensor reports motion faster than [`MonitorSettings::moving_speed`] (a live
    /// analogue sensor on a moving suspension never repeats its value exactly).
    Frozen,
    /// The coil's supply monitor reports no supply.
    PowerLoss,
}

/// The settings of [`SensorMonitor`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MonitorSettings {
    /// Each sensor's full scale.
    pub ranges: SensorRanges,
    /// Consecutive bit-identical samples that count as frozen (20: 20 ms at Δ = 1 ms).
    pub frozen_samples: u32,
    /// A speed (m/s) above which the suspension counts as moving, so that no reading may
    /// repeat (1 mm/s: at Δ = 1 ms a displacement moves 1 µm, some 10¹⁰ times its rounding).
    pub moving_speed: f64,
}

impl Default for MonitorSettings {
    fn default() -> Self {
        Self { ranges: SensorRanges::quarter_car(), frozen_samples: 20, moving_speed: 1e-3 }
    }
}

/// The velocity sensors that tell whether the suspension moves.
const VELOCITIES: [Sensor; 3] = [Sensor::UpperVelocity, Sensor::LowerVelocity, Sensor::StrokeVelocity];

/// Validates every sensed observation; allocation-free, state of fixed size.
///
/// Checks, in order, per sensor: non-finite; beyond full scale; frozen (bit-identical for
/// `frozen_samples` samples while a velocity sensor reports motion: a car at rest in a
/// simulation repeats its values, a moving one — or a real sensor's noise — never does). Bias,
/// noise and delay within the full scale pass every check: they need a model-based observer,
/// which this monitor does not have.
#[derive(Clone, Debug, PartialEq)]
pub struct SensorMonitor {
    settings: MonitorSettings,
    last: [u64; 8],
    /// Consecutive samples each sensor has repeated its last value.
    repeats: [u32; 8],
    started: bool,
}

impl SensorMonitor {
    /// A monitor with the settings `settings`.
    pub fn new(settings: MonitorSettings) -> Self {
        Self { settings, last: [0; 8], repeats: [0; 8], started: false }
    }

    /// Its settings.
    pub fn settings(&self) -> &MonitorSettings {
        &self.settings
    }

    /// Checks one sample (called once per sample, in time order); calls `found(sensor, check)`
    /// for each sensor that fails a check (at most one check per sensor per sample).
    pub fn check(&mut self, obs: &Observation, mut found: impl FnMut(Sensor, Check)) {
        let n = self.settings.frozen_samples.max(1);
        for s in Sensor::ALL {
            let bits = s.read(obs).to_bits();
            let i = s.index();
            self.repeats[i] = if self.started && bits == self.last[i] { self.repeats[i] + 1 } else { 0 };
            self.last[i] = bits;
        }
        self.started = true;
        let moving = VELOCITIES.iter().any(|v| v.read(obs).abs() > self.settings.moving_speed);
        for s in Sensor::ALL {
            let value = s.read(obs);
            let i = s.index();
            if !value.is_finite() {
                found(s, Check::NonFinite);
            } else if value.abs() > self.settings.ranges.of(s) {
                found(s, Check::OutOfRange);
            } else if self.repeats[i] >= n && moving {
                found(s, Check::Frozen);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn moving(t: f64) -> Observation {
        let mut obs = Observation { time: t, ..Default::default() };
        for s in Sensor::ALL {
            s.write(&mut obs, 0.01 * (t * 10.0 + s.index() as f64).sin());
        }
        obs
    }

    fn run(
        monitor: &mut SensorMonitor,
        obs: impl Fn(usize) -> Observation,
        n: usize,
    ) -> Vec<(usize, Sensor, Check)> {
        let mut out = Vec::new();
        for k in 0..n {
            monitor.check(&obs(k), |s, c| out.push((k, s, c)));
        }
        out
    }

    #[test]
    fn healthy_motion_and_rest_pass() {
        let mut m = SensorMonitor::new(MonitorSettings::default());
        assert!(run(&mut m, |k| moving(k as f64 * 1e-3), 500).is_empty());
        let mut m = SensorMonitor::new(MonitorSettings::default());
        let rest = |_| Observation {
            upper_velocity: 0.0,
            lower_velocity: 0.0,
            damper: mrdamp_core::DamperKinematics { xdot: 0.0, ..moving(0.3).damper },
            ..moving(0.3)
        };
        assert!(run(&mut m, rest, 500).is_empty(), "a car at rest is not a fault");
    }

    #[test]
    fn each_check_fires_on_its_fault() {
        let mut m = SensorMonitor::new(MonitorSettings::default());
        let nan = |k: usize| {
            let mut o = moving(k as f64 * 1e-3);
            if k >= 10 {
                o.damper_force = f64::NAN;
            }
            o
        };
        assert_eq!(run(&mut m, nan, 11)[0], (10, Sensor::Force, Check::NonFinite));
        let mut m = SensorMonitor::new(MonitorSettings::default());
        let big =
            |k: usize| Observation { upper_acceleration: if k > 3 { 60.0 } else { 0.0 }, ..moving(k as f64) };
        assert_eq!(run(&mut m, big, 5)[0], (4, Sensor::UpperAcceleration, Check::OutOfRange));
        // One stuck sensor: found after exactly 20 repeats.
        let mut m = SensorMonitor::new(MonitorSettings::default());
        let stuck = |k: usize| {
            let mut o = moving(k as f64 * 1e-3);
            if k >= 100 {
                o.lower_velocity = 0.5;
            }
            o
        };
        assert_eq!(run(&mut m, stuck, 121), vec![(120, Sensor::LowerVelocity, Check::Frozen)]);
        // Every sensor frozen while the velocities read motion: all are found.
        let mut m = SensorMonitor::new(MonitorSettings::default());
        let frozen = |k: usize| {
            let mut o = moving(k.min(100) as f64 * 1e-3);
            if k >= 100 {
                o.damper.xdot = 0.05;
            }
            o
        };
        let found = run(&mut m, frozen, 121);
        assert_eq!(found, Sensor::ALL.map(|s| (120, s, Check::Frozen)).to_vec());
    }
}
