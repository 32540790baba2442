//! The vehicle studies of chapter 6: Tables 6.4–6.7 and Fig 6.11, as functions.
//!
//! Systems, as in §6.5: conventional passive (980 N·s/m), MR passive (0 V), sliding mode with
//! continuous-state damper control (`cs`), and sliding mode with the inverse RNN
//! (`inverse-rnn`). The MR damper is the Table 4.1 model (§6.5.1) or the virtual rig in the
//! loop standing in for HILS (§6.5.2).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use mrdamp_bouc_wen::{LinearViscous, ModifiedBoucWen};
use mrdamp_core::{Damper, DamperEval, DamperKinematics, Error, PlantDynamics};
use mrdamp_nn::{Narx, NarxState};
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_rig::{Rig, RigConfig};
use mrdamp_road::{BandLimitedRoad, BandLimitedRoadConfig, Bump, BumpParams, RandomRoad, RandomRoadConfig};
use mrdamp_signal::{peak_to_peak, rms};
use mrdamp_sim::{Record, SimConfig};
use serde::{Deserialize, Serialize};

use mrdamp_scenario::{ControllerSpec, Hardware, Suspension, Target};

/// The four systems of Tables 6.4–6.7: `(row key of fixtures/thesis, suspension)`.
pub const SYSTEMS: [(&str, Suspension); 4] = [
    ("conventional-passive", Suspension::Passive),
    ("mr-passive", Suspension::MrPassive),
    ("cs", Suspension::SMC_CS),
    ("inverse-rnn", Suspension::SMC_RNN),
];

/// The three criteria (signal names of the quarter car's record).
pub const SIGNALS: [&str; 3] = ["sws", "body_acceleration", "dynamic_tyre_load"];

/// Settings of the chapter-6 studies (the thesis leaves these open; recorded in the fixtures).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VehicleConfig {
    /// Engine settings (dt 1 ms, 10 RK4 sub-steps; durations below).
    pub sim: SimConfig,
    /// Bump run length (s).
    pub bump_duration: f64,
    /// Random-road run length (s) and seeds (Table 6.6: mean and spread over the seeds).
    pub random_duration: f64,
    /// Seeds of the random road.
    pub random_seeds: Vec<u64>,
    /// HILS run length (s) and road seed (Table 6.7).
    pub hils_duration: f64,
    /// Seed of the band-limited HILS road.
    pub hils_seed: u64,
    /// The virtual rig standing in for the HILS test machine.
    pub rig: RigConfig,
    /// The inverse network of the `inverse-rnn` rows.
    pub inverse_network: PathBuf,
    /// The direct network of Fig 6.11.
    pub direct_network: PathBuf,
}

impl VehicleConfig {
    /// The settings of the reproduced tables, with the shipped networks of `networks_dir`
    /// (`inverse-rnn.json`, `direct-rnn.json`; in the repository, `fixtures/networks/`).
    pub fn standard(networks_dir: &Path) -> Self {
        Self {
            sim: SimConfig::default(),
            bump_duration: 5.0,
            random_duration: 10.0,
            random_seeds: (1..=10).collect(),
            hils_duration: 20.0,
            hils_seed: 1,
            rig: RigConfig::default(),
            inverse_network: networks_dir.join("inverse-rnn.json"),
            direct_network: networks_dir.join("direct-rnn.json"),
        }
    }
}

/// One system's value of each criterion.
pub type Values = BTreeMap<String, f64>;

/// A table's rows: `(system, criterion → value)`, in row order.
pub type Rows = Vec<(String, Values)>;

/// A table's rows over seeds: `(system, criterion → spread)`.
pub type SpreadRows = Vec<(String, BTreeMap<String, Spread>)>;

fn quarter() -> Result<QuarterCar, Error> {
    QuarterCar::new(QuarterCarParams::table_6_1())
}

/// One run of the Table 6.1 quarter car with the controllers `spec` and the MR damper `mr`
/// (Table 6.1's conventional damper for `passive`), its record kept.
///
/// # Errors
/// Those of [`ControllerSpec::run`].
pub fn thesis_quarter_car<R: mrdamp_core::Road, D: Damper>(
    spec: &ControllerSpec,
    road: R,
    mr: D,
    sim: &SimConfig,
) -> Result<Record, Error> {
    let mut record = Record::default();
    let hardware = Hardware::one_damper(quarter()?, road, mr, LinearViscous::table_6_1());
    spec.run(hardware, sim, &mut record)?;
    Ok(record)
}

