#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]
//! Closed-loop smoke test: the quarter car (Table 6.1) with the Table 4.1 modified Bouc-Wen
//! damper over the thesis bump (eq 6.22 at V₀), sliding mode + continuous state against the
//! MR-passive suspension (0 V).

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::{ConstantVoltage, IdealSensors, Observation, Sensors};
use mrdamp_damper_control::{ContinuousState, ContinuousStateParams};
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_road::{Bump, BumpParams};
use mrdamp_signal::peak_to_peak;
use mrdamp_sim::{ClosedLoop, Record, SimConfig, simulate};
use mrdamp_system_control::{SlidingMode, SlidingModeParams};

fn cfg() -> SimConfig {
    SimConfig { duration: 3.0, ..SimConfig::default() }
}

fn run_smc_cs() -> Record {
    run_smc_cs_through(IdealSensors)
}

fn run_smc_cs_through<N: Sensors>(sensors: N) -> Record {
    let mut lp = ClosedLoop {
        plant: QuarterCar::new(QuarterCarParams::table_6_1()).unwrap(),
        dampers: [ModifiedBoucWen::table_4_1()],
        road: Bump::thesis(BumpParams::THESIS_SPEED).unwrap(),
        sensors: [sensors],
        system: SlidingMode::new(SlidingModeParams::table_6_2()).unwrap(),
        controllers: [ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap()],
    };
    simulate(&mut lp, &cfg()).unwrap()
}

fn run_mr_passive() -> Record {
    let mut lp = ClosedLoop {
        plant: QuarterCar::new(QuarterCarParams::table_6_1()).unwrap(),
        dampers: [ModifiedBoucWen::table_4_1()],
        road: Bump::thesis(BumpParams::THESIS_SPEED).unwrap(),
        sensors: [IdealSensors],
        system: mrdamp_core::NoController,
        controllers: [ConstantVoltage(0.0)],
    };
    simulate(&mut lp, &cfg()).unwrap()
}

fn col<'a>(r: &'a Record, name: &str) -> &'a [f64] {
    r.column(name).unwrap_or_else(|| panic!("no column {name}"))
}

