//! The files each run of a sweep reads ([`mrdamp_scenario::Scenario::files_read`]: a `csv:`
//! road profile, a network file), by the content hash the results journal records for them,
//! so that a resumed sweep keeps a run only while the files it read are unchanged. Each file
//! is hashed once, as the sweep starts (a change while it runs shows at the next resume).

use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};

use mrdamp_scenario::GridRun;
use mrdamp_signal::Fnv1a64;
use serde_json::Value;

use crate::error::CliError;

/// The hashes of the files one run reads, by the setting that names each (`road`,
/// `network`): `"fnv1a64:"` and the 64-bit FNV-1a hash of the file's bytes in 16 hex digits.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Inputs(BTreeMap<&'static str, String>);

impl Inputs {
    /// The inputs of `run` of the grid file `grid`, each file hashed once (`hashes`, by path).
    /// A file that cannot be read exits as the grid's error, naming the setting.
    pub fn of(run: &GridRun, grid: &Path, hashes: &mut FileHashes) -> Result<Self, CliError> {
        let mut inputs = BTreeMap::new();
        for (setting, path) in run.scenario.files_read() {
            let hash = hashes.of(path).map_err(|e| {
                CliError::unreadable(&format!("{}: run {}: {setting}", grid.display(), run.index), path, &e)
            })?;
            inputs.insert(setting, hash);
        }
        Ok(Self(inputs))
    }

    /// Their part of a journal line, `"inputs":{…},` (nothing for a run that reads no file).
    pub fn json_field(&self) -> String {
        if self.0.is_empty() {
            return String::new();
        }
        // Strings by name: cannot fail to serialise.
        serde_json::to_string(&self.0).map(|m| format!("\"inputs\":{m},")).unwrap_or_default()
    }

    /// The first file whose hash differs from `recorded` (a journal line's `inputs`, absent
    /// in a line of a run that read no file), or `None` when they agree.
    pub fn changed(&self, recorded: Option<&Value>) -> Option<Stale> {
        let recorded = |setting: &str| recorded.and_then(|r| r.get(setting)).and_then(Value::as_str);
        self.0
            .iter()
            .find(|&(setting, hash)| recorded(setting) != Some(hash))
            .map(|(&setting, _)| Stale { setting, recorded: recorded(setting).is_some() })
    }
}

/// Why a run of a journal line is run again: a file it read, by the setting that names it,
/// whose hash is not the one the line records.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Stale {
    /// The setting (`road`, `network`).
    pub setting: &'static str,
    /// Whether the line records a hash of it (then the file changed), or none.
    pub recorded: bool,
}

/// The content hashes of the files a sweep reads, each file read once.
#[derive(Debug, Default)]
pub struct FileHashes(BTreeMap<PathBuf, String>);

impl FileHashes {
    /// The hash of the file at `path`, `fnv1a64:` and 16 hex digits.
    fn of(&mut self, path: &Path) -> std::io::Result<String> {
        if let Some(hash) = self.0.get(path) {
            return Ok(hash.clone());
        }
        let hash = format!("fnv1a64:{:016x}", hash_file(path)?);
        self.0.insert(path.to_path_buf(), hash.clone());
        Ok(hash)
    }
}

/// The 64-bit FNV-1a hash of the file at `path`, read in chunks.
fn hash_file(path: &Path) -> std::io::Result<u64> {
    let mut file = std::fs::File::open(path)?;
    let mut buffer = vec![0u8; 64 * 1024];
    let mut hash = Fnv1a64::new();
    loop {
        match file.read(&mut buffer) {
            Ok(0) => return Ok(hash.value()),
            Ok(n) => hash = hash.update(&buffer[..n]),
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
}

/// Tells on stderr which input files changed since the runs of the journal that read them
/// (`stale`, by run index), so that those runs are run again.
pub fn note_changed(stale: &BTreeMap<usize, Stale>, runs: &[GridRun]) {
    let mut by_file: BTreeMap<(Stale, &Path), usize> = BTreeMap::new();
    for (&index, &why) in stale {
        let files = runs.get(index).map(|r| r.scenario.files_read()).unwrap_or_default();
        if let Some((_, path)) = files.into_iter().find(|(s, _)| *s == why.setting) {
            *by_file.entry((why, path)).or_default() += 1;
        }
    }
    for ((why, path), n) in by_file {
        let (runs, they) = if n == 1 { ("run", "it runs") } else { ("runs", "they run") };
        let file = format!("{} file {}", why.setting, path.display());
        if why.recorded {
            note!("sweep: {file} changed since {n} {runs} in the results file read it: {they} again");
        } else {
            note!("sweep: {n} {runs} in the results file read {file} but record no hash of it: {they} again");
        }
    }
}
