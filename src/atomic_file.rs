//! Output files the CLI writes, such that a user's data is never damaged.
//!
//! [`Output::create`] looks at the destination before any work is done:
//! - a regular file or a new name: written to a hidden temporary sibling `.NAME.partial-PID-N`
//!   and renamed over the destination on [`Output::commit`]; the destination appears whole or
//!   not at all, and keeps the permissions it had;
//! - a symbolic link: followed; its final target is treated as above (a regular target is
//!   replaced atomically in its own folder, the link stays a link);
//! - a character device or a FIFO (`/dev/null`, `/dev/stdout`, a named pipe): written through,
//!   streaming, never replaced;
//! - a directory, a block device, a socket, a missing folder, a read-only file: refused, one line.
//!
//! The temporary file is removed on every error (on drop without commit) and on SIGINT, SIGTERM
//! and SIGHUP (a signal handler unlinks the temporaries still registered, then lets the signal
//! end the process as it would have). Only SIGKILL or a power cut can leave one behind.

#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

use std::fmt;
use std::fs::{self, File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Why an output file cannot be opened, written or moved into place: the path as the user gave
/// it and what went wrong there. [`Display`](fmt::Display) words it as one line, `PATH: why`.
#[derive(Debug)]
pub struct OutputError {
    /// The path as given to [`Output::create`] (empty for [`OutputProblem::EmptyPath`]).
    pub path: PathBuf,
    /// What is wrong with it.
    pub problem: OutputProblem,
}

/// What is wrong with an output destination, or what failed while writing it.
#[derive(Debug)]
pub enum OutputProblem {
    /// The path is the empty string.
    EmptyPath,
    /// A symbolic link on the way cannot be read.
    ReadLink(std::io::Error),
    /// More than 40 symbolic links in a row (the kernel's ELOOP limit).
    LinkLoop,
    /// The destination is a directory.
    Directory,
    /// The destination is a regular file that this process may not write.
    NotWritable,
    /// The destination is something that cannot take an output (`a block device`, `a socket`).
    Special(&'static str),
    /// The destination's folder does not exist.
    NoFolder(PathBuf),
    /// What should be the destination's folder is not one.
    NotAFolder(PathBuf),
    /// The path names no file (it ends in `..`).
    NotAFilePath,
    /// The temporary file cannot be created in the destination's folder.
    CreateTemporary {
        /// The folder.
        dir: PathBuf,
        /// The error creating the file there.
        error: std::io::Error,
    },
    /// Opening the destination or moving the finished file into place failed.
    Write(std::io::Error),
    /// Writing out the contents failed (a full disk shows here).
    WriteFailed(std::io::Error),
}

impl OutputError {
    /// `problem` at `path`.
    pub fn new(path: &Path, problem: OutputProblem) -> OutputError {
        OutputError {
            path: path.to_path_buf(),
            problem,
        }
    }

    /// The operating system's error behind it, when there is one.
    pub fn io_error(&self) -> Option<&std::io::Error> {
        match &self.problem {
            OutputProblem::ReadLink(e)
            | OutputProblem::CreateTemporary { error: e, .. }
            | OutputProblem::Write(e)
            | OutputProblem::WriteFailed(e) => Some(e),
            _ => None,
        }
    }
}

impl fmt::Display for OutputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let OutputProblem::EmptyPath = self.problem {
            return f.write_str("an output path is empty");
        }
        write!(f, "{}: ", self.path.display())?;
        match &self.problem {
            OutputProblem::EmptyPath => Ok(()),
            OutputProblem::ReadLink(e) => write!(f, "cannot read the link: {e}"),
            OutputProblem::LinkLoop => {
                write!(f, "more than {MAX_LINKS} symbolic links in a row (a loop?)")
            }
            OutputProblem::Directory => f.write_str("is a directory, not a file"),
            OutputProblem::NotWritable => f.write_str("the file is not writable"),
            OutputProblem::Special(kind) => write!(
                f,
                "is {kind}; write to a regular file, a pipe or a character device"
            ),
            OutputProblem::NoFolder(dir) => {
                write!(f, "the folder {} does not exist", dir.display())
            }
            OutputProblem::NotAFolder(dir) => write!(f, "{} is not a folder", dir.display()),
            OutputProblem::NotAFilePath => f.write_str("not a file path"),
            OutputProblem::CreateTemporary { dir, error } => {
                write!(f, "cannot create a file in {}: {error}", dir.display())
            }
            OutputProblem::Write(e) => write!(f, "cannot write: {e}"),
            OutputProblem::WriteFailed(e) => write!(f, "write failed: {e}"),
        }
    }
}

