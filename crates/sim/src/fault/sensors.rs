//! Fault injection in the sensor stage: [`FaultySensors`] wraps any [`Sensors`] and applies
//! the sensor faults of a list, in order, to what the controllers see.

use mrdamp_core::{Error, IdealSensors, Observation, Sensors};
use mrdamp_signal::{ChaCha8Rng, standard_normal, stream};

use super::monitor::SensorRanges;
use super::spec::{Dropout, Fault, FaultKind, FaultTarget, Sensor};

/// One fault's stage: its resolved values and its memory.
#[derive(Clone, Debug)]
struct Stage {
    fault: Fault,
    /// The fault's value for each sensor, resolved against its full scale (SI).
    value: [f64; 8],
    /// The held reading (dropout=hold, stuck), captured when the fault begins.
    held: [Option<f64>; 8],
    /// The stage's input at the previous sample.
    previous: [f64; 8],
    /// The noise drawn at the last sample (noise).
    draw: [f64; 8],
    /// The delay line of the stage's inputs (delay), `lag + 1` samples, oldest at `head`.
    line: Vec<[f64; 8]>,
    head: usize,
    /// The delayed reading at the last sample.
    delayed: [f64; 8],
    rng: Option<ChaCha8Rng>,
    started: bool,
}

impl Stage {
    fn new(fault: Fault, ranges: &SensorRanges, dt: f64, seed: u64, stream_name: &str) -> Self {
        let mut value = [0.0; 8];
        for s in fault.target.sensors() {
            let full_scale = ranges.of(*s);
            value[s.index()] = match fault.kind {
                FaultKind::Stuck(Some(l))
                | FaultKind::Bias(l)
                | FaultKind::Noise(l)
                | FaultKind::Quantise(l) => l.resolve(full_scale),
                _ => 0.0,
            };
        }
        let lag = match fault.kind {
            FaultKind::Delay(d) => (d / dt).round() as usize,
            _ => 0,
        };
        let rng = matches!(fault.kind, FaultKind::Noise(_)).then(|| stream(seed, stream_name));
        Self {
            fault,
            value,
            held: [None; 8],
            previous: [0.0; 8],
            draw: [0.0; 8],
            line: vec![[0.0; 8]; lag + 1],
            head: 0,
            delayed: [0.0; 8],
            rng,
            started: false,
        }
    }

    /// Applies the stage to `obs` at a sample, advancing its memory.
    fn sample(&mut self, obs: &mut Observation) {
        let mut input = [0.0; 8];
        for s in Sensor::ALL {
            input[s.index()] = s.read(obs);
        }
        if !self.started {
            self.line.fill(input);
            self.previous = input;
            self.delayed = input;
            self.started = true;
        }
        // The delay line runs whether or not the fault acts, so that it is full when it begins.
        self.line[self.head] = input;
        self.head = (self.head + 1) % self.line.len();
        self.delayed = self.line[self.head];
        let active = self.fault.active(obs.time);
        for s in self.fault.target.sensors() {
            let i = s.index();
            if !active {
                self.held[i] = None;
                continue;
            }
            match self.fault.kind {
                FaultKind::Dropout(Dropout::Hold) => {
                    self.held[i].get_or_insert(self.previous[i]);
                }
                FaultKind::Stuck(None) => {
                    self.held[i].get_or_insert(input[i]);
                }
                FaultKind::Noise(_) => {
                    if let Some(rng) = &mut self.rng {
                        self.draw[i] = self.value[i] * standard_normal(rng);
                    }
                }
                _ => {}
            }
        }
        self.previous = input;
        self.apply(obs);
    }

