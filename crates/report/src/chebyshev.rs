//! The Chebyshev artifact (thesis chapter 4): every fit and validation case, and the Dyke
//! least-squares fit (`chapter-4.json`).

use std::path::PathBuf;

use mrdamp_core::Error;
use mrdamp_experiments::chebyshev::{Chapter4Config, chapter_4, markdown as chebyshev_markdown};
use serde_json::json;

use crate::artifact::{Artifact, GENERATED};

/// `chapter-4.json`: every Chebyshev fit and validation case, and the least-squares fit to
/// the Dyke record `dyke` (skipped when `None`).
pub fn artifact(dyke: Option<PathBuf>, progress: &mut dyn FnMut(&str)) -> Result<Artifact, Error> {
    let cfg = Chapter4Config { dyke_path: dyke, ..Chapter4Config::default() };
    let r = chapter_4(&cfg, progress)?;
    let mut json = serde_json::to_value(&r).map_err(|e| Error::data("chapter 4", e.to_string()))?;
    if let Some(o) = json.as_object_mut() {
        o.insert("_generated".to_string(), json!(GENERATED));
    }
    Ok(Artifact {
        file: "chapter-4.json".to_string(),
        json,
        markdown: format!("## Chapter 4: Chebyshev restoring-force surfaces\n\n{}\n", chebyshev_markdown(&r)),
        figures: Vec::new(),
    })
}
