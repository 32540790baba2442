#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]
//! Closed-loop smoke test: the quarter car (Table 6.1) with the Table 4.1 modified Bouc-Wen
//! damper over the thesis bump (eq 6.22 at V₀), sliding mode + continuous state against the
//! MR-passive suspension (0 V).

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::ConstantVoltage;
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
    let mut lp = ClosedLoop {
        plant: QuarterCar::new(QuarterCarParams::table_6_1()).unwrap(),
        damper: ModifiedBoucWen::table_4_1(),
        road: Bump::thesis(BumpParams::THESIS_SPEED).unwrap(),
        system: SlidingMode::new(SlidingModeParams::table_6_2()).unwrap(),
        controller: ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap(),
    };
    simulate(&mut lp, &cfg()).unwrap()
}

fn run_mr_passive() -> Record {
    let mut lp = ClosedLoop {
        plant: QuarterCar::new(QuarterCarParams::table_6_1()).unwrap(),
        damper: ModifiedBoucWen::table_4_1(),
        road: Bump::thesis(BumpParams::THESIS_SPEED).unwrap(),
        system: mrdamp_core::NoController,
        controller: ConstantVoltage(0.0),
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
    let v = col(&smc, "voltage");
    eprintln!(
        "bump V0, 3 s: SWS ptp {sws_c:.5} m (SMC+CS) vs {sws_p:.5} m (MR-passive); \
         BA ptp {ba_c:.4} vs {ba_p:.4} m/s^2; DTL ptp {dtl_c:.2} vs {dtl_p:.2} N; \
         mean voltage {:.4} V, max {:.3} V",
        v.iter().sum::<f64>() / v.len() as f64,
        v.iter().cloned().fold(0.0, f64::max)
    );
    // Stability: every recorded signal finite, the voltage within [0, 2] V, no fail-safe.
    for name in smc.names() {
        assert!(col(&smc, name).iter().all(|x| x.is_finite()), "{name} not finite");
    }
    assert!(v.iter().all(|&x| (0.0..=2.0).contains(&x)));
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
    use mrdamp_road::PrescribedMotion;
    let body = run_mr_passive();
    let base = PrescribedMotion::new(
        body.dt,
        col(&body, "x_b").to_vec(),
        col(&body, "xdot_b").to_vec(),
        col(&body, "body_acceleration").to_vec(),
    )
    .unwrap();
    let seat = || Seat::new(SeatParams::section_7_2()).unwrap();
    let mut con = ClosedLoop {
        plant: seat(),
        damper: ModifiedBoucWen::table_4_1(),
        road: &base,
        system: SlidingMode::new(SlidingModeParams::seat_chosen()).unwrap(),
        controller: ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap(),
    };
    let c = simulate(&mut con, &cfg()).unwrap();
    let mut pas = ClosedLoop {
        plant: seat(),
        damper: ModifiedBoucWen::table_4_1(),
        road: &base,
        system: mrdamp_core::NoController,
        controller: ConstantVoltage(0.0),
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
