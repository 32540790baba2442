//! The Chebyshev fit file that `mrdamp chebyshev fit` writes and `mrdamp chebyshev validate`
//! reads: a woven Table 4.2 surface with the settings that made it, or the Dyke 1996
//! least-squares fit with its data file and settings. JSON, tagged by `kind`.

use std::path::PathBuf;

use mrdamp_chebyshev::ChebyshevSeries;
use mrdamp_core::{Error, Result};
use mrdamp_records::{ColumnMap, DataQuality, Units};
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
        /// The data file's columns when not the Dyke record's own (`--units`, `--columns`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        layout: Option<RecordLayout>,
        /// Its settings.
        config: DykeChebyshevConfig,
        /// The training part's defects, and whether its saturated samples were left out of
        /// the fit (absent from fit files written before it was recorded).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        data_quality: Option<DataQuality>,
        /// The series (displacement m, velocity m/s, voltage V → N).
        series: ChebyshevSeries,
    },
}

/// A record's units and the names of its time, displacement, voltage and force columns.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RecordLayout {
    /// The units (and default names) of the columns.
    pub units: Units,
    /// Time, displacement, voltage and force, by name.
    pub columns: [String; 4],
}

impl RecordLayout {
    /// The column map that reads such a record.
    pub fn column_map(&self) -> ColumnMap {
        let [t, x, v, f] = &self.columns;
        ColumnMap::with_names(self.units, [t, x, v, f])
    }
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

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn a_dyke_fit_file_without_data_quality_still_parses() {
        let series = mrdamp_chebyshev::fit_least_squares(
            vec![mrdamp_chebyshev::Range::new("x", -1.0, 1.0).unwrap()],
            vec![2],
            &[-1.0, 0.0, 1.0],
            &[1.0, 2.0, 3.0],
        )
        .unwrap();
        let file = ChebyshevFitFile::Dyke {
            data: "d.csv".into(),
            layout: None,
            config: DykeChebyshevConfig::default(),
            data_quality: Some(DataQuality { samples: 3, ..DataQuality::default() }),
            series,
        };
        let text = file.to_json().unwrap();
        assert!(text.contains("\"data_quality\""));
        assert_eq!(ChebyshevFitFile::from_json(&text, "f").unwrap(), file);
        let mut old: serde_json::Value = serde_json::from_str(&text).unwrap();
        old.as_object_mut().unwrap().remove("data_quality");
        let ChebyshevFitFile::Dyke { data_quality, .. } =
            ChebyshevFitFile::from_json(&old.to_string(), "f").unwrap()
        else {
            panic!("not a Dyke fit")
        };
        assert_eq!(data_quality, None);
    }
}
