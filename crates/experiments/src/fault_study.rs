//! The fault study: every controlled quarter-car suspension × every fault kind, on the thesis
//! bump and on the random road, through the faulty sensor stage and the fail-safe supervisor
//! (`mrdamp_sim::fault`). For each run: the loss against the fault-free run (RMS body
//! acceleration, RMS dynamic tyre load), the detection and fallback latency, and the
//! invariants (voltage within `[0, V_max]` at every sample; the car stays bounded).

use std::path::PathBuf;

use mrdamp_core::{DamperController, Error};
use mrdamp_road::{BumpParams, RoadSpec};
use mrdamp_scenario::{AnyDamperController, NetworkSource, PlantKind, Scenario, Suspension, run};
use mrdamp_signal::{max_abs, rms};
use mrdamp_sim::SimConfig;
use mrdamp_sim::fault::{Check, Fault};
use rayon::prelude::*;
use serde::Serialize;

/// The bound (m) on the body displacement a run must stay within to count as not diverged
/// (the bump is 35 mm high, the random road's σ about 17 mm).
pub const BODY_BOUND: f64 = 1.0;

/// Settings of the study.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FaultStudyConfig {
    /// Engine settings (durations below).
    pub sim: SimConfig,
    /// Bump run length (s), as Tables 6.4/6.5.
    pub bump_duration: f64,
    /// Random-road run length (s) and seed, as one seed of Table 6.6.
    pub random_duration: f64,
    /// Seed of the random road.
    pub random_seed: u64,
    /// The faults, one per kind, by short name.
    pub faults: Vec<(String, Fault)>,
    /// The controlled suspensions.
    pub suspensions: Vec<Suspension>,
    /// The inverse network for the `…+inverse-rnn` suspensions.
    pub network: PathBuf,
}

impl FaultStudyConfig {
    /// The report's settings: every `SYSTEM+DAMPER` suspension of `mrdamp simulate`, the bump
    /// (5 s) and random road (10 s, seed 1), and one fault of each kind on every sensor at once
    /// from 0.7 s (on the bump's rising half) to the end: NaN, dropout (held, zero), stuck at
    /// 20 % of full scale, bias 10 %, noise σ 2 %, delay 20 ms, quantisation 1 % of full scale,
    /// and the coil's power loss.
    pub fn standard(network: PathBuf) -> Result<Self, Error> {
        let faults = [
            ("nan", "all:nan@0.7"),
            ("dropout-hold", "all:dropout=hold@0.7"),
            ("dropout-zero", "all:dropout=zero@0.7"),
            ("stuck", "all:stuck=20%@0.7"),
            ("bias", "all:bias=10%@0.7"),
            ("noise", "all:noise=2%@0.7"),
            ("delay", "all:delay=0.02@0.7"),
            ("quantise", "all:quantise=1%@0.7"),
            ("power-loss", "power:loss@0.7"),
        ]
        .into_iter()
        .map(|(name, text)| Ok((name.to_string(), text.parse()?)))
        .collect::<Result<_, Error>>()?;
        let suspensions = Suspension::names()
            .iter()
            .filter_map(|n| n.parse().ok())
            .filter(|s| matches!(s, Suspension::Controlled(..)))
            .collect();
        Ok(Self {
            sim: SimConfig::default(),
            bump_duration: 5.0,
            random_duration: 10.0,
            random_seed: 1,
            faults,
            suspensions,
            network,
        })
    }

    fn roads(&self) -> [(&'static str, RoadSpec, f64); 2] {
        [
            ("bump", RoadSpec::Bump { speed: BumpParams::THESIS_SPEED }, self.bump_duration),
            (
                "random",
                RoadSpec::Random { seed: self.random_seed, speed: 20.0, duration: self.random_duration },
                self.random_duration,
            ),
        ]
    }
}

/// One run of the study.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FaultRun {
    /// The suspension.
    pub suspension: String,
    /// `bump` or `random`.
    pub road: String,
    /// The fault's short name (`none` for the fault-free run).
    pub fault: String,
    /// The fault in the grammar of `--fault` (empty for the fault-free run).
    pub spec: String,
    /// RMS body acceleration (m/s²).
    pub rms_body_acceleration: f64,
    /// RMS dynamic tyre load (N).
    pub rms_dynamic_tyre_load: f64,
    /// Change of the RMS body acceleration against the fault-free run (fraction).
    pub body_acceleration_change: f64,
    /// Change of the RMS dynamic tyre load against the fault-free run (fraction).
    pub tyre_load_change: f64,
    /// Detection − fault start (s); `None`: not detected.
    pub detection_latency: Option<f64>,
    /// Fallback − detection (s).
    pub fallback_latency: Option<f64>,
    /// The check that found it.
    pub check: Option<Check>,
    /// Detections before the fault began or on no faulted sensor (false alarms).
    pub false_alarms: usize,
    /// The smallest and largest commanded voltage (V), and the controller's `V_max`.
    pub voltage_range: (f64, f64),
    /// The damper controller's `V_max` (V).
    pub v_max: f64,
    /// `max |x_b|` (m).
    pub max_body_displacement: f64,
    /// Both invariants held: voltage within `[0, V_max]` at every sample, the run finished
    /// with `max |x_b|` within [`BODY_BOUND`].
    pub invariants_hold: bool,
}

