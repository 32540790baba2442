//! Invariants under every fault (proptest): whatever fault hits the sensors or the supply, on
//! whatever controlled suspension, the commanded voltage stays within `[0, V_max]` at every
//! sample and the quarter car stays bounded (the run finishes, `max |x_b|` < 1 m).

use mrdamp_core::DamperController;
use mrdamp_road::RoadSpec;
use mrdamp_scenario::{AnyDamperController, DamperKind, PlantKind, Scenario, Suspension, SystemKind, run};
use mrdamp_sim::SimConfig;
use mrdamp_sim::fault::Sensor;
use proptest::prelude::*;

fn kinds() -> impl Strategy<Value = String> {
    let level = prop_oneof![
        (-3.0f64..3.0).prop_map(|p| format!("{}%", (p * 100.0).round())),
        (-2000.0f64..2000.0).prop_map(|v| format!("{v}")),
    ];
    let positive = prop_oneof![
        (0.1f64..300.0).prop_map(|p| format!("{p}%")),
        (1e-4f64..500.0).prop_map(|v| format!("{v}")),
    ];
    prop_oneof![
        Just("nan".to_string()),
        Just("dropout=hold".to_string()),
        Just("dropout=zero".to_string()),
        Just("stuck".to_string()),
        level.clone().prop_map(|l| format!("stuck={l}")),
        level.prop_map(|l| format!("bias={l}")),
        positive.clone().prop_map(|l| format!("noise={l}")),
        positive.prop_map(|l| format!("quantise={l}")),
        (0.0f64..0.2).prop_map(|d| format!("delay={d}")),
    ]
}

fn fault() -> impl Strategy<Value = String> {
    let target = prop_oneof![
        (0..Sensor::ALL.len()).prop_map(|i| Sensor::NAMES[i].to_string()),
        Just("all".to_string()),
    ];
    let window = (0.0f64..1.2, proptest::option::of(0.01f64..1.0))
        .prop_map(|(s, len)| len.map_or(format!("{s}"), |l| format!("{s}-{}", s + l)));
    prop_oneof![
        4 => (target, kinds(), window.clone()).prop_map(|(t, k, w)| format!("{t}:{k}@{w}")),
        1 => window.prop_map(|w| format!("power:loss@{w}")),
    ]
}

fn suspension() -> impl Strategy<Value = Suspension> {
    // The inverse RNN needs a network file; the other 12 controlled suspensions are sampled here
    // (the fault study in the report runs all 16 under every kind).
    (0..4usize, 0..3usize).prop_map(|(s, d)| {
        let damper = [DamperKind::Cs, DamperKind::Hsf, DamperKind::Sfm][d];
        Suspension::Controlled(SystemKind::ALL[s].0, damper)
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn voltage_in_range_and_car_bounded_under_any_fault(
        suspension in suspension(),
        faults in proptest::collection::vec(fault(), 1..3),
        random in any::<bool>(),
    ) {
        let road = if random {
            RoadSpec::Random { seed: 3, speed: 20.0, duration: 1.5 }
        } else {
            RoadSpec::Bump { speed: 0.856 }
        };
        let sim = SimConfig { duration: 1.5, ..SimConfig::default() };
        let mut scenario = Scenario::new(PlantKind::QuarterCar, road, suspension, None, sim);
        scenario.faults = faults.iter().map(|f| f.parse().unwrap()).collect();
        let Suspension::Controlled(_, damper) = suspension else { unreachable!() };
        let v_max = AnyDamperController::new(damper, &Default::default(), None).unwrap().v_max();
        let result = run(&scenario);
        prop_assert!(result.is_ok(), "{faults:?} on {suspension}: {:?}", result.err());
        let result = result.unwrap();
        let volts = result.record.column("voltage").unwrap();
        prop_assert!(volts.iter().all(|v| (0.0..=v_max).contains(v)), "{faults:?} on {suspension}");
        let x_b = result.record.column("body_displacement").unwrap();
        prop_assert!(x_b.iter().all(|x| x.abs() < 1.0), "{faults:?} on {suspension}");
        // Every detected fault: 0 V and the fail-safe flag from the sample of detection on
        // (power back after a loss window may resume control, so only that sample is checked).
        let flags = result.record.column("fail_safe").unwrap();
        for outcome in &result.faults.as_ref().unwrap().faults {
            if let Some(t) = outcome.detected_at {
                let k = (t / sim.dt).round() as usize;
                prop_assert_eq!(volts[k], 0.0, "{}", outcome.fault);
                prop_assert_eq!(flags[k], 1.0, "{}", outcome.fault);
            }
        }
    }
}