/// One quarter-car run with the Table 4.1 damper.
pub fn run_quarter_car<R: mrdamp_core::Road>(
    road: R,
    s: Suspension,
    network: &Path,
    sim: &SimConfig,
) -> Result<Record, Error> {
    let spec = ControllerSpec::new(s, Target::Vehicle).with_network(network);
    thesis_quarter_car(&spec, road, ModifiedBoucWen::table_4_1(), sim)
}

fn stats(r: &Record, f: fn(&[f64]) -> f64) -> Result<Values, Error> {
    SIGNALS
        .iter()
        .map(|s| {
            r.column(s)
                .map(|c| ((*s).to_string(), f(c)))
                .ok_or_else(|| Error::data("record", format!("no `{s}`")))
        })
        .collect()
}

/// Tables 6.4/6.5: PTP of each criterion for each system on the bump at `speed` (m/s).
pub fn bump_rows(cfg: &VehicleConfig, speed: f64) -> Result<Rows, Error> {
    let sim = SimConfig { duration: cfg.bump_duration, ..cfg.sim };
    SYSTEMS
        .iter()
        .map(|(name, s)| {
            let r = run_quarter_car(Bump::new(BumpParams::thesis(speed))?, *s, &cfg.inverse_network, &sim)?;
            Ok(((*name).to_string(), stats(&r, peak_to_peak)?))
        })
        .collect()
}

/// Mean and spread of a criterion over seeds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    /// Mean over seeds.
    pub mean: f64,
    /// Sample standard deviation over seeds.
    pub std: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl Spread {
    /// Of a set of values (at least one).
    pub fn of(v: &[f64]) -> Self {
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let var =
            if v.len() > 1 { v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0) } else { 0.0 };
        Self {
            mean,
            std: var.sqrt(),
            min: v.iter().copied().fold(f64::INFINITY, f64::min),
            max: v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }
}

/// Table 6.6: RMS of each criterion on the random road, over `cfg.random_seeds`.
/// Also returns, per seed, whether the inverse RNN beat CS on every criterion.
pub fn random_rows(cfg: &VehicleConfig) -> Result<(SpreadRows, Vec<bool>), Error> {
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let mut per_system: Vec<(String, Vec<Values>)> = Vec::new();
    for (name, s) in SYSTEMS {
        per_system.push((name.to_string(), random_sweep(cfg, s, &cfg.random_seeds, threads)?));
    }
    let wins = (0..cfg.random_seeds.len())
        .map(|i| SIGNALS.iter().all(|s| per_system[3].1[i][*s] < per_system[2].1[i][*s]))
        .collect();
    let rows = per_system
        .into_iter()
        .map(|(name, runs)| {
            let m = SIGNALS
                .iter()
                .map(|s| ((*s).to_string(), Spread::of(&runs.iter().map(|r| r[*s]).collect::<Vec<_>>())))
                .collect();
            (name, m)
        })
        .collect();
    Ok((rows, wins))
}

/// RMS of each criterion for one suspension over many random-road seeds, on a pool of
/// `threads` threads (rayon); the result is in seed order and does not depend on `threads`.
pub fn random_sweep(
    cfg: &VehicleConfig,
    s: Suspension,
    seeds: &[u64],
    threads: usize,
) -> Result<Vec<Values>, Error> {
    use rayon::prelude::*;
    let sim = SimConfig { duration: cfg.random_duration, ..cfg.sim };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::invalid("threads", threads, format!("cannot start a pool: {e}")))?;
    pool.install(|| {
        seeds
            .par_iter()
            .map(|seed| {
                let road = RandomRoad::new(RandomRoadConfig::thesis(*seed, cfg.random_duration), cfg.sim.dt)?;
                stats(&run_quarter_car(road, s, &cfg.inverse_network, &sim)?, rms)
            })
            .collect()
    })
}

/// The HILS road: band-limited 0–3 Hz, ±0.02 m (§6.5.2).
pub fn hils_road(cfg: &VehicleConfig) -> Result<BandLimitedRoad, Error> {
    BandLimitedRoad::new(BandLimitedRoadConfig::hils(cfg.hils_seed, cfg.hils_duration), cfg.sim.dt)
}

