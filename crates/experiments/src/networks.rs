//! Neural-network identification of the damper (thesis §5.3–5.6) on the virtual rig.
//!
//! - [`train_all`]: the direct/inverse FNN/RNN of §5.4–5.5 on the Table 5.1 record, the
//!   cold/room/hot inverse RNNs of the scheduled controller (§5.6), and the direct RNN of the
//!   Dyke 1996 real data (written to `fixtures/networks/` by `cargo xtask train-networks`).
//! - [`validate`]: free-run and one-step errors on a record; [`two_step`]: the inverse
//!   models' two-step test of §5.4.2 (predict `v̂` from the recorded `x`, `F`; replay `v̂` on
//!   the rig under the same `x`; compare `F̃` with `F`).
//! - [`temperature`]: the §5.6 study; [`dyke`]: the real data. The figures (Figs 5.7, 5.9,
//!   5.12, 5.14–5.16, 5.18) and the written fixtures are `mrdamp-report`'s.
//!
//! Every "experimental" record here comes from the virtual rig (`mrdamp_rig`), a modified
//! Bouc-Wen damper with load-cell noise, LVDT quantisation and actuator lag — not the
//! thesis's RD-1005-3. Errors are NRMSE fractions `rms(ŷ − y)/rms(y)` over samples 1.. of
//! each record (sample 0 is the zero initial condition).

pub mod dyke;
pub mod records;
pub mod temperature;

use std::path::Path;

use mrdamp_core::{Error, Result};
use mrdamp_nn::{DamperRecord, Direction, Narx, NarxSpec, NetworkKind, TrainConfig};
use mrdamp_rig::{Program, Rig, RigConfig, RigRecord};
use serde::{Deserialize, Serialize};

/// Room temperature (°C) of the main networks (§5.6: the inverse RNN "trained at 20 °C").
pub const ROOM_TEMPERATURE: f64 = 20.0;

/// Settings of the network experiments.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetworksConfig {
    /// The rig (its temperature and seed are set per record). Default: the default rig
    /// (0.5 % FS load-cell noise, LVDT quantisation, 5 ms actuator lag).
    pub rig: RigConfig,
    /// Master seed: Table 5.1 program seed, network initialisation; record noise seeds are
    /// derived from it (see [`NetworksConfig::noise_seed`]).
    pub seed: u64,
    /// Training settings of the FNNs (series-parallel only).
    pub fnn: TrainConfig,
    /// Training settings of the RNNs (series-parallel start, then closed-loop stages).
    pub rnn: TrainConfig,
    /// Temperatures (°C) of the cold, room and hot inverse RNNs of the scheduled controller.
    pub schedule: [f64; 3],
    /// Fraction of the Dyke record (from its start) used for training; the rest validates.
    pub dyke_train_fraction: f64,
    /// Show progress bars and per-iteration logs.
    pub progress: bool,
}

impl Default for NetworksConfig {
    fn default() -> Self {
        Self::standard(1)
    }
}

impl NetworksConfig {
    /// The settings `cargo xtask train-networks` uses: FNNs ≤ 60 series-parallel LM
    /// iterations; RNNs [`TrainConfig::standard`] (60 series-parallel iterations with
    /// fed-back noise 0.3, then closed-loop stages of 20, 100, 500 and 2000 samples with
    /// ≤ 30, 40, 60 and 100 iterations; early stopping on a 15 % hold-out of the training
    /// record may end each sooner): ≈ 250 iterations, about 2 minutes per RNN on this
    /// 2-core machine. Schedule 0 / 20 / 40 °C; Dyke split 70 %.
    pub fn standard(seed: u64) -> Self {
        let fnn = TrainConfig { parallel_stages: vec![], ..TrainConfig::standard(seed) };
        let rnn = TrainConfig::standard(seed);
        Self {
            rig: RigConfig::default(),
            seed,
            fnn,
            rnn,
            schedule: [0.0, ROOM_TEMPERATURE, 40.0],
            dyke_train_fraction: 0.7,
            progress: false,
        }
    }

    /// Seed of the load-cell noise of a record: `seed·1000 + purpose`, with purpose 0 for
    /// the training record, 10 + set for validation set `set`, 20 + set for its replay (the
    /// second step of the two-step test is a new measurement with new noise).
    pub fn noise_seed(&self, purpose: u64) -> u64 {
        self.seed.wrapping_mul(1000).wrapping_add(purpose)
    }

