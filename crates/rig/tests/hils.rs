//! The rig as the damper of the closed-loop quarter car (hardware in the loop).
#![allow(clippy::unwrap_used, missing_docs)]

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::{ConstantVoltage, Excitation, NoController, Road};
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_rig::{Rig, RigConfig};
use mrdamp_signal::{peak_to_peak, rms, std_dev};
use mrdamp_sim::{ClosedLoop, SimConfig, simulate};

/// A smooth test road: x_r = a·sin(2πft) (m), ramped in over the first second.
struct RampedSine(f64, f64);

impl Road for RampedSine {
    fn excitation(&self, t: f64) -> Excitation {
        let (a, w) = (self.0, 2.0 * std::f64::consts::PI * self.1);
        let r = (t.min(1.0) * std::f64::consts::PI / 2.0).sin().powi(2);
        let dr = if t < 1.0 { std::f64::consts::PI / 2.0 * (t * std::f64::consts::PI).sin() } else { 0.0 };
        Excitation {
            displacement: r * a * (w * t).sin(),
            velocity: r * a * w * (w * t).cos() + dr * a * (w * t).sin(),
            acceleration: 0.0,
        }
    }
    fn name(&self) -> &str {
        "sine"
    }
}

fn run<D: mrdamp_core::Damper>(
    damper: D,
    v: f64,
) -> (
    mrdamp_sim::Record,
    ClosedLoop<QuarterCar, D, RampedSine, NoController, ConstantVoltage, mrdamp_core::IdealSensors, 1>,
) {
    let plant = QuarterCar::new(QuarterCarParams::table_6_1()).unwrap();
    let mut lp = ClosedLoop {
        plant,
        dampers: [damper],
        road: RampedSine(0.02, 1.5),
        sensors: [mrdamp_core::IdealSensors],
        system: NoController,
        controllers: [ConstantVoltage(v)],
    };
    let rec = simulate(&mut lp, &SimConfig { duration: 4.0, ..Default::default() }).unwrap();
    (rec, lp)
}

#[test]
fn ideal_rig_in_the_loop_matches_the_model_in_the_loop() {
    // The ideal rig differs from the model simulated inside the loop only by its sample-and-
    // hold: the force is held over each 1 ms interval and the head reaches the plant's
    // displacement one sample late. At the 1.5 Hz excitation (and the wheel's ≈ 10 Hz mode)
    // a 1 ms delay is a phase of ≤ 0.06 rad, so the SWS and force records agree to a few per
    // cent; 5 % of the RMS is that bound with margin, while a wrong sign or a force one
    // interval off in magnitude fails it by far.
    let (direct, _) = run(ModifiedBoucWen::table_4_1(), 1.0);
    let rig = Rig::new(RigConfig::ideal()).unwrap();
    let (hils, lp) = run(rig.hils_damper().unwrap(), 1.0);
    assert!(lp.dampers[0].fault().is_none() && lp.dampers[0].adjusted_commands() == 0);
    for col in ["sws", "damper_force", "body_acceleration"] {
        let (a, b) = (direct.column(col).unwrap(), hils.column(col).unwrap());
        let e: Vec<f64> = a.iter().zip(b).map(|(a, b)| a - b).collect();
        let rel = rms(&e) / rms(a);
        assert!(rel < 0.05, "{col}: relative RMS difference {rel}");
    }
    // The rig ran one sample per controller sample (4 s = 4000 intervals).
    assert_eq!(lp.dampers[0].last_sample().unwrap().index, 4000);
    // The held force reported at t_{k+1} is the load cell's reading at the end of interval k.
    let f = hils.column("damper_force").unwrap();
    assert_eq!(f[4000], lp.dampers[0].last_sample().unwrap().force);
    assert!(peak_to_peak(hils.column("sws").unwrap()) > 0.005);
}

#[test]
fn noisy_rig_feeds_its_load_cell_reading_into_the_loop() {
    let rig = Rig::new(RigConfig::default()).unwrap();
    let (rec, lp) = run(rig.hils_damper().unwrap().logging(4001), 1.0);
    let log = lp.dampers[0].samples();
    assert_eq!(log.len(), 4001);
    // The simulation's force at t_{k+1} is the load cell's reading at the end of rig
    // interval k (row 0 is the static force before the rig starts).
    let f = rec.column("damper_force").unwrap();
    for k in 1..4001 {
        assert_eq!(f[k], log[k].force);
    }
    // Measured − true is the load-cell noise, σ = 12.5 N: 4000 samples give a standard
    // error of the std of σ/√8000 = 1.1 %; the tolerance 5 % is 4.5 standard errors.
    let e: Vec<f64> = log.iter().map(|s| s.force - s.true_force).collect();
    assert!((std_dev(&e) / 12.5 - 1.0).abs() < 0.05, "{}", std_dev(&e));
    // The head follows the plant's displacement one sample late through the lag.
    let sws = rec.column("sws").unwrap();
    assert!(log.iter().skip(1).zip(sws).all(|(s, x)| s.x_command == *x));
}

#[test]
fn out_of_range_voltages_are_clamped_and_counted() {
    let rig = Rig::new(RigConfig::ideal()).unwrap();
    let (_, lp) = run(rig.hils_damper().unwrap(), 7.0);
    assert_eq!(lp.dampers[0].adjusted_commands(), 4000);
    assert_eq!(lp.dampers[0].last_sample().unwrap().voltage, 5.0);
}
