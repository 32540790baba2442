//! Tests of the defaults and of a patch applied to a scenario.

use std::path::{Path, PathBuf};

use mrdamp_road::RoadSpec;

use super::*;
use crate::patch::named;
use crate::{SlidingModePatch, ValidScenario};
use mrdamp_road::RoadName;

fn message(a: &ScenarioPatch) -> String {
    resolve(a).unwrap_err().to_string()
}

#[test]
fn defaults_are_the_flags_defaults() {
    let s = resolve(&named("quarter-car", "random", "skyhook+cs")).unwrap();
    assert_eq!(s.road, RoadSpec::Random { seed: 1, speed: 20.0, duration: 10.0 });
    assert_eq!((s.sim.dt, s.sim.substeps, s.sim.duration), (1e-3, 10, 10.0));
    assert_eq!(s.network, None, "no network for a suspension that does not use it");
    let s = resolve(&named("seat", "bump", "smc+inverse-rnn")).unwrap();
    assert_eq!(s.network.map(|n| n.name()).as_deref(), Some("inverse-rnn (shipped)"));
    assert_eq!(s.base, Some(Suspension::Passive));
    assert_eq!(s.sim.duration, 5.0);
    let s = resolve(&named("full-car", "band-limited", "skyhook+cs")).unwrap();
    assert_eq!(s.vehicle.and_then(|v| v.speed), Some(mrdamp_road::RoadSpec::DEFAULT_SPEED));
}

#[test]
fn the_default_scenario_is_the_required_settings_alone() {
    let d = Scenario::default();
    assert_eq!(resolve(&named("quarter-car", "bump", "passive")).unwrap(), d);
    assert_eq!(
        (d.plant, d.suspension, d.road.clone()),
        (PlantKind::QuarterCar, Suspension::Passive, RoadSpec::Bump { speed: 0.856 })
    );
    assert_eq!((d.sim.dt, d.sim.substeps, d.sim.duration), (1e-3, 10, 5.0));
    d.check().unwrap();
    assert_eq!(d.apply(&ScenarioPatch::default()).unwrap(), d, "nothing given: the defaults");
}

#[test]
fn bad_input_names_the_setting_by_its_path() {
    let a = named("quarter-car", "bump", "passive");
    assert_eq!(
        message(&ScenarioPatch { duration: Some(-1.0), ..a.clone() }),
        "sim.duration = -1: must be finite and > 0 (s)"
    );
    assert!(message(&ScenarioPatch { dt: Some(0.0), ..a.clone() }).starts_with("sim.dt = 0:"));
    let m = message(&ScenarioPatch { base: Some(Suspension::Passive), ..a.clone() });
    assert!(m.starts_with("base = passive: applies only to the seat"), "{m}");
    for (path, missing) in [
        ("plant", ScenarioPatch { plant: None, ..a.clone() }),
        ("suspension", ScenarioPatch { suspension: None, ..a.clone() }),
        ("road", ScenarioPatch { road: None, ..a.clone() }),
    ] {
        let m = message(&missing);
        assert_eq!(m, format!("{path} = (none): is required (or a base scenario)"));
    }
    let sliding_mode = SlidingModePatch { mu: Some(0.5), ..SlidingModePatch::default() };
    let m =
        message(&ScenarioPatch { sliding_mode, suspension: Some("smc+cs".parse().unwrap()), ..a.clone() });
    assert!(m.starts_with("sliding_mode.mu = 0.5:"), "{m}");
    let m = message(&ScenarioPatch { sliding_mode, ..a.clone() });
    assert!(m.starts_with("sliding_mode = passive: applies only when"), "{m}");
    let m = message(&ScenarioPatch { speed: Some(-3.0), ..a.clone() });
    assert!(m.starts_with("road.speed = -3:"), "{m}");
    let missing = PathBuf::from("/nonexistent/params.json");
    let m = message(&ScenarioPatch {
        damper_params: Some(missing),
        suspension: Some(Suspension::MrPassive),
        ..a
    });
    assert!(m.starts_with("mr_damper /nonexistent/params.json: "), "{m}");
}

