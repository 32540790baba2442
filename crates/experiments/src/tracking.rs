//! The force-tracking study of thesis §5.7.5 (Fig 5.22): each damper controller makes the
//! virtual rig's damper follow a desired force while the rig imposes a random relative
//! displacement.
//!
//! **Signals.** Both come from one closed-loop run of the quarter car (Table 6.1) with the
//! Table 4.1 modified Bouc-Wen damper on the random road of eq 6.23 (seeded), controlled by the
//! sliding-mode system controller (Table 6.2) with the CS damper controller (§6.3.2.1): the
//! relative displacement is its suspension working space `x_b − x_w`, the desired force its
//! `f_d`, both sampled at Δ = 1 ms. (The thesis says only that `F_d` "was the output of the
//! system controller of a vehicle MR-suspension subjected to random road excitation"; which
//! damper controller ran in that vehicle loop is not stated. CS needs no network, so the
//! signals do not depend on a trained network.) The eq 6.23 road as SPEC §6 reads it is
//! harsh: on seed 1 the SWS has an RMS of 17 mm, peaks of 60 mm and speeds up to 2 m/s, and
//! `f_d` an RMS of 2.6 kN with peaks of 12 kN — beyond what the damper can deliver at 2 V and
//! beyond the Table 5.1 training envelope of the inverse RNN (±20 mm, 0–3 Hz). The gentler
//! HILS road of §6.5.2 is available as [`TrackingRoad::BandLimited`].
//!
//! **Rig.** `mrdamp_rig` with its default settings (load-cell noise σ = 12.5 N, LVDT
//! quantisation, 5 ms actuator lag, 20 °C) but a 3 m/s head-speed limit ([`study_rig`]),
//! seeded with the same seed. At sample `k` the
//! controller reads the rig's measured force `F_a,k` (load cell) and displacement `x_k`
//! (LVDT) — the inverse RNN reads only `x_k` — and commands `v_k`, held while the head moves to
//! `x_{k+1}`.
//!
//! **Metrics**, over samples `k = 0 … n−1` (`n = duration/Δ`), with `F_a` the *measured*
//! force (as in the experiment): force NRMSE `rms(F_a − F_d)/rms(F_d)`; peak error
//! `max|F_a − F_d|` (N); mean and RMS voltage (V); voltage total variation per second
//! `Σ|v_{k+1} − v_k| / T` (V/s); mean coil power `mean(v²)/R` with `R = 5 Ω` (the RD-1005-3
//! coil) (W); voltage switches per second — a *switch* is a sample-to-sample step
//! `|v_{k+1} − v_k| ≥ 0.1·V_max` (0.2 V), i.e. a jump, not the continuous drift of the CS or
//! RNN voltage.

use std::fmt;
use std::path::Path;
use std::str::FromStr;

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::{DamperController, DamperKinematics, Error, Observation, ensure_positive, ensure_range};
use mrdamp_damper_control::{
    ContinuousState, ContinuousStateParams, Heaviside, HeavisideParams, InverseRnnParams, NarxInverse,
    Signum, SignumParams,
};
use mrdamp_nn::Narx;
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_rig::{Rig, RigConfig};
use mrdamp_road::{BandLimitedRoad, BandLimitedRoadConfig, RandomRoad, RandomRoadConfig};
use mrdamp_sim::{ClosedLoop, Record, SimConfig, simulate};
use mrdamp_system_control::{SlidingMode, SlidingModeParams};
use serde::{Deserialize, Serialize};

/// The RD-1005-3 coil resistance (Ω), its nominal ≈ 5 Ω.
pub const COIL_RESISTANCE: f64 = 5.0;

/// Reads and validates a network file.
///
/// # Errors
/// [`Error::Data`] when the file cannot be read or parsed, [`Error::InvalidParameter`] when
/// its contents are invalid.
pub fn load_network(path: &Path) -> Result<Narx, Error> {
    Narx::load(path)
}

