//! What the binary ships inside itself, so that an installed `mrdamp` (`cargo install --path
//! crates/cli`) works from any directory with the source tree gone: the trained networks of
//! `fixtures/networks/` (written by `cargo xtask train-networks`), compiled in with
//! `include_str!`. This is the one place that knows where they come from.
//!
//! A shipped network is named `NAME (shipped)` in the scenario JSON; a user's network
//! (`--network FILE`) by the path given.

use std::path::Path;
use std::sync::Arc;

use mrdamp_nn::{Direction, Narx};
use mrdamp_scenario::NetworkSource;

use crate::error::CliError;

/// A network compiled into the binary.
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

impl ShippedNetwork {
    /// The shipped network `name`, if there is one.
    pub fn named(name: &str) -> Option<Self> {
        NETWORKS.iter().copied().find(|n| n.name == name)
    }

    /// How it is shown: `NAME (shipped)`.
    pub fn label(&self) -> String {
        format!("{} (shipped)", self.name)
    }

    /// It as a scenario's network source.
    pub fn source(&self) -> NetworkSource {
        NetworkSource::Text { name: self.label(), json: Arc::from(self.json) }
    }
}

/// The inverse network of `flag`: the user's file when given, else the shipped default;
/// read and checked before any work (valid JSON, layer sizes, finite weights, an inverse
/// model, trained at the controller interval `dt` s). Errors exit 2 naming `flag` and the file.
pub fn inverse_network(flag: &str, path: Option<&Path>, dt: f64) -> Result<(NetworkSource, Narx), CliError> {
    let (source, label) = match path {
        Some(p) => (NetworkSource::File(p.to_path_buf()), p.display().to_string()),
        None => {
            let net = ShippedNetwork::named(DEFAULT_INVERSE).ok_or_else(|| {
                CliError::usage(flag, "(none)", format!("no shipped network {DEFAULT_INVERSE}"))
            })?;
            (net.source(), net.label())
        }
    };
    let bad = |why: String| CliError::usage(flag, &label, why);
    let text = match &source {
        NetworkSource::File(p) => {
            std::fs::read_to_string(p).map_err(|e| bad(format!("cannot be read: {e}")))?
        }
        NetworkSource::Text { json, .. } => json.to_string(),
    };
    let net = Narx::from_json(&label, &text).map_err(|e| bad(format!("is not a valid network file: {e}")))?;
    if net.spec.direction != Direction::Inverse {
        return Err(bad(
            "is a direct network (x, v -> F); the controller needs an inverse one (F, x -> v)".into()
        ));
    }
    let trained = net.spec.dt;
    if (trained - dt).abs() > 1e-9 * dt.abs().max(trained.abs()) {
        return Err(bad(format!(
            "was trained at dt = {trained} s; the run's controller interval is {dt} s (--dt): \
             a NARX network runs only at its own sample interval"
        )));
    }
    Ok((source, net))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn every_shipped_network_loads_and_the_default_is_inverse() {
        for n in NETWORKS {
            Narx::from_json(n.name, n.json).unwrap();
        }
        let (source, net) = inverse_network("--network", None, 1e-3).unwrap();
        assert_eq!(source.name(), "inverse-rnn (shipped)");
        assert_eq!(net.spec.direction, Direction::Inverse);
        let e = inverse_network("--network", None, 2e-3).unwrap_err();
        assert!(
            matches!(e, CliError::Usage(m) if m.starts_with("--network = inverse-rnn (shipped): was trained at dt = 0.001 s"))
        );
    }
}
