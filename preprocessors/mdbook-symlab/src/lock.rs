//! The book lock: one build of a book at a time.
//!
//! Two builds of the same book at once (a second terminal, an editor's build-on-save next to
//! `symlab serve`) would write the same generated crates, cache entries and site directory.
//! Each build therefore holds an exclusive lock on `target/symlab.lock` below the book root,
//! from its first read of the cache to its last rename of the site; a second build waits for
//! it, saying so on standard error.
//!
//! **Invariant:** a lock is held by exactly one [`BookLock`] value at a time for a book, and
//! released when it is dropped or its process ends (the operating system releases the file
//! lock of a killed process, so a crashed build never leaves the book locked).

use std::fs::{File, OpenOptions};
use std::path::{Path, PathBuf};

use crate::error::{PreprocessError, io_context};

/// An exclusive lock on a book's build; released on drop.
#[derive(Debug)]
pub struct BookLock {
    /// The open lock file; the lock lives as long as this handle.
    _file: File,
    path: PathBuf,
}

impl BookLock {
    /// The lock file of the book at `root`.
    pub fn path_for(root: &Path) -> PathBuf {
        root.join("target").join("symlab.lock")
    }

    /// Takes the lock of the book at `root`, waiting for another build that holds it.
    /// `on_wait` is called once, before waiting, if the lock is taken.
    pub fn acquire(root: &Path, on_wait: impl FnOnce(&Path)) -> Result<BookLock, PreprocessError> {
        let path = BookLock::path_for(root);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .map_err(io_context(format!("creating {}", parent.display())))?;
        }
        let file = OpenOptions::new()
            .create(true)
            .truncate(false)
            .read(true)
            .write(true)
            .open(&path)
            .map_err(io_context(format!(
                "opening the lock file {}",
                path.display()
            )))?;
        match try_lock_exclusive(&file) {
            Ok(true) => {}
            Ok(false) => {
                on_wait(&path);
                lock_exclusive(&file).map_err(io_context(format!(
                    "waiting for the lock {}",
                    path.display()
                )))?;
            }
            Err(error) => return Err(io_context(format!("locking {}", path.display()))(error)),
        }
        Ok(BookLock { _file: file, path })
    }

    /// Takes the lock, printing a notice on standard error if another build holds it.
    pub fn acquire_with_notice(root: &Path) -> Result<BookLock, PreprocessError> {
        BookLock::acquire(root, |path| {
            eprintln!(
                "symlab: waiting for another build of this book to finish (it holds {})",
                path.display()
            );
        })
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

// `File::lock` is stable only from Rust 1.89, above the workspace's rust-version, so the
// lock is `flock(2)` directly: the same call the standard library makes on Unix.

/// Takes an exclusive lock without waiting; `Ok(false)` if another handle holds it.
#[cfg(unix)]
fn try_lock_exclusive(file: &File) -> std::io::Result<bool> {
    use std::os::unix::io::AsRawFd;
    // SAFETY: flock only reads the descriptor, which `file` keeps open for the call.
    if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } == 0 {
        return Ok(true);
    }
    let error = std::io::Error::last_os_error();
    if error.kind() == std::io::ErrorKind::WouldBlock {
        Ok(false)
    } else {
        Err(error)
    }
}

/// Takes an exclusive lock, waiting for it.
#[cfg(unix)]
fn lock_exclusive(file: &File) -> std::io::Result<()> {
    use std::os::unix::io::AsRawFd;
    loop {
        // SAFETY: as in `try_lock_exclusive`.
        if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX) } == 0 {
            return Ok(());
        }
        let error = std::io::Error::last_os_error();
        if error.kind() != std::io::ErrorKind::Interrupted {
            return Err(error);
        }
    }
}

/// Without `flock` (Windows) builds are not serialised; the cache's write-then-rename still
/// keeps every entry whole.
#[cfg(not(unix))]
fn try_lock_exclusive(_file: &File) -> std::io::Result<bool> {
    Ok(true)
}

#[cfg(not(unix))]
fn lock_exclusive(_file: &File) -> std::io::Result<()> {
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_lock_waits_until_the_first_is_dropped() {
        let directory = tempfile::tempdir().unwrap();
        let first = BookLock::acquire(directory.path(), |_| panic!("nobody holds it")).unwrap();
        let root = directory.path().to_path_buf();
        let (sender, receiver) = std::sync::mpsc::channel();
        let waiter = std::thread::spawn(move || {
            let mut waited = false;
            let second = BookLock::acquire(&root, |_| waited = true).unwrap();
            sender.send(()).unwrap();
            drop(second);
            waited
        });
        // The second lock cannot be taken while the first is held.
        assert!(
            receiver
                .recv_timeout(std::time::Duration::from_millis(300))
                .is_err(),
            "the second lock was taken while the first was held"
        );
        drop(first);
        receiver
            .recv_timeout(std::time::Duration::from_secs(10))
            .expect("the second lock is taken once the first is released");
        assert!(waiter.join().unwrap(), "the waiter was told that it waits");
    }
}