/// The damper controllers of the study, by their CLI names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TrackController {
    /// Heaviside step function, eq 5.8.
    Hsf,
    /// Signum function method with `v_Sign2`, eq 5.9.
    Sfm,
    /// Signum function method without `v_Sign2` (eq 5.9a with `v_Sign2 = 1`).
    SfmWithoutVSign2,
    /// Continuous state, eq 5.10.
    Cs,
    /// Inverse RNN, Fig 5.20.
    InverseRnn,
}

impl TrackController {
    /// The four controllers of Fig 5.22, in the thesis's order.
    pub const THESIS: [TrackController; 4] = [Self::Hsf, Self::Sfm, Self::Cs, Self::InverseRnn];
    /// Every controller.
    pub const ALL: [TrackController; 5] =
        [Self::Hsf, Self::Sfm, Self::SfmWithoutVSign2, Self::Cs, Self::InverseRnn];
    /// The command-line names.
    pub const NAMES: [&'static str; 5] = ["hsf", "sfm", "sfm-without-v-sign2", "cs", "inverse-rnn"];

    /// Its command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Hsf => "hsf",
            Self::Sfm => "sfm",
            Self::SfmWithoutVSign2 => "sfm-without-v-sign2",
            Self::Cs => "cs",
            Self::InverseRnn => "inverse-rnn",
        }
    }
}

impl fmt::Display for TrackController {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for TrackController {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        Self::ALL.into_iter().find(|c| c.name() == s).ok_or_else(|| {
            Error::invalid("controller", s, format!("must be one of {}", Self::NAMES.join(", ")))
        })
    }
}

/// The road under the vehicle that generates the signals.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TrackingRoad {
    /// The random road of eq 6.23 (ρ = 0.45 1/m, σ² = 300 mm², V = 20 m/s): the thesis's.
    Random,
    /// The HILS road of §6.5.2 (band-limited 0–3 Hz, ±0.02 m): gentler, inside the envelope
    /// of the Table 5.1 training record.
    BandLimited,
}

impl TrackingRoad {
    /// The command-line names.
    pub const NAMES: [&'static str; 2] = ["random", "band-limited"];

    /// Its command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Random => "random",
            Self::BandLimited => "band-limited",
        }
    }
}

impl FromStr for TrackingRoad {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "random" => Ok(Self::Random),
            "band-limited" => Ok(Self::BandLimited),
            _ => Err(Error::invalid("road", s, format!("must be one of {}", Self::NAMES.join(", ")))),
        }
    }
}

/// The virtual rig of the study: the default rig ([`RigConfig::default`]: load-cell noise,
/// LVDT quantisation, 5 ms actuator lag, 20 °C) with the head speed limit raised from 1 to
/// 3 m/s, because the vehicle's suspension working space on the eq 6.23 road moves at up to
/// ≈ 2.4 m/s (seeds 1–3, 10 s), and 30 RK4 sub-steps, the fewest the rig's stability check
/// accepts for the damper's fastest rate at 3 m/s. A real servo-hydraulic machine would not
/// follow such a signal; the thesis's own rig signals were gentler.
pub fn study_rig() -> RigConfig {
    RigConfig { max_speed: 3.0, substeps: 30, ..RigConfig::default() }
}

/// Settings of the study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackingConfig {
    /// Seed of the random road (`random-road` stream) and of the rig's load-cell noise.
    pub seed: u64,
    /// Duration (s) of the tracking run; the thesis does not state it. Default 10 s.
    pub duration: f64,
    /// The road under the signal-generating vehicle. Default [`TrackingRoad::Random`].
    pub road: TrackingRoad,
    /// The rig (its `seed` is replaced by [`TrackingConfig::seed`]); its `dt` is the sample
    /// interval of everything. Default [`study_rig`] (Δ = 1 ms).
    pub rig: RigConfig,
    /// System controller of the vehicle loop that generates the signals. Table 6.2.
    pub smc: SlidingModeParams,
    /// Damper controller of that vehicle loop. §6.3.2.1.
    pub vehicle_cs: ContinuousStateParams,
    /// HSF under test. `V_max = 2 V`.
    pub hsf: HeavisideParams,
    /// SFM under test (its `v_sign2` is set per controller). N = 6, K = −0.001, 2 V.
    pub sfm: SignumParams,
    /// CS under test. G = 0.0038 V/N, H = 1, 2 V.
    pub cs: ContinuousStateParams,
    /// Inverse RNN under test. 2 V.
    pub inverse_rnn: InverseRnnParams,
    /// Coil resistance (Ω) for the power metric. Default 5 Ω.
    pub coil_resistance: f64,
    /// A voltage step of at least this fraction of `V_max` in one sample counts as a switch.
    /// Default 0.1.
    pub switch_fraction: f64,
}

