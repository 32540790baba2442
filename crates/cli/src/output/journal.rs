//! Journals: files appended to line by line, one writer at a time ([`Journal`]).

use std::fs;
use std::io::Write;
use std::path::Path;

use super::{OutFile, Staging, check_replaceable_file, live, refuse, unregister, write_error};
use crate::error::CliError;

/// How many times [`OutFile::journal`] opens a journal whose name changes under it (another
/// sweep replacing or removing it between the open and the lock) before giving up.
const JOURNAL_ATTEMPTS: usize = 5;

impl OutFile {
    /// Opens the file as a journal (a resumable output, `mrdamp sweep`'s results), created
    /// when absent, and locks it before it is read ([`Journal`]). Exit 2 when another
    /// process holds its lock, naming that process ([`lock_holder`]).
    pub fn journal(&self) -> Result<Journal, CliError> {
        for _ in 0..JOURNAL_ATTEMPTS {
            check_replaceable_file(self.flag, &self.path)?;
            let mut journal = self.open_journal()?;
            match journal.file.try_lock() {
                Ok(()) => {}
                Err(fs::TryLockError::WouldBlock) => {
                    let holder =
                        lock_holder(&journal.file).map_or(String::new(), |pid| format!(" (pid {pid})"));
                    journal.disown();
                    return Err(refuse(
                        self.flag,
                        &self.path,
                        format!(
                            "another mrdamp sweep{holder} is writing it; wait for it or name another file"
                        ),
                    ));
                }
                Err(fs::TryLockError::Error(e)) => {
                    // No process can lock it here: one this sweep created is removed on drop.
                    return Err(refuse(
                        self.flag,
                        &self.path,
                        format!("cannot be locked for writing ({e}); name a file on a local file system"),
                    ));
                }
            }
            if names(&journal.file, &self.path) {
                return Ok(journal);
            }
            // Replaced or removed between the open and the lock: what is locked is not the file.
            journal.disown();
        }
        Err(refuse(self.flag, &self.path, "kept being replaced while mrdamp opened it; name another file"))
    }

    /// The journal's file opened, unlocked: created (and registered, for the signals to
    /// remove it while it is empty) when absent.
    fn open_journal(&self) -> Result<Journal, CliError> {
        let mut options = fs::OpenOptions::new();
        options.read(true).append(true);
        let mut held = live();
        let (file, fresh) = match options.clone().create_new(true).open(&self.path) {
            Ok(file) => {
                held.push(self.path.clone());
                (file, true)
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                (options.open(&self.path).map_err(|e| write_error(&self.path, e))?, false)
            }
            Err(e) => return Err(write_error(&self.path, e)),
        };
        Ok(Journal { file, out: self.clone(), keep: None, fresh })
    }
}

/// Whether `path` names `file` (the same device and inode).
fn names(file: &fs::File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), fs::symlink_metadata(path)) {
        (Ok(open), Ok(named)) => open.dev() == named.dev() && open.ino() == named.ino(),
        _ => false,
    }
}

/// The process holding a lock on `file`, as Linux lists it in `/proc/locks`: each lock's
/// pid, then its file's `MAJOR:MINOR:INODE` (matched by inode alone when the device numbers
/// differ, as on btrfs subvolumes, if that finds one lock). `None` where there is no such
/// list or the lock is not in it.
fn lock_holder(file: &fs::File) -> Option<u32> {
    use std::os::unix::fs::MetadataExt;
    let meta = file.metadata().ok()?;
    let dev = meta.dev();
    // The device number's major and minor, as glibc's `major(3)` and `minor(3)` split it.
    let major = ((dev >> 8) & 0xfff) | ((dev >> 32) & 0xffff_f000);
    let minor = (dev & 0xff) | ((dev >> 12) & 0xffff_ff00);
    let inode = format!(":{}", meta.ino());
    let id = format!("{major:02x}:{minor:02x}{inode}");
    let text = fs::read_to_string("/proc/locks").ok()?;
    let locks: Vec<(u32, &str)> = text
        .lines()
        .filter(|line| !line.contains("->")) // a process waiting for the lock, not holding it
        .filter_map(|line| {
            let fields: Vec<&str> = line.split_whitespace().collect();
            let at = fields.iter().position(|f| f.matches(':').count() == 2)?;
            let pid = fields.get(at.checked_sub(1)?)?.parse().ok().filter(|&pid| pid > 0)?;
            Some((pid, fields[at]))
        })
        .collect();
    let same_inode: Vec<u32> =
        locks.iter().filter(|(_, f)| f.ends_with(&inode)).map(|&(pid, _)| pid).collect();
    let exact = locks.iter().find(|(_, f)| *f == id).map(|&(pid, _)| pid);
    exact.or(match same_inode.as_slice() {
        [pid] => Some(*pid),
        _ => None,
    })
}

