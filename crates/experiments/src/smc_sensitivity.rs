//! Sensitivity of the controlled rows to the sliding mode's settings: the Table 6.4/6.5 rows
//! (CS, inverse RNN; bump at V₀, 2V₀, 4V₀), the Table 7.2 seat rows and the desired force, as
//! λ runs over a logarithmic range (0 included) and the switching gain's `φ`, `μ` over ranges.
//!
//! Each point changes one setting of Table 6.2 (SPEC §8: the printed values stay the
//! defaults; these are sensitivities). The vehicle's and (for Con seats) the seat's sliding
//! modes both take the point's gains ([`SlidingModeSettings::seat`]).

use std::path::PathBuf;

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::Error;
use mrdamp_road::{Bump, BumpParams, RandomRoad, RandomRoadConfig, RoadSpec};
use mrdamp_scenario::{ControllerSpec, PlantKind, Scenario, SlidingModeSettings, Suspension, Target, run};
use mrdamp_signal::{peak_to_peak, rms};
use mrdamp_sim::{Record, SimConfig};
use serde::{Deserialize, Serialize};

use crate::vehicle::{Rows, Values};

/// Which setting a point varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Axis {
    /// The sliding-surface slope `λ` (1/s).
    Lambda,
    /// The reaching constant `φ` (m/s²) of the switching gain `K` (eq 6.9).
    Phi,
    /// The mass-uncertainty bound `μ` of the switching gain `K` (eq 6.9).
    Mu,
}

impl Axis {
    /// Its name (the settings field).
    pub fn name(self) -> &'static str {
        match self {
            Self::Lambda => "lambda",
            Self::Phi => "phi",
            Self::Mu => "mu",
        }
    }
    /// Table 6.2 with this setting at `value`.
    pub fn settings(self, value: f64) -> SlidingModeSettings {
        let s = SlidingModeSettings::table_6_2();
        match self {
            Self::Lambda => SlidingModeSettings { lambda: value, ..s },
            Self::Phi => SlidingModeSettings { phi: value, ..s },
            Self::Mu => SlidingModeSettings { mu: value, ..s },
        }
    }
}

/// Settings of the study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensitivityConfig {
    /// Engine settings (durations below).
    pub sim: SimConfig,
    /// Bump run length (s), as Tables 6.4/6.5/7.2.
    pub bump_duration: f64,
    /// Random-road run (s) for the desired force on the road of the tracking study.
    pub random_duration: f64,
    /// Seed of that random road (the tracking study's).
    pub random_seed: u64,
    /// `λ` values (1/s): a logarithmic range with 0 and beyond Table 6.2's 120.
    pub lambdas: Vec<f64>,
    /// `φ` values (m/s²), Table 6.2: 1.
    pub phis: Vec<f64>,
    /// `μ` values, Table 6.2: 1.25.
    pub mus: Vec<f64>,
    /// The damper's force capacity (N) a feasible demand stays within: the Table 4.1 damper
    /// gives about ±2 kN at 2 V at the bump's stroke speeds.
    pub force_capacity: f64,
    /// The inverse network (vehicle and seat).
    pub network: PathBuf,
}

impl SensitivityConfig {
    /// The settings of the report: λ ∈ {0, 0.3, 1, 3, 10, 30, 120, 400, 1200} 1/s,
    /// φ ∈ {0, 0.1, 1, 10, 100} m/s², μ ∈ {1, 1.25, 1.5, 2}, capacity 2 kN.
    pub fn standard(network: PathBuf) -> Self {
        Self {
            sim: SimConfig::default(),
            bump_duration: 5.0,
            random_duration: 10.0,
            random_seed: 1,
            lambdas: vec![0.0, 0.3, 1.0, 3.0, 10.0, 30.0, 120.0, 400.0, 1200.0],
            phis: vec![0.0, 0.1, 1.0, 10.0, 100.0],
            mus: vec![1.0, 1.25, 1.5, 2.0],
            force_capacity: 2000.0,
            network,
        }
    }