    /// Applies the stage to `obs` with its memory as it is (no change).
    fn apply(&self, obs: &mut Observation) {
        if !self.fault.active(obs.time) {
            return;
        }
        for s in self.fault.target.sensors() {
            let i = s.index();
            let reading = s.read(obs);
            let faulty = match self.fault.kind {
                FaultKind::Nan => f64::NAN,
                FaultKind::Dropout(Dropout::Zero) => 0.0,
                FaultKind::Dropout(Dropout::Hold) | FaultKind::Stuck(None) => self.held[i].unwrap_or(reading),
                FaultKind::Stuck(Some(_)) => self.value[i],
                FaultKind::Bias(_) => reading + self.value[i],
                FaultKind::Noise(_) => reading + self.draw[i],
                FaultKind::Delay(_) => self.delayed[i],
                FaultKind::Quantise(_) => (reading / self.value[i]).round() * self.value[i],
                FaultKind::Loss => reading,
            };
            s.write(obs, faulty);
        }
    }
}

/// One corner's sensors with faults: the readings of `inner` (the truth, for
/// [`IdealSensors`]) with the sensor faults of a list that act at the corner applied in order,
/// each in its window. Power-loss faults are not the sensors' (see [`super::PowerCut`]) and
/// are skipped here.
///
/// Deterministic: the noise of fault number `i` of the list is the seeded stream
/// `sensor-fault-{i}:{fault}` of `seed` ([`mrdamp_signal::stream`]) at the one corner of a
/// one-damper plant, `sensor-fault-{i}-{corner}:{fault}` at a vehicle's corner (each corner
/// draws its own noise); the memory (held values, the delay line, allocated once here)
/// advances only in [`Sensors::sample`].
#[derive(Clone, Debug)]
pub struct FaultySensors<N = IdealSensors> {
    inner: N,
    stages: Vec<Stage>,
}

impl<N: Sensors> FaultySensors<N> {
    /// `inner` at the corner named `corner` (`""` for a one-damper plant) with the sensor
    /// faults of `faults` that act there ([`Fault::at`]); `N%` values are resolved against
    /// `ranges`, delays rounded to whole samples of `dt` (s); `seed` seeds the noise.
    ///
    /// # Errors
    /// `dt` not finite and > 0.
    pub fn new(
        inner: N,
        faults: &[Fault],
        corner: &str,
        ranges: &SensorRanges,
        dt: f64,
        seed: u64,
    ) -> Result<Self, Error> {
        mrdamp_core::ensure_positive("dt", dt, "s")?;
        let stream_name = |i: usize, f: &Fault| match corner {
            "" => format!("sensor-fault-{i}:{f}"),
            c => format!("sensor-fault-{i}-{c}:{f}"),
        };
        let stages = faults
            .iter()
            .enumerate()
            .filter(|(_, f)| f.target != FaultTarget::Power && f.at(corner))
            .map(|(i, f)| Stage::new(*f, ranges, dt, seed, &stream_name(i, f)))
            .collect();
        Ok(Self { inner, stages })
    }
}

impl<N: Sensors> Sensors for FaultySensors<N> {
    fn sample(&mut self, truth: &Observation) -> Observation {
        let mut obs = self.inner.sample(truth);
        for stage in &mut self.stages {
            stage.sample(&mut obs);
        }
        obs
    }

