//! The files the studies read, as the caller names them.

use std::path::PathBuf;

use mrdamp_experiments::seat::SeatConfig;
use mrdamp_experiments::vehicle::VehicleConfig;

/// The files the studies read, named by the caller (only `cli` and `xtask` know where the
/// repository keeps them).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sources {
    /// The repository root: paths under it are written relative to it in the fixtures, so
    /// that they do not depend on where the repository is checked out.
    pub root: PathBuf,
    /// The shipped networks' folder (`fixtures/networks/` in the repository).
    pub networks_dir: PathBuf,
    /// The Dyke 1996 record for the Chebyshev real-data fit (skipped when `None`).
    pub dyke_record: Option<PathBuf>,
}

impl Sources {
    /// The vehicle studies' settings of the reproduced tables, with these networks.
    pub fn vehicle(&self) -> VehicleConfig {
        VehicleConfig::standard(&self.networks_dir)
    }

    /// The seat studies' settings of the reproduced tables, with these networks.
    pub fn seat(&self) -> SeatConfig {
        SeatConfig::standard(self.networks_dir.join("inverse-rnn.json"))
    }

    /// The shipped network `name` (`NAME.json` in [`Sources::networks_dir`]).
    pub fn network(&self, name: &str) -> PathBuf {
        self.networks_dir.join(format!("{name}.json"))
    }
}
