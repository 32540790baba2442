//! A §5.7.5 tracking study that can rank: the thesis's four damper controllers (HSF, SFM, CS,
//! inverse RNN) on the virtual rig following desired forces the damper *can* produce.
//!
//! Cases:
//! - **`smc-feasible`**: the study of [`crate::tracking`] with the sliding mode at a feasible
//!   setting (found by [`crate::smc_sensitivity`]; the caller passes it): the SMC + CS vehicle
//!   on the seeded eq 6.23 road gives the displacement (its SWS) and the desired force.
//! - **`recorded-N`**: the rig damper's own force under the recorded displacement and voltage
//!   programme of Table 5.2 validation set `N` (as in the two-step test, §5.4.2): the desired
//!   force is the measured force of that record and the rig replays its true head motion, so
//!   a perfect controller that found the recorded voltage would track it to the load-cell
//!   noise. The programmes go up to 3 V, so every controller's `V_max` is the rig's 5 V here
//!   (the vehicle's 2 V elsewhere).
//!
//! Metrics are [`TrackingMetrics`]: force NRMSE and peak error against the measured force,
//! voltage statistics, coil power and switching.

use mrdamp_core::Error;
use mrdamp_nn::Narx;
use mrdamp_system_control::SlidingModeSettings;
use serde::{Deserialize, Serialize};

use crate::networks::{NetworksConfig, validation_record};
use crate::tracking::{
    TrackController, TrackingConfig, TrackingMetrics, TrackingSignals, run_controller, signals,
};

/// One desired-force case and every controller's metrics on it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RankingCase {
    /// `smc-feasible` or `recorded-1` … `recorded-3`.
    pub name: String,
    /// Peak `|F_d|` (N) over the tracked samples.
    pub desired_peak: f64,
    /// RMS of `F_d` (N).
    pub desired_rms: f64,
    /// `V_max` (V) of every controller in this case.
    pub v_max: f64,
    /// One entry per controller, in [`TrackController::THESIS`] order.
    pub runs: Vec<TrackingMetrics>,
}

impl RankingCase {
    /// Controller names from the lowest force NRMSE to the highest.
    pub fn ranking(&self) -> Vec<String> {
        let mut r: Vec<&TrackingMetrics> = self.runs.iter().collect();
        r.sort_by(|a, b| a.force_nrmse.total_cmp(&b.force_nrmse));
        r.iter().map(|m| m.controller.clone()).collect()
    }
}

/// The study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RankingStudy {
    /// The sliding-mode settings of the `smc-feasible` case.
    pub smc: SlidingModeSettings,
    /// The cases.
    pub cases: Vec<RankingCase>,
}

fn with_v_max(cfg: &TrackingConfig, v_max: f64) -> TrackingConfig {
    let mut c = cfg.clone();
    c.hsf.v_max = v_max;
    c.sfm.v_max = v_max;
    c.cs.v_max = v_max;
    c.inverse_rnn.v_max = v_max;
    c
}

fn case(
    name: String,
    cfg: &TrackingConfig,
    sig: &TrackingSignals,
    network: &Narx,
    v_max: f64,
) -> Result<RankingCase, Error> {
    let n = cfg.samples();
    let f = &sig.f_d[..n.min(sig.f_d.len())];
    let runs = TrackController::THESIS
        .iter()
        .map(|c| run_controller(cfg, sig, *c, Some(network)).map(|r| r.metrics))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(RankingCase {
        name,
        desired_peak: f.iter().fold(0.0, |m, x| m.max(x.abs())),
        desired_rms: mrdamp_signal::rms(f),
        v_max,
        runs,
    })
}

/// Runs every case with the tracking settings `cfg` (its seed, duration, rig), the feasible
/// sliding-mode setting `smc` and the inverse network `network`.
///
/// # Errors
/// Invalid settings, or as [`signals`], [`run_controller`] and [`validation_record`].
pub fn ranking_study(
    cfg: &TrackingConfig,
    smc: &SlidingModeSettings,
    network: &Narx,
) -> Result<RankingStudy, Error> {
    let mut cases = Vec::new();
    let smc_cfg = TrackingConfig { smc: smc.vehicle()?, ..cfg.clone() };
    let sig = signals(&smc_cfg)?;
    cases.push(case("smc-feasible".to_string(), &smc_cfg, &sig, network, smc_cfg.cs.v_max)?);
    let net_cfg = NetworksConfig::standard(cfg.seed);
    let v_max = mrdamp_rig::VOLTAGE_RANGE.1;
    for set in 1..=3u8 {
        let (_, rec) = validation_record(&net_cfg, set, crate::networks::ROOM_TEMPERATURE)?;
        let x = rec.truth.as_ref().map_or_else(|| rec.record.x.clone(), |t| t.x.clone());
        let dt = rec.record.dt;
        let sig = TrackingSignals { dt, x, f_d: rec.record.force.clone() };
        let samples = sig.x.len().min(sig.f_d.len()).saturating_sub(1);
        let rig = mrdamp_rig::RigConfig { dt, ..cfg.rig };
        let c = with_v_max(&TrackingConfig { rig, duration: samples as f64 * dt, ..cfg.clone() }, v_max);
        cases.push(case(format!("recorded-{set}"), &c, &sig, network, v_max)?);
    }
    Ok(RankingStudy { smc: *smc, cases })
}