    /// Every point `(axis, value)`, in order: λ, then φ, then μ.
    pub fn points(&self) -> Vec<(Axis, f64)> {
        let l = self.lambdas.iter().map(|v| (Axis::Lambda, *v));
        let p = self.phis.iter().map(|v| (Axis::Phi, *v));
        l.chain(p).chain(self.mus.iter().map(|v| (Axis::Mu, *v))).collect()
    }
}

/// Peak and RMS of a desired force.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForceStats {
    /// `max |f_d|` (N).
    pub peak: f64,
    /// RMS of `f_d` (N).
    pub rms: f64,
}

impl ForceStats {
    fn of(r: &Record) -> Result<Self, Error> {
        let f = r.column("desired_force").ok_or_else(|| Error::data("record", "no `desired_force`"))?;
        Ok(Self { peak: f.iter().fold(0.0, |m, x| m.max(x.abs())), rms: rms(f) })
    }
}

/// Desired-force statistics by run name.
pub type NamedForces = Vec<(String, ForceStats)>;

/// One point of the study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensitivityPoint {
    /// The setting varied.
    pub axis: Axis,
    /// Its value.
    pub value: f64,
    /// The full settings.
    pub settings: SlidingModeSettings,
    /// Bump PTP rows `cs`, `inverse-rnn` at V₀, 2V₀, 4V₀ (Tables 6.4, 6.5).
    pub bump: Vec<Rows>,
    /// Seat bump PTP rows `pas-con`, `con-pas`, `con-con` (Table 7.2).
    pub seat: Rows,
    /// Desired force on the V₀ bump (`cs`, `inverse-rnn`) and on the random road (`random-cs`).
    pub desired_force: Vec<(String, ForceStats)>,
}

impl SensitivityPoint {
    /// Whether every desired force of the point stays within `capacity` (N).
    pub fn feasible(&self, capacity: f64) -> bool {
        self.desired_force.iter().all(|(_, f)| f.peak <= capacity)
    }
}

/// The study: the passive rows (which no setting moves) and every point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensitivityStudy {
    /// The settings.
    pub config: SensitivityConfig,
    /// Bump PTP rows `conventional-passive`, `mr-passive` at V₀, 2V₀, 4V₀.
    pub passive_bump: Vec<Rows>,
    /// Seat bump PTP row `pas-pas`.
    pub pas_pas: Values,
    /// The points, in [`SensitivityConfig::points`] order.
    pub points: Vec<SensitivityPoint>,
}

fn values(r: &Record, signals: &[&str]) -> Result<Values, Error> {
    signals
        .iter()
        .map(|s| {
            r.column(s)
                .map(|c| ((*s).to_string(), peak_to_peak(c)))
                .ok_or_else(|| Error::data("record", format!("no `{s}`")))
        })
        .collect()
}

fn quarter_car<R: mrdamp_core::Road>(
    cfg: &SensitivityConfig,
    road: R,
    s: Suspension,
    smc: &SlidingModeSettings,
    duration: f64,
) -> Result<Record, Error> {
    let spec = ControllerSpec {
        sliding_mode: *smc,
        ..ControllerSpec::new(s, Target::Vehicle).with_network(cfg.network.as_path())
    };
    let sim = SimConfig { duration, ..cfg.sim };
    crate::vehicle::thesis_quarter_car(&spec, road, ModifiedBoucWen::table_4_1(), &sim)
}

fn seat_row(
    cfg: &SensitivityConfig,
    vehicle: Suspension,
    seat: Suspension,
    smc: &SlidingModeSettings,
) -> Result<Values, Error> {
    let sim = SimConfig { duration: cfg.bump_duration, ..cfg.sim };
    let road = RoadSpec::Bump { speed: BumpParams::THESIS_SPEED };
    let mut sc =
        Scenario::new(PlantKind::Seat, road, seat, Some(vehicle), sim).with_network(cfg.network.clone());
    sc.sliding_mode = *smc;
    values(&run(&sc)?.record, &crate::seat::SIGNALS)
}

