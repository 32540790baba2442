//! The ride-comfort study (beyond the thesis): every suspension on the quarter car and the
//! full car, on ISO 8608 roads of classes B, C and D at 36, 72 and 108 km/h, ten road seeds
//! each, scored by ISO 2631-1 (Wk-weighted `a_w` and VDV at the seat and the body) and by
//! the suspension's own criteria (RMS travel, RMS dynamic tyre load, mean damper power).
//!
//! **The seat.** On the quarter car the seat is the §7.2 seat plant (86.4 kg, 7004 N/m,
//! 830 N·s/m, passive) on the quarter car's body, driven one way by the body's recorded
//! motion ([`PlantKind::Seat`] with the suspension under test as its `base`): the seat's
//! force does not act back on the 240 kg quarter-car body. On the full car it is the car's own
//! seat ([`mrdamp_plants::VehicleParams::SEDAN`]: the same seat, 0.3 m ahead of and 0.35 m
//! left of the centre of mass), coupled both ways. In both the seat's damper is passive; the
//! suspension under test is the car's.
//!
//! **The road.** One [`Iso8608Road`](mrdamp_road::Iso8608Road) per class and seed, of length
//! [`ComfortStudyConfig::road_length`], serves every speed and suspension (common random
//! numbers: suspensions are compared on the same roads). The full car's tracks are
//! independent realisations ([`Tracks::Independent`], zero coherence: an upper bound on roll,
//! which reaches the off-centre seat); the quarter car drives the left track.
//!
//! **The metrics** are taken after a warm-up ([`ComfortStudyConfig::warm_up`]) that lets the
//! start from static equilibrium and the Wk filter's start from rest die out; the filter
//! runs over the whole record. The body acceleration is the quarter car's body, or the full
//! car's heave at the centre of mass. On the full car, RMS travel and RMS dynamic tyre load
//! are the quadratic mean over the four corners and the damper power the mean per corner.
//! The damper power is the work `∫ F dx` (trapezoids over the samples, `F` the damper force,
//! `x` the suspension travel) over the measured time: the power the damper dissipates.
//! VDV is the dose of the measured window (it grows as `T^(1/4)`), not an 8-hour dose.

use std::path::PathBuf;

use mrdamp_comfort::{Weighting, WeightingFilter, vdv};
use mrdamp_core::Error;
use mrdamp_road::{Iso8608Class, Iso8608Profile, RoadSpec, Tracks};
use mrdamp_scenario::{NetworkSource, PlantKind, Scenario, Suspension, run};
use mrdamp_signal::{mean, rms};
use mrdamp_sim::{Record, SimConfig};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The vehicle of a comfort run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ComfortPlant {
    /// The Table 6.1 quarter car with the §7.2 seat on its body (one-way).
    QuarterCar,
    /// The sedan full car with its seat (two-way).
    FullCar,
}

impl ComfortPlant {
    /// The name (`quarter-car`, `full-car`).
    pub fn name(self) -> &'static str {
        match self {
            Self::QuarterCar => "quarter-car",
            Self::FullCar => "full-car",
        }
    }
}

/// What the study runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComfortStudyConfig {
    /// The suspensions, in table order.
    pub suspensions: Vec<Suspension>,
    /// The vehicles.
    pub plants: Vec<ComfortPlant>,
    /// The ISO 8608 road classes.
    pub classes: Vec<Iso8608Class>,
    /// Forward speeds (m/s).
    pub speeds: Vec<f64>,
    /// Road seeds (one road realisation each).
    pub seeds: Vec<u64>,
    /// The road length (m): at least the fastest speed times the duration, so no run drives
    /// a road twice; it also sets the road's line spacing `1/length` (cycles/m).
    pub road_length: f64,
    /// Engine settings; `duration` is the whole simulated time (s), warm-up included.
    pub sim: SimConfig,
    /// Time (s) left out at the start of every metric.
    pub warm_up: f64,
    /// The inverse network for the `…+inverse-rnn` suspensions.
    pub network: PathBuf,
}