impl std::error::Error for OutputError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.io_error().map(|e| e as _)
    }
}

/// An output file being written (see the module documentation).
pub struct Output {
    /// The path as the user gave it, for messages.
    shown: PathBuf,
    mode: Mode,
    writer: Option<BufWriter<File>>,
}

enum Mode {
    /// Written to `temp`, renamed over `target` on commit.
    Replace {
        target: PathBuf,
        temp: PathBuf,
        permissions: Option<fs::Permissions>,
        slot: Option<usize>,
    },
    /// Written straight to the destination (a device or a pipe).
    Stream,
}

/// Previously called `AtomicFile`: every output goes through [`Output`].
pub type AtomicFile = Output;

/// Symbolic links followed before giving up (as the kernel's ELOOP limit).
const MAX_LINKS: usize = 40;

/// The final destination of `path`, following symbolic links (a dangling link's target is the
/// file to create).
fn resolve_links(path: &Path) -> Result<PathBuf, OutputError> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = fs::read_link(&p)
                    .map_err(|e| OutputError::new(path, OutputProblem::ReadLink(e)))?;
                p = match p.parent() {
                    Some(dir) if link.is_relative() => dir.join(link),
                    _ => link,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(OutputError::new(path, OutputProblem::LinkLoop))
}

/// What a destination that exists and is not a regular file or a directory is.
#[cfg(unix)]
fn special_kind(m: &fs::Metadata) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    let t = m.file_type();
    if t.is_fifo() || t.is_char_device() {
        None
    } else if t.is_block_device() {
        Some("a block device")
    } else if t.is_socket() {
        Some("a socket")
    } else {
        Some("not a regular file")
    }
}

#[cfg(not(unix))]
fn special_kind(_: &fs::Metadata) -> Option<&'static str> {
    None
}

#[cfg(unix)]
fn writable(path: &Path) -> bool {
    use std::os::unix::ffi::OsStrExt;
    let Ok(c) = std::ffi::CString::new(path.as_os_str().as_bytes()) else {
        return false;
    };
    // SAFETY: `c` is a NUL-terminated path that lives for the call.
    unsafe { libc::access(c.as_ptr(), libc::W_OK) == 0 }
}

#[cfg(not(unix))]
fn writable(path: &Path) -> bool {
    fs::metadata(path).is_ok_and(|m| !m.permissions().readonly())
}