    fn train_config(&self, kind: NetworkKind) -> TrainConfig {
        if kind.feedback() == mrdamp_nn::Feedback::Parallel { self.rnn.clone() } else { self.fnn.clone() }
    }
}

/// The rig at `temperature` (°C) with noise seed `noise_seed`.
pub fn rig(cfg: &NetworksConfig, temperature: f64, noise_seed: u64) -> Result<Rig> {
    Rig::new(cfg.rig.at_temperature(temperature).with_seed(noise_seed))
}

/// The Table 5.1 training record measured on the rig at `temperature` (°C).
///
/// # Errors
/// As [`Rig::run`].
pub fn training_record(cfg: &NetworksConfig, temperature: f64) -> Result<RigRecord> {
    rig(cfg, temperature, cfg.noise_seed(0))?.run(&Program::table_5_1(cfg.seed)?)
}

/// Table 5.2 validation set `set` (1, 2, 3) measured on the rig at `temperature` (°C).
///
/// # Errors
/// [`Error::InvalidParameter`] for a set other than 1–3; as [`Rig::run`].
pub fn validation_record(cfg: &NetworksConfig, set: u8, temperature: f64) -> Result<(Program, RigRecord)> {
    let program = Program::validation(set, cfg.seed)?;
    let rec = rig(cfg, temperature, cfg.noise_seed(10 + u64::from(set)))?.run(&program)?;
    Ok((program, rec))
}

/// The measured channels of a rig record as a network record.
pub fn damper_record(rec: &RigRecord) -> DamperRecord {
    rec.record.clone()
}

/// Trains a thesis-size network of `kind` on the Table 5.1 record at `temperature` (°C).
///
/// # Errors
/// As [`training_record`] and [`mrdamp_nn::train`].
pub fn train_on_rig(cfg: &NetworksConfig, kind: NetworkKind, temperature: f64) -> Result<Narx> {
    let rec = training_record(cfg, temperature)?;
    let settings = serde_json::to_value(
        rig(cfg, temperature, cfg.noise_seed(0))?.settings(&Program::table_5_1(cfg.seed)?),
    )
    .map_err(|e| Error::data("rig settings", e.to_string()))?;
    let data = format!("virtual rig, Table 5.1 record (program seed {}), {temperature} degC", cfg.seed);
    let tc = cfg.train_config(kind);
    let mut net =
        train_reporting(cfg, kind.name(), NarxSpec::thesis(kind), &damper_record(&rec), &data, &tc)?;
    net.provenance.data_settings = settings;
    Ok(net)
}

/// [`mrdamp_nn::train`], printing one line per Levenberg–Marquardt iteration on stderr when
/// `cfg.progress` is set (`cargo xtask train-networks`); the network is the same either way.
pub(crate) fn train_reporting(
    cfg: &NetworksConfig,
    name: &str,
    spec: NarxSpec,
    record: &DamperRecord,
    data: &str,
    tc: &TrainConfig,
) -> Result<Narx> {
    if !cfg.progress {
        return mrdamp_nn::train(spec, record, data, tc);
    }
    mrdamp_nn::train_with_observer(spec, record, data, tc, &mut |p| {
        let validation = p.log.validation_mse.map_or(String::new(), |v| format!(", validation MSE {v:.3e}"));
        eprintln!(
            "{name} {}: iteration {}, training MSE {:.3e}{validation}, mu {:.1e}",
            p.stage, p.log.iteration, p.log.train_mse, p.log.mu
        );
    })
}

/// Errors of a network on one record.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Validation {
    /// Free-run NRMSE against the recorded output (fraction).
    pub nrmse: f64,
    /// One-step-ahead NRMSE against the recorded output, fed the recorded output (fraction).
    pub one_step_nrmse: f64,
    /// Samples compared.
    pub samples: usize,
    /// Two-step force NRMSE `rms(F̃ − F)/rms(F)` of an inverse network (fraction), when
    /// the record is a rig validation set that can be replayed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub force_nrmse: Option<f64>,
}

/// Free-run and one-step errors of `net` on `rec`.
///
/// # Errors
/// When the record is invalid or its Δ differs from the network's.
pub fn validate(net: &Narx, rec: &DamperRecord) -> Result<Validation> {
    validate_scored(net, rec, None)
}