/// The study's result.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FaultStudy {
    /// Its settings.
    pub config: FaultStudyConfig,
    /// Every run: per suspension and road, the fault-free run first, then each fault.
    pub runs: Vec<FaultRun>,
}

impl FaultStudy {
    /// True when every run kept both invariants.
    pub fn all_invariants_hold(&self) -> bool {
        self.runs.iter().all(|r| r.invariants_hold)
    }
}

fn column<'a>(r: &'a mrdamp_sim::Record, name: &str) -> Result<&'a [f64], Error> {
    r.column(name).ok_or_else(|| Error::data("fault study record", format!("no `{name}`")))
}

/// Runs the study on the rayon pool (the result does not depend on the thread count).
///
/// # Errors
/// A network that does not load, or a fault-free run that fails. A faulty run that diverges
/// is not an error: it is a run whose invariants do not hold.
pub fn fault_study(cfg: &FaultStudyConfig) -> Result<FaultStudy, Error> {
    let network = NetworkSource::from(cfg.network.clone());
    let cases: Vec<(Suspension, usize)> =
        cfg.suspensions.iter().flat_map(|s| (0..cfg.roads().len()).map(move |r| (*s, r))).collect();
    let runs: Vec<Vec<FaultRun>> = cases
        .par_iter()
        .map(|(suspension, road_index)| {
            let (road_name, road, duration) = cfg.roads()[*road_index].clone();
            let sim = SimConfig { duration, ..cfg.sim };
            let scenario = Scenario::new(PlantKind::QuarterCar, road, *suspension, None, sim)
                .with_network(network.clone());
            let v_max = match suspension {
                Suspension::Controlled(_, d) => {
                    AnyDamperController::new(*d, &scenario.controllers, Some(&network))?.v_max()
                }
                _ => 0.0,
            };
            let base = run(&scenario)?;
            let base_ba = rms(column(&base.record, "body_acceleration")?);
            let base_dtl = rms(column(&base.record, "dynamic_tyre_load")?);
            let mut out = Vec::new();
            let none = (String::from("none"), None);
            for (name, fault) in
                std::iter::once(none).chain(cfg.faults.iter().map(|(n, f)| (n.clone(), Some(*f))))
            {
                let faulty = Scenario { faults: fault.into_iter().collect(), ..scenario.clone() };
                let result = if fault.is_some() { run(&faulty) } else { Ok(base.clone()) };
                let row = match result {
                    Ok(r) => {
                        let ba = rms(column(&r.record, "body_acceleration")?);
                        let dtl = rms(column(&r.record, "dynamic_tyre_load")?);
                        let volts = column(&r.record, "voltage")?;
                        let lo = volts.iter().copied().fold(f64::INFINITY, f64::min);
                        let hi = volts.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                        let x_b = max_abs(column(&r.record, "body_displacement")?);
                        let outcome = r.faults.as_ref().and_then(|f| f.faults.first().cloned());
                        FaultRun {
                            suspension: suspension.to_string(),
                            road: road_name.to_string(),
                            fault: name,
                            spec: fault.map(|f| f.to_string()).unwrap_or_default(),
                            rms_body_acceleration: ba,
                            rms_dynamic_tyre_load: dtl,
                            body_acceleration_change: ba / base_ba - 1.0,
                            tyre_load_change: dtl / base_dtl - 1.0,
                            detection_latency: outcome.as_ref().and_then(|o| o.detection_latency),
                            fallback_latency: outcome.as_ref().and_then(|o| o.fallback_latency),
                            check: outcome.as_ref().and_then(|o| o.check),
                            false_alarms: r.faults.as_ref().map_or(0, |f| f.unattributed.len()),
                            voltage_range: (lo, hi),
                            v_max,
                            max_body_displacement: x_b,
                            invariants_hold: lo >= 0.0 && hi <= v_max && x_b.is_finite() && x_b <= BODY_BOUND,
                        }
                    }
                    Err(Error::Diverged { .. }) => FaultRun {
                        suspension: suspension.to_string(),
                        road: road_name.to_string(),
                        fault: name,
                        spec: fault.map(|f| f.to_string()).unwrap_or_default(),
                        rms_body_acceleration: f64::NAN,
                        rms_dynamic_tyre_load: f64::NAN,
                        body_acceleration_change: f64::NAN,
                        tyre_load_change: f64::NAN,
                        detection_latency: None,
                        fallback_latency: None,
                        check: None,
                        false_alarms: 0,
                        voltage_range: (f64::NAN, f64::NAN),
                        v_max,
                        max_body_displacement: f64::INFINITY,
                        invariants_hold: false,
                    },
                    Err(other) => return Err(other),
                };
                out.push(row);
            }
            Ok(out)
        })
        .collect::<Result<_, Error>>()?;
    Ok(FaultStudy { config: cfg.clone(), runs: runs.into_iter().flatten().collect() })
}
