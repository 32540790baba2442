//! The temperature study of §5.6 and a cold/room/hot scheduled inverse controller.
//!
//! The inverse RNN trained at 20 °C is put through the two-step test of validation set 3 at
//! every study temperature (0, 20, 40, 60 °C); so is the scheduled controller, which picks
//! the inverse RNN whose training temperature is nearest the measured surface temperature
//! (cold 0 °C, room 20 °C, hot 40 °C by default: switching at 10 °C and 30 °C).

use mrdamp_core::{Error, Result};
use mrdamp_nn::{Direction, Narx};
use serde::{Deserialize, Serialize};

use super::{NetworksConfig, TwoStep, two_step, two_step_with};

/// Inverse networks, each with the surface temperature (°C) it was trained at.
#[derive(Clone, Debug)]
pub struct Scheduled {
    nets: Vec<(f64, Narx)>,
}

impl Scheduled {
    /// A schedule of inverse networks and their training temperatures (°C).
    ///
    /// # Errors
    /// When the list is empty, a temperature is not finite, or a network is not inverse.
    pub fn new(nets: Vec<(f64, Narx)>) -> Result<Self> {
        if nets.is_empty() {
            return Err(Error::invalid("schedule", 0, "must hold >= 1 network"));
        }
        for (t, n) in &nets {
            mrdamp_core::ensure_finite("schedule.temperature", *t)?;
            if n.spec.direction != Direction::Inverse {
                return Err(Error::invalid("schedule.network", "direct", "must be inverse (F, x -> v)"));
            }
        }
        Ok(Self { nets })
    }

    /// The network trained nearest the measured temperature `celsius` (the colder one on a
    /// tie), and its training temperature.
    pub fn select(&self, celsius: f64) -> (f64, &Narx) {
        let mut best = &self.nets[0];
        for n in &self.nets[1..] {
            if (n.0 - celsius).abs() < (best.0 - celsius).abs() {
                best = n;
            }
        }
        (best.0, &best.1)
    }
}

/// One row of the study: validation set 3's two-step force error at one temperature.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForceErrorAtTemperature {
    /// Surface temperature (°C) of both steps.
    pub temperature: f64,
    /// Two-step force NRMSE of the room-temperature inverse RNN (fraction).
    pub room_force_nrmse: f64,
    /// The same, noise-free forces (fraction).
    pub room_true_force_nrmse: f64,
    /// Training temperature (°C) of the network the scheduler picked.
    pub scheduled_network_temperature: f64,
    /// Two-step force NRMSE of the scheduled controller (fraction).
    pub scheduled_force_nrmse: f64,
    /// The same, noise-free forces (fraction).
    pub scheduled_true_force_nrmse: f64,
}

/// The study's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TemperatureStudy {
    /// Validation set used (3, as Fig 5.18).
    pub set: u8,
    /// One row per temperature.
    pub rows: Vec<ForceErrorAtTemperature>,
    /// Fig 5.18's data: the room network's two-step test at the coldest temperature.
    pub cold_room_network: TwoStep,
}

/// Runs the study at `temperatures` (°C; the first is Fig 5.18's).
///
/// # Errors
/// As [`two_step`]; an empty temperature list.
pub fn study(
    cfg: &NetworksConfig,
    room: &Narx,
    schedule: &Scheduled,
    temperatures: &[f64],
) -> Result<TemperatureStudy> {
    let set = 3;
    let mut rows = Vec::new();
    let mut cold = None;
    for &t in temperatures {
        let r = two_step(cfg, room, set, t)?;
        let (tn, net) = schedule.select(t);
        let s = two_step_with(cfg, set, t, |rec| {
            let (e0, x, y) = Direction::Inverse.channels(rec);
            net.predict(e0, x, y)
        })?;
        rows.push(ForceErrorAtTemperature {
            temperature: t,
            room_force_nrmse: r.force_nrmse,
            room_true_force_nrmse: r.true_force_nrmse,
            scheduled_network_temperature: tn,
            scheduled_force_nrmse: s.force_nrmse,
            scheduled_true_force_nrmse: s.true_force_nrmse,
        });
        if cold.is_none() {
            cold = Some(r);
        }
    }
    let cold_room_network =
        cold.ok_or_else(|| Error::invalid("temperatures", "[]", "must hold >= 1 value"))?;
    Ok(TemperatureStudy { set, rows, cold_room_network })
}