#[test]
fn a_setting_text_is_parsed_once_and_named_by_its_path() {
    use crate::setting_names::parse;
    let e = parse::<Suspension>("base", "sky").unwrap_err().to_string();
    assert!(e.starts_with("base = sky: must be passive"), "{e}");
    let e = parse::<Suspension>("suspension", "sky").unwrap_err().to_string();
    assert!(e.starts_with("suspension = sky:"), "{e}");
    let e = parse::<PlantKind>("plant", "bus").unwrap_err().to_string();
    assert!(e.starts_with("plant = bus:"), "{e}");
    let e = parse::<RoadName>("road", "iso8608:Q").unwrap_err().to_string();
    assert!(e.starts_with("road = iso8608:Q:"), "{e}");
}

#[test]
fn each_front_end_renders_the_path_in_its_words() {
    use crate::setting_names::{FrontEnd, in_words, parse};
    let a = named("quarter-car", "bump", "smc+cs");
    let sliding_mode = SlidingModePatch { m_0: Some(-1.0), ..SlidingModePatch::default() };
    let e = resolve(&ScenarioPatch { sliding_mode, ..a }).unwrap_err();
    assert!(in_words(e.clone(), FrontEnd::Cli).to_string().starts_with("--smc-m0 = -1:"), "{e}");
    assert!(in_words(e, FrontEnd::Python).to_string().starts_with("smc_m0 = -1:"));
    let e = parse::<PlantKind>("plant", "bus").unwrap_err();
    assert!(in_words(e.clone(), FrontEnd::Cli).to_string().starts_with("--plant = bus:"));
    assert!(in_words(e, FrontEnd::Python).to_string().starts_with("plant = bus:"));
}

#[test]
fn settings_override_a_base_and_the_rest_is_kept() {
    let mut base = resolve(&named("quarter-car", "random", "smc+cs")).unwrap();
    base.quarter_car.m_b = 250.0;
    base.faults = vec!["force:stuck@1".parse().unwrap()];
    assert_eq!(base.apply(&ScenarioPatch::default()).unwrap(), base, "nothing given: the base itself");
    let rerun = base.apply(&ScenarioPatch { seed: Some(3), ..ScenarioPatch::default() }).unwrap();
    assert_eq!(rerun.faults, base.faults, "a base's faults are kept");
    let a = ScenarioPatch { seed: Some(7), duration: Some(4.0), dt: Some(5e-4), ..ScenarioPatch::default() };
    let s = base.apply(&a).unwrap();
    assert_eq!(s.road, RoadSpec::Random { seed: 7, speed: 20.0, duration: 4.0 });
    assert_eq!((s.sim.dt, s.sim.duration, s.quarter_car.m_b), (5e-4, 4.0, 250.0));
    let s = base.apply(&ScenarioPatch { road: Some(RoadName::Bump), ..ScenarioPatch::default() }).unwrap();
    assert_eq!((s.road, s.sim.duration), (RoadSpec::Bump { speed: 0.856 }, 5.0));
    let s = base
        .apply(&ScenarioPatch { suspension: Some(Suspension::Passive), ..ScenarioPatch::default() })
        .unwrap();
    assert_eq!((s.suspension, s.mr_damper), (Suspension::Passive, None));
    let e = base
        .apply(&ScenarioPatch { network: Some(Path::new("n.json").into()), ..ScenarioPatch::default() })
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("network = n.json: applies only"), "{e}");
}

#[test]
fn only_a_validated_scenario_runs() {
    let mut s = resolve(&named("quarter-car", "bump", "passive")).unwrap();
    s.sim.duration = 0.01;
    let good = s.clone();
    s.quarter_car.m_b = -1.0;
    let e = s.clone().validate().unwrap_err().to_string();
    assert!(e.starts_with("quarter_car.m_b = -1"), "{e}");
    let e = crate::run(&s).unwrap_err().to_string();
    assert!(e.starts_with("quarter_car.m_b = -1"), "a scenario is validated before it runs: {e}");
    let valid: ValidScenario = good.clone().validate().unwrap();
    assert_eq!(*valid, good);
    assert_eq!(crate::run(&valid).unwrap().scenario, good);
}
