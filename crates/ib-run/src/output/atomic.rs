//! Atomic file writes: write a temporary file beside the target, sync it, rename it over.
//!
//! A reader (ParaView, a plotting script, a restarted run) sees either the old file whole or
//! the new file whole, never a half-written one, even if the writer is killed mid-write.

use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Calls of [`write_atomic_with`] in this process so far: makes temporary names unique.
static COUNTER: AtomicU64 = AtomicU64::new(0);

/// Writes `bytes` to `path` atomically, replacing any existing file there.
///
/// See [`write_atomic_with`] for the procedure and its guarantees.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// Writes the file `path` atomically from a callback that streams its contents.
///
/// `write` receives a buffered writer on a fresh temporary file in the same directory as
/// `path`, named `.NAME.tmp.PID.COUNTER` so that parallel writers (threads or processes) never
/// share one. After `write` returns `Ok`, the buffer is flushed, the file is synced to disk
/// (`fsync`) and renamed over `path`, which replaces an existing file whole. On Unix the
/// directory is then synced too, best effort, so that the rename itself survives a crash.
///
/// If `write` returns an error or panics, or any step fails, the temporary file is removed and
/// `path` is left as it was.
///
/// # Errors
///
/// The error of `write`, or of creating, writing, syncing or renaming the temporary file.
/// A `path` without a file name (such as `/` or `..`) gives [`io::ErrorKind::InvalidInput`].
pub fn write_atomic_with<F>(path: &Path, write: F) -> io::Result<()>
where
    F: FnOnce(&mut dyn Write) -> io::Result<()>,
{
    let (file, guard) = create_temp(path)?;
    let mut w = BufWriter::with_capacity(1 << 16, file);
    write(&mut w)?;
    finish(path, w, guard)
}

/// Removes the temporary file when dropped, unless it has been renamed into place.
struct TempGuard {
    path: PathBuf,
    armed: bool,
}

impl Drop for TempGuard {
    fn drop(&mut self) {
        if self.armed {
            // Best effort: the temporary file is ours and of no use to anyone.
            let _ = fs::remove_file(&self.path);
        }
    }
}

/// The directory that holds `path` (`.` for a bare file name).
fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Creates the temporary file for `path` and the guard that removes it on failure.
fn create_temp(path: &Path) -> io::Result<(File, TempGuard)> {
    let Some(name) = path.file_name() else {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("cannot write {}: the path has no file name", path.display()),
        ));
    };
    let dir = parent_dir(path);
    loop {
        let k = COUNTER.fetch_add(1, Ordering::Relaxed);
        let mut tmp_name = std::ffi::OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(format!(".tmp.{}.{k}", std::process::id()));
        let tmp = dir.join(tmp_name);
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(file) => {
                let guard = TempGuard {
                    path: tmp,
                    armed: true,
                };
                return Ok((file, guard));
            }
            // A stale file left by a killed process that had the same pid: take the next name.
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
}

/// Flushes and syncs the temporary file, renames it over `path` and syncs the directory.
fn finish(path: &Path, w: BufWriter<File>, mut guard: TempGuard) -> io::Result<()> {
    let file = w.into_inner().map_err(io::IntoInnerError::into_error)?;
    file.sync_all()?;
    drop(file);
    fs::rename(&guard.path, path)?;
    guard.armed = false;
    sync_dir(parent_dir(path));
    Ok(())
}

/// Syncs a directory so that a rename in it is durable. Best effort: some file systems refuse.
#[cfg(unix)]
fn sync_dir(dir: &Path) {
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
}

/// Directories cannot be opened as files on this platform; the rename is still atomic.
#[cfg(not(unix))]
fn sync_dir(_dir: &Path) {}
