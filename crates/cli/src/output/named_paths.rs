//! The files one command names, kept apart: no output is one of the command's inputs, and
//! no two outputs are one file. Files are compared by identity (device and inode), so a
//! path spelt another way (`./d.csv`), a hard link or a symbolic link to an input counts as
//! that input; an output that does not exist yet is identified by its directory and name.

use std::cell::RefCell;
use std::ffi::OsString;
use std::fs;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

use crate::error::CliError;

/// Which file a path names.
#[derive(Clone, Debug, PartialEq, Eq)]
enum FileId {
    /// An existing file (after following links).
    Existing { dev: u64, ino: u64 },
    /// A file not created yet: its directory's identity and its name.
    New { dev: u64, ino: u64, name: OsString },
}

impl FileId {
    /// `None` when `path` can be neither inspected nor created (the destination's own
    /// checks say why).
    fn of(path: &Path) -> Option<Self> {
        match fs::metadata(path) {
            Ok(m) => Some(Self::Existing { dev: m.dev(), ino: m.ino() }),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let m = fs::metadata(super::parent_of(path)).ok()?;
                Some(Self::New { dev: m.dev(), ino: m.ino(), name: path.file_name()?.to_os_string() })
            }
            Err(_) => None,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Role {
    Input,
    Output,
}

/// A path the running command names, with the flag (or file setting) that names it.
#[derive(Debug)]
struct Named {
    flag: String,
    path: PathBuf,
    id: FileId,
    role: Role,
}

thread_local! {
    /// The paths named so far by the command running on this thread (a command names its
    /// files on the thread that runs it; each test runs on its own).
    static NAMED: RefCell<Vec<Named>> = const { RefCell::new(Vec::new()) };
}

/// Records that the command reads `path` (named by `flag`), refusing it when it is one of
/// the command's outputs. Standard input (`-`) and paths that cannot be inspected are not
/// recorded (their reader reports them).
pub fn reads(flag: &str, path: &Path) -> Result<(), CliError> {
    if path.as_os_str() == "-" {
        return Ok(());
    }
    name(flag, path, Role::Input)
}

/// Records that the command writes `path` (named by `flag`), refusing it when it is one of
/// the command's inputs or another of its outputs.
pub(super) fn writes(flag: &str, path: &Path) -> Result<(), CliError> {
    name(flag, path, Role::Output)
}

fn name(flag: &str, path: &Path, role: Role) -> Result<(), CliError> {
    let Some(id) = FileId::of(path) else { return Ok(()) };
    NAMED.with_borrow_mut(|named| {
        let same_name = |n: &Named| n.flag == flag && n.role == role;
        let clash = named
            .iter()
            .find(|n| n.id == id && (n.role == Role::Output || role == Role::Output) && !same_name(n));
        if let Some(other) = clash {
            return Err(clash_error(flag, path, role, other));
        }
        // A file named again by the same flag (each run of a sweep reading one road) is kept once.
        if !named.iter().any(|n| n.id == id && same_name(n)) {
            named.push(Named { flag: flag.to_string(), path: path.to_path_buf(), id, role });
        }
        Ok(())
    })
}

/// The error for `path` (named by `flag` as `role`) being the file `other` names.
fn clash_error(flag: &str, path: &Path, role: Role, other: &Named) -> CliError {
    let same = if other.path == path { String::new() } else { format!(" ({})", other.path.display()) };
    let (out_flag, out_path, why) = match (role, other.role) {
        (Role::Output, Role::Input) => (
            flag,
            path,
            format!("is the file{same} that {} reads; mrdamp never replaces an input", other.flag),
        ),
        (Role::Input, _) => (
            other.flag.as_str(),
            other.path.as_path(),
            format!("is the file that {flag} reads; mrdamp never replaces an input"),
        ),
        (Role::Output, Role::Output) => {
            (flag, path, format!("is the file{same} that {} writes; one file cannot take both", other.flag))
        }
    };
    CliError::usage(out_flag, out_path.display(), format!("{why} (name another file)"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn usage(e: CliError) -> String {
        match e {
            CliError::Usage(message) => message,
            other => panic!("not a usage error: {other:?}"),
        }
    }

    #[test]
    fn an_output_that_is_an_input_is_refused_whichever_is_named_first() {
        let dir = tempfile::tempdir().unwrap();
        let data = dir.path().join("d.csv");
        fs::write(&data, "t,x\n").unwrap();
        let link = dir.path().join("link.csv");
        std::os::unix::fs::symlink(&data, &link).unwrap();
        reads("--data", &data).unwrap();
        let e = writes("--out", &link).map_err(usage).unwrap_err();
        assert!(e.contains("--out") && e.contains("--data reads"), "{e}");
        NAMED.with_borrow_mut(Vec::clear);
        writes("--out", &data).unwrap();
        let e = reads("--data", &data).map_err(usage).unwrap_err();
        assert!(e.starts_with("--out = ") && e.contains("--data reads"), "{e}");
        NAMED.with_borrow_mut(Vec::clear);
    }

    #[test]
    fn two_outputs_of_one_new_file_are_refused_and_inputs_may_repeat() {
        let dir = tempfile::tempdir().unwrap();
        let new = dir.path().join("new.csv");
        writes("--out", &new).unwrap();
        let e = writes("--save-scenario", &dir.path().join(".").join("new.csv")).map_err(usage).unwrap_err();
        assert!(e.contains("--out writes"), "{e}");
        let input = dir.path().join("in.csv");
        fs::write(&input, "").unwrap();
        reads("--data", &input).unwrap();
        reads("--compare", &input).unwrap();
        NAMED.with_borrow_mut(Vec::clear);
    }
}
