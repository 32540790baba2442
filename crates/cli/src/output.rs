//! Output: the one way every subcommand writes files, JSON on stdout, the `--format
//! json|table` flag, and messages on stderr.
//!
//! Files are written safely, in three steps:
//! 1. **before any work** the destination is checked ([`OutFile::check`], [`OutDir::check`]):
//!    its directory exists and takes new files; the destination is absent or a regular,
//!    writable file (or, for a directory, a real directory). Symbolic links, directories in
//!    place of files, devices, FIFOs, sockets and read-only files are refused (exit 2), and
//!    so is a destination that is one of the command's inputs (each command names the
//!    files it reads with [`reads`]) or another of its outputs;
//! 2. content goes to uniquely named temporary files (the `tempfile` crate) in the
//!    destination's own directory, collected in a [`Staging`]; every temporary path is
//!    registered, so that SIGINT, SIGTERM and SIGHUP remove them before the process exits
//!    (130, 143, 129: [`install_signal_cleanup`]) and any error path removes them on drop;
//! 3. [`Staging::commit`] renames them all into place at the end, holding the registry so
//!    that a signal sees either none or all of them renamed.
//!
//! A resumable output (`mrdamp sweep`'s results) is a [`journal::Journal`] instead: locked,
//! read, and appended to line by line.

use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use tempfile::{NamedTempFile, TempDir};

use crate::error::CliError;

mod journal;
mod named_paths;
pub use named_paths::reads;

/// `println!` for command output: a failed write (a closed pipe, `mrdamp … | head`) is
/// returned with `?` from the calling function instead of panicking, and `main` treats a
/// broken pipe as the reader's choice (exit 0).
macro_rules! outln {
    ($($arg:tt)*) => {
        std::io::Write::write_fmt(&mut std::io::stdout().lock(), format_args!("{}\n", format_args!($($arg)*)))
            .map_err($crate::error::CliError::stdout)?
    };
}

/// `eprintln!` that never panics: a message that cannot be written (`2>/dev/full`, a closed
/// stderr) is dropped, never turned into exit 101.
macro_rules! note {
    ($($arg:tt)*) => {
        $crate::output::stderr_line(format_args!($($arg)*))
    };
}

/// Writes one line to stderr, ignoring a failure to write it (see `note!`).
pub fn stderr_line(args: std::fmt::Arguments<'_>) {
    let _ = writeln!(std::io::stderr().lock(), "{args}");
}

/// The `--format` of the commands that print either JSON or a table on stdout.
///
/// The values (`json`, `table`) are the same everywhere; what the JSON and the table hold
/// differs, so each command gives the help of each value to [`OutputFormat::parser`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputFormat {
    /// JSON.
    Json,
    /// A table.
    Table,
}

impl OutputFormat {
    /// The value parser of a `--format` flag: `json` or `table`, each shown in `--help` with
    /// the command's own description (`json_help`, `table_help`).
    pub fn parser(json_help: &'static str, table_help: &'static str) -> impl TypedValueParser<Value = Self> {
        PossibleValuesParser::new([
            PossibleValue::new("json").help(json_help),
            PossibleValue::new("table").help(table_help),
        ])
        .map(|v| if v == "json" { Self::Json } else { Self::Table })
    }
}

/// Prints a value as pretty JSON on stdout.
pub fn print_json<T: serde::Serialize>(value: &T) -> Result<(), CliError> {
    let text = serde_json::to_string_pretty(value).map_err(anyhow::Error::from)?;
    writeln!(std::io::stdout().lock(), "{text}").map_err(CliError::stdout)?;
    Ok(())
}

// ---------------------------------------------------------------------------------------
// The registry of live temporary paths, cleaned on SIGINT/SIGTERM/SIGHUP.

/// Temporary files and directories not yet renamed into place.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn live() -> MutexGuard<'static, Vec<PathBuf>> {
    LIVE.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn unregister(path: &Path) {
    live().retain(|p| p != path);
}

/// Starts the thread that, on SIGINT, SIGTERM or SIGHUP, removes every registered temporary
/// path and exits with 128 + the signal's number (130, 143, 129). Call once, first thing in
/// `main`; without it the signals keep their default action (exit, leaving temporaries).
pub fn install_signal_cleanup() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
        return;
    };
    let _ = std::thread::Builder::new().name("signal-cleanup".into()).spawn(move || {
        if let Some(signal) = signals.forever().next() {
            // Held until exit: a commit in progress finishes first, none starts after.
            let paths = live();
            for p in paths.iter() {
                if p.is_dir() {
                    let _ = fs::remove_dir_all(p);
                } else {
                    let _ = fs::remove_file(p);
                }
            }
            std::process::exit(128 + signal);
        }
    });
}