impl ComfortStudyConfig {
    /// The suspensions of the study: passive, MR passive, skyhook, groundhook, hybrid (each
    /// with CS damper control), SMC + CS and SMC + inverse RNN.
    pub fn suspensions() -> Vec<Suspension> {
        ["passive", "mr-passive", "skyhook+cs", "groundhook+cs", "hybrid+cs", "smc+cs", "smc+inverse-rnn"]
            .iter()
            .filter_map(|s| s.parse().ok())
            .collect()
    }

    /// The report's study: both vehicles, classes B, C, D, 36/72/108 km/h, seeds 1–10, 12 s
    /// runs (2 s warm-up, 10 s measured), a 512 m road (≥ 30 m/s × 12 s = 360 m), Δ = 1 ms
    /// with 10 sub-steps. Why this length: see the report section.
    pub fn standard(network: impl Into<PathBuf>) -> Self {
        Self {
            suspensions: Self::suspensions(),
            plants: vec![ComfortPlant::QuarterCar, ComfortPlant::FullCar],
            classes: vec![Iso8608Class::B, Iso8608Class::C, Iso8608Class::D],
            speeds: vec![10.0, 20.0, 30.0],
            seeds: (1..=10).collect(),
            road_length: 512.0,
            sim: SimConfig { duration: 12.0, ..SimConfig::default() },
            warm_up: 2.0,
            network: network.into(),
        }
    }

    /// The ISO 8608 profile of `class` as the study drives it.
    pub fn profile(&self, class: Iso8608Class) -> Iso8608Profile {
        Iso8608Profile {
            length: self.road_length,
            tracks: Tracks::Independent,
            ..Iso8608Profile::of_class(class)
        }
    }

    /// Every run of the sweep, in result order: plant, class, speed, seed, suspension.
    pub fn runs(&self) -> Vec<RunKey> {
        let mut v = Vec::new();
        for &plant in &self.plants {
            for &class in &self.classes {
                for &speed in &self.speeds {
                    for &seed in &self.seeds {
                        for &suspension in &self.suspensions {
                            v.push(RunKey { plant, class, speed, seed, suspension });
                        }
                    }
                }
            }
        }
        v
    }

    fn validate(&self) -> Result<(), Error> {
        self.sim.validate()?;
        let fastest = self.speeds.iter().copied().fold(0.0, f64::max);
        if !(self.warm_up >= 0.0 && self.warm_up + 1.0 <= self.sim.duration) {
            return Err(Error::invalid(
                "warm_up",
                self.warm_up,
                format!("must be within [0, duration − 1 s] = [0, {}] (s)", self.sim.duration - 1.0),
            ));
        }
        if self.road_length < fastest * self.sim.duration {
            return Err(Error::invalid(
                "road_length",
                self.road_length,
                format!("must be >= fastest speed × duration = {} m", fastest * self.sim.duration),
            ));
        }
        Ok(())
    }
}

/// One run of the sweep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunKey {
    /// The vehicle.
    pub plant: ComfortPlant,
    /// The road class.
    pub class: Iso8608Class,
    /// Forward speed (m/s).
    pub speed: f64,
    /// Road seed.
    pub seed: u64,
    /// The suspension under test.
    pub suspension: Suspension,
}

/// The metrics of one run (SI), over the measured window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RunMetrics {
    /// Wk-weighted RMS seat acceleration `a_w` (m/s²).
    pub seat_a_w: f64,
    /// Wk VDV at the seat (m/s^1.75).
    pub seat_vdv: f64,
    /// Unweighted RMS seat acceleration (m/s²).
    pub seat_rms: f64,
    /// Wk-weighted RMS body acceleration (m/s²).
    pub body_a_w: f64,
    /// Wk VDV of the body (m/s^1.75).
    pub body_vdv: f64,
    /// Unweighted RMS body acceleration (m/s²).
    pub body_rms: f64,
    /// RMS suspension travel (m).
    pub travel_rms: f64,
    /// RMS dynamic tyre load (N).
    pub tyre_load_rms: f64,
    /// Mean power dissipated per damper (W).
    pub damper_power: f64,
}

