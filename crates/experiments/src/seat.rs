//! The seat studies of chapter 7: Tables 7.2 (bump, PTP) and 7.3 (random road, RMS).
//!
//! Pas/Pas, Pas/Con, Con/Pas, Con/Con = (vehicle, seat) suspensions. "Pas" is the conventional
//! passive damper (980 N·s/m vehicle, 830 N·s/m seat); "Con" is sliding mode with the inverse
//! RNN on the Table 4.1 MR damper (chapter 7 uses the inverse RNN for the seat and does not
//! name the vehicle's controller; we use the same pair there, the thesis's proposed system).

use std::collections::BTreeMap;

use mrdamp_core::Error;
use mrdamp_road::{BumpParams, RoadSpec};
use mrdamp_scenario::{PlantKind, Scenario, ScenarioResult, Suspension, run};
use mrdamp_signal::{peak_to_peak, rms};
use mrdamp_sim::SimConfig;
use serde::{Deserialize, Serialize};

use crate::vehicle::{Rows, Spread, SpreadRows};

/// The four combinations: `(row key, vehicle suspension, seat suspension)`.
pub const COMBINATIONS: [(&str, Suspension, Suspension); 4] = [
    ("pas-pas", Suspension::Passive, Suspension::Passive),
    ("pas-con", Suspension::Passive, Suspension::SMC_RNN),
    ("con-pas", Suspension::SMC_RNN, Suspension::Passive),
    ("con-con", Suspension::SMC_RNN, Suspension::SMC_RNN),
];

/// The two criteria.
pub const SIGNALS: [&str; 2] = ["seat_travel", "seat_acceleration"];

/// Settings of the chapter-7 studies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatConfig {
    /// Engine settings.
    pub sim: SimConfig,
    /// Bump run length (s).
    pub bump_duration: f64,
    /// Random-road run length (s).
    pub random_duration: f64,
    /// Seeds of the random road (Table 7.3 reports the mean; the spread is recorded).
    pub random_seeds: Vec<u64>,
    /// The inverse network (vehicle and seat).
    pub network: std::path::PathBuf,
}

impl SeatConfig {
    /// The settings of the reproduced tables, with the inverse network `network` (in the
    /// repository, `fixtures/networks/inverse-rnn.json`).
    pub fn standard(network: std::path::PathBuf) -> Self {
        Self {
            sim: SimConfig::default(),
            bump_duration: 5.0,
            random_duration: 10.0,
            random_seeds: (1..=10).collect(),
            network,
        }
    }
}

fn one(
    cfg: &SeatConfig,
    road: RoadSpec,
    vehicle: Suspension,
    seat: Suspension,
    duration: f64,
) -> Result<ScenarioResult, Error> {
    let sim = SimConfig { duration, ..cfg.sim };
    run(&Scenario::new(PlantKind::Seat, road, seat, Some(vehicle), sim).with_network(cfg.network.clone()))
}

fn column<'a>(r: &'a ScenarioResult, s: &str) -> Result<&'a [f64], Error> {
    r.record.column(s).ok_or_else(|| Error::data("seat record", format!("no `{s}`")))
}

/// Table 7.2: PTP on the bump at V₀.
pub fn bump_rows(cfg: &SeatConfig) -> Result<Rows, Error> {
    COMBINATIONS
        .iter()
        .map(|(name, v, s)| {
            let r = one(cfg, RoadSpec::Bump { speed: BumpParams::THESIS_SPEED }, *v, *s, cfg.bump_duration)?;
            let m = SIGNALS
                .iter()
                .map(|k| Ok(((*k).to_string(), peak_to_peak(column(&r, k)?))))
                .collect::<Result<_, Error>>()?;
            Ok(((*name).to_string(), m))
        })
        .collect()
}

/// Table 7.3: RMS on the random road, over the seeds.
pub fn random_rows(cfg: &SeatConfig) -> Result<SpreadRows, Error> {
    COMBINATIONS
        .iter()
        .map(|(name, v, s)| {
            let mut vals: BTreeMap<String, Vec<f64>> = BTreeMap::new();
            for seed in &cfg.random_seeds {
                let road = RoadSpec::Random { seed: *seed, speed: 20.0, duration: cfg.random_duration };
                let r = one(cfg, road, *v, *s, cfg.random_duration)?;
                for k in SIGNALS {
                    vals.entry(k.to_string()).or_default().push(rms(column(&r, k)?));
                }
            }
            Ok(((*name).to_string(), vals.into_iter().map(|(k, v)| (k, Spread::of(&v))).collect()))
        })
        .collect()
}
