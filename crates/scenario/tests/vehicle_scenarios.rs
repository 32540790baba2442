//! The half and full car through the scenario layer: every suspension name runs, the
//! per-corner presets scale with the corner, a symmetric car on identical tracks stays
//! symmetric, and the scenario lists the vehicle.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::PathBuf;

use mrdamp_plants::{FullCar, SeatMount, VehicleParams};
use mrdamp_road::RoadSpec;
use mrdamp_scenario::{
    CarSetup, PlantKind, Scenario, Suspension, SystemKind, corner_properties, corner_system, run,
};
use mrdamp_sim::SimConfig;

fn network() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/networks/inverse-rnn.json"))
}

fn sim(duration: f64) -> SimConfig {
    SimConfig { duration, ..SimConfig::default() }
}

#[test]
fn every_suspension_name_runs_on_both_cars() {
    let road = RoadSpec::Random { seed: 3, speed: 20.0, duration: 0.3 };
    let mut names = Suspension::names();
    names.extend(Suspension::modal_names());
    for plant in [PlantKind::HalfCar, PlantKind::FullCar] {
        let mut rms = Vec::new();
        for name in &names {
            let s: Suspension = name.parse().unwrap();
            let sc = Scenario::new(plant, road.clone(), s, None, sim(0.3)).with_network(network());
            let r = run(&sc).unwrap_or_else(|e| panic!("{plant:?} {name}: {e}"));
            let corners = if plant == PlantKind::FullCar { 4 } else { 2 };
            let expected = 3 * corners + if plant == PlantKind::FullCar { 5 } else { 4 };
            let with_mr = if s.uses_mr_damper() { 2 * corners } else { 0 };
            assert_eq!(r.signals.len(), expected + with_mr, "{name}: {:?}", r.signals);
            assert!(r.metrics.values().all(|m| m.rms.is_finite()), "{name}");
            rms.push(r.metrics["body_acceleration"].rms);
        }
        // The suspensions differ: the passive car and the MR-passive one are not the same run.
        assert!((rms[0] - rms[1]).abs() > 1e-6 * rms[0], "{plant:?}: {rms:?}");
    }
}

#[test]
fn per_corner_presets_scale_with_each_corner() {
    let car = FullCar::new(&VehicleParams::SEDAN).unwrap();
    let sky: Vec<_> =
        corner_properties(&car).iter().map(|c| corner_system(SystemKind::Skyhook, c).unwrap()).collect();
    let masses = car.corner_mass();
    // The front corners carry more of the body (b > a) and have the stiffer springs.
    assert!(masses[0] > masses[2]);
    let gains: Vec<String> = sky.iter().map(|c| format!("{c:?}")).collect();
    assert_eq!(gains[0], gains[1]);
    assert_ne!(gains[0], gains[2]);
    let sum: f64 = masses.iter().sum();
    assert!((sum - VehicleParams::SEDAN.m_s).abs() < 1e-9, "{sum}");
}

#[test]
fn a_symmetric_car_on_identical_tracks_does_not_roll() {
    let mut params = VehicleParams::SEDAN;
    params.seat = Some(SeatMount { y: 0.0, ..SeatMount::THESIS_DRIVER });
    let road = RoadSpec::Bump { speed: 2.0 };
    let mut sc = Scenario::new(PlantKind::FullCar, road, Suspension::SMC_CS, None, sim(2.0));
    sc.vehicle = Some(CarSetup { params, speed: None });
    let r = run(&sc).unwrap();
    let col = |n: &str| r.record.column(n).unwrap().to_vec();
    assert_eq!(col("sws_fl"), col("sws_fr"));
    assert_eq!(col("sws_rl"), col("sws_rr"));
    assert!(r.metrics["roll_acceleration"].max_abs < 1e-9, "{:?}", r.metrics["roll_acceleration"]);
    // The rear wheels meet the bump a wheelbase later, so they move.
    assert!(r.metrics["sws_rl"].max_abs > 1e-3);
    // With the seat off-centre (the default) the car rolls.
    let asym = run(&Scenario::new(
        PlantKind::FullCar,
        RoadSpec::Bump { speed: 2.0 },
        Suspension::SMC_CS,
        None,
        sim(2.0),
    ))
    .unwrap();
    assert!(asym.metrics["roll_acceleration"].max_abs > 1e-3);
}

#[test]
fn the_scenario_lists_the_vehicle_and_rejects_what_does_not_apply() {
    let sc = Scenario::new(
        PlantKind::HalfCar,
        RoadSpec::BandLimited { seed: 1, f_max: 3.0, peak: 0.02, duration: 1.0 },
        Suspension::Passive,
        None,
        sim(0.1),
    );
    let v = serde_json::to_value(&sc).unwrap();
    assert_eq!(v["vehicle"]["params"]["m_s"], 1460.0);
    assert_eq!(v["vehicle"]["speed"], 20.0);
    let back: Scenario = serde_json::from_value(v).unwrap();
    assert_eq!(back, sc);
    // The quarter car's JSON has no vehicle.
    let qc = Scenario::new(
        PlantKind::QuarterCar,
        RoadSpec::Bump { speed: 1.0 },
        Suspension::Passive,
        None,
        sim(0.1),
    );
    assert!(serde_json::to_value(&qc).unwrap().get("vehicle").is_none());
    // modal-skyhook is for cars only.
    for plant in [PlantKind::QuarterCar, PlantKind::Seat] {
        let s = "modal-skyhook+cs".parse().unwrap();
        let e = run(&Scenario::new(plant, RoadSpec::Bump { speed: 1.0 }, s, None, sim(0.1))).unwrap_err();
        assert!(e.to_string().contains("half-car and full-car"), "{e}");
    }
    // A speed on a road that has its own.
    let mut sc =
        Scenario::new(PlantKind::FullCar, RoadSpec::Bump { speed: 1.0 }, Suspension::Passive, None, sim(0.1));
    sc.vehicle.as_mut().unwrap().speed = Some(3.0);
    assert!(run(&sc).unwrap_err().to_string().starts_with("vehicle.speed = 3"));
}
