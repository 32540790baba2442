//! A run with faults: the plant's own loop runs through the faulty sensor stage, its damper
//! controller under the fail-safe supervisor ([`FaultStage`], also what the FMUs build), and
//! the run reports each fault's detection and fallback times.

use mrdamp_core::{Error, IdealSensors};
use mrdamp_sim::fault::{
    FailSafe, Fault, FaultReport, FaultySensors, MonitorSettings, PowerCut, SystemGuard,
};

use crate::{AnyDamperController, AnySystem};

/// The seed of the fault noise streams (`sensor-fault-{i}:{fault}` of [`mrdamp_signal::stream`]).
pub const FAULT_SEED: u64 = 1;

/// The damper controller under the fail-safe supervisor and the power cut.
pub type Supervised = PowerCut<FailSafe<AnyDamperController>>;

/// The fault stage around a suspension's controllers: the sensors the controllers see
/// ([`FaultySensors`] over the truth), the system controller kept finite ([`SystemGuard`]) and
/// the damper controller under the fail-safe supervisor inside the power cut ([`Supervised`]).
/// The three fill the `sensors`, `system` and `controller` of a [`ClosedLoop`]; `mrdamp
/// simulate --fault` and the FMUs' `faults` parameter build this one stage.
#[derive(Clone, Debug)]
pub struct FaultStage {
    /// The faulty sensor stage.
    pub sensors: FaultySensors,
    /// The guarded system controller.
    pub system: SystemGuard<AnySystem>,
    /// The supervised damper controller.
    pub controller: Supervised,
}

impl FaultStage {
    /// `system` and `controller` behind `faults`: the monitor settings `monitor` (its full
    /// scales also resolve `N%` values), delays in whole samples of `dt` (s), noise seeded by
    /// [`FAULT_SEED`].
    ///
    /// # Errors
    /// `dt` not finite and > 0.
    pub fn new(
        system: AnySystem,
        controller: AnyDamperController,
        faults: &[Fault],
        monitor: &MonitorSettings,
        dt: f64,
    ) -> Result<Self, Error> {
        Ok(Self {
            sensors: FaultySensors::new(IdealSensors, faults, &monitor.ranges, dt, FAULT_SEED)?,
            system: SystemGuard(system),
            controller: PowerCut::new(FailSafe::new(controller, *monitor), faults),
        })
    }

    /// What `faults` did so far, from the supervised controller of a stage built with them.
    pub fn report(controller: &Supervised, faults: &[Fault]) -> FaultReport {
        FaultReport::new(faults, Some(controller.inner().log()), controller.losses())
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

    #[test]
    fn passive_and_cars_are_refused_by_name() {
        let passive = Scenario {
            faults: vec!["sws:nan@0".parse().unwrap()],
            ..scenario("passive", RoadSpec::Bump { speed: 0.856 }, 1.0)
        };
        let e = run(&passive).unwrap_err().to_string();
        assert!(e.starts_with("fault = sws:nan@0") && e.contains("not passive"), "{e}");
    }
}