/// A run with the rig in the loop (MR systems) or the linear damper (conventional passive:
/// §6.5.2's shock absorber scaled to 980 N·s/m, modelled as the ideal linear damper).
pub fn hils_run(cfg: &VehicleConfig, s: Suspension) -> Result<Record, Error> {
    let sim = SimConfig { duration: cfg.hils_duration, ..cfg.sim };
    let rig = Rig::new(cfg.rig)?.hils_damper()?;
    let spec = ControllerSpec::new(s, Target::Vehicle).with_network(cfg.inverse_network.as_path());
    thesis_quarter_car(&spec, hils_road(cfg)?, rig, &sim)
}

/// Table 6.7: RMS of each criterion with the rig in the loop.
pub fn hils_rows(cfg: &VehicleConfig) -> Result<Rows, Error> {
    SYSTEMS.iter().map(|(name, s)| Ok(((*name).to_string(), stats(&hils_run(cfg, *s)?, rms)?))).collect()
}

/// A direct NARX network as a damper: at each sample it predicts the next force from the
/// voltage and displacement, and holds its current prediction over the sample (zero-order
/// hold of the network's output, which is one sample behind its inputs as trained).
#[derive(Clone, Debug)]
pub struct NeuralDamper {
    net: Narx,
    state: NarxState,
    held: f64,
    next: f64,
}

impl NeuralDamper {
    /// From a trained direct network.
    pub fn new(net: Narx) -> Self {
        // Zero initial conditions in normalised units (eqs 5.6–5.7, k < 1): the training mean.
        let state = net.state();
        let f0 = net.normalisation.mean[2];
        Self { net, state, held: f0, next: f0 }
    }
}

impl Damper for NeuralDamper {
    type State = [f64; 0];
    fn state_names(&self) -> &'static [&'static str] {
        &[]
    }
    fn rest_state(&self, _: f64, _: f64) -> [f64; 0] {
        []
    }
    fn evaluate(&self, _: &[f64; 0], _: DamperKinematics, _: f64) -> DamperEval<[f64; 0]> {
        DamperEval { force: self.held, derivative: [] }
    }
    fn on_sample(&mut self, _: &mut [f64; 0], k: DamperKinematics, v: f64) {
        self.held = self.next;
        self.next = self.net.step(&mut self.state, [v, k.x]);
    }
}

/// Fig 6.11: the direct RNN as a substitute for the rig in the loop (inverse-RNN control on the
/// HILS road). Body displacement of both runs and the error between them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fig611 {
    /// RMS of the rig-in-the-loop body displacement (m).
    pub hils_rms: f64,
    /// RMS of the neural-damper body displacement (m).
    pub neural_rms: f64,
    /// RMS of their difference over the RMS of the HILS displacement (a fraction; the thesis
    /// reports "less than 0.4 %").
    pub nrmse: f64,
    /// Largest |difference| over the peak |HILS displacement| (a fraction).
    pub peak_error: f64,
}

/// Runs Fig 6.11 and returns its figures with both records.
pub fn fig_6_11(cfg: &VehicleConfig) -> Result<(Fig611, Record, Record), Error> {
    let sim = SimConfig { duration: cfg.hils_duration, ..cfg.sim };
    let hils = hils_run(cfg, Suspension::SMC_RNN)?;
    let neural = NeuralDamper::new(Narx::load(&cfg.direct_network)?);
    let spec =
        ControllerSpec::new(Suspension::SMC_RNN, Target::Vehicle).with_network(cfg.inverse_network.as_path());
    let nn = thesis_quarter_car(&spec, hils_road(cfg)?, neural, &sim)?;
    let (a, b) = match (hils.column("body_displacement"), nn.column("body_displacement")) {
        (Some(a), Some(b)) => (a, b),
        _ => return Err(Error::data("fig 6.11", "no body_displacement")),
    };
    let diff: Vec<f64> = a.iter().zip(b).map(|(x, y)| y - x).collect();
    let peak = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let fig = Fig611 {
        hils_rms: rms(a),
        neural_rms: rms(b),
        nrmse: rms(&diff) / rms(a),
        peak_error: diff.iter().fold(0.0_f64, |m, x| m.max(x.abs())) / peak,
    };
    Ok((fig, hils, nn))
}

/// The thesis speeds of Table 6.5: V₀, 2V₀, 4V₀ (m/s).
pub fn speeds() -> [f64; 3] {
    let v0 = BumpParams::THESIS_SPEED;
    [v0, 2.0 * v0, 4.0 * v0]
}

/// The quarter car's fastest natural rate (rad/s), for reference in reports.
pub fn quarter_car_rate() -> f64 {
    quarter().map(|q| q.max_rate(0.0)).unwrap_or(f64::NAN)
}