impl Default for TrackingConfig {
    fn default() -> Self {
        Self {
            seed: 1,
            duration: 10.0,
            road: TrackingRoad::Random,
            rig: study_rig(),
            smc: SlidingModeParams::table_6_2(),
            vehicle_cs: ContinuousStateParams::section_6_3_2(),
            hsf: HeavisideParams::vehicle(),
            sfm: SignumParams::section_5_7_2(),
            cs: ContinuousStateParams::section_6_3_2(),
            inverse_rnn: InverseRnnParams::vehicle(),
            coil_resistance: COIL_RESISTANCE,
            switch_fraction: 0.1,
        }
    }
}

impl TrackingConfig {
    /// Checks the duration (within [0.01, 3600] s), the rig and every controller, the coil
    /// resistance (> 0 Ω) and the switch fraction (within (0, 1]).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<(), Error> {
        ensure_range("duration", self.duration, 0.01, 3600.0, "s")?;
        self.rig.validate()?;
        self.smc.validate()?;
        self.vehicle_cs.validate()?;
        self.hsf.validate()?;
        self.sfm.validate()?;
        self.cs.validate()?;
        self.inverse_rnn.validate()?;
        ensure_positive("coil_resistance", self.coil_resistance, "ohm")?;
        if !(self.switch_fraction > 0.0 && self.switch_fraction <= 1.0) {
            return Err(Error::invalid("switch_fraction", self.switch_fraction, "must be within (0, 1]"));
        }
        Ok(())
    }

    /// Number of control samples `n = round(duration/dt)`.
    pub fn samples(&self) -> usize {
        (self.duration / self.rig.dt).round() as usize
    }
}

/// The two signals of the study, sampled at `dt`: `n + 1` samples each.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackingSignals {
    /// Sample interval (s).
    pub dt: f64,
    /// Prescribed relative displacement (m): the vehicle's SWS.
    pub x: Vec<f64>,
    /// Desired force (N): the vehicle's sliding-mode `f_d`.
    pub f_d: Vec<f64>,
}

/// The study's signals: the SMC + CS quarter car on the seeded road.
///
/// # Errors
/// When the config is invalid or the vehicle run diverges.
pub fn signals(cfg: &TrackingConfig) -> Result<TrackingSignals, Error> {
    cfg.validate()?;
    let dt = cfg.rig.dt;
    let n = cfg.samples();
    let duration = n as f64 * dt;
    let sim = SimConfig { dt, duration, ..SimConfig::default() };
    let rec = match cfg.road {
        TrackingRoad::Random => {
            let road = RandomRoad::new(RandomRoadConfig::thesis(cfg.seed, duration + dt), dt)?;
            vehicle(cfg, road, &sim)?
        }
        TrackingRoad::BandLimited => {
            let road = BandLimitedRoad::new(BandLimitedRoadConfig::hils(cfg.seed, duration + dt), dt)?;
            vehicle(cfg, road, &sim)?
        }
    };
    let col = |name: &str| {
        rec.column(name)
            .map(<[f64]>::to_vec)
            .ok_or_else(|| Error::data("vehicle record", format!("no `{name}`")))
    };
    Ok(TrackingSignals { dt, x: col("sws")?, f_d: col("desired_force")? })
}