impl RunMetrics {
    /// From the seat's and the body's `(a_w, VDV, RMS)` (as `acceleration_metrics` gives them),
    /// the RMS travel (m), the RMS dynamic tyre load (N) and the mean damper power (W).
    fn new(
        seat: (f64, f64, f64),
        body: (f64, f64, f64),
        travel_rms: f64,
        tyre_load_rms: f64,
        damper_power: f64,
    ) -> Self {
        Self {
            seat_a_w: seat.0,
            seat_vdv: seat.1,
            seat_rms: seat.2,
            body_a_w: body.0,
            body_vdv: body.1,
            body_rms: body.2,
            travel_rms,
            tyre_load_rms,
            damper_power,
        }
    }
}

impl RunMetrics {
    /// The metric names, in [`RunMetrics::values`] order.
    pub const NAMES: [&'static str; 9] = [
        "seat_a_w",
        "seat_vdv",
        "seat_rms",
        "body_a_w",
        "body_vdv",
        "body_rms",
        "travel_rms",
        "tyre_load_rms",
        "damper_power",
    ];

    /// The metrics as an array, in [`RunMetrics::NAMES`] order.
    pub fn values(&self) -> [f64; 9] {
        [
            self.seat_a_w,
            self.seat_vdv,
            self.seat_rms,
            self.body_a_w,
            self.body_vdv,
            self.body_rms,
            self.travel_rms,
            self.tyre_load_rms,
            self.damper_power,
        ]
    }

    fn from_values(v: [f64; 9]) -> Self {
        Self {
            seat_a_w: v[0],
            seat_vdv: v[1],
            seat_rms: v[2],
            body_a_w: v[3],
            body_vdv: v[4],
            body_rms: v[5],
            travel_rms: v[6],
            tyre_load_rms: v[7],
            damper_power: v[8],
        }
    }
}

fn column<'a>(record: &'a Record, name: &str) -> Result<&'a [f64], Error> {
    record.column(name).ok_or_else(|| Error::data("comfort study", format!("the record has no `{name}`")))
}

/// `(a_w, VDV, unweighted RMS)` of an acceleration (m/s²) after `skip` samples; the Wk filter
/// runs from the first sample.
fn acceleration_metrics(acceleration: &[f64], dt: f64, skip: usize) -> Result<(f64, f64, f64), Error> {
    let weighted = WeightingFilter::new(Weighting::Wk, dt)?.apply(acceleration);
    let w = weighted.get(skip..).unwrap_or(&[]);
    Ok((rms(w), vdv(w, dt), rms(acceleration.get(skip..).unwrap_or(&[]))))
}

/// The mean power (W) a damper dissipates: `∫ F dx / T` by trapezoids over the samples after
/// `skip`, `F` (N) positive resisting extension, `x` (m) the travel, extension positive.
pub fn damper_power(force: &[f64], travel: &[f64], dt: f64, skip: usize) -> f64 {
    let n = force.len().min(travel.len());
    if n < skip + 2 {
        return 0.0;
    }
    let work: f64 =
        (skip..n - 1).map(|k| 0.5 * (force[k] + force[k + 1]) * (travel[k + 1] - travel[k])).sum();
    work / ((n - 1 - skip) as f64 * dt)
}

