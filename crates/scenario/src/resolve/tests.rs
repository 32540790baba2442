//! Tests of the resolution of `mrdamp simulate`'s settings.

use std::path::{Path, PathBuf};

use mrdamp_road::RoadSpec;

use super::*;

fn message(a: &SimulateArgs) -> String {
    resolve(a).unwrap_err().to_string()
}

#[test]
fn defaults_are_the_flags_defaults() {
    let s = resolve(&SimulateArgs::new("quarter-car", "random", "skyhook+cs")).unwrap();
    assert_eq!(s.road, RoadSpec::Random { seed: 1, speed: 20.0, duration: 10.0 });
    assert_eq!((s.sim.dt, s.sim.substeps, s.sim.duration), (1e-3, 10, 10.0));
    assert_eq!(s.network, None, "no network for a suspension that does not use it");
    let s = resolve(&SimulateArgs::new("seat", "bump", "smc+inverse-rnn")).unwrap();
    assert_eq!(s.network.map(|n| n.name()).as_deref(), Some("inverse-rnn (shipped)"));
    assert_eq!(s.base, Some(Suspension::Passive));
    assert_eq!(s.sim.duration, 5.0);
    let s = resolve(&SimulateArgs::new("full-car", "band-limited", "skyhook+cs")).unwrap();
    assert_eq!(s.vehicle.and_then(|v| v.speed), Some(mrdamp_road::RoadSpec::DEFAULT_SPEED));
}

#[test]
fn bad_input_names_the_setting_by_its_path() {
    let a = SimulateArgs::new("quarter-car", "bump", "passive");
    assert!(
        message(&SimulateArgs { suspension: Some("sky".into()), ..a.clone() })
            .starts_with("suspension = sky:")
    );
    assert!(message(&SimulateArgs { plant: Some("bus".into()), ..a.clone() }).starts_with("plant = bus:"));
    assert_eq!(
        message(&SimulateArgs { duration: Some(-1.0), ..a.clone() }),
        "sim.duration = -1: must be finite and > 0 (s)"
    );
    assert!(message(&SimulateArgs { dt: Some(0.0), ..a.clone() }).starts_with("sim.dt = 0:"));
    assert!(message(&SimulateArgs { base: Some("passive".into()), ..a.clone() }).starts_with("base"));
    assert!(message(&SimulateArgs { plant: None, ..a.clone() }).starts_with("plant = (none): is required"));
    let smc = SmcArgs { mu: Some(0.5), ..SmcArgs::default() };
    let m = message(&SimulateArgs { smc, suspension: Some("smc+cs".into()), ..a.clone() });
    assert!(m.starts_with("sliding_mode.mu = 0.5:"), "{m}");
    let m = message(&SimulateArgs { road: Some("iso8608:Q".into()), ..a.clone() });
    assert!(m.starts_with("road = iso8608:Q:"), "{m}");
    let m = message(&SimulateArgs { speed: Some(-3.0), ..a.clone() });
    assert!(m.starts_with("road.speed = -3:"), "{m}");
    let missing = PathBuf::from("/nonexistent/params.json");
    let m =
        message(&SimulateArgs { damper_params: Some(missing), suspension: Some("mr-passive".into()), ..a });
    assert!(m.starts_with("mr_damper /nonexistent/params.json: "), "{m}");
}

#[test]
fn each_front_end_renders_the_path_in_its_words() {
    use crate::setting_names::{FrontEnd, in_words};
    let a = SimulateArgs::new("quarter-car", "bump", "smc+cs");
    let smc = SmcArgs { m_0: Some(-1.0), ..SmcArgs::default() };
    let e = resolve(&SimulateArgs { smc, ..a.clone() }).unwrap_err();
    assert!(in_words(e.clone(), FrontEnd::Cli).to_string().starts_with("--smc-m0 = -1:"), "{e}");
    assert!(in_words(e, FrontEnd::Python).to_string().starts_with("smc_m0 = -1:"));
    let e = resolve(&SimulateArgs { plant: Some("bus".into()), ..a }).unwrap_err();
    assert!(in_words(e.clone(), FrontEnd::Cli).to_string().starts_with("--plant = bus:"));
    assert!(in_words(e, FrontEnd::Python).to_string().starts_with("plant = bus:"));
}

#[test]
fn flags_override_a_base_and_the_rest_is_kept() {
    let mut base = resolve(&SimulateArgs::new("quarter-car", "random", "smc+cs")).unwrap();
    base.quarter_car.m_b = 250.0;
    assert_eq!(
        resolve_onto(&base, &SimulateArgs::default()).unwrap(),
        base,
        "nothing given: the base itself"
    );
    let a = SimulateArgs { seed: Some(7), duration: Some(4.0), dt: Some(5e-4), ..SimulateArgs::default() };
    let s = resolve_onto(&base, &a).unwrap();
    assert_eq!(s.road, RoadSpec::Random { seed: 7, speed: 20.0, duration: 4.0 });
    assert_eq!((s.sim.dt, s.sim.duration, s.quarter_car.m_b), (5e-4, 4.0, 250.0));
    let s =
        resolve_onto(&base, &SimulateArgs { road: Some("bump".into()), ..SimulateArgs::default() }).unwrap();
    assert_eq!((s.road, s.sim.duration), (RoadSpec::Bump { speed: 0.856 }, 5.0));
    let s =
        resolve_onto(&base, &SimulateArgs { suspension: Some("passive".into()), ..SimulateArgs::default() })
            .unwrap();
    assert_eq!((s.suspension, s.mr_damper), (Suspension::Passive, None));
    let e = resolve_onto(
        &base,
        &SimulateArgs { network: Some(Path::new("n.json").into()), ..SimulateArgs::default() },
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("network = n.json: applies only"), "{e}");
}