/// [`validate`] scoring only the samples `k` with `scored[k]` (all for `None`): the network
/// runs through the whole record, and the NRMSEs and `samples` count the scored predictions
/// (samples 1.. that are scored).
///
/// # Errors
/// As [`validate`], and when `scored` is not as long as the record or scores fewer than 2.
pub fn validate_scored(net: &Narx, rec: &DamperRecord, scored: Option<&[bool]>) -> Result<Validation> {
    rec.validate()?;
    if (rec.dt - net.spec.dt).abs() > 1e-9 * net.spec.dt {
        return Err(Error::invalid(
            "record.dt",
            rec.dt,
            format!("must equal the network's dt = {} s", net.spec.dt),
        ));
    }
    let (e0, x, y) = net.spec.direction.channels(rec);
    let free = net.free_run(e0, x)?;
    let one = net.one_step(e0, x, y)?;
    Ok(Validation {
        nrmse: mrdamp_nn::prediction_nrmse_scored(&free, y, scored)?,
        one_step_nrmse: mrdamp_nn::prediction_nrmse_scored(&one, y, scored)?,
        samples: scored.map_or(rec.len() - 1, |s| s.iter().skip(1).filter(|&&s| s).count()),
        force_nrmse: None,
    })
}

/// The two-step test of an inverse network (§5.4.2) on validation set `set`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TwoStep {
    /// Validation set (Table 5.2).
    pub set: u8,
    /// Rig temperature (°C) of both steps.
    pub temperature: f64,
    /// Time (s).
    pub t: Vec<f64>,
    /// Recorded voltage `v` (V).
    pub voltage: Vec<f64>,
    /// Predicted voltage `v̂` (V), as the network gave it (before clamping).
    pub predicted_voltage: Vec<f64>,
    /// Recorded (desired) force `F` (N).
    pub force: Vec<f64>,
    /// Force `F̃` (N) measured when `v̂`, clamped to [0, 5] V, is replayed under the same `x`.
    pub force_tilde: Vec<f64>,
    /// Displacement (m) and velocity (m/s) of the record (true head motion), for loops.
    pub x: Vec<f64>,
    /// True head velocity (m/s).
    pub velocity: Vec<f64>,
    /// NRMSE of `v̂` against `v` (fraction), the network's own mode of use.
    pub voltage_nrmse: f64,
    /// NRMSE of `F̃` against `F` (fraction): the two-step force error.
    pub force_nrmse: f64,
    /// The same with the rig's noise-free forces (fraction): the error not due to noise.
    pub true_force_nrmse: f64,
}

/// Runs the two-step test: step 1 records set `set` at `temperature` and predicts `v̂` from
/// its `F`, `x` (an FNN is fed the recorded `v`, an RNN its own output); step 2 replays
/// `v̂` (clamped to [0, 5] V) under the same commanded `x` on the rig at the same
/// temperature, with new load-cell noise, and compares `F̃` with `F`.
///
/// # Errors
/// When `net` is not inverse, for a bad set, or as [`Rig::run`].
pub fn two_step(cfg: &NetworksConfig, net: &Narx, set: u8, temperature: f64) -> Result<TwoStep> {
    if net.spec.direction != Direction::Inverse {
        return Err(Error::invalid(
            "network.spec.direction",
            "direct",
            "must be inverse (F, x -> v) for the two-step test",
        ));
    }
    two_step_with(cfg, set, temperature, |rec| {
        let (e0, x, y) = Direction::Inverse.channels(rec);
        net.predict(e0, x, y)
    })
}

/// [`two_step`] with any voltage predictor `predict(record) -> v̂` (used by the scheduled
/// controller of [`temperature`]).
///
/// # Errors
/// As [`two_step`].
pub fn two_step_with(
    cfg: &NetworksConfig,
    set: u8,
    temperature: f64,
    predict: impl Fn(&DamperRecord) -> Result<Vec<f64>>,
) -> Result<TwoStep> {
    let (program, rec) = validation_record(cfg, set, temperature)?;
    let v_hat = predict(&damper_record(&rec))?;
    let (lo, hi) = mrdamp_rig::VOLTAGE_RANGE;
    let applied: Vec<f64> = v_hat.iter().map(|v| v.clamp(lo, hi)).collect();
    let replay =
        rig(cfg, temperature, cfg.noise_seed(20 + u64::from(set)))?.run(&program.with_voltage(applied)?)?;
    let truth = |r: &RigRecord| r.truth.as_ref().map(|t| t.force.clone()).unwrap_or_default();
    let (tf, ttf) = (truth(&rec), truth(&replay));
    let true_force_nrmse = if tf.len() == rec.len() && ttf.len() == rec.len() {
        mrdamp_nn::prediction_nrmse(&ttf, &tf)?
    } else {
        f64::NAN
    };
    let tr = rec.truth.clone().unwrap_or_default();
    Ok(TwoStep {
        set,
        temperature,
        t: rec.times(),
        voltage_nrmse: mrdamp_nn::prediction_nrmse(&v_hat, &rec.voltage)?,
        force_nrmse: mrdamp_nn::prediction_nrmse(&replay.force, &rec.force)?,
        true_force_nrmse,
        voltage: rec.voltage.clone(),
        predicted_voltage: v_hat,
        force: rec.force.clone(),
        force_tilde: replay.record.force,
        x: if tr.x.len() == rec.len() { tr.x } else { rec.x.clone() },
        velocity: tr.velocity,
    })
}

