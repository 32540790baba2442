//! SPEC §7: the passive rows are deterministic and must land within 2 % of print.
//! Conventional and MR passive at V₀ (Table 6.4, the V₀ column of 6.5) and Pas/Pas (Table 7.2).
//! The 2V₀ and 4V₀ columns are reported by `cargo xtask reproduce-tables`, not asserted.

use mrdamp_experiments::passive::{passive_tables, quarter_car_bump};
use mrdamp_experiments::thesis::printed;
use mrdamp_road::BumpParams;
use mrdamp_scenario::Suspension;
use mrdamp_sim::SimConfig;

const TOL: f64 = 0.02;

fn close(what: &str, got: f64, want: f64) {
    let rel = (got - want).abs() / want.abs();
    assert!(rel <= TOL, "{what}: reproduced {got}, printed {want}, relative difference {rel:.4} > {TOL}");
}

#[test]
fn table_6_4_and_6_5_v0_passive_rows_within_2_percent() {
    let t = passive_tables(SimConfig::default()).unwrap();
    for row in &t.table_6_5 {
        let v0 = &row.values[0];
        for (sig, got) in [
            ("sws", v0.sws),
            ("body_acceleration", v0.body_acceleration),
            ("dynamic_tyre_load", v0.dynamic_tyre_load),
        ] {
            close(
                &format!("6.5 {} {sig} V0", row.system),
                got,
                printed("6.5", &row.system, sig, Some(0)).unwrap(),
            );
            // Table 6.4 prints BA with one decimal fewer (5.7 vs 5.67); compare SWS and DTL there too.
            if sig != "body_acceleration" {
                close(
                    &format!("6.4 {} {sig}", row.system),
                    got,
                    printed("6.4", &row.system, sig, None).unwrap(),
                );
            }
        }
    }
    close(
        "7.2 pas/pas seat travel",
        t.table_7_2_pas_pas.seat_travel,
        printed("7.2", "pas-pas", "seat_travel", None).unwrap(),
    );
    close(
        "7.2 pas/pas seat acceleration",
        t.table_7_2_pas_pas.seat_acceleration,
        printed("7.2", "pas-pas", "seat_acceleration", None).unwrap(),
    );
}

#[test]
fn halving_the_substep_changes_every_metric_by_less_than_0_1_percent() {
    let v0 = BumpParams::THESIS_SPEED;
    for susp in [Suspension::Passive, Suspension::MrPassive] {
        for speed in [v0, 4.0 * v0] {
            let a = quarter_car_bump(susp, speed, SimConfig::default()).unwrap();
            let b =
                quarter_car_bump(susp, speed, SimConfig { substeps: 20, ..SimConfig::default() }).unwrap();
            for (x, y) in [
                (a.sws, b.sws),
                (a.body_acceleration, b.body_acceleration),
                (a.dynamic_tyre_load, b.dynamic_tyre_load),
            ] {
                let rel = (x - y).abs() / y.abs();
                assert!(rel < 1e-3, "{susp} at {speed} m/s: {x} vs {y} ({rel:.2e})");
            }
        }
    }
}

#[test]
fn halving_the_substep_on_the_random_road_changes_rms_by_less_than_0_1_percent() {
    // The random road is rough (an AR(1) profile): stroke speeds reach ~2 m/s, where the
    // engine must cut samples finer than the 10-sub-step floor to stay stable.
    use mrdamp_road::RoadSpec;
    use mrdamp_scenario::{PlantKind, Scenario, run};
    let road = RoadSpec::Random { seed: 7, speed: 20.0, duration: 5.0 };
    let rms = |substeps: usize| {
        let sim = SimConfig { substeps, duration: 5.0, ..SimConfig::default() };
        let r = run(&Scenario::new(PlantKind::QuarterCar, road.clone(), Suspension::MrPassive, None, sim))
            .unwrap();
        ["sws", "body_acceleration", "dynamic_tyre_load"].map(|s| r.metrics[s].rms)
    };
    for (a, b) in rms(10).into_iter().zip(rms(20)) {
        assert!((a - b).abs() / b < 1e-3, "{a} vs {b}");
    }
}