fn vehicle<R: mrdamp_core::Road>(cfg: &TrackingConfig, road: R, sim: &SimConfig) -> Result<Record, Error> {
    let mut lp = ClosedLoop {
        plant: QuarterCar::new(QuarterCarParams::table_6_1())?,
        dampers: [ModifiedBoucWen::table_4_1()],
        road,
        sensors: [mrdamp_core::IdealSensors],
        system: SlidingMode::new(cfg.smc)?,
        controllers: [ContinuousState::new(cfg.vehicle_cs)?],
    };
    simulate(&mut lp, sim)
}

/// The metrics of one controller; the field names are the `mrdamp track` JSON keys.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackingMetrics {
    /// The controller's CLI name.
    pub controller: String,
    /// `rms(F_a − F_d)/rms(F_d)` with the measured force (fraction).
    pub force_nrmse: f64,
    /// `max|F_a − F_d|` (N).
    pub peak_error: f64,
    /// Mean voltage (V).
    pub mean_voltage: f64,
    /// RMS voltage (V).
    pub rms_voltage: f64,
    /// `Σ|v_{k+1} − v_k|` per second (V/s).
    pub voltage_total_variation_per_s: f64,
    /// `mean(v²)/R` (W).
    pub mean_power_w: f64,
    /// Steps `|v_{k+1} − v_k| ≥ switch_fraction·V_max` per second (1/s).
    pub switches_per_s: f64,
}

/// One controller's run: its metrics and time series (`n` samples, `t_k = k·dt`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackingRun {
    /// The metrics.
    pub metrics: TrackingMetrics,
    /// Force NRMSE against the rig's *true* (noise-free) force (fraction), for reference.
    pub true_force_nrmse: f64,
    /// Samples at which the controller fell back to 0 V (non-finite input).
    pub fail_safe_samples: usize,
    /// Samples at which the rig's actuator ran at its speed limit (`RigConfig::max_speed`)
    /// and so fell behind the prescribed displacement.
    pub actuator_saturated_samples: u64,
    /// Command voltage `v_k` (V).
    pub voltage: Vec<f64>,
    /// Measured force `F_a,k` (N).
    pub force: Vec<f64>,
}

/// The whole study: settings, signals, and one run per controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackingStudy {
    /// The settings.
    pub config: TrackingConfig,
    /// The prescribed displacement and the desired force.
    pub signals: TrackingSignals,
    /// The runs, in the order asked for.
    pub runs: Vec<TrackingRun>,
}

