//! The sensor stage: both controllers see the sensed observation, sampled once per sample in
//! time order, while the record keeps the plant's true signals.
#![allow(clippy::unwrap_used)] // a panic is how a test fails

use mrdamp_bouc_wen::LinearViscous;
use mrdamp_core::{
    DamperController, Excitation, IdealSensors, NoController, Observation, Road, Sensors, VoltageCommand,
};
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_sim::{ClosedLoop, Record, SimConfig, simulate};

/// A 1 cm road step at t > 0, so that the damper force moves.
#[derive(Clone, Copy)]
struct Step;
impl Road for Step {
    fn excitation(&self, t: f64) -> Excitation {
        Excitation { displacement: if t > 0.0 { 0.01 } else { 0.0 }, ..Excitation::default() }
    }
    fn name(&self) -> &str {
        "step"
    }
}

/// Keeps every damper force (N) and time (s) it is shown; commands 0 V.
#[derive(Default)]
struct Witness {
    forces: Vec<f64>,
    times: Vec<f64>,
}
impl DamperController for Witness {
    fn command(&mut self, _: f64, obs: &Observation) -> VoltageCommand {
        self.forces.push(obs.damper_force);
        self.times.push(obs.time);
        VoltageCommand::default()
    }
    fn v_max(&self) -> f64 {
        0.0
    }
}

/// Reports the damper force `bias` (N) too high, and counts its samples.
struct ForceBias {
    bias: f64,
    samples: usize,
}
impl Sensors for ForceBias {
    fn sample(&mut self, truth: &Observation) -> Observation {
        self.samples += 1;
        self.between_samples(truth)
    }
    fn between_samples(&self, truth: &Observation) -> Observation {
        Observation { damper_force: truth.damper_force + self.bias, ..*truth }
    }
}

fn run<N: Sensors>(
    sensors: N,
) -> (Record, ClosedLoop<QuarterCar, LinearViscous, Step, NoController, Witness, N, 1>) {
    let mut lp = ClosedLoop {
        plant: QuarterCar::new(QuarterCarParams::table_6_1()).unwrap(),
        dampers: [LinearViscous::table_6_1()],
        road: Step,
        sensors: [sensors],
        system: NoController,
        controllers: [Witness::default()],
    };
    let r = simulate(&mut lp, &SimConfig { duration: 0.2, ..SimConfig::default() }).unwrap();
    (r, lp)
}

#[test]
fn the_damper_controller_sees_the_sensed_force_and_the_record_keeps_the_true_one() {
    let (ideal, ideal_loop) = run(IdealSensors);
    let (biased, biased_loop) = run(ForceBias { bias: 10.0, samples: 0 });
    // Sampled once per sample, in time order, t = 0 included.
    assert_eq!(biased_loop.sensors[0].samples, biased.len());
    assert_eq!(biased_loop.controllers[0].times, ideal.column("t").unwrap());
    // The controller saw the true force plus the bias, exactly; the record holds the truth.
    let truth = biased.column("damper_force").unwrap();
    assert!(truth.iter().any(|f| f.abs() > 1.0), "the step must move the damper");
    for (seen, true_force) in biased_loop.controllers[0].forces.iter().zip(truth) {
        assert_eq!(*seen, true_force + 10.0);
    }
    assert_eq!(ideal_loop.controllers[0].forces, ideal.column("damper_force").unwrap());
    // With 0 V commanded either way the plant runs the same: the bias reached only the input.
    assert_eq!(biased, ideal);
}

#[test]
fn a_zero_bias_sensor_reproduces_the_ideal_record_bit_for_bit() {
    let (ideal, _) = run(IdealSensors);
    let (zero, _) = run(ForceBias { bias: 0.0, samples: 0 });
    for name in ideal.names() {
        let (a, b) = (ideal.column(name).unwrap(), zero.column(name).unwrap());
        assert!(a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()), "{name}");
    }
}