fn bump_rows(
    cfg: &SensitivityConfig,
    systems: &[(&str, Suspension)],
    smc: &SlidingModeSettings,
) -> Result<(Vec<Rows>, NamedForces), Error> {
    let mut by_speed = Vec::new();
    let mut forces = Vec::new();
    for (i, speed) in crate::vehicle::speeds().into_iter().enumerate() {
        let mut rows = Vec::new();
        for (name, s) in systems {
            let r = quarter_car(cfg, Bump::new(BumpParams::thesis(speed))?, *s, smc, cfg.bump_duration)?;
            if i == 0 && *s != Suspension::Passive && *s != Suspension::MrPassive {
                forces.push(((*name).to_string(), ForceStats::of(&r)?));
            }
            rows.push(((*name).to_string(), values(&r, &crate::vehicle::SIGNALS)?));
        }
        by_speed.push(rows);
    }
    Ok((by_speed, forces))
}

/// One point.
///
/// # Errors
/// Invalid settings, a missing network, or a failed run.
pub fn point(cfg: &SensitivityConfig, axis: Axis, value: f64) -> Result<SensitivityPoint, Error> {
    let smc = axis.settings(value);
    smc.validate()?;
    let controlled = [("cs", Suspension::SMC_CS), ("inverse-rnn", Suspension::SMC_RNN)];
    let (bump, mut desired_force) = bump_rows(cfg, &controlled, &smc)?;
    let road = RandomRoad::new(RandomRoadConfig::thesis(cfg.random_seed, cfg.random_duration), cfg.sim.dt)?;
    let random = quarter_car(cfg, road, Suspension::SMC_CS, &smc, cfg.random_duration)?;
    desired_force.push(("random-cs".to_string(), ForceStats::of(&random)?));
    let seat = crate::seat::COMBINATIONS
        .iter()
        .filter(|(name, ..)| *name != "pas-pas")
        .map(|(name, v, s)| Ok(((*name).to_string(), seat_row(cfg, *v, *s, &smc)?)))
        .collect::<Result<Rows, Error>>()?;
    Ok(SensitivityPoint { axis, value, settings: smc, bump, seat, desired_force })
}

/// The whole study, the points run on a pool of `available_parallelism` threads (the result
/// is in point order and does not depend on the thread count).
///
/// # Errors
/// As [`point`].
pub fn study(cfg: &SensitivityConfig) -> Result<SensitivityStudy, Error> {
    use rayon::prelude::*;
    let table = SlidingModeSettings::table_6_2();
    let passive = [("conventional-passive", Suspension::Passive), ("mr-passive", Suspension::MrPassive)];
    let (passive_bump, _) = bump_rows(cfg, &passive, &table)?;
    let pas_pas = seat_row(cfg, Suspension::Passive, Suspension::Passive, &table)?;
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::invalid("threads", threads, format!("cannot start a pool: {e}")))?;
    let points = pool.install(|| {
        cfg.points().par_iter().map(|(axis, value)| point(cfg, *axis, *value)).collect::<Result<Vec<_>, _>>()
    })?;
    Ok(SensitivityStudy { config: cfg.clone(), passive_bump, pas_pas, points })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn network() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/networks/inverse-rnn.json")
    }

    /// The Table 6.2 point reproduces the default closed loop exactly (the settings are
    /// threaded through, not approximated), and λ = 0 lowers the demand.
    #[test]
    fn table_6_2_point_is_the_default_run_and_zero_slope_lowers_the_demand() {
        let cfg = SensitivityConfig {
            bump_duration: 2.0,
            random_duration: 1.0,
            ..SensitivityConfig::standard(network())
        };
        let sim = SimConfig { duration: 2.0, ..cfg.sim };
        let bump = Bump::new(BumpParams::thesis(BumpParams::THESIS_SPEED)).unwrap();
        let default = crate::vehicle::run_quarter_car(bump, Suspension::SMC_CS, &network(), &sim).unwrap();
        let p = point(&cfg, Axis::Lambda, 120.0).unwrap();
        let cs = &p.bump[0].iter().find(|(n, _)| n == "cs").unwrap().1;
        assert_eq!(cs["sws"], peak_to_peak(default.column("sws").unwrap()));
        let zero = point(&cfg, Axis::Lambda, 0.0).unwrap();
        assert!(zero.desired_force[0].1.peak < 0.2 * p.desired_force[0].1.peak);
        assert!(point(&cfg, Axis::Phi, -1.0).is_err());
    }
}