impl Output {
    /// Checks the destination and opens the output (see the module documentation). Call it
    /// before the work whose result it receives, so that a bad destination costs nothing.
    pub fn create(path: &Path) -> Result<Output, OutputError> {
        let shown = path.to_path_buf();
        let fail = |problem| Err(OutputError::new(path, problem));
        if path.as_os_str().is_empty() {
            return fail(OutputProblem::EmptyPath);
        }
        let target = resolve_links(path)?;
        match fs::metadata(&target) {
            Ok(m) if m.is_dir() => fail(OutputProblem::Directory),
            Ok(m) if m.is_file() => {
                if !writable(&target) {
                    return fail(OutputProblem::NotWritable);
                }
                Self::replace(shown, target, Some(m.permissions()))
            }
            Ok(m) => match special_kind(&m) {
                Some(kind) => fail(OutputProblem::Special(kind)),
                None => {
                    let file = OpenOptions::new()
                        .write(true)
                        .open(&target)
                        .map_err(|e| OutputError::new(path, OutputProblem::Write(e)))?;
                    Ok(Output {
                        shown,
                        mode: Mode::Stream,
                        writer: Some(BufWriter::with_capacity(1 << 16, file)),
                    })
                }
            },
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let dir = match target.parent() {
                    Some(d) if !d.as_os_str().is_empty() => d,
                    _ => Path::new("."),
                };
                match fs::metadata(dir) {
                    Ok(m) if m.is_dir() => Self::replace(shown, target, None),
                    Ok(_) => fail(OutputProblem::NotAFolder(dir.to_path_buf())),
                    Err(_) => fail(OutputProblem::NoFolder(dir.to_path_buf())),
                }
            }
            Err(e) => fail(OutputProblem::Write(e)),
        }
    }

    fn replace(
        shown: PathBuf,
        target: PathBuf,
        permissions: Option<fs::Permissions>,
    ) -> Result<Output, OutputError> {
        static COUNTER: AtomicU64 = AtomicU64::new(0);
        let file_name = target
            .file_name()
            .ok_or_else(|| OutputError::new(&shown, OutputProblem::NotAFilePath))?
            .to_string_lossy()
            .into_owned();
        // From the temporary's creation to its registration no signal may end the process
        // unseen: the file would be left behind (docs: only SIGKILL may).
        let creating = cleanup::Creation::begin().ok_or_else(|| {
            let dir = target.parent().unwrap_or(Path::new(".")).to_path_buf();
            let error = std::io::Error::new(
                std::io::ErrorKind::Interrupted,
                "the process is ending on a signal",
            );
            OutputError::new(&shown, OutputProblem::CreateTemporary { dir, error })
        })?;
        let (file, temp) = loop {
            let temp = target.with_file_name(format!(
                ".{file_name}.partial-{}-{}",
                std::process::id(),
                COUNTER.fetch_add(1, Ordering::Relaxed)
            ));
            // create_new: never write through a file (or a link) someone else put at that name
            match OpenOptions::new().write(true).create_new(true).open(&temp) {
                Ok(f) => break (f, temp),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => {
                    let dir = temp.parent().unwrap_or(Path::new(".")).to_path_buf();
                    return Err(OutputError::new(
                        &shown,
                        OutputProblem::CreateTemporary { dir, error: e },
                    ));
                }
            }
        };
        let slot = cleanup::register(&temp);
        drop(creating);
        Ok(Output {
            shown,
            mode: Mode::Replace {
                target,
                temp,
                permissions,
                slot,
            },
            writer: Some(BufWriter::with_capacity(1 << 20, file)),
        })
    }

    /// The path as given to [`Output::create`].
    pub fn path(&self) -> &Path {
        &self.shown
    }

    /// Where to write the contents (buffered; nothing is final before [`Output::commit`]).
    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.writer.as_mut().expect("writer present until commit")
    }

    /// Writes out what is buffered and, for a regular file, syncs it: the step that can fail
    /// for lack of space. The output is not yet in place.
    fn flush(&mut self) -> Result<(), OutputError> {
        let w = self.writer.as_mut().expect("writer present until commit");
        let failed = |e| OutputError::new(&self.shown, OutputProblem::WriteFailed(e));
        w.flush().map_err(failed)?;
        if let Mode::Replace { permissions, .. } = &self.mode {
            if let Some(p) = permissions {
                w.get_ref().set_permissions(p.clone()).map_err(failed)?;
            }
            w.get_ref().sync_all().map_err(failed)?;
        }
        Ok(())
    }

    /// Moves the flushed file into place.
    fn finish(mut self) -> Result<(), OutputError> {
        drop(self.writer.take());
        if let Mode::Replace {
            target, temp, slot, ..
        } = &self.mode
        {
            let r = fs::rename(temp, target);
            if r.is_err() {
                let _ = fs::remove_file(temp);
            }
            if let Some(s) = slot {
                cleanup::unregister(*s);
            }
            r.map_err(|e| OutputError::new(&self.shown, OutputProblem::Write(e)))?;
        }
        Ok(())
    }

    /// Flushes and moves the file into place (for a device or a pipe: flushes).
    pub fn commit(mut self) -> Result<(), OutputError> {
        self.flush()?;
        self.finish()
    }
}

/// Commits several outputs as one: all are flushed first (where a full disk shows), and only
/// when every one succeeded are they moved into place, so a failure leaves none of them.
pub fn commit_all(outputs: Vec<Output>) -> Result<(), OutputError> {
    let mut outputs = outputs;
    for o in &mut outputs {
        o.flush()?;
    }
    for o in outputs {
        o.finish()?;
    }
    Ok(())
}

impl Drop for Output {
    fn drop(&mut self) {
        if self.writer.take().is_some()
            && let Mode::Replace { temp, slot, .. } = &self.mode
        {
            let _ = fs::remove_file(temp);
            if let Some(s) = slot {
                cleanup::unregister(*s);
            }
        }
    }
}