/// Runs one key of the sweep and scores it.
///
/// # Errors
/// Those of the scenario run, or a record lacking a signal.
pub fn run_one(cfg: &ComfortStudyConfig, key: &RunKey) -> Result<RunMetrics, Error> {
    let road = RoadSpec::Iso8608 { profile: cfg.profile(key.class), seed: key.seed, speed: key.speed };
    let network = NetworkSource::from(cfg.network.clone());
    let dt = cfg.sim.dt;
    let skip = (cfg.warm_up / dt).round() as usize;
    match key.plant {
        ComfortPlant::QuarterCar => {
            let scenario =
                Scenario::new(PlantKind::Seat, road, Suspension::Passive, Some(key.suspension), cfg.sim)
                    .with_network(network);
            let result = run(&scenario)?;
            let body = result
                .vehicle_record
                .as_ref()
                .ok_or_else(|| Error::data("comfort study", "the seat run kept no quarter-car record"))?;
            let seat = acceleration_metrics(column(&result.record, "seat_acceleration")?, dt, skip)?;
            let car = acceleration_metrics(column(body, "body_acceleration")?, dt, skip)?;
            let travel = column(body, "sws")?;
            Ok(RunMetrics::new(
                seat,
                car,
                rms(&travel[skip.min(travel.len())..]),
                rms(&column(body, "dynamic_tyre_load")?[skip..]),
                damper_power(column(body, "damper_force")?, travel, dt, skip),
            ))
        }
        ComfortPlant::FullCar => {
            let scenario =
                Scenario::new(PlantKind::FullCar, road, key.suspension, None, cfg.sim).with_network(network);
            let result = run(&scenario)?;
            let r = &result.record;
            let seat = acceleration_metrics(column(r, "seat_acceleration")?, dt, skip)?;
            let car = acceleration_metrics(column(r, "body_acceleration")?, dt, skip)?;
            let (mut travel2, mut load2, mut power) = (0.0, 0.0, 0.0);
            let corners = ["fl", "fr", "rl", "rr"];
            for c in corners {
                let travel = column(r, &format!("sws_{c}"))?;
                travel2 += rms(&travel[skip.min(travel.len())..]).powi(2);
                load2 += rms(&column(r, &format!("dynamic_tyre_load_{c}"))?[skip..]).powi(2);
                power += damper_power(column(r, &format!("damper_force_{c}"))?, travel, dt, skip);
            }
            let n = corners.len() as f64;
            Ok(RunMetrics::new(seat, car, (travel2 / n).sqrt(), (load2 / n).sqrt(), power / n))
        }
    }
}

/// Mean and spread over the seeds of one suspension in one cell (plant, class, speed).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellSummary {
    /// The vehicle.
    pub plant: ComfortPlant,
    /// The road class.
    pub class: Iso8608Class,
    /// Forward speed (m/s).
    pub speed: f64,
    /// The suspension's name.
    pub suspension: String,
    /// Mean over the seeds.
    pub mean: RunMetrics,
    /// Sample standard deviation over the seeds (`n − 1`).
    pub spread: RunMetrics,
    /// Mean over the seeds of the per-seed ratio to passive on the same road (paired).
    pub ratio_mean: RunMetrics,
    /// Sample standard deviation over the seeds of that ratio.
    pub ratio_spread: RunMetrics,
}

/// The study's results.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComfortStudy {
    /// What was run.
    pub config: ComfortStudyConfig,
    /// One entry per (plant, class, speed, suspension), in [`ComfortStudyConfig::runs`] order
    /// without the seeds.
    pub cells: Vec<CellSummary>,
}

fn sample_spread(values: &[f64]) -> f64 {
    let m = mean(values);
    if values.len() < 2 {
        return 0.0;
    }
    (values.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (values.len() - 1) as f64).sqrt()
}

fn summarise(runs: &[RunMetrics], passive: &[RunMetrics]) -> [RunMetrics; 4] {
    let stat = |f: &dyn Fn(usize, usize) -> f64, g: fn(&[f64]) -> f64| {
        RunMetrics::from_values(std::array::from_fn(|m| {
            let v: Vec<f64> = (0..runs.len()).map(|s| f(s, m)).collect();
            g(&v)
        }))
    };
    let value = |s: usize, m: usize| runs[s].values()[m];
    let ratio = |s: usize, m: usize| runs[s].values()[m] / passive[s].values()[m];
    [stat(&value, mean), stat(&value, sample_spread), stat(&ratio, mean), stat(&ratio, sample_spread)]
}

