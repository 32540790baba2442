use serde_json::json;

use super::*;
use crate::{PlantKind, Scenario, Suspension};
use mrdamp_road::RoadSpec;

fn grid(text: &str) -> SweepGrid {
    toml::from_str(text).unwrap()
}

fn expand_err(text: &str) -> (String, String, String) {
    let g = grid(text);
    match expand(&g, &ExpandOptions::default()) {
        Err(Error::InvalidParameter { field, value, expected }) => (field, value, expected),
        other => panic!("expected an invalid parameter, got {other:?}"),
    }
}

const BASE: &str = r#"
[base]
plant = "quarter-car"
road = { kind = "random", duration = 0.05 }
suspension = "passive"
"#;

#[test]
fn axes_keep_the_written_order_and_the_last_varies_fastest() {
    let g = grid(&format!(
        "{BASE}\n[grid]\nsuspension = [\"passive\", \"skyhook+cs\"]\nroad.speed = {{ start = 10, through = 30, step = 10 }}\nseeds = [1, 2]\n"
    ));
    let keys: Vec<&str> = g.axes.iter().map(|a| a.key.as_str()).collect();
    assert_eq!(keys, ["suspension", "road.speed", "seeds"]);
    assert_eq!(g.len(), 12);
    let runs = expand(&g, &ExpandOptions::default()).unwrap();
    assert_eq!(runs.len(), 12);
    let seen: Vec<(String, f64, u64)> = runs
        .iter()
        .map(|r| match &r.scenario.road {
            RoadSpec::Random { seed, speed, .. } => (r.scenario.suspension.to_string(), *speed, *seed),
            other => panic!("{other:?}"),
        })
        .collect();
    let mut expected = Vec::new();
    for s in ["passive", "skyhook+cs"] {
        for v in [10.0, 20.0, 30.0] {
            for seed in [1, 2] {
                expected.push((s.to_string(), v, seed));
            }
        }
    }
    assert_eq!(seen, expected);
    assert!(runs.iter().enumerate().all(|(i, r)| r.index == i));
    assert_eq!(
        runs[7].point,
        vec![
            ("suspension".to_string(), json!("skyhook+cs")),
            ("road.speed".to_string(), json!(10)),
            ("seeds".to_string(), json!(2))
        ]
    );
    // Only the MR runs carry the MR damper, as `Scenario::new` makes them.
    assert!(runs[0].scenario.mr_damper.is_none());
    assert!(runs[6].scenario.mr_damper.is_some());
}

#[test]
fn defaults_are_simulate_s() {
    let g = grid("[base]\nplant = \"quarter-car\"\nroad = \"random\"\nsuspension = \"skyhook+cs\"\n");
    let runs = expand(&g, &ExpandOptions::default()).unwrap();
    assert_eq!(runs.len(), 1);
    let road = RoadSpec::Random { seed: 1, speed: 20.0, duration: 10.0 };
    let sim = mrdamp_sim::SimConfig { duration: 10.0, ..Default::default() };
    let expected = Scenario::new(PlantKind::QuarterCar, road, "skyhook+cs".parse().unwrap(), None, sim);
    assert_eq!(*runs[0].scenario, expected);
    // The bump runs 5 s; `sim.duration` sets a random road's length.
    let g = grid("[base]\nplant = \"seat\"\nroad = \"bump\"\nsuspension = \"passive\"\n");
    let s = &expand(&g, &ExpandOptions::default()).unwrap()[0].scenario;
    assert_eq!((s.sim.duration, s.base), (5.0, Some(Suspension::Passive)));
    assert!(s.seat.is_some());
    let g = grid(
        "[base]\nplant = \"quarter-car\"\nroad = \"random\"\nsuspension = \"passive\"\nsim.duration = 0.5\n",
    );
    let s = &expand(&g, &ExpandOptions::default()).unwrap()[0].scenario;
    assert_eq!(s.road, RoadSpec::Random { seed: 1, speed: 20.0, duration: 0.5 });
}

#[test]
fn whole_tables_are_set_before_the_fields_inside_them() {
    let g = grid(&format!(
        "{BASE}\n[grid]\nseeds = [7]\nroad = [\"random\", {{ kind = \"band-limited\", duration = 1.0 }}]\nplant = [\"quarter-car\", \"seat\"]\n"
    ));
    let runs = expand(&g, &ExpandOptions::default()).unwrap();
    assert_eq!(runs.len(), 4);
    assert!(matches!(runs[0].scenario.road, RoadSpec::Random { seed: 7, .. }));
    assert!(matches!(runs[3].scenario.road, RoadSpec::BandLimited { seed: 7, .. }));
    // The seat's parameters and base appear only on the seat's runs.
    assert!(runs[0].scenario.seat.is_none() && runs[0].scenario.base.is_none());
    assert!(runs[1].scenario.seat.is_some() && runs[1].scenario.base.is_some());
}

