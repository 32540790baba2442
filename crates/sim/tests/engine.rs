//! The engine's contract: zero-order hold, divergence reporting, equilibrium start, energy.
#![allow(clippy::unwrap_used)] // test helpers outside #[test] fns; a panic is how a test fails

use mrdamp_bouc_wen::LinearViscous;
use mrdamp_core::{
    ConstantVoltage, DamperController, Error, Excitation, IdealSensors, NoController, Observation, Road,
    VoltageCommand,
};
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_sim::{ClosedLoop, SimConfig, simulate};
use proptest::prelude::*;

/// A road at `r0` for t > 0 (0 at t = 0): a step, then no input at all.
#[derive(Clone, Copy)]
struct Step(f64);
impl Road for Step {
    fn excitation(&self, t: f64) -> Excitation {
        Excitation { displacement: if t > 0.0 { self.0 } else { 0.0 }, ..Excitation::default() }
    }
    fn name(&self) -> &str {
        "step"
    }
}

/// Counts the samples it is asked for and commands a ramp, to check the hold.
struct Counter(usize);
impl DamperController for Counter {
    fn command(&mut self, _: f64, _: &Observation) -> VoltageCommand {
        self.0 += 1;
        VoltageCommand { voltage: self.0 as f64 * 1e-3, fail_safe: false }
    }
    fn v_max(&self) -> f64 {
        10.0
    }
}

fn plant() -> QuarterCar {
    QuarterCar::new(QuarterCarParams::table_6_1()).unwrap()
}

#[test]
fn one_command_per_sample_and_recorded_as_held() {
    let mut lp = ClosedLoop {
        plant: plant(),
        dampers: [LinearViscous::table_6_1()],
        road: Step(0.0),
        sensors: [IdealSensors],
        system: NoController,
        controllers: [Counter(0)],
    };
    let cfg = SimConfig { duration: 0.1, ..SimConfig::default() };
    let r = simulate(&mut lp, &cfg).unwrap();
    assert_eq!(r.len(), 101);
    assert_eq!(lp.controllers[0].0, 101);
    let v = r.column("voltage").unwrap();
    assert!((v[0] - 1e-3).abs() < 1e-15 && (v[100] - 0.101).abs() < 1e-12);
    // At rest on a level road nothing moves.
    assert!(r.column("sws").unwrap().iter().all(|x| *x == 0.0));
}

#[test]
fn divergence_names_time_and_state() {
    // A negative damper coefficient pumps energy in: the run must stop with a named state.
    let mut lp = ClosedLoop {
        plant: plant(),
        dampers: [LinearViscous { c: -20_000.0 }],
        road: Step(0.01),
        sensors: [IdealSensors],
        system: NoController,
        controllers: [ConstantVoltage(0.0)],
    };
    let cfg = SimConfig { duration: 20.0, ..SimConfig::default() };
    match simulate(&mut lp, &cfg) {
        Err(Error::Diverged { time, state, value }) => {
            assert!(time > 0.0 && time < 20.0, "{time}");
            assert!(["x_b", "xdot_b", "x_w", "xdot_w"].contains(&state.as_str()), "{state}");
            assert!(!value.is_finite() || value.abs() > 1e4);
        }
        other => panic!("expected divergence, got {other:?}"),
    }
}

fn energy(p: &QuarterCarParams, s: [f64; 4], r0: f64) -> f64 {
    0.5 * p.m_b * s[1] * s[1]
        + 0.5 * p.m_w * s[3] * s[3]
        + 0.5 * p.k_s * (s[0] - s[2]).powi(2)
        + 0.5 * p.k_t * (s[2] - r0).powi(2)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// With no road input after a step, a linearly damped quarter car's mechanical energy
    /// (relative to its new equilibrium) never rises from one sample to the next. Tolerance:
    /// 1e-12 of the initial energy, for rounding (RK4 at these step sizes is dissipative).
    #[test]
    fn damped_quarter_car_energy_never_rises(
        m_b in 50.0..1000.0_f64, m_w in 10.0..100.0_f64, k_s in 5e3..1e5_f64,
        k_t in 5e4..5e5_f64, c in 50.0..5000.0_f64, r0 in -0.05..0.05_f64,
    ) {
        let p = QuarterCarParams { m_b, m_w, k_s, k_t };
        let mut lp = ClosedLoop {
            plant: QuarterCar::new(p).unwrap(),
            dampers: [LinearViscous::new(c).unwrap()],
            road: Step(r0),
            sensors: [IdealSensors],
            system: NoController,
            controllers: [ConstantVoltage(0.0)],
        };
        let r = simulate(&mut lp, &SimConfig { duration: 2.0, ..SimConfig::default() }).unwrap();
        let cols = ["x_b", "xdot_b", "x_w", "xdot_w"].map(|n| r.column(n).unwrap().to_vec());
        let e: Vec<f64> = (0..r.len()).map(|k| energy(&p, [cols[0][k], cols[1][k], cols[2][k], cols[3][k]], r0)).collect();
        let tol = 1e-12 * e[0].max(1e-300);
        for k in 1..e.len() {
            prop_assert!(e[k] <= e[k - 1] + tol, "energy rose at sample {k}: {} -> {}", e[k - 1], e[k]);
        }
    }
}