/// Runs the sweep on the current rayon pool (every run independent, results collected in
/// sweep order, so the results are the same for any thread count) and summarises it.
///
/// # Errors
/// An invalid configuration, or the first run that fails.
pub fn comfort_study(cfg: &ComfortStudyConfig) -> Result<ComfortStudy, Error> {
    cfg.validate()?;
    if cfg.suspensions.first() != Some(&Suspension::Passive) {
        return Err(Error::invalid(
            "suspensions",
            "no passive first",
            "passive first (the ratios' reference)",
        ));
    }
    let keys = cfg.runs();
    let results: Vec<RunMetrics> = keys.par_iter().map(|k| run_one(cfg, k)).collect::<Result<_, _>>()?;
    let (n_susp, n_seeds) = (cfg.suspensions.len(), cfg.seeds.len());
    let mut cells = Vec::new();
    for (block, chunk) in results.chunks(n_susp * n_seeds).enumerate() {
        let key = keys[block * n_susp * n_seeds];
        let of = |i: usize| -> Vec<RunMetrics> { (0..n_seeds).map(|s| chunk[s * n_susp + i]).collect() };
        let passive = of(0);
        for (i, suspension) in cfg.suspensions.iter().enumerate() {
            let [mean, spread, ratio_mean, ratio_spread] = summarise(&of(i), &passive);
            cells.push(CellSummary {
                plant: key.plant,
                class: key.class,
                speed: key.speed,
                suspension: suspension.to_string(),
                mean,
                spread,
                ratio_mean,
                ratio_spread,
            });
        }
    }
    Ok(ComfortStudy { config: cfg.clone(), cells })
}

/// Kendall's rank correlation τ (tau-a) between two scorings of the same items:
/// `Σ sign((xᵢ − xⱼ)(yᵢ − yⱼ)) / (n(n−1)/2)` over the pairs `i < j`; 1 for the same order,
/// −1 for the reverse, `NaN` for fewer than two items.
pub fn kendall_tau(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len().min(y.len());
    let mut sum = 0.0;
    for i in 0..n {
        for j in i + 1..n {
            let s = ((x[i] - x[j]) * (y[i] - y[j])).signum();
            if s.is_finite() && (x[i] - x[j]) * (y[i] - y[j]) != 0.0 {
                sum += s;
            }
        }
    }
    sum / (n * n.saturating_sub(1)) as f64 * 2.0
}

/// Where the Wk weighting changes the ranking of the suspensions against the unweighted RMS
/// acceleration, at one location of one vehicle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RankComparison {
    /// The vehicle.
    pub plant: ComfortPlant,
    /// `seat` or `body`.
    pub location: String,
    /// Suspensions from the best (lowest) to the worst by the mean over every cell of the
    /// paired ratio to passive of `a_w`.
    pub weighted: Vec<String>,
    /// The same by the unweighted RMS acceleration.
    pub unweighted: Vec<String>,
    /// Kendall τ between the two overall scorings.
    pub kendall_tau: f64,
    /// Per cell (class, speed, in sweep order): `(class, speed (m/s), τ)` between the
    /// suspensions' mean `a_w` and mean unweighted RMS.
    pub per_cell: Vec<(Iso8608Class, f64, f64)>,
}

fn order(names: &[String], score: &[f64]) -> Vec<String> {
    let mut idx: Vec<usize> = (0..names.len()).collect();
    idx.sort_by(|a, b| score[*a].total_cmp(&score[*b]));
    idx.into_iter().map(|i| names[i].clone()).collect()
}

impl ComfortStudy {
    /// The cells of `plant` at `class` and `speed` (m/s), one per suspension in table order.
    pub fn cell(&self, plant: ComfortPlant, class: Iso8608Class, speed: f64) -> Vec<&CellSummary> {
        self.cells.iter().filter(|c| c.plant == plant && c.class == class && c.speed == speed).collect()
    }