/// Leaves SIGINT, SIGTERM and SIGHUP to the process's own handlers: the output files of this
/// module no longer install the handler that removes their temporaries and ends the process.
/// For a host that is not the CLI (the Python package: Ctrl-C must stay Python's
/// `KeyboardInterrupt`, not the end of the interpreter); call it before the first output is
/// created. An output's temporary is still removed on every error and on drop, only not when
/// a signal ends the process.
pub fn leave_signal_handlers() {
    #[cfg(unix)]
    cleanup::LEAVE_HANDLERS.store(true, std::sync::atomic::Ordering::SeqCst);
}

/// The temporaries to unlink when a signal ends the process.
#[cfg(unix)]
mod cleanup {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    use std::path::Path;
    use std::ptr::null_mut;
    use std::sync::Once;
    use std::sync::atomic::{AtomicBool, AtomicPtr, AtomicUsize, Ordering};

    /// Temporaries open at once (the case study writes a few per worker); beyond, a temporary is
    /// still removed on error, only not on a signal.
    const SLOTS: usize = 256;
    static TEMPS: [AtomicPtr<libc::c_char>; SLOTS] = [const { AtomicPtr::new(null_mut()) }; SLOTS];
    const SIGNALS: [libc::c_int; 3] = [libc::SIGINT, libc::SIGTERM, libc::SIGHUP];

    /// Set by the handler before it unlinks: no temporary is created after it.
    static DYING: AtomicBool = AtomicBool::new(false);
    /// Threads between creating a temporary and registering it (signals blocked there).
    static CREATING: AtomicUsize = AtomicUsize::new(0);

    /// A thread creating a temporary: the process's signals blocked on it, and counted, until
    /// the temporary is registered. A signal then runs the handler on another thread, which
    /// waits for the count to reach zero before it unlinks, or stays pending on this one until
    /// the drop; a creation that begins after the handler has started is refused. So a
    /// temporary is registered before any handler looks, or never created.
    pub struct Creation {
        blocked: Option<libc::sigset_t>,
    }

    impl Creation {
        /// None: a signal is ending the process.
        pub fn begin() -> Option<Creation> {
            install();
            if LEAVE_HANDLERS.load(Ordering::SeqCst) {
                return Some(Creation { blocked: None });
            }
            // SAFETY: sigset_t is plain data, filled in by sigemptyset/sigaddset;
            // pthread_sigmask changes this thread's mask only.
            let blocked = unsafe {
                let mut set: libc::sigset_t = std::mem::zeroed();
                let mut old: libc::sigset_t = std::mem::zeroed();
                libc::sigemptyset(&mut set);
                for s in SIGNALS {
                    libc::sigaddset(&mut set, s);
                }
                libc::pthread_sigmask(libc::SIG_BLOCK, &set, &mut old);
                old
            };
            CREATING.fetch_add(1, Ordering::SeqCst);
            let creation = Creation {
                blocked: Some(blocked),
            };
            if DYING.load(Ordering::SeqCst) {
                return None; // the drop undoes the count and the mask
            }
            Some(creation)
        }
    }

    impl Drop for Creation {
        fn drop(&mut self) {
            if let Some(old) = self.blocked {
                CREATING.fetch_sub(1, Ordering::SeqCst);
                // SAFETY: restores the mask `begin` saved; a pending signal is delivered now.
                unsafe { libc::pthread_sigmask(libc::SIG_SETMASK, &old, null_mut()) };
            }
        }
    }

    extern "C" fn on_signal(sig: libc::c_int) {
        // Only async-signal-safe calls: nanosleep, unlink, signal, raise.
        DYING.store(true, Ordering::SeqCst);
        // Wait for the threads between creating and registering a temporary (they block the
        // signals, so this is never one of them), at most 0.1 s in case one is stuck in open.
        for _ in 0..1000 {
            if CREATING.load(Ordering::SeqCst) == 0 {
                break;
            }
            let pause = libc::timespec {
                tv_sec: 0,
                tv_nsec: 100_000,
            };
            // SAFETY: nanosleep with a valid timespec and no remainder.
            unsafe { libc::nanosleep(&pause, null_mut()) };
        }
        for slot in &TEMPS {
            let p = slot.load(Ordering::SeqCst);
            if !p.is_null() {
                // SAFETY: a registered pointer is a leaked, never freed, NUL-terminated string.
                unsafe { libc::unlink(p) };
            }
        }
        // SAFETY: restoring the default action and re-raising ends the process as the signal
        // would have (the exit status shows the signal); it is delivered when the handler returns.
        unsafe {
            libc::signal(sig, libc::SIG_DFL);
            libc::raise(sig);
        }
    }