/// Errors of one network on the three Table 5.2 sets at room temperature.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetworkReport {
    /// File stem (`direct-rnn`, …).
    pub name: String,
    /// Kind.
    pub kind: NetworkKind,
    /// Validation sets 1–3 (for an inverse network `force_nrmse` holds the two-step error).
    pub sets: Vec<Validation>,
    /// The thesis's target for the network's headline error, if it sets one (fraction).
    pub target: Option<f64>,
}

/// The targets: direct FNN one-step ≤ 2 %, direct RNN free-run ≤ 5 %, inverse RNN
/// two-step force ≤ 10 % (NRMSE over each 2 s set).
pub fn target(kind: NetworkKind) -> Option<f64> {
    match kind {
        NetworkKind::DirectFnn => Some(0.02),
        NetworkKind::DirectRnn => Some(0.05),
        NetworkKind::InverseRnn => Some(0.10),
        NetworkKind::InverseFnn => None,
    }
}

/// The headline error of a validation: one-step for an FNN, free-run for a direct RNN,
/// the two-step force error for an inverse network.
pub fn headline(kind: NetworkKind, v: &Validation) -> f64 {
    match kind {
        NetworkKind::DirectFnn => v.one_step_nrmse,
        NetworkKind::DirectRnn => v.nrmse,
        NetworkKind::InverseFnn | NetworkKind::InverseRnn => v.force_nrmse.unwrap_or(f64::NAN),
    }
}

/// Validates `net` on the three Table 5.2 sets at `temperature` (°C); inverse networks also
/// get the two-step force error.
///
/// # Errors
/// As [`validation_record`], [`validate`], [`two_step`].
pub fn validate_sets(cfg: &NetworksConfig, net: &Narx, temperature: f64) -> Result<Vec<Validation>> {
    (1..=3u8)
        .map(|set| {
            let (_, rec) = validation_record(cfg, set, temperature)?;
            let mut v = validate(net, &damper_record(&rec))?;
            if net.spec.direction == Direction::Inverse {
                v.force_nrmse = Some(two_step(cfg, net, set, temperature)?.force_nrmse);
            }
            Ok(v)
        })
        .collect()
}

/// A direct network's errors against the rig's noise-free force on one validation set,
/// beside the floor the load-cell noise sets for errors against the measured force.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseFreeErrors {
    /// Validation set (Table 5.2).
    pub set: u8,
    /// `rms(F_measured − F_true) / rms(F_measured)` (fraction): no prediction of the
    /// measured force can do better on average than this.
    pub noise_floor: f64,
    /// One-step NRMSE against the noise-free force, `rms(F̂ − F_true)/rms(F_true)` (fraction);
    /// the network is still fed the measured force, as in use.
    pub one_step_nrmse: f64,
    /// Free-run NRMSE against the noise-free force (fraction).
    pub free_run_nrmse: f64,
}