/// Runs the rig under `ctl` following `signals`; `name` labels the result.
///
/// # Errors
/// When the config is invalid, the signals are shorter than `cfg.samples() + 1`, or the rig
/// rejects a command or diverges (a command beyond the actuator's speed limit saturates it
/// and is counted in [`TrackingRun::actuator_saturated_samples`]).
pub fn run_with<C: DamperController>(
    cfg: &TrackingConfig,
    signals: &TrackingSignals,
    name: &str,
    ctl: &mut C,
) -> Result<TrackingRun, Error> {
    cfg.validate()?;
    let n = cfg.samples();
    if signals.x.len() <= n || signals.f_d.len() <= n {
        return Err(Error::invalid(
            "signals.len",
            signals.x.len().min(signals.f_d.len()),
            format!("must be >= samples + 1 = {}", n + 1),
        ));
    }
    let rig_cfg = cfg.rig.with_seed(cfg.seed);
    let dt = rig_cfg.dt;
    let rig = Rig::new(rig_cfg)?;
    let mut session = rig.session(signals.x[0], 0.0)?;
    let mut sample = *session.last();
    let (mut voltage, mut force, mut true_force) =
        (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
    let mut fail_safe_samples = 0;
    let mut x_prev = sample.x;
    for k in 0..n {
        let obs = Observation {
            time: sample.time,
            damper: DamperKinematics { x: sample.x, xdot: (sample.x - x_prev) / dt },
            damper_force: sample.force,
            temperature: sample.temperature,
            ..Observation::default()
        };
        let cmd = ctl.command(signals.f_d[k], &obs);
        fail_safe_samples += usize::from(cmd.fail_safe);
        voltage.push(cmd.voltage);
        force.push(sample.force);
        true_force.push(sample.true_force);
        x_prev = sample.x;
        sample = session.step(signals.x[k + 1], cmd.voltage)?;
    }
    let f_d = &signals.f_d[..n];
    let metrics = metrics(name, &voltage, &force, f_d, dt, ctl.v_max(), cfg)?;
    let true_force_nrmse = mrdamp_signal::nrmse(&true_force, f_d)?;
    let actuator_saturated_samples = session.saturated_samples();
    Ok(TrackingRun {
        metrics,
        true_force_nrmse,
        fail_safe_samples,
        actuator_saturated_samples,
        voltage,
        force,
    })
}

fn metrics(
    name: &str,
    v: &[f64],
    force: &[f64],
    f_d: &[f64],
    dt: f64,
    v_max: f64,
    cfg: &TrackingConfig,
) -> Result<TrackingMetrics, Error> {
    let duration = v.len() as f64 * dt;
    let steps = v.windows(2).map(|w| (w[1] - w[0]).abs());
    let tv: f64 = steps.clone().sum();
    let switches = steps.filter(|&d| d >= cfg.switch_fraction * v_max).count();
    let mean_sq = v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64;
    Ok(TrackingMetrics {
        controller: name.to_string(),
        force_nrmse: mrdamp_signal::nrmse(force, f_d)?,
        peak_error: force.iter().zip(f_d).map(|(a, d)| (a - d).abs()).fold(0.0, f64::max),
        mean_voltage: mrdamp_signal::mean(v),
        rms_voltage: mean_sq.sqrt(),
        voltage_total_variation_per_s: tv / duration,
        mean_power_w: mean_sq / cfg.coil_resistance,
        switches_per_s: switches as f64 / duration,
    })
}

/// Runs one controller of the study; `network` is the trained inverse network, needed only
/// for [`TrackController::InverseRnn`].
///
/// # Errors
/// As [`run_with`]; [`Error::InvalidParameter`] (`network`) when the inverse RNN is asked for
/// without a network, or the network is not an inverse model.
pub fn run_controller(
    cfg: &TrackingConfig,
    signals: &TrackingSignals,
    which: TrackController,
    network: Option<&Narx>,
) -> Result<TrackingRun, Error> {
    let name = which.name();
    match which {
        TrackController::Hsf => run_with(cfg, signals, name, &mut Heaviside::new(cfg.hsf)?),
        TrackController::Sfm => {
            run_with(cfg, signals, name, &mut Signum::new(SignumParams { v_sign2: true, ..cfg.sfm })?)
        }
        TrackController::SfmWithoutVSign2 => {
            run_with(cfg, signals, name, &mut Signum::new(SignumParams { v_sign2: false, ..cfg.sfm })?)
        }
        TrackController::Cs => run_with(cfg, signals, name, &mut ContinuousState::new(cfg.cs)?),
        TrackController::InverseRnn => {
            let net = network.ok_or_else(|| {
                Error::invalid(
                    "network",
                    "none",
                    "the inverse-rnn controller needs a trained inverse network file \
                     (default fixtures/networks/inverse-rnn.json)",
                )
            })?;
            let mut ctl = NarxInverse::new(net.clone())?.into_controller(cfg.inverse_rnn)?;
            run_with(cfg, signals, name, &mut ctl)
        }
    }
}

/// The study for the given controllers (each on the same signals and the same rig noise).
///
/// # Errors
/// As [`signals`] and [`run_controller`].
pub fn study(
    cfg: &TrackingConfig,
    controllers: &[TrackController],
    network: Option<&Narx>,
) -> Result<TrackingStudy, Error> {
    let signals = signals(cfg)?;
    let runs = controllers
        .iter()
        .map(|&c| run_controller(cfg, &signals, c, network))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(TrackingStudy { config: cfg.clone(), signals, runs })
}

#[cfg(test)]
mod tests;