    /// Set by [`super::leave_signal_handlers`]: the process's handlers are not replaced.
    pub static LEAVE_HANDLERS: AtomicBool = AtomicBool::new(false);

    fn install() {
        if LEAVE_HANDLERS.load(Ordering::SeqCst) {
            return;
        }
        static ONCE: Once = Once::new();
        ONCE.call_once(|| {
            for sig in SIGNALS {
                // SAFETY: plain sigaction calls with a zeroed, filled-in struct; a signal the
                // parent ignores (nohup) stays ignored.
                unsafe {
                    let mut old: libc::sigaction = std::mem::zeroed();
                    if libc::sigaction(sig, std::ptr::null(), &mut old) != 0
                        || old.sa_sigaction == libc::SIG_IGN
                    {
                        continue;
                    }
                    let mut act: libc::sigaction = std::mem::zeroed();
                    act.sa_sigaction = on_signal as extern "C" fn(libc::c_int) as usize;
                    libc::sigemptyset(&mut act.sa_mask);
                    for s in SIGNALS {
                        libc::sigaddset(&mut act.sa_mask, s);
                    }
                    libc::sigaction(sig, &act, std::ptr::null_mut());
                }
            }
        });
    }

    pub fn register(path: &Path) -> Option<usize> {
        install();
        let c = CString::new(path.as_os_str().as_bytes()).ok()?.into_raw();
        for (i, slot) in TEMPS.iter().enumerate() {
            if slot
                .compare_exchange(null_mut(), c, Ordering::SeqCst, Ordering::SeqCst)
                .is_ok()
            {
                return Some(i);
            }
        }
        // SAFETY: `c` came from into_raw above and was never shared.
        drop(unsafe { CString::from_raw(c) });
        None
    }

    pub fn unregister(slot: usize) {
        // The string is leaked, not freed: a handler running on another thread may still read
        // it. A few bytes per output file, for the life of a command.
        TEMPS[slot].store(null_mut(), Ordering::SeqCst);
    }
}

#[cfg(not(unix))]
mod cleanup {
    pub struct Creation;
    impl Creation {
        pub fn begin() -> Option<Creation> {
            Some(Creation)
        }
    }
    pub fn register(_: &std::path::Path) -> Option<usize> {
        None
    }
    pub fn unregister(_: usize) {}
}

/// Writes an f64 at round-trip precision (shortest representation that parses back exactly).
#[inline]
pub fn write_f64(w: &mut impl Write, x: f64, buf: &mut ryu::Buffer) -> std::io::Result<()> {
    if x.is_finite() {
        w.write_all(buf.format_finite(x).as_bytes())
    } else {
        write!(w, "{x}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_directory_is_refused_naming_the_path() {
        let d = tempfile::tempdir().unwrap();
        let e = Output::create(d.path())
            .err()
            .expect("a directory is refused");
        assert_eq!(e.path, d.path());
        assert!(matches!(e.problem, OutputProblem::Directory), "{e:?}");
        assert_eq!(
            e.to_string(),
            format!("{}: is a directory, not a file", d.path().display())
        );
    }

    #[test]
    fn a_missing_folder_is_refused_naming_the_folder() {
        let d = tempfile::tempdir().unwrap();
        let missing = d.path().join("no/such");
        let e = Output::create(&missing.join("x.csv"))
            .err()
            .expect("a missing folder is refused");
        assert!(
            matches!(&e.problem, OutputProblem::NoFolder(dir) if *dir == missing),
            "{e:?}"
        );
        assert!(e.io_error().is_none());
    }

    #[test]
    fn an_empty_path_is_refused_without_a_path_prefix() {
        let e = Output::create(Path::new("")).err().expect("refused");
        assert_eq!(e.to_string(), "an output path is empty");
    }
}