/// [`NoiseFreeErrors`] of a direct network on validation set `set` at `temperature` (°C).
///
/// # Errors
/// When `net` is not direct, for a bad set, or as [`Rig::run`]; when the rig record has no
/// noise-free channel.
pub fn noise_free_errors(
    cfg: &NetworksConfig,
    net: &Narx,
    set: u8,
    temperature: f64,
) -> Result<NoiseFreeErrors> {
    if net.spec.direction != Direction::Direct {
        return Err(Error::invalid("network.spec.direction", "inverse", "must be direct (v, x -> F)"));
    }
    let (_, rec) = validation_record(cfg, set, temperature)?;
    let truth = rec
        .truth
        .as_ref()
        .map(|t| t.force.clone())
        .ok_or_else(|| Error::data("rig record", "no noise-free force recorded"))?;
    let noise: Vec<f64> = rec.force.iter().zip(&truth).map(|(m, t)| m - t).collect();
    let d = damper_record(&rec);
    Ok(NoiseFreeErrors {
        set,
        // Over samples 1.., like every NRMSE here (sample 0 is the initial condition).
        noise_floor: mrdamp_signal::rms(&noise[1..]) / mrdamp_signal::rms(&rec.force[1..]),
        one_step_nrmse: mrdamp_nn::prediction_nrmse(&net.one_step(&d.voltage, &d.x, &d.force)?, &truth)?,
        free_run_nrmse: mrdamp_nn::prediction_nrmse(&net.free_run(&d.voltage, &d.x)?, &truth)?,
    })
}

/// One trained network with its file stem.
#[derive(Clone, Debug)]
pub struct NamedNetwork {
    /// File stem under `fixtures/networks/`.
    pub name: String,
    /// The network (its provenance carries the validation errors).
    pub net: Narx,
}

/// Trains every shipped network: `direct-fnn`, `inverse-fnn`, `direct-rnn`, `inverse-rnn`
/// (20 °C), `inverse-rnn-cold`, `inverse-rnn-hot` (the schedule's other temperatures), and
/// `dyke-direct-rnn` (from `dyke_csv`, when given). Each network's provenance gets its
/// Table 5.2 errors (`validation_<set>_<metric>`) and `generated_by`. Deterministic for
/// `cfg.seed`.
///
/// # Errors
/// As the training and validation functions.
pub fn train_all(cfg: &NetworksConfig, dyke_csv: Option<&Path>) -> Result<Vec<NamedNetwork>> {
    let mut out = Vec::new();
    for kind in NetworkKind::ALL {
        let mut net = train_on_rig(cfg, kind, ROOM_TEMPERATURE)?;
        let sets = validate_sets(cfg, &net, ROOM_TEMPERATURE)?;
        record_sets(&mut net, &sets);
        out.push(NamedNetwork { name: kind.name().to_string(), net });
    }
    for (label, t) in [("cold", cfg.schedule[0]), ("hot", cfg.schedule[2])] {
        let mut net = train_on_rig(cfg, NetworkKind::InverseRnn, t)?;
        let sets = validate_sets(cfg, &net, t)?;
        record_sets(&mut net, &sets);
        out.push(NamedNetwork { name: format!("inverse-rnn-{label}"), net });
    }
    if let Some(path) = dyke_csv {
        out.push(NamedNetwork { name: "dyke-direct-rnn".into(), net: dyke::train(cfg, path)? });
    }
    for n in &mut out {
        n.net.provenance.generated_by = "cargo xtask train-networks".into();
    }
    Ok(out)
}