    fn between_samples(&self, truth: &Observation) -> Observation {
        let mut obs = self.inner.between_samples(truth);
        for stage in &self.stages {
            stage.apply(&mut obs);
        }
        obs
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn truth(k: usize) -> Observation {
        let t = k as f64 * 1e-3;
        let mut obs = Observation { time: t, ..Default::default() };
        for s in Sensor::ALL {
            s.write(&mut obs, (t * 7.0 + s.index() as f64).sin());
        }
        obs
    }

    fn sensed(faults: &str, n: usize, sensor: Sensor) -> Vec<f64> {
        let faults: Vec<Fault> = faults.split(';').map(|f| f.parse().unwrap()).collect();
        let mut s =
            FaultySensors::new(IdealSensors, &faults, "", &SensorRanges::quarter_car(), 1e-3, 1).unwrap();
        (0..n).map(|k| sensor.read(&s.sample(&truth(k)))).collect()
    }

    #[test]
    fn each_kind_changes_its_sensor_in_its_window_only() {
        let f = Sensor::Force;
        let clean: Vec<f64> = (0..40).map(|k| f.read(&truth(k))).collect();
        let check = |text: &str, expect: &dyn Fn(usize, f64) -> bool| {
            let got = sensed(text, 40, f);
            for k in 0..40 {
                if (10..20).contains(&k) {
                    assert!(expect(k, got[k]), "{text} at {k}: {}", got[k]);
                } else {
                    assert_eq!(got[k], clean[k], "{text} outside its window at {k}");
                }
            }
            // Another sensor is untouched.
            assert_eq!(sensed(text, 40, Sensor::Sws)[15], Sensor::Sws.read(&truth(15)));
        };
        check("force:nan@0.01-0.02", &|_, v| v.is_nan());
        check("force:dropout=zero@0.01-0.02", &|_, v| v == 0.0);
        check("force:dropout@0.01-0.02", &|_, v| v == clean[9]);
        check("force:stuck@0.01-0.02", &|_, v| v == clean[10]);
        check("force:stuck=12@0.01-0.02", &|_, v| v == 12.0);
        let two_percent = 0.02 * SensorRanges::quarter_car().of(f);
        check("force:bias=2%@0.01-0.02", &|k, v| (v - clean[k] - two_percent).abs() < 1e-9);
        check("force:delay=0.003@0.01-0.02", &|k, v| v == clean[k - 3]);
        check("force:quantise=0.5@0.01-0.02", &|k, v| v == (clean[k] / 0.5).round() * 0.5);
        check("force:noise=0.1@0.01-0.02", &|k, v| v != clean[k] && (v - clean[k]).abs() < 1.0);
    }

    #[test]
    fn noise_is_seeded_and_stages_compose_in_order() {
        let a = sensed("all:noise=1%@0", 100, Sensor::UpperVelocity);
        assert_eq!(a, sensed("all:noise=1%@0", 100, Sensor::UpperVelocity));
        // bias then stuck=VALUE: the stuck value wins; stuck then bias: biased.
        assert_eq!(sensed("sws:bias=1@0;sws:stuck=3@0", 5, Sensor::Sws)[4], 3.0);
        assert_eq!(sensed("sws:stuck=3@0;sws:bias=1@0", 5, Sensor::Sws)[4], 4.0);
    }

    #[test]
    fn a_corner_sees_its_own_faults_and_draws_its_own_noise() {
        let faults: Vec<Fault> = ["sws_fl:stuck=3@0", "force:noise=5@0"].map(|f| f.parse().unwrap()).to_vec();
        let at = |corner| {
            let mut s =
                FaultySensors::new(IdealSensors, &faults, corner, &SensorRanges::quarter_car(), 1e-3, 1)
                    .unwrap();
            (1..20).map(|k| s.sample(&truth(k))).collect::<Vec<_>>()
        };
        let (fl, fr) = (at("fl"), at("fr"));
        assert!(fl.iter().all(|o| o.damper.x == 3.0));
        assert!(fr.iter().zip(1..).all(|(o, k)| o.damper.x == truth(k).damper.x));
        assert!(fl.iter().zip(&fr).all(|(a, b)| a.damper_force != b.damper_force), "independent noise");
    }

    #[test]
    fn between_samples_reads_without_advancing() {
        let faults: Vec<Fault> = vec!["force:noise=5@0".parse().unwrap()];
        let mut s =
            FaultySensors::new(IdealSensors, &faults, "", &SensorRanges::quarter_car(), 1e-3, 7).unwrap();
        let seen = s.sample(&truth(3));
        let between = s.between_samples(&truth(3));
        assert_eq!(seen.damper_force, between.damper_force);
        assert_eq!(s.between_samples(&truth(3)).damper_force, between.damper_force);
    }
}