    /// The weighted-against-unweighted ranking at the seat and the body of every vehicle.
    pub fn rank_comparisons(&self) -> Vec<RankComparison> {
        let names: Vec<String> = self.config.suspensions.iter().map(ToString::to_string).collect();
        let mut out = Vec::new();
        for &plant in &self.config.plants {
            type Pick = fn(&RunMetrics) -> (f64, f64);
            let locations: [(&str, Pick); 2] =
                [("seat", |m| (m.seat_a_w, m.seat_rms)), ("body", |m| (m.body_a_w, m.body_rms))];
            for (location, pick) in locations {
                let (mut w, mut u) = (vec![0.0; names.len()], vec![0.0; names.len()]);
                let mut per_cell = Vec::new();
                for &class in &self.config.classes {
                    for &speed in &self.config.speeds {
                        let cell = self.cell(plant, class, speed);
                        let (cw, cu): (Vec<f64>, Vec<f64>) = cell.iter().map(|c| pick(&c.mean)).unzip();
                        per_cell.push((class, speed, kendall_tau(&cw, &cu)));
                        for (i, c) in cell.iter().enumerate() {
                            let (rw, ru) = pick(&c.ratio_mean);
                            w[i] += rw;
                            u[i] += ru;
                        }
                    }
                }
                out.push(RankComparison {
                    plant,
                    location: location.to_string(),
                    weighted: order(&names, &w),
                    unweighted: order(&names, &u),
                    kendall_tau: kendall_tau(&w, &u),
                    per_cell,
                });
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damper_power_is_the_work_of_a_viscous_damper() {
        // F = c·ẋ on x = A sin(ωt): mean power c·A²ω²/2 over whole periods.
        let (c, a, w, dt) = (1000.0, 0.01, 2.0 * std::f64::consts::PI, 1e-3);
        let t: Vec<f64> = (0..=2000).map(|k| k as f64 * dt).collect();
        let x: Vec<f64> = t.iter().map(|t| a * (w * t).sin()).collect();
        let f: Vec<f64> = t.iter().map(|t| c * a * w * (w * t).cos()).collect();
        let want = c * a * a * w * w / 2.0;
        assert!((damper_power(&f, &x, dt, 0) / want - 1.0).abs() < 1e-4);
        // A spring does no net work over a period.
        let spring: Vec<f64> = x.iter().map(|x| 1e4 * x).collect();
        assert!(damper_power(&spring, &x, dt, 0).abs() < 1e-9);
    }

    #[test]
    fn kendall_tau_counts_concordant_pairs() {
        assert_eq!(kendall_tau(&[1.0, 2.0, 3.0], &[10.0, 20.0, 30.0]), 1.0);
        assert_eq!(kendall_tau(&[1.0, 2.0, 3.0], &[3.0, 2.0, 1.0]), -1.0);
        // One swapped pair of three: (2 − 1)/3.
        assert!((kendall_tau(&[1.0, 2.0, 3.0], &[2.0, 1.0, 3.0]) - 1.0 / 3.0).abs() < 1e-15);
        assert!(kendall_tau(&[1.0], &[1.0]).is_nan());
    }

    /// A small sweep (both vehicles, class C, one speed, two seeds, passive and skyhook, 3 s):
    /// the same results on one thread and on two, and passive's paired ratio exactly 1.
    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let cfg = ComfortStudyConfig {
            suspensions: vec![Suspension::Passive, "skyhook+cs".parse().unwrap()],
            classes: vec![Iso8608Class::C],
            speeds: vec![20.0],
            seeds: vec![1, 2],
            road_length: 100.0,
            sim: SimConfig { duration: 3.0, ..SimConfig::default() },
            warm_up: 1.0,
            ..ComfortStudyConfig::standard("unused.json")
        };
        let on = |n: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
            pool.install(|| comfort_study(&cfg)).unwrap()
        };
        let (one, two) = (on(1), on(2));
        assert_eq!(serde_json::to_string(&one).unwrap(), serde_json::to_string(&two).unwrap());
        assert_eq!(one.cells.len(), 4);
        for c in one.cells.iter().filter(|c| c.suspension == "passive") {
            assert!(c.ratio_mean.values().iter().all(|r| *r == 1.0), "{c:?}");
        }
        // The seat filters the body's motion and every metric is a positive number.
        for c in &one.cells {
            assert!(c.mean.values().iter().all(|v| v.is_finite() && *v > 0.0), "{c:?}");
        }
        assert_eq!(one.rank_comparisons().len(), 4);
    }

    #[test]
    fn a_bad_configuration_is_refused() {
        let mut cfg = ComfortStudyConfig::standard("none.json");
        cfg.road_length = 100.0;
        assert!(comfort_study(&cfg).unwrap_err().to_string().contains("road_length"));
        let mut cfg = ComfortStudyConfig::standard("none.json");
        cfg.warm_up = 11.5;
        assert!(comfort_study(&cfg).unwrap_err().to_string().contains("warm_up"));
    }
}
