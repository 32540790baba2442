//! Where a scenario's inverse network comes from: a file, or JSON text held in memory (a
//! network shipped inside a program), each named as the user would name it.

use std::path::PathBuf;
use std::sync::Arc;

use mrdamp_core::Error;
use mrdamp_damper_control::NarxInverse;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The inverse network of a [`crate::Scenario`].
///
/// Serialised as one string: a file's path as given, or an in-memory network's name (e.g.
/// `inverse-rnn (shipped)`), so that the scenario JSON never shows where a program was built.
/// Deserialised, `NAME (shipped)` is that shipped network ([`crate::ShippedNetwork`]) and any
/// other string a file's path, so that a scenario written out reads back as the same run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NetworkSource {
    /// A network file (JSON), read when the scenario runs.
    File(PathBuf),
    /// A network's JSON text held in memory, shown by `name`.
    Text {
        /// The name it is shown by, in the scenario JSON and in errors.
        name: String,
        /// The network file's contents.
        json: Arc<str>,
    },
}

impl NetworkSource {
    /// The name it is shown by: the path as given, or the in-memory network's name.
    pub fn name(&self) -> String {
        match self {
            Self::File(p) => p.display().to_string(),
            Self::Text { name, .. } => name.clone(),
        }
    }

    /// Reads and validates the inverse network.
    ///
    /// # Errors
    /// [`Error::Data`] when the file cannot be read or parsed; [`Error::InvalidParameter`]
    /// when the network is invalid or not an inverse model.
    pub fn load(&self) -> Result<NarxInverse, Error> {
        match self {
            Self::File(p) => NarxInverse::load(p),
            Self::Text { name, json } => NarxInverse::from_json(name, json),
        }
    }

    /// Reads the network and checks that it was trained at the controller's sample interval
    /// `dt` (s) (the one rule of `shipped::trained_at`).
    ///
    /// # Errors
    /// As [`NetworkSource::load`]; [`Error::InvalidParameter`] (`network`) when its `dt`
    /// differs from `dt` by more than round-off.
    pub fn load_at(&self, dt: f64) -> Result<NarxInverse, Error> {
        let net = self.load()?;
        crate::shipped::trained_at(net.network().spec.dt, dt)
            .map_err(|why| Error::invalid("network", self.name(), why))?;
        Ok(net)
    }
}

impl From<PathBuf> for NetworkSource {
    fn from(p: PathBuf) -> Self {
        Self::File(p)
    }
}

impl From<&std::path::Path> for NetworkSource {
    fn from(p: &std::path::Path) -> Self {
        Self::File(p.to_path_buf())
    }
}

impl Serialize for NetworkSource {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.name())
    }
}

impl<'de> Deserialize<'de> for NetworkSource {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        if let Some(shipped) = crate::ShippedNetwork::labelled(&text) {
            return Ok(shipped.source());
        }
        if let Some(name) = text.strip_suffix(" (shipped)") {
            let names: Vec<&str> = crate::shipped::NETWORKS.iter().map(|n| n.name).collect();
            return Err(serde::de::Error::custom(format!(
                "no shipped network `{name}` (one of {})",
                names.join(", ")
            )));
        }
        Ok(Self::File(PathBuf::from(text)))
    }
}