/// A file appended to line by line by one process at a time: a resumable output
/// (`mrdamp sweep`'s results, [`OutFile::journal`]).
///
/// - **One writer.** It is locked ([`fs::File::try_lock`], an advisory exclusive lock:
///   `flock(2)` on Linux) before it is read, until the journal is dropped; a rewrite
///   ([`Journal::replace`]) locks the new file before it takes the name, so the name stays
///   locked.
/// - **Whole lines.** Each line (the first with the cut of a torn last line,
///   [`Journal::keep`]) is written while the signal registry is held, so SIGINT, SIGTERM or
///   SIGHUP ([`super::install_signal_cleanup`]) exit between lines, never inside one: an
///   interrupted file ends with a complete line (a torn one only after a crash or SIGKILL,
///   which its reader drops).
/// - **Nothing left unasked.** A journal it created stays registered, and is removed on a
///   signal or when dropped, until its first line: a run stopped before that leaves no file
///   it did not find (SIGKILL leaves an empty one, an empty journal).
pub struct Journal {
    file: fs::File,
    out: OutFile,
    /// The bytes to keep (a torn last line cut) before the first line is appended.
    keep: Option<u64>,
    /// Created by this process and not written yet.
    fresh: bool,
}

impl Journal {
    /// Its whole content.
    pub fn read(&mut self) -> Result<Vec<u8>, CliError> {
        use std::io::{Read, Seek};
        let mut bytes = Vec::new();
        self.file
            .seek(std::io::SeekFrom::Start(0))
            .and_then(|_| self.file.read_to_end(&mut bytes))
            .map_err(|e| CliError::unreadable(self.out.flag, &self.out.path, &e))?;
        Ok(bytes)
    }

    /// Keeps only its first `len` bytes once the first line is appended (a torn last line
    /// dropped); until then the file stays as it is.
    pub fn keep(&mut self, len: u64) {
        self.keep = Some(len);
    }

    /// Appends `line` (which ends with its newline).
    pub fn write_line(&mut self, line: &str) -> Result<(), CliError> {
        use std::io::Seek;
        let mut held = live();
        let path = &self.out.path;
        if let Some(len) = self.keep.take() {
            let now = self.file.metadata().map_err(|e| write_error(path, e))?.len();
            if len < now {
                self.file.set_len(len).map_err(|e| write_error(path, e))?;
            }
        }
        // At the end, whichever file it is: the one opened for appending, or a replacement.
        self.file.seek(std::io::SeekFrom::End(0)).map_err(|e| write_error(path, e))?;
        self.file.write_all(line.as_bytes()).map_err(|e| write_error(path, e))?;
        if std::mem::take(&mut self.fresh) {
            held.retain(|p| p != path);
        }
        Ok(())
    }

    /// Replaces it whole: `write` fills a temporary file, which is locked and then renamed
    /// over it (an interruption leaves the old file); lines appended after go to the new one.
    pub fn replace(
        &mut self,
        write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<(), CliError> {
        let path = &self.out.path;
        let mut staging = Staging::default();
        staging.file(&self.out, write)?;
        let new = match staging.files.first().and_then(|(temp, _)| temp.inner.as_ref()) {
            Some(temp) => temp.as_file().try_clone().map_err(|e| write_error(path, e))?,
            None => return Err(write_error(path, std::io::Error::other("temporary file gone"))),
        };
        // A file no other process has seen yet: only an I/O failure keeps it from the lock.
        new.try_lock().map_err(|e| write_error(path, e))?;
        if std::mem::take(&mut self.fresh) {
            unregister(path);
        }
        staging.commit()?;
        self.file = new;
        self.keep = None;
        Ok(())
    }

    /// Flushes it to disk and releases its lock.
    pub fn finish(self) -> Result<(), CliError> {
        self.file.sync_all().map_err(|e| write_error(&self.out.path, e))
    }

    /// Leaves the file to whoever else has it: a journal this process created is no longer
    /// its to remove.
    fn disown(&mut self) {
        if std::mem::take(&mut self.fresh) {
            unregister(&self.out.path);
        }
    }
}

impl Drop for Journal {
    /// Removes a journal it created and never wrote (before its lock is released).
    fn drop(&mut self) {
        if self.fresh {
            let mut held = live();
            let _ = fs::remove_file(&self.out.path);
            held.retain(|p| p != &self.out.path);
        }
    }
}
