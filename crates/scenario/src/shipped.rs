//! The networks shipped inside every program built from this workspace (the `mrdamp`
//! binary, the Python package), so that an installed copy works from any directory with the
//! source tree gone: the trained networks of `fixtures/networks/` (written by `cargo xtask
//! train-networks`), compiled in with `include_str!`. This is the one place that knows where
//! they come from; nothing reads the repository at run time.
//!
//! A shipped network is named `NAME (shipped)` in the scenario JSON and TOML (and read back
//! by that name, [`NetworkSource`]'s `Deserialize`); a user's network by the path given.

use std::path::Path;
use std::sync::Arc;

use mrdamp_core::Error;
use mrdamp_nn::{Direction, Narx};

use crate::NetworkSource;

/// A network compiled into the program.
#[derive(Clone, Copy, Debug)]
pub struct ShippedNetwork {
    /// Its name, the file stem in `fixtures/networks/` (`inverse-rnn`).
    pub name: &'static str,
    /// The network file's contents (JSON).
    pub json: &'static str,
}

macro_rules! shipped {
    ($name:literal) => {
        ShippedNetwork {
            name: $name,
            json: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../fixtures/networks/",
                $name,
                ".json"
            )),
        }
    };
}

/// Every shipped network.
pub const NETWORKS: [ShippedNetwork; 7] = [
    shipped!("direct-fnn"),
    shipped!("direct-rnn"),
    shipped!("dyke-direct-rnn"),
    shipped!("inverse-fnn"),
    shipped!("inverse-rnn"),
    shipped!("inverse-rnn-cold"),
    shipped!("inverse-rnn-hot"),
];

/// The default inverse network of `simulate` and `track` (room temperature, §5.5).
pub const DEFAULT_INVERSE: &str = "inverse-rnn";

/// The suffix of a shipped network's label.
const SUFFIX: &str = " (shipped)";

impl ShippedNetwork {
    /// The shipped network `name`, if there is one.
    pub fn named(name: &str) -> Option<Self> {
        NETWORKS.iter().copied().find(|n| n.name == name)
    }

    /// The shipped network shown as `label` (`NAME (shipped)`), if there is one.
    pub fn labelled(label: &str) -> Option<Self> {
        label.strip_suffix(SUFFIX).and_then(Self::named)
    }

    /// How it is shown: `NAME (shipped)`.
    pub fn label(&self) -> String {
        format!("{}{SUFFIX}", self.name)
    }

    /// It as a scenario's network source.
    pub fn source(&self) -> NetworkSource {
        NetworkSource::Text { name: self.label(), json: Arc::from(self.json) }
    }
}

/// The inverse network of `flag`: the user's file when given, else the shipped default;
/// read and checked before any work (valid JSON, layer sizes, finite weights, an inverse
/// model, trained at the controller interval `dt` s).
///
/// # Errors
/// [`Error::InvalidParameter`] whose field is `flag` and whose value is the file (or the
/// shipped network's label), saying what is wrong.
pub fn inverse_network(flag: &str, path: Option<&Path>, dt: f64) -> Result<(NetworkSource, Narx), Error> {
    let source = match path {
        Some(p) => NetworkSource::File(p.to_path_buf()),
        None => ShippedNetwork::named(DEFAULT_INVERSE)
            .ok_or_else(|| Error::invalid(flag, "(none)", format!("no shipped network {DEFAULT_INVERSE}")))?
            .source(),
    };
    checked_inverse(flag, source, dt)
}

/// [`inverse_network`] for any source (a scenario file's `network`).
///
/// # Errors
/// As [`inverse_network`].
pub fn checked_inverse(flag: &str, source: NetworkSource, dt: f64) -> Result<(NetworkSource, Narx), Error> {
    let label = source.name();
    let bad = |why: String| Error::invalid(flag, &label, why);
    let text = match &source {
        NetworkSource::File(p) => {
            std::fs::read_to_string(p).map_err(|e| match mrdamp_core::read_failure(&label, &e) {
                io @ Error::Io { .. } => io,
                _ => bad(format!("cannot be read: {e}")),
            })?
        }
        NetworkSource::Text { json, .. } => json.to_string(),
    };
    let net = Narx::from_json(&label, &text).map_err(|e| bad(format!("is not a valid network file: {e}")))?;
    if net.spec.direction != Direction::Inverse {
        return Err(bad(
            "is a direct network (x, v -> F); the controller needs an inverse one (F, x -> v)".into()
        ));
    }
    trained_at(net.spec.dt, dt).map_err(bad)?;
    Ok((source, net))
}

/// The one rule for a NARX network's sample interval: its taps are samples, so a network
/// trained at `trained` (s) runs only at that controller sample interval; `dt` (s) is the
/// run's. The reason, when they differ by more than round-off.
pub(crate) fn trained_at(trained: f64, dt: f64) -> Result<(), String> {
    if (trained - dt).abs() > 1e-9 * dt.abs().max(trained.abs()) {
        return Err(format!(
            "was trained at dt = {trained} s; the run's controller sample interval is {dt} s: \
             a NARX network runs only at its own sample interval"
        ));
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn every_shipped_network_loads_and_the_default_is_inverse() {
        for n in NETWORKS {
            Narx::from_json(n.name, n.json).unwrap();
            assert_eq!(ShippedNetwork::labelled(&n.label()).map(|s| s.name), Some(n.name));
        }
        let (source, net) = inverse_network("--network", None, 1e-3).unwrap();
        assert_eq!(source.name(), "inverse-rnn (shipped)");
        assert_eq!(net.spec.direction, Direction::Inverse);
        let e = inverse_network("--network", None, 2e-3).unwrap_err().to_string();
        assert!(e.starts_with("--network = inverse-rnn (shipped): was trained at dt = 0.001 s"), "{e}");
        assert!(ShippedNetwork::labelled("inverse-rnn").is_none());
    }
}