#[test]
fn smc_cs_runs_stably_and_reduces_peak_to_peak_sws() {
    let smc = run_smc_cs();
    let pas = run_mr_passive();
    let (sws_c, sws_p) = (peak_to_peak(col(&smc, "sws")), peak_to_peak(col(&pas, "sws")));
    let (ba_c, ba_p) =
        (peak_to_peak(col(&smc, "body_acceleration")), peak_to_peak(col(&pas, "body_acceleration")));
    let (dtl_c, dtl_p) =
        (peak_to_peak(col(&smc, "dynamic_tyre_load")), peak_to_peak(col(&pas, "dynamic_tyre_load")));
    let voltage = col(&smc, "voltage");
    eprintln!(
        "bump V0, 3 s: SWS ptp {sws_c:.5} m (SMC+CS) vs {sws_p:.5} m (MR-passive); \
         BA ptp {ba_c:.4} vs {ba_p:.4} m/s^2; DTL ptp {dtl_c:.2} vs {dtl_p:.2} N; \
         mean voltage {:.4} V, max {:.3} V",
        voltage.iter().sum::<f64>() / voltage.len() as f64,
        voltage.iter().cloned().fold(0.0, f64::max)
    );
    // Stability: every recorded signal finite, the voltage within [0, 2] V, no fail-safe.
    for name in smc.names() {
        assert!(col(&smc, name).iter().all(|x| x.is_finite()), "{name} not finite");
    }
    assert!(voltage.iter().all(|&x| (0.0..=2.0).contains(&x)));
    assert!(col(&smc, "fail_safe").iter().all(|&f| f == 0.0));
    // Settling: the bump is over at 1.43 s. The skyhook reference has a slow pole
    // k_ref/c_ref = 0.39 1/s (τ = 2.6 s), so the body creeps back rather than coming to rest;
    // over the last 0.5 s we require no oscillation left: |ẋ_b| < 5 mm/s and |SWS| < 5 mm
    // (the bump's SWS excursion is ≈ 28 mm peak to peak).
    let tail = |name: &str| col(&smc, name)[smc.len() - 500..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (vb_tail, sws_tail) = (tail("xdot_b"), tail("sws"));
    eprintln!("last 0.5 s: max |xdot_b| {vb_tail:.2e} m/s, max |sws| {sws_tail:.2e} m");
    assert!(vb_tail < 5e-3 && sws_tail < 5e-3, "not settled");
    // The controller does something: SMC+CS reduces the peak-to-peak SWS.
    assert!(sws_c < sws_p, "SWS ptp {sws_c} >= {sws_p}");
}

/// The seat (§7.2) with the chosen seat SMC (eqs 7.10–7.15) and CS, on the body motion of the
/// MR-passive quarter car over the bump (Pas/Con), against the MR-passive seat (Pas/Pas).
#[test]
fn seat_smc_cs_runs_stably_on_the_passive_body_motion() {
    use mrdamp_plants::{Seat, SeatParams};
    use mrdamp_road::BaseMotion;
    let body = run_mr_passive();
    let base = BaseMotion::new(
        body.dt,
        col(&body, "x_b").to_vec(),
        col(&body, "xdot_b").to_vec(),
        col(&body, "body_acceleration").to_vec(),
    )
    .unwrap();
    let seat = || Seat::new(SeatParams::section_7_2()).unwrap();
    let mut con = ClosedLoop {
        plant: seat(),
        dampers: [ModifiedBoucWen::table_4_1()],
        road: &base,
        sensors: [IdealSensors],
        system: SlidingMode::new(SlidingModeParams::seat_chosen()).unwrap(),
        controllers: [ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap()],
    };
    let c = simulate(&mut con, &cfg()).unwrap();
    let mut pas = ClosedLoop {
        plant: seat(),
        dampers: [ModifiedBoucWen::table_4_1()],
        road: &base,
        sensors: [IdealSensors],
        system: mrdamp_core::NoController,
        controllers: [ConstantVoltage(0.0)],
    };
    let p = simulate(&mut pas, &cfg()).unwrap();
    let (st_c, st_p) = (peak_to_peak(col(&c, "seat_travel")), peak_to_peak(col(&p, "seat_travel")));
    let (sa_c, sa_p) =
        (peak_to_peak(col(&c, "seat_acceleration")), peak_to_peak(col(&p, "seat_acceleration")));
    eprintln!(
        "seat on MR-passive body, bump V0, 3 s: travel ptp {st_c:.5} m (SMC+CS) vs {st_p:.5} m (MR-passive); \
         acceleration ptp {sa_c:.4} vs {sa_p:.4} m/s^2"
    );
    for name in c.names() {
        assert!(col(&c, name).iter().all(|x| x.is_finite()), "{name} not finite");
    }
    assert!(col(&c, "voltage").iter().all(|&x| (0.0..=2.0).contains(&x)));
}

/// FNV-1a over every recorded value's bits, column by column, names included.
fn digest(r: &Record) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for b in bytes {
            h = (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for name in r.names() {
        eat(name.as_bytes());
        for x in col(r, name) {
            eat(&x.to_bits().to_le_bytes());
        }
    }
    h
}

/// The engine's output bit for bit: the SMC + CS quarter car over the bump (every column,
/// 3 s) hashes to the recorded digest `GOLDEN_SMC_CS`. Any change to the arithmetic of the
/// plant, the damper, the controllers or the integrator moves it; a refactoring that claims
/// to be bit-identical must keep it.
#[test]
fn smc_cs_record_is_bit_identical_to_the_recorded_digest() {
    let d = digest(&run_smc_cs());
    eprintln!("digest {d:#018x}");
    assert_eq!(d, GOLDEN_SMC_CS, "{d:#018x}");
}

const GOLDEN_SMC_CS: u64 = 0xf0ea_4c59_19bb_5aa6;

/// Reports the damper force `force` (N) and the wheel displacement `wheel` (m) too high;
/// `at_samples` false applies the biases only between samples (to the reference model).
struct Bias {
    force: f64,
    wheel: f64,
    at_samples: bool,
}
impl Sensors for Bias {
    fn sample(&mut self, truth: &Observation) -> Observation {
        if self.at_samples { self.between_samples(truth) } else { *truth }
    }
    fn between_samples(&self, truth: &Observation) -> Observation {
        Observation {
            damper_force: truth.damper_force + self.force,
            lower_displacement: truth.lower_displacement + self.wheel,
            ..*truth
        }
    }
}

#[test]
fn a_zero_bias_sensor_reproduces_the_ideal_record_bit_for_bit() {
    let zero = run_smc_cs_through(Bias { force: 0.0, wheel: 0.0, at_samples: true });
    assert_eq!(digest(&zero), GOLDEN_SMC_CS);
}

#[test]
fn a_force_bias_reaches_the_damper_controller_and_moves_the_voltage() {
    let ideal = run_smc_cs();
    let biased = run_smc_cs_through(Bias { force: 50.0, wheel: 0.0, at_samples: true });
    // CS reads the measured force (eq 6.12): 50 N too high changes the command...
    let (vi, vb) = (col(&ideal, "voltage"), col(&biased, "voltage"));
    let changed = vi.iter().zip(vb).filter(|(a, b)| a != b).count();
    eprintln!("force bias 50 N: {changed} of {} voltages changed", vi.len());
    assert!(changed > vi.len() / 10, "{changed}");
    // ...while the first row's plant signals, recorded before any command acts, are the truth.
    for name in ["sws", "body_acceleration", "dynamic_tyre_load", "damper_force", "x_b", "x_w"] {
        assert_eq!(col(&ideal, name)[0].to_bits(), col(&biased, name)[0].to_bits(), "{name}");
    }
}

#[test]
fn the_reference_model_integrates_the_sensors_view_between_samples() {
    let ideal = run_smc_cs();
    let biased = run_smc_cs_through(Bias { force: 0.0, wheel: 0.01, at_samples: false });
    // Only the reference model (eq 6.4, driven by the wheel displacement) sees the bias: the
    // first command is the ideal one, later ones follow the shifted reference.
    let (fi, fb) = (col(&ideal, "desired_force"), col(&biased, "desired_force"));
    assert_eq!(fi[0].to_bits(), fb[0].to_bits());
    assert!(fi.iter().zip(fb).any(|(a, b)| (a - b).abs() > 1.0), "the reference model ignored the sensors");
}
