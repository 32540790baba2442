//! A run with faults: the plant's own loop runs through each corner's faulty sensor stage,
//! each corner's damper controller under the fail-safe supervisor ([`FaultStage`], also what
//! the FMUs build), and the run reports each fault's detection and fallback times.

use mrdamp_core::{Error, IdealSensors};
use mrdamp_sim::fault::{
    CornerLog, FailSafe, Fault, FaultReport, FaultySensors, MonitorSettings, PowerCut, SystemGuard,
};

use crate::{AnyDamperController, AnySystem, PlantSystem};

/// The seed of the fault noise streams (see [`FaultySensors`]).
pub const FAULT_SEED: u64 = 1;

/// The damper controller under the fail-safe supervisor and the power cut.
pub type Supervised = PowerCut<FailSafe<AnyDamperController>>;

/// The fault stage around a plant's controllers, for its `K` corners: the sensors the
/// controllers see at each corner ([`FaultySensors`] over the truth, with the faults that act
/// there), the system controller kept finite ([`SystemGuard`] at each corner) and each
/// corner's damper controller under the fail-safe supervisor inside the power cut
/// ([`Supervised`]). The three fill the `sensors`, `system` and `controllers` of a
/// `ClosedLoop`; `mrdamp simulate --fault` and the FMUs' `faults` parameter build this one
/// stage.
#[derive(Clone, Debug)]
pub struct FaultStage<const K: usize> {
    /// Each corner's faulty sensor stage.
    pub sensors: [FaultySensors; K],
    /// The guarded system controller.
    pub system: PlantSystem<SystemGuard<AnySystem>, K>,
    /// Each corner's supervised damper controller.
    pub controllers: [Supervised; K],
}

