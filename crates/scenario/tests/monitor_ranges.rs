#![allow(clippy::panic)] // the test helper `peaks` fails the test on a missing column
//! The sensor monitor's full scales (`SensorRanges::quarter_car`) against healthy runs: every
//! controlled quarter-car suspension, fault-free, on the thesis bump and on the random road of
//! the fault study (`mrdamp_experiments::fault_study`: bump 5 s, random road seed 1 at 20 m/s
//! for 10 s) runs under the supervisor without a single alarm. A fault that never begins
//! (`all:nan@1000`) puts the run through the faulty sensor stage and the fail-safe supervisor
//! while the controllers see the truth, so any detection is a false alarm.

use mrdamp_road::{BumpParams, RoadSpec};
use mrdamp_scenario::{PlantKind, Scenario, ShippedNetwork, Suspension, run};
use mrdamp_sim::SimConfig;
use mrdamp_sim::fault::{Sensor, SensorRanges};

/// The fault study's roads and run lengths (s).
fn roads() -> [(&'static str, RoadSpec, f64); 2] {
    [
        ("bump", RoadSpec::Bump { speed: BumpParams::THESIS_SPEED }, 5.0),
        ("random", RoadSpec::Random { seed: 1, speed: 20.0, duration: 10.0 }, 10.0),
    ]
}

/// Each sensor's largest |reading| over a quarter-car record, in the order of [`Sensor::ALL`].
fn peaks(record: &mrdamp_sim::Record) -> [f64; 8] {
    let col = |name: &str| record.column(name).unwrap_or_else(|| panic!("no `{name}`"));
    let (xdot_b, xdot_w) = (col("xdot_b"), col("xdot_w"));
    let stroke_velocity: Vec<f64> = xdot_b.iter().zip(xdot_w).map(|(b, w)| b - w).collect();
    let columns: [&[f64]; 8] = [
        col("x_b"),
        xdot_b,
        col("body_acceleration"),
        col("x_w"),
        xdot_w,
        col("sws"),
        &stroke_velocity,
        col("damper_force"),
    ];
    columns.map(|c| c.iter().fold(0.0_f64, |m, v| m.max(v.abs())))
}

#[test]
fn fault_free_runs_of_every_suspension_on_bump_and_random_road_raise_no_alarm() {
    let network = ShippedNetwork::named("inverse-rnn").expect("the shipped inverse network").source();
    let suspensions: Vec<Suspension> = Suspension::names()
        .iter()
        .filter_map(|n| n.parse().ok())
        .filter(|s| matches!(s, Suspension::Controlled(..)))
        .collect();
    assert_eq!(suspensions.len(), 16);
    let ranges = SensorRanges::quarter_car();
    let mut alarms = Vec::new();
    let mut worst: [(f64, String); 8] = std::array::from_fn(|_| (0.0, String::new()));
    for suspension in &suspensions {
        for (road_name, road, duration) in roads() {
            let sim = SimConfig { duration, ..SimConfig::default() };
            let mut scenario = Scenario::new(PlantKind::QuarterCar, road, *suspension, None, sim)
                .with_network(network.clone());
            scenario.faults = vec!["all:nan@1000".parse().unwrap()];
            let result = run(&scenario).unwrap_or_else(|e| panic!("{suspension} on {road_name}: {e}"));
            let report = result.faults.as_ref().expect("a fault report");
            for a in &report.unattributed {
                let (sensor, check, time) = (a.sensor.name(), a.check, a.time);
                alarms.push(format!("{suspension} on {road_name}: {sensor} {check:?} at {time} s"));
            }
            for (i, peak) in peaks(&result.record).into_iter().enumerate() {
                if peak > worst[i].0 {
                    worst[i] = (peak, format!("{suspension} on {road_name}"));
                }
            }
        }
    }
    for (s, (peak, run)) in Sensor::ALL.iter().zip(&worst) {
        println!(
            "{:>18}: fault-free peak {peak:.4} ({run}), full scale {} (peak = {:.0} % of it)",
            s.name(),
            ranges.of(*s),
            100.0 * peak / ranges.of(*s)
        );
    }
    assert!(alarms.is_empty(), "false alarms on fault-free runs:\n{}", alarms.join("\n"));
    // The peaks read in the runs are below every full scale (what the range check tests).
    for (s, (peak, run)) in Sensor::ALL.iter().zip(&worst) {
        assert!(
            *peak < ranges.of(*s),
            "{}: {peak} ({run}) beyond the full scale {}",
            s.name(),
            ranges.of(*s)
        );
    }
}

#[test]
fn the_load_cell_reads_the_damper_force_at_the_stroke_velocity_full_scale() {
    // The argument of `SensorRanges::quarter_car`: the Table 4.1 damper, driven at the stroke
    // velocity's full scale at the vehicle's V_max, exerts a force within the load cell's.
    use mrdamp_bouc_wen::ModifiedBoucWen;
    use mrdamp_core::{Damper, DamperController};
    use mrdamp_scenario::AnyDamperController;
    use mrdamp_sim::prescribed::{Analytic, DriveSettings, drive};
    let ranges = SensorRanges::quarter_car();
    let speed = ranges.of(Sensor::StrokeVelocity);
    let v_max =
        AnyDamperController::new(mrdamp_scenario::DamperKind::Cs, &Default::default(), None).unwrap().v_max();
    let d = ModifiedBoucWen::table_4_1();
    let n = 50; // 50 ms from mid-stroke: the hysteretic part saturates within it
    let x0 = -0.5 * speed * n as f64 * 1e-3;
    let motion = Analytic { trajectory: move |t: f64| (x0 + speed * t, speed), t0: 0.0, dt: 1e-3 };
    let settings = DriveSettings { t0: 0.0, dt: 1e-3, substeps: 100, divergence_limit: 1e7 };
    let driven = drive(&d, &motion, &vec![v_max; n], settings, d.rest_state(x0, v_max)).unwrap();
    let force = driven.force.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
    println!(
        "damper force at {speed} m/s and {v_max} V: {force:.0} N; load cell {} N",
        ranges.of(Sensor::Force)
    );
    assert!(force > 0.8 * ranges.of(Sensor::Force) && force < ranges.of(Sensor::Force), "{force} N");
}