// ---------------------------------------------------------------------------------------
// Destinations, checked before any work.

fn refuse(flag: &str, path: &Path, why: impl std::fmt::Display) -> CliError {
    CliError::usage(flag, path.display(), why)
}

/// The directory a destination's temporaries go to (its parent, or `.`).
pub(super) fn parent_of(path: &Path) -> &Path {
    path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."))
}

/// Checks that `dir` exists, is a directory and takes new files (tried by creating and
/// removing a temporary file, which is what counts, whoever runs the program).
fn check_writable_dir(flag: &str, path: &Path, dir: &Path) -> Result<(), CliError> {
    match fs::metadata(dir) {
        Err(_) => return Err(refuse(flag, path, format!("directory {} does not exist", dir.display()))),
        Ok(m) if !m.is_dir() => {
            return Err(refuse(flag, path, format!("{} is not a directory", dir.display())));
        }
        Ok(_) => {}
    }
    tempfile::Builder::new()
        .prefix(".mrdamp-probe.")
        .tempfile_in(dir)
        .map(drop)
        .map_err(|e| refuse(flag, path, format!("cannot create files in directory {}: {e}", dir.display())))
}

/// Checks that an existing `path` may be replaced by a new regular file.
fn check_replaceable_file(flag: &str, path: &Path) -> Result<(), CliError> {
    let meta = match fs::symlink_metadata(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(refuse(flag, path, format!("cannot be inspected: {e}"))),
        Ok(m) => m,
    };
    let kind = meta.file_type();
    if kind.is_symlink() {
        Err(refuse(
            flag,
            path,
            "is a symbolic link; mrdamp does not replace links (name its target, or remove it)",
        ))
    } else if kind.is_dir() {
        Err(refuse(flag, path, "is a directory; name a file"))
    } else if !kind.is_file() {
        Err(refuse(
            flag,
            path,
            "is not a regular file (a device, FIFO or socket); mrdamp replaces only regular files",
        ))
    } else if meta.permissions().readonly() {
        Err(refuse(flag, path, "is read-only; mrdamp does not replace read-only files"))
    } else {
        Ok(())
    }
}

/// An output file, checked before any work.
#[derive(Clone, Debug)]
pub struct OutFile {
    flag: &'static str,
    path: PathBuf,
}

impl OutFile {
    /// Checks `path` as the output file of `flag`: its directory exists and takes new
    /// files, `path` is absent or a regular writable file (not a link, directory, device or
    /// FIFO), and it is neither an input of the command ([`reads`]) nor another output.
    pub fn check(flag: &'static str, path: &Path) -> Result<Self, CliError> {
        let text = path.as_os_str().to_string_lossy();
        if path.file_name().is_none() || text.ends_with('/') || text.is_empty() {
            return Err(refuse(flag, path, "must name a file"));
        }
        check_writable_dir(flag, path, parent_of(path))?;
        check_replaceable_file(flag, path)?;
        named_paths::writes(flag, path)?;
        remove_stale_temporaries(path);
        Ok(Self { flag, path: path.to_path_buf() })
    }

    /// The destination.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The same check for another file that goes with this one (a sidecar), by `path`.
    pub fn sibling(&self, path: &Path) -> Result<Self, CliError> {
        Self::check(self.flag, path)
    }

    /// Writes the file: `write` fills a temporary file, renamed over the destination only
    /// when it succeeds.
    pub fn write(&self, write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<(), CliError> {
        let mut staging = Staging::default();
        staging.file(self, write)?;
        staging.commit()
    }
}

/// An output directory, checked before any work.
#[derive(Clone, Debug)]
pub struct OutDir {
    flag: &'static str,
    path: PathBuf,
    exists: bool,
}

impl OutDir {
    /// Checks `path` as the output directory of `flag`: an existing real directory that
    /// takes new files, or (when `may_create`) an absent one whose parent does.
    pub fn check(flag: &'static str, path: &Path, may_create: bool) -> Result<Self, CliError> {
        match fs::symlink_metadata(path) {
            Ok(m) if m.file_type().is_symlink() => {
                Err(refuse(flag, path, "is a symbolic link; name the directory itself"))
            }
            Ok(m) if !m.is_dir() => Err(refuse(flag, path, "exists and is not a directory")),
            Ok(_) => {
                check_writable_dir(flag, path, path)?;
                Ok(Self { flag, path: path.to_path_buf(), exists: true })
            }
            Err(_) if may_create => {
                if path.file_name().is_none() {
                    return Err(refuse(flag, path, "must name a directory"));
                }
                check_writable_dir(flag, path, parent_of(path))?;
                Ok(Self { flag, path: path.to_path_buf(), exists: false })
            }
            Err(_) => Err(refuse(flag, path, "must be an existing directory")),
        }
    }

