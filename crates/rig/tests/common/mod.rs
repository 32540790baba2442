//! Shared helpers of the rig's integration tests.
#![allow(dead_code, missing_docs)]

use std::path::PathBuf;

/// A fresh, empty scratch directory under the system temp dir, unique to this process and
/// `name`.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mrdamp-rig-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    assert!(std::fs::create_dir_all(&dir).is_ok(), "cannot create {}", dir.display());
    dir
}