fn record_sets(net: &mut Narx, sets: &[Validation]) {
    for (i, v) in sets.iter().enumerate() {
        let e = &mut net.provenance.errors;
        e.insert(format!("validation_{}_free_run_nrmse", i + 1), v.nrmse);
        e.insert(format!("validation_{}_one_step_nrmse", i + 1), v.one_step_nrmse);
        if let Some(f) = v.force_nrmse {
            e.insert(format!("validation_{}_two_step_force_nrmse", i + 1), f);
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use std::path::PathBuf;

    use super::*;

    fn root() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join("..")
    }

    fn shipped(name: &str) -> Narx {
        Narx::load(&root().join("fixtures/networks").join(format!("{name}.json"))).unwrap()
    }

    /// The shipped networks are up to date: re-running their Table 5.2 validation (rig
    /// records regenerated from the seed in their provenance) reproduces the errors stored
    /// by `cargo xtask train-networks`. The rig and the networks are deterministic, so the
    /// tolerance is round-off only (1e-9 relative); a changed rig, network code or stale
    /// fixture fails.
    #[test]
    fn noise_floor_is_the_load_cell_noise_and_bounds_the_measured_error() {
        let cfg = NetworksConfig::standard(1);
        let net = shipped("direct-fnn");
        for set in 1..=3u8 {
            let e = noise_free_errors(&cfg, &net, set, ROOM_TEMPERATURE).unwrap();
            // The floor times the measured force's RMS is the load-cell noise's RMS: its
            // standard deviation (0.5 % of 2.5 kN = 12.5 N) within the sampling error of
            // 2000 samples (≈ 1.6 %) and the small quantisation; 5 % allows that.
            let (_, rec) = validation_record(&cfg, set, ROOM_TEMPERATURE).unwrap();
            let noise = e.noise_floor * mrdamp_signal::rms(&rec.force[1..]);
            assert!((noise / cfg.rig.noise_std() - 1.0).abs() < 0.05, "set {set}: {noise} N");
            // A prediction error against the measured force cannot fall below the floor by
            // more than chance: the measured-force NRMSE exceeds the noise-free one.
            let v = validate(&net, &damper_record(&rec)).unwrap();
            assert!(v.one_step_nrmse > e.one_step_nrmse, "set {set}: {v:?} vs {e:?}");
        }
        assert!(noise_free_errors(&cfg, &shipped("inverse-rnn"), 1, ROOM_TEMPERATURE).is_err());
    }

    #[test]
    fn shipped_networks_reproduce_their_validation_errors() {
        for name in
            ["direct-fnn", "inverse-fnn", "direct-rnn", "inverse-rnn", "inverse-rnn-cold", "inverse-rnn-hot"]
        {
            let net = shipped(name);
            let cfg = NetworksConfig::standard(net.provenance.seed);
            let t = match name {
                "inverse-rnn-cold" => cfg.schedule[0],
                "inverse-rnn-hot" => cfg.schedule[2],
                _ => ROOM_TEMPERATURE,
            };
            let sets = validate_sets(&cfg, &net, t).unwrap();
            for (i, v) in sets.iter().enumerate() {
                let stored = |m: &str| net.provenance.errors[&format!("validation_{}_{m}", i + 1)];
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1e-12);
                assert!(close(v.nrmse, stored("free_run_nrmse")), "{name} set {}: {}", i + 1, v.nrmse);
                assert!(close(v.one_step_nrmse, stored("one_step_nrmse")), "{name} set {}", i + 1);
                if let Some(f) = v.force_nrmse {
                    assert!(close(f, stored("two_step_force_nrmse")), "{name} set {}: {f}", i + 1);
                }
                assert_eq!(v.samples, 1999);
            }
        }
    }

    #[test]
    fn schedule_picks_the_nearest_training_temperature() {
        let n = shipped("inverse-rnn");
        let s = temperature::Scheduled::new(vec![(0.0, n.clone()), (20.0, n.clone()), (40.0, n.clone())])
            .unwrap();
        assert_eq!(s.select(-5.0).0, 0.0);
        assert_eq!(s.select(10.0).0, 0.0);
        assert_eq!(s.select(11.0).0, 20.0);
        assert_eq!(s.select(60.0).0, 40.0);
        assert!(temperature::Scheduled::new(vec![(0.0, shipped("direct-rnn"))]).is_err());
        assert!(two_step(&NetworksConfig::default(), &shipped("direct-fnn"), 1, 20.0).is_err());
    }

    #[test]
    fn dyke_record_reads_in_si_and_splits() {
        let path = root().join("fixtures/data/dyke-1996/ranran_50_converted.csv");
        let rec = dyke::read(&path, 1e-3).unwrap();
        // 24.65 s at 1 ms: 24 650 ± 2 samples. The file's D spans −0.557…0.667 cm and Y
        // −0.43…2.69 V (switching transients around the nominal 0 / 2.25 V): in SI the
        // displacement must stay within ±1 cm (a missed cm → m conversion gives ±0.67 m).
        assert!((rec.len() as i64 - 24_650).abs() <= 2, "{}", rec.len());
        assert!(mrdamp_signal::max_abs(&rec.x) < 0.01);
        assert!(rec.voltage.iter().all(|v| (-0.5..2.7).contains(v)));
        let (a, b) = dyke::split(&rec, 0.7).unwrap();
        assert_eq!(a.len() + b.len(), rec.len());
        assert!(dyke::split(&rec, 0.01).is_err());
        // The shipped network's held-out errors reproduce (deterministic; round-off only).
        let net = shipped("dyke-direct-rnn");
        let v = dyke::validate_held_out(&NetworksConfig::standard(net.provenance.seed), &net, &path).unwrap();
        let stored = net.provenance.errors["dyke_validation_free_run_nrmse"];
        assert!((v.nrmse - stored).abs() <= 1e-9 * stored, "{} vs {stored}", v.nrmse);
    }
}