    /// The output file `name` (may contain `/`) inside it, checked as [`OutFile::check`]
    /// when the directory exists.
    pub fn file(&self, name: &str) -> Result<OutFile, CliError> {
        let path = self.path.join(name);
        if self.exists && path.parent().is_some_and(Path::is_dir) {
            OutFile::check(self.flag, &path)
        } else {
            Ok(OutFile { flag: self.flag, path })
        }
    }
}

/// A temporary file or directory: registered while it lives, removed on drop unless kept.
struct Temp<T> {
    inner: Option<T>,
    path: PathBuf,
}

impl<T> Drop for Temp<T> {
    fn drop(&mut self) {
        drop(self.inner.take()); // `tempfile` removes it
        unregister(&self.path);
    }
}

/// Files staged for one command, renamed into place together by [`Staging::commit`];
/// dropped uncommitted (an error, a panic), every temporary is removed.
#[derive(Default)]
pub struct Staging {
    files: Vec<(Temp<NamedTempFile>, OutFile)>,
    dirs: Vec<(Temp<TempDir>, OutDir)>,
}

/// An I/O failure writing `path` (exit 1, naming the path).
pub fn write_error(path: &Path, e: impl Into<anyhow::Error>) -> CliError {
    CliError::Other(e.into().context(format!("writing {}", path.display())))
}

impl Staging {
    /// Writes `out`'s content to a new temporary file beside it.
    pub fn file(
        &mut self,
        out: &OutFile,
        write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<(), CliError> {
        self.stream(out, |w| write(w).map_err(|e| write_error(&out.path, e)))
    }

    /// Writes `out`'s content to a new temporary file beside it as `write` produces it (a
    /// long run streaming its rows), returning what `write` returns. On an error (`write`'s
    /// own, or a failed write), the temporary file is removed and nothing is staged.
    pub fn stream<T>(
        &mut self,
        out: &OutFile,
        write: impl FnOnce(&mut dyn Write) -> Result<T, CliError>,
    ) -> Result<T, CliError> {
        // A file inside a directory being created goes into that directory's staging copy.
        if let Some((dir, dest)) = self.dirs.iter().find(|(_, d)| out.path.starts_with(&d.path)) {
            let rel = out.path.strip_prefix(&dest.path).unwrap_or(&out.path);
            let target = dir.path.join(rel);
            if let Some(p) = target.parent() {
                fs::create_dir_all(p).map_err(|e| write_error(p, e))?;
            }
            let file = fs::File::create(&target).map_err(|e| write_error(&out.path, e))?;
            return fill(file, &out.path, write);
        }
        let temp = {
            let mut live = live();
            let file = tempfile::Builder::new()
                .prefix(&temp_prefix(&out.path))
                .suffix(".tmp")
                .permissions(default_permissions())
                .tempfile_in(temp_dir_of(&out.path))
                .map_err(|e| write_error(&out.path, e))?;
            live.push(file.path().to_path_buf());
            Temp { path: file.path().to_path_buf(), inner: Some(file) }
        };
        let file = temp.inner.as_ref().map(|f| f.as_file());
        let value = match file.map(fs::File::try_clone) {
            Some(Ok(f)) => fill(f, &out.path, write)?,
            Some(Err(e)) => return Err(write_error(&out.path, e)),
            None => return Err(write_error(&out.path, std::io::Error::other("temporary file gone"))),
        };
        self.files.push((temp, out.clone()));
        Ok(value)
    }

    /// Stages a directory that does not exist yet: a temporary directory beside it, which
    /// files later staged under its path go into, renamed into place on commit. An existing
    /// directory needs no staging (its files are staged one by one).
    pub fn dir(&mut self, out: &OutDir) -> Result<(), CliError> {
        if out.exists {
            return Ok(());
        }
        let name = out.path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        let mut live = live();
        let dir = tempfile::Builder::new()
            .prefix(&format!(".{name}."))
            .suffix(".tmp")
            .tempdir_in(parent_of(&out.path))
            .map_err(|e| write_error(&out.path, e))?;
        live.push(dir.path().to_path_buf());
        self.dirs.push((Temp { path: dir.path().to_path_buf(), inner: Some(dir) }, out.clone()));
        Ok(())
    }

    /// Renames every staged file and directory into place, re-checking each destination.
    pub fn commit(mut self) -> Result<(), CliError> {
        let held = live();
        let result = self.rename_all();
        drop(held);
        // Dropping the (now renamed or removed) temporaries unregisters them: after the lock.
        drop(self);
        result
    }

    /// The renames of [`Staging::commit`], with the registry held.
    fn rename_all(&mut self) -> Result<(), CliError> {
        for (_, out) in &self.files {
            check_replaceable_file(out.flag, &out.path)?;
        }
        for (_, out) in &self.dirs {
            if fs::symlink_metadata(&out.path).is_ok() {
                return Err(refuse(out.flag, &out.path, "appeared while mrdamp ran; nothing was written"));
            }
        }
        for (temp, out) in &mut self.files {
            if let Some(parent) = out.path.parent().filter(|p| !p.as_os_str().is_empty()) {
                fs::create_dir_all(parent).map_err(|e| write_error(parent, e))?;
            }
            if let Some(file) = temp.inner.take() {
                file.persist(&out.path).map_err(|e| write_error(&out.path, e.error))?;
            }
        }
        for (temp, out) in &mut self.dirs {
            if let Some(dir) = temp.inner.take() {
                let kept = dir.keep();
                if let Err(e) = fs::rename(&kept, &out.path) {
                    let _ = fs::remove_dir_all(&kept);
                    return Err(write_error(&out.path, e));
                }
            }
        }
        Ok(())
    }
}

/// The start of the name of `destination`'s temporary files: `.NAME.mrdamp-PID.`, so that a
/// later run can tell a temporary left by a killed run (its process gone) from one in use.
fn temp_prefix(destination: &Path) -> String {
    let name = destination.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
    format!(".{name}.mrdamp-{}.", std::process::id())
}

/// Removes, with a note naming each, the temporary files beside `destination` that a run
/// killed before it could clean up (SIGKILL, a power cut) left: named as [`temp_prefix`]
/// makes them, by a process that no longer runs (no `/proc/PID`). Others are left alone.
fn remove_stale_temporaries(destination: &Path) {
    let Some(name) = destination.file_name().map(|n| n.to_string_lossy().to_string()) else { return };
    let ours = format!(".{name}.mrdamp-");
    let Ok(entries) = fs::read_dir(temp_dir_of(destination)) else { return };
    for entry in entries.flatten() {
        let file = entry.file_name().to_string_lossy().to_string();
        let Some(pid) = file.strip_prefix(&ours).and_then(|rest| rest.split('.').next()) else { continue };
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        let gone = pid.parse::<u32>().is_ok_and(|p| !Path::new(&format!("/proc/{p}")).exists());
        if is_file && gone && file.ends_with(".tmp") && fs::remove_file(entry.path()).is_ok() {
            note!(
                "note: removed {}, a temporary file a killed mrdamp run (pid {pid}) left",
                entry.path().display()
            );
        }
    }
}

/// The directory a file's temporary goes to: the nearest existing ancestor of its
/// destination directory (a file staged under an existing output directory's subfolder that
/// does not exist yet goes beside it, and the subfolder is made on commit).
fn temp_dir_of(path: &Path) -> PathBuf {
    let mut dir = parent_of(path).to_path_buf();
    while !dir.is_dir() {
        match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => dir = p.to_path_buf(),
            _ => return PathBuf::from("."),
        }
    }
    dir
}

fn fill<T>(
    file: fs::File,
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> Result<T, CliError>,
) -> Result<T, CliError> {
    let mut w = BufWriter::new(file);
    let value = write(&mut w)?;
    let io = |e: std::io::Error| write_error(path, e);
    w.flush().map_err(io)?;
    w.into_inner().map_err(|e| io(e.into_error()))?.sync_all().map_err(io)?;
    Ok(value)
}

/// `rw-rw-rw-` less the umask, as a file created by `open(2)` would have (the temporary
/// file's own default is owner-only).
fn default_permissions() -> fs::Permissions {
    use std::os::unix::fs::PermissionsExt;
    fs::Permissions::from_mode(0o666)
}