#[test]
fn ranges_state_their_end_and_round_float_steps() {
    let values = |r: &str| {
        let g = grid(&format!("[grid]\nx = {r}\n"));
        g.axes[0].values.clone()
    };
    assert_eq!(values("{ start = 1, stop = 4, step = 1 }"), vec![json!(1), json!(2), json!(3)]);
    assert_eq!(values("{ start = 1, through = 4, step = 1 }"), vec![json!(1), json!(2), json!(3), json!(4)]);
    assert_eq!(
        values("{ start = 0.1, through = 0.3, step = 0.1 }"),
        vec![json!(0.1), json!(0.2), json!(0.3)]
    );
    assert_eq!(values("{ start = 0.0, stop = 0.3, step = 0.1 }"), vec![json!(0.0), json!(0.1), json!(0.2)]);
    assert_eq!(values("{ start = 3, through = 1, step = -1 }"), vec![json!(3), json!(2), json!(1)]);
    assert_eq!(values("{ start = 2, through = 2, step = 1 }"), vec![json!(2)]);
    for bad in [
        "{ start = 1, step = 1 }",
        "{ start = 1, stop = 3, through = 3, step = 1 }",
        "{ start = 1, stop = 3, step = 0 }",
        "{ start = 1, stop = 3, step = -1 }",
        "{ start = 0, stop = 1e9, step = 1e-3 }",
        "{ start = 0, stop = 3, step = 1, by = 2 }",
        "[]",
        "3",
    ] {
        let e = toml::from_str::<SweepGrid>(&format!("[grid]\nx = {bad}\n")).unwrap_err().to_string();
        assert!(e.contains("x = "), "{bad}: {e}");
    }
}

#[test]
fn a_bad_value_names_the_grid_key_its_value_and_the_valid_range() {
    let (key, value, expected) =
        expand_err(&format!("{BASE}\n[grid]\nsuspension = [\"passive\", \"skyhok+cs\"]\n"));
    assert_eq!((key.as_str(), value.as_str()), ("suspension", "\"skyhok+cs\""));
    assert!(expected.contains("skyhook"), "{expected}");
    let smc = BASE.replace("\"passive\"", "\"smc+cs\"");
    let (key, value, expected) = expand_err(&format!("{smc}\n[grid]\nsliding_mode.lambda = [120, -5]\n"));
    assert_eq!((key.as_str(), value.as_str()), ("sliding_mode.lambda", "-5"));
    assert!(expected.contains("physical range [0, 10000] 1/s"), "{expected}");
    let (key, _, expected) = expand_err(&format!("{BASE}\n[grid]\nroad.speed = [20, \"fast\"]\n"));
    assert_eq!(key, "road.speed");
    assert!(
        expected.contains("fast") || expected.contains("f64") || expected.contains("float"),
        "{expected}"
    );
    let (key, _, expected) = expand_err(&format!("{BASE}\n[grid]\nplant = [\"quarter-car\", \"bus\"]\n"));
    assert_eq!(key, "plant");
    assert!(expected.contains("quarter-car"), "{expected}");
}

#[test]
fn an_unknown_field_is_refused_with_the_fields_there_are() {
    let (key, value, expected) = expand_err(&format!("{BASE}\n[grid]\nsim.seed = [1, 2]\n"));
    assert_eq!((key.as_str(), value.as_str()), ("sim.seed", "1"));
    assert!(expected.contains("dt") && expected.contains("substeps"), "{expected}");
    let (key, ..) = expand_err(&format!("{BASE}\n[grid]\nvehicle_speed = [1, 2]\n"));
    assert_eq!(key, "vehicle_speed");
    // A misspelt field inside the road is refused by the road itself.
    let (key, _, expected) = expand_err(&format!("{BASE}\n[grid]\nroad.sped = [1, 2]\n"));
    assert_eq!(key, "road.sped");
    assert!(expected.contains("sped"), "{expected}");
    // A base field is named as such.
    let (key, ..) = expand_err(&format!("{BASE}\nsim.dtt = 1\n"));
    assert_eq!(key, "[base] sim.dtt");
    let (key, _, expected) = expand_err("[base]\nplant = \"quarter-car\"\nroad = \"bump\"\n");
    assert_eq!(key, "suspension");
    assert!(expected.contains("[base]"), "{expected}");
}

#[test]
fn a_field_set_twice_is_refused() {
    let e = toml::from_str::<SweepGrid>("[grid]\nseeds = [1]\nroad.seed = [2]\n").unwrap_err().to_string();
    assert!(e.contains("road.seed") && e.contains("seeds"), "{e}");
    // A table and a field inside it may both be swept: the table is set first.
    assert!(toml::from_str::<SweepGrid>("[grid]\nroad = [\"bump\"]\n\"road.speed\" = [2]\n").is_ok());
    let e = toml::from_str::<SweepGrid>("[grid]\nx = [1]\n[other]\n").unwrap_err().to_string();
    assert!(e.contains("other"), "{e}");
}

#[test]
fn networks_resolve_by_name_and_default_only_where_used() {
    let net = NetworkSource::File("no/such/network.json".into());
    let options = ExpandOptions { networks: vec![], default_network: Some(net) };
    let g = grid(&format!("{BASE}\n[grid]\nsuspension = [\"passive\", \"smc+inverse-rnn\"]\n"));
    // The default is used by the inverse-RNN run only; reading it fails, naming it.
    match expand(&g, &options) {
        Err(e) => assert!(e.to_string().contains("no/such/network.json"), "{e}"),
        Ok(_) => panic!("a missing network must be refused"),
    }
    let g = grid(&format!("{BASE}\nnetwork = \"no/such/network.json\"\n"));
    let runs = expand(&g, &options).unwrap();
    assert_eq!(runs[0].scenario.network, None, "a passive run names no network");
}