impl<const K: usize> FaultStage<K> {
    /// `system` and `controllers` at the corners named `corners` behind `faults`: the
    /// monitor settings `monitor` (its full scales also resolve `N%` values), delays in whole
    /// samples of `dt` (s), noise seeded by [`FAULT_SEED`].
    ///
    /// # Errors
    /// `dt` not finite and > 0.
    pub fn new(
        system: PlantSystem<AnySystem, K>,
        controllers: [AnyDamperController; K],
        faults: &[Fault],
        corners: &[&'static str; K],
        monitor: &MonitorSettings,
        dt: f64,
    ) -> Result<Self, Error> {
        let mut sensors = Vec::with_capacity(K);
        for corner in corners {
            sensors.push(FaultySensors::new(IdealSensors, faults, corner, &monitor.ranges, dt, FAULT_SEED)?);
        }
        let sensors: [FaultySensors; K] =
            sensors.try_into().map_err(|_| Error::invalid("corners", K, "one sensor stage per corner"))?;
        let mut corner = corners.iter();
        let controllers = controllers.map(|controller| {
            let at = corner.next().copied().unwrap_or_default();
            PowerCut::new(FailSafe::new(controller, *monitor), faults, at)
        });
        Ok(Self { sensors, system: system.guarded(), controllers })
    }

    /// What `faults` did so far, from the supervised controllers at the corners named
    /// `corners` of a stage built with them.
    pub fn report(
        controllers: &[Supervised; K],
        corners: &[&'static str; K],
        faults: &[Fault],
    ) -> FaultReport {
        let logs: Vec<CornerLog<'_>> = controllers
            .iter()
            .zip(corners)
            .map(|(c, corner)| CornerLog { corner, log: Some(c.inner().log()), losses: c.losses().collect() })
            .collect();
        FaultReport::new(faults, &logs)
    }
}

/// The faults as `--fault` texts, space-separated.
pub(crate) fn faults_text(faults: &[Fault]) -> String {
    faults.iter().map(ToString::to_string).collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use mrdamp_road::RoadSpec;
    use mrdamp_sim::SimConfig;

    use crate::{PlantKind, Scenario, run};

    fn scenario(suspension: &str, road: RoadSpec, duration: f64) -> Scenario {
        let sim = SimConfig { duration, ..SimConfig::default() };
        Scenario::new(PlantKind::QuarterCar, road, suspension.parse().unwrap(), None, sim)
    }

    #[test]
    fn a_fault_that_never_begins_changes_nothing_and_raises_no_alarm() {
        for (suspension, road) in [
            ("smc+cs", RoadSpec::Bump { speed: 0.856 }),
            ("skyhook+hsf", RoadSpec::Random { seed: 1, speed: 20.0, duration: 3.0 }),
            ("groundhook+sfm", RoadSpec::Bump { speed: 0.856 }),
        ] {
            let plain = scenario(suspension, road.clone(), 3.0);
            let late = Scenario { faults: vec!["all:nan@100".parse().unwrap()], ..plain.clone() };
            let (a, b) = (run(&plain).unwrap(), run(&late).unwrap());
            for name in ["body_acceleration", "dynamic_tyre_load", "voltage", "sws"] {
                let (x, y) = (a.record.column(name).unwrap(), b.record.column(name).unwrap());
                assert!(x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits()), "{suspension}: {name}");
            }
            let report = b.faults.unwrap();
            assert_eq!(report.fallback_at, None, "{suspension}: false alarm {report:?}");
            assert!(report.unattributed.is_empty());
        }
    }

    #[test]
    fn a_nan_force_falls_back_to_passive_on_the_sample_it_begins() {
        let s = Scenario {
            faults: vec!["force:nan@1".parse().unwrap()],
            ..scenario("smc+cs", RoadSpec::Bump { speed: 0.856 }, 2.0)
        };
        let r = run(&s).unwrap();
        let outcome = &r.faults.as_ref().unwrap().faults[0];
        assert_eq!(outcome.detected_at, Some(1.0));
        assert_eq!(outcome.fallback_latency, Some(0.0));
        let (volts, flags) = (r.record.column("voltage").unwrap(), r.record.column("fail_safe").unwrap());
        let k = (1.0 / s.sim.dt).round() as usize;
        assert!(volts[..k].iter().any(|v| *v > 0.0), "controlled before the fault");
        assert!(volts[k..].iter().all(|v| *v == 0.0) && flags[k..].iter().all(|f| *f == 1.0));
        assert!(flags[..k].iter().all(|f| *f == 0.0));
    }

    #[test]
    fn faults_are_absent_from_the_json_when_empty_and_round_trip_otherwise() {
        let plain = scenario("smc+cs", RoadSpec::Bump { speed: 0.856 }, 1.0);
        let json = serde_json::to_value(&plain).unwrap();
        assert!(json.get("faults").is_none());
        let faulty = Scenario {
            faults: vec!["sws:stuck@0.5".parse().unwrap(), "power:loss@0.2-0.3".parse().unwrap()],
            ..plain
        };
        let json = serde_json::to_value(&faulty).unwrap();
        assert_eq!(json["faults"], serde_json::json!(["sws:stuck@0.5", "power:loss@0.2-0.3"]));
        let back: Scenario = serde_json::from_value(json).unwrap();
        assert_eq!(back, faulty);
    }

    fn car(plant: PlantKind, suspension: &str, faults: &[&str], duration: f64) -> Scenario {
        let sim = SimConfig { duration, ..SimConfig::default() };
        let road = "iso8608:C".parse::<RoadSpec>().unwrap();
        let mut s = Scenario::new(plant, road, suspension.parse().unwrap(), None, sim);
        s.faults = faults.iter().map(|f| f.parse().unwrap()).collect();
        s
    }

    #[test]
    fn a_fault_at_one_corner_of_a_car_turns_that_corner_passive_and_no_other() {
        let r = run(&car(PlantKind::FullCar, "skyhook+cs", &["sws_fl:stuck@1"], 3.0)).unwrap();
        let report = r.faults.unwrap();
        let outcome = &report.faults[0];
        assert_eq!((outcome.corner, outcome.detected_at), (Some("fl"), Some(1.02)), "{outcome:?}");
        assert_eq!(outcome.fallback_at, Some(1.02));
        assert!(report.unattributed.is_empty(), "{:?}", report.unattributed);
        let k = (1.02 / 1e-3_f64).round() as usize;
        let v = |c: &str| r.record.column(&format!("voltage_{c}")).unwrap();
        assert!(v("fl")[k..].iter().all(|x| *x == 0.0) && v("fl")[..k].iter().any(|x| *x > 0.0));
        for c in ["fr", "rl", "rr"] {
            assert!(v(c)[k..].iter().any(|x| *x > 0.0), "{c} still controlled");
        }
        assert!(r.record.column("fail_safe").unwrap()[k..].iter().all(|f| *f == 1.0));
    }

    #[test]
    fn an_unaddressed_fault_acts_at_every_corner_and_a_late_one_changes_nothing() {
        let r = run(&car(PlantKind::HalfCar, "smc+cs", &["force:nan@1"], 2.0)).unwrap();
        let outcome = &r.faults.unwrap().faults[0];
        assert_eq!((outcome.corner, outcome.detected_at), (Some("f"), Some(1.0)), "first corner found");
        for c in ["f", "r"] {
            let v = r.record.column(&format!("voltage_{c}")).unwrap();
            assert!(v[1000..].iter().all(|x| *x == 0.0), "{c}");
        }
        let plain = run(&car(PlantKind::FullCar, "modal-skyhook+cs", &[], 1.0)).unwrap();
        let late = run(&car(PlantKind::FullCar, "modal-skyhook+cs", &["all:noise=5%@100"], 1.0)).unwrap();
        for name in ["body_acceleration", "voltage_rr", "sws_fl"] {
            let (x, y) = (plain.record.column(name).unwrap(), late.record.column(name).unwrap());
            assert!(x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits()), "{name}");
        }
    }

    #[test]
    fn a_corner_the_plant_does_not_have_is_refused_by_name() {
        let e =
            run(&car(PlantKind::HalfCar, "skyhook+cs", &["sws_fl:stuck@1"], 1.0)).unwrap_err().to_string();
        assert!(e.starts_with("fault = sws_fl:stuck@1") && e.contains("f, r"), "{e}");
        let q = Scenario {
            faults: vec!["sws_rr:stuck@1".parse().unwrap()],
            ..scenario("smc+cs", RoadSpec::Bump { speed: 0.856 }, 1.0)
        };
        let e = run(&q).unwrap_err().to_string();
        assert!(e.contains("one damper has no corners"), "{e}");
    }

    #[test]
    fn passive_is_refused_by_name() {
        let passive = Scenario {
            faults: vec!["sws:nan@0".parse().unwrap()],
            ..scenario("passive", RoadSpec::Bump { speed: 0.856 }, 1.0)
        };
        let e = run(&passive).unwrap_err().to_string();
        assert!(e.starts_with("fault = sws:nan@0") && e.contains("not passive"), "{e}");
    }
}
