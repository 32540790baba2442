//! The Chebyshev fit file that `mrdamp chebyshev fit` writes and `mrdamp chebyshev validate`
//! reads: a woven Table 4.2 surface with the settings that made it, or the Dyke 1996
//! least-squares fit with its data file and settings. JSON, tagged by `kind`.

use std::path::PathBuf;

use mrdamp_chebyshev::ChebyshevSeries;
use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

use super::{Chapter4Config, DykeChebyshevConfig, StoredFit};

/// A Chebyshev fit with what it was made from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ChebyshevFitFile {
    /// A woven Table 4.2 surface (eq 4.18).
    Surface {
        /// How it was made.
        config: Chapter4Config,
        /// The fit.
        fit: Box<StoredFit>,
    },
    /// The Dyke 1996 least-squares fit.
    Dyke {
        /// The data file it was trained on.
        data: PathBuf,
        /// Its settings.
        config: DykeChebyshevConfig,
        /// The series (displacement m, velocity m/s, voltage V → N).
        series: ChebyshevSeries,
    },
}

impl ChebyshevFitFile {
    /// The file's text (pretty JSON).
    ///
    /// # Errors
    /// [`Error::Data`] if serialisation fails (a non-finite coefficient).
    pub fn to_json(&self) -> Result<String> {
        serde_json::to_string_pretty(self).map_err(|e| Error::data("chebyshev fit", e.to_string()))
    }

    /// Parses a fit file's text; `source` names it in the error.
    ///
    /// # Errors
    /// [`Error::Data`] naming `source`, with serde's line and column, when the text is not a
    /// Chebyshev fit file.
    pub fn from_json(text: &str, source: &str) -> Result<Self> {
        serde_json::from_str(mrdamp_core::strip_bom(text))
            .map_err(|e| Error::data(source, format!("is not a chebyshev fit file: {e}")))
    }
}
