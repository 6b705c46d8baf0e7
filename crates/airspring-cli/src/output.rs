//! Where the command's results go: files, stdout and stderr.
//!
//! Files are planned before any run ([`Files`]): every path a command reads or
//! writes is registered with the flag that named it, a folder of outputs
//! (`--plot DIR`, `figures --out DIR`) with every file the command may write in it
//! ([`Files::folder`]), and an output is refused (bad input, exit 2, naming the
//! flag and the path) when
//! - it resolves to the same file as another path of the command (an input or
//!   another output; compared by device and inode, and by the path with every
//!   symbolic link resolved, so `a.csv`, `./a.csv` and a link to it are one file);
//! - it is a symbolic link: airspring neither writes through a link (its target may
//!   be anything, an input among them) nor replaces it;
//! - it is a folder, a FIFO, a device or a socket: airspring writes regular files
//!   only and refuses the others rather than write into them or replace them;
//! - it is a read-only file (no write bit): airspring does not replace it;
//! - its folder does not exist, is read-only (no write bit) or a file cannot be
//!   created in it.
//!
//! A planned file is written to a temporary file beside it and renamed over it, so
//! an output is never left half-written; a run interrupted by SIGINT, SIGTERM or
//! SIGHUP removes its temporary files (and the folders it created, if still empty)
//! and exits with 130 ([`remove_unfinished`], called by `main`'s signal thread).
//! An existing target keeps its permissions (and, where the OS allows, its owner);
//! a new file is `rw-r--r--`. Each file written is reported on stderr in one line,
//! `wrote PATH (WHAT)`.
//!
//! Everything for stdout goes through [`stdout`], which reports a failed write
//! (`> /dev/full`) as an error naming stdout (exit 1). A closed pipe (`| head`)
//! ends the process quietly by SIGPIPE (`main` restores its default action);
//! every command writes its files before it prints, so they are complete then.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

use anyhow::{anyhow, Context};

use crate::bad_input::bad;

/// Writes one line to stderr; a failing stderr is ignored (there is nowhere left to
/// report it), unlike `eprintln!`, which panics.
pub fn note_line(args: std::fmt::Arguments<'_>) {
    let mut e = io::stderr().lock();
    let _ = e.write_fmt(args);
    let _ = e.write_all(b"\n");
}

/// `note!("…", args)`: one line on stderr, see [`note_line`].
macro_rules! note {
    ($($arg:tt)*) => {
        $crate::output::note_line(format_args!($($arg)*))
    };
}
pub(crate) use note;

/// Writes to stdout through a buffer with what `fill` produces, then flushes;
/// a failed write is an error naming stdout (exit 1).
pub fn stdout(fill: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> anyhow::Result<()> {
    let lock = io::stdout().lock();
    let mut w = io::BufWriter::new(lock);
    fill(&mut w)
        .and_then(|()| w.flush())
        .map_err(|e| anyhow!("cannot write to stdout: {e}"))
}

/// Whether a path is read, or written by the command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    Input,
    Output,
}

/// A path registered with [`Files`]: who named it and which file it is.
#[derive(Debug, Clone)]
struct Entry {
    name: String,
    given: PathBuf,
    role: Role,
    resolved: Option<PathBuf>,
    inode: Option<(u64, u64)>,
}

impl Entry {
    fn new(name: &str, given: &Path, role: Role) -> Self {
        let resolved = resolve(given).ok();
        let inode = fs::metadata(given).ok().and_then(|m| inode_of(&m));
        Self {
            name: name.to_string(),
            given: given.to_path_buf(),
            role,
            resolved,
            inode,
        }
    }

    fn same_file(&self, other: &Entry) -> bool {
        match (self.inode, other.inode) {
            (Some(a), Some(b)) if a == b => return true,
            _ => {}
        }
        matches!((&self.resolved, &other.resolved), (Some(a), Some(b)) if a == b)
    }
}

#[cfg(unix)]
fn inode_of(m: &fs::Metadata) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    Some((m.dev(), m.ino()))
}

#[cfg(not(unix))]
fn inode_of(_: &fs::Metadata) -> Option<(u64, u64)> {
    None
}

/// The paths one command reads and writes; see the module documentation.
#[derive(Debug, Default)]
pub struct Files {
    entries: Vec<Entry>,
}

impl Files {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Registers a file the command reads; `name` is the flag or argument (`PATH`,
    /// `--recording`). Reading it is left to the command (and its errors).
    pub fn input(&mut self, name: &str, path: &Path) -> anyhow::Result<()> {
        self.add(Entry::new(name, path, Role::Input))
    }

    /// Registers an input if it is given.
    pub fn input_opt(&mut self, name: &str, path: Option<&PathBuf>) -> anyhow::Result<()> {
        match path {
            Some(p) => self.input(name, p),
            None => Ok(()),
        }
    }

    /// Plans a file the command writes: checks it can be written (see the module
    /// documentation) and that no other path of the command is the same file.
    pub fn output(&mut self, flag: &str, path: &Path) -> anyhow::Result<Output> {
        // Same-file first: a link to an input is named as the input it would overwrite.
        self.add(Entry::new(flag, path, Role::Output))?;
        Output::plan(flag, path)
    }

    /// Plans an output if it is given.
    pub fn output_opt(
        &mut self,
        flag: &str,
        path: Option<&PathBuf>,
    ) -> anyhow::Result<Option<Output>> {
        path.map(|p| self.output(flag, p)).transpose()
    }

    /// Plans a folder the command writes into (created by [`Folder::create`] if
    /// missing) and each file it may write there, `names` (the list the writer
    /// takes its files from, [`Folder::file`]): each is checked as [`Files::output`]
    /// checks a file, `flag` naming it with its path in the folder.
    pub fn folder(&mut self, flag: &str, dir: &Path, names: &[String]) -> anyhow::Result<Folder> {
        plan_folder(flag, dir)?;
        let exists = dir.is_dir();
        let mut files = Vec::with_capacity(names.len());
        for name in names {
            let path = dir.join(name);
            let out = if exists {
                self.output(flag, &path)?
            } else {
                // A new folder holds nothing yet: only another path can be the same file.
                self.add(Entry::new(flag, &path, Role::Output))?;
                Output {
                    flag: flag.to_string(),
                    given: path,
                }
            };
            files.push((name.clone(), out));
        }
        Ok(Folder {
            flag: flag.to_string(),
            dir: dir.to_path_buf(),
            files,
        })
    }

    fn add(&mut self, e: Entry) -> anyhow::Result<()> {
        for other in &self.entries {
            if (e.role == Role::Output || other.role == Role::Output) && e.same_file(other) {
                let what = if e.role == Role::Input || other.role == Role::Input {
                    "the output would overwrite the input"
                } else {
                    "one file cannot hold both"
                };
                return Err(bad(format!(
                    "{} {} and {} {} are the same file: {what}",
                    other.name,
                    other.given.display(),
                    e.name,
                    e.given.display()
                )));
            }
        }
        self.entries.push(e);
        Ok(())
    }
}

/// A planned folder of outputs and the files planned in it (see [`Files::folder`]).
#[derive(Debug)]
pub struct Folder {
    flag: String,
    dir: PathBuf,
    files: Vec<(String, Output)>,
}

impl Folder {
    /// Creates the folder if missing (after the checks, when the command writes).
    pub fn create(&self) -> anyhow::Result<()> {
        create_folder(&self.flag, &self.dir)
    }

    /// The planned file `name`; a name that was not planned is an error of the
    /// program (exit 1), never a file written unchecked.
    pub fn file(&self, name: &str) -> anyhow::Result<&Output> {
        self.files
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, o)| o)
            .ok_or_else(|| {
                anyhow!(
                    "{} {}: {name} was not planned before the run (a bug in airspring)",
                    self.flag,
                    self.dir.display()
                )
            })
    }
}

/// The folder a file path lies in (`.` for a bare name).
fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// The file a path names, with every symbolic link (of the path and of its folders)
/// resolved; for a path that does not exist yet (or a link to one), its resolved
/// folder (which may not exist yet either) joined with its name.
fn resolve(path: &Path) -> io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    // As the kernel does (ELOOP after 40 links).
    for _ in 0..40 {
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = fs::read_link(&p)?;
                p = if target.is_absolute() {
                    target
                } else {
                    folder_of(&p).join(target)
                };
            }
            Ok(_) => return fs::canonicalize(&p),
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                let name = p.file_name().ok_or_else(|| {
                    io::Error::new(io::ErrorKind::InvalidInput, "the path names no file")
                })?;
                return Ok(resolve(folder_of(&p))?.join(name));
            }
            Err(e) => return Err(e),
        }
    }
    Err(io::Error::new(
        io::ErrorKind::InvalidInput,
        "too many levels of symbolic links",
    ))
}

/// What kind of non-regular file a file type is, in words.
fn special_kind(t: &fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    let _ = t;
    "not a regular file"
}

/// The permissions and owner an existing target keeps.
#[derive(Debug, Clone)]
struct Existing {
    permissions: fs::Permissions,
    #[cfg(unix)]
    owner: (u32, u32),
}

/// A file the command will write, checked (see the module documentation).
#[derive(Debug, Clone)]
pub struct Output {
    flag: String,
    /// The path as given: the file written (never a link, see [`Output::plan`]).
    given: PathBuf,
}

impl Output {
    /// Checks that `path` can be written as the output of `flag`.
    pub fn plan(flag: &str, path: &Path) -> anyhow::Result<Self> {
        let refuse = |why: String| bad(format!("{flag} {}: {why}", path.display()));
        let dir = folder_of(path);
        if !dir.is_dir() {
            return Err(refuse(format!(
                "the folder {} does not exist",
                dir.display()
            )));
        }
        match fs::symlink_metadata(path) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = fs::read_link(path)
                    .map(|t| format!(" to {}", t.display()))
                    .unwrap_or_default();
                return Err(refuse(format!(
                    "is a symbolic link{to}; airspring does not write through a link or \
                     replace it (give the path of the file itself, or remove the link)"
                )));
            }
            Ok(m) if m.is_dir() => return Err(refuse("is a folder, not a file".to_string())),
            Ok(m) if !m.is_file() => {
                return Err(refuse(format!(
                    "is {}; airspring writes regular files only and does not write \
                     into or replace others (write to a file and copy it there)",
                    special_kind(&m.file_type())
                )))
            }
            Ok(m) if m.permissions().readonly() => {
                return Err(refuse(
                    "is a read-only file; airspring does not replace it (make it \
                     writable or choose another path)"
                        .to_string(),
                ))
            }
            Ok(_) => {}
            Err(e) if e.kind() == io::ErrorKind::NotFound => {}
            Err(e) => return Err(refuse(format!("cannot inspect it: {e}"))),
        }
        match fs::metadata(dir) {
            Ok(m) if m.permissions().readonly() => {
                return Err(refuse(format!("the folder {} is read-only", dir.display())));
            }
            Ok(_) => {}
            Err(e) => return Err(refuse(format!("cannot inspect its folder: {e}"))),
        }
        // The only sure test of a folder's writability (a read-only file system, ACLs).
        Temp::new(dir, ".airspring-probe", "").map_err(|e| {
            refuse(format!(
                "cannot create a file in the folder {}: {}",
                dir.display(),
                io_reason(&e)
            ))
        })?;
        Ok(Self {
            flag: flag.to_string(),
            given: path.to_path_buf(),
        })
    }

    /// The path as the user gave it.
    pub fn path(&self) -> &Path {
        &self.given
    }

    /// Writes the file with what `fill` produces, then reports `wrote PATH (WHAT)`.
    pub fn write(
        &self,
        what: &str,
        fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
    ) -> anyhow::Result<()> {
        self.write_via_path(what, "", |tmp| {
            let file = fs::OpenOptions::new().write(true).open(tmp)?;
            let mut w = io::BufWriter::new(file);
            fill(&mut w)?;
            let file = w.into_inner().map_err(|e| e.into_error())?;
            file.sync_all()?;
            Ok(())
        })
    }

    /// Writes the file through `draw`, which fills the (empty) temporary file at the
    /// path it is given, ending in `suffix` (a plotting backend picks the format by
    /// the extension); then reports `wrote PATH (WHAT)`.
    pub fn write_via_path(
        &self,
        what: &str,
        suffix: &str,
        draw: impl FnOnce(&Path) -> anyhow::Result<()>,
    ) -> anyhow::Result<()> {
        let tmp = self.temporary(suffix)?;
        draw(tmp.path()).map_err(|e| self.fail(&format!("{e:#}")))?;
        self.commit(tmp, what)
    }

    /// Starts writing the file as a stream (a long run's time history, row by row):
    /// a temporary file beside the target, put in place by [`Pending::commit`] and
    /// removed if dropped uncommitted (a failed run leaves nothing).
    pub fn begin(&self) -> anyhow::Result<Pending<'_>> {
        let tmp = self.temporary("")?;
        let file = tmp
            .as_file()
            .and_then(fs::File::try_clone)
            .map_err(|e| self.fail(&io_reason(&e)))?;
        Ok(Pending {
            output: self,
            tmp,
            writer: io::BufWriter::new(file),
        })
    }

    fn fail(&self, e: &dyn std::fmt::Display) -> anyhow::Error {
        anyhow!(
            "{} {}: cannot write it: {e}",
            self.flag,
            self.given.display()
        )
    }

    fn temporary(&self, suffix: &str) -> anyhow::Result<Temp> {
        Temp::new(folder_of(&self.given), ".airspring-", suffix)
            .map_err(|e| self.fail(&io_reason(&e)))
    }

    /// Puts a filled temporary file in place of the target (keeping an existing
    /// target's permissions) and reports `wrote PATH (WHAT)`.
    fn commit(&self, tmp: Temp, what: &str) -> anyhow::Result<()> {
        // The target may have changed since it was planned.
        let existing = match fs::symlink_metadata(&self.given) {
            Ok(m) if !m.is_file() => {
                let kind = if m.file_type().is_symlink() {
                    "a symbolic link"
                } else {
                    special_kind(&m.file_type())
                };
                return Err(bad(format!(
                    "{} {}: became {kind} while airspring ran; not replaced",
                    self.flag,
                    self.given.display(),
                )));
            }
            Ok(m) => Some(Existing {
                permissions: m.permissions(),
                #[cfg(unix)]
                owner: {
                    use std::os::unix::fs::MetadataExt;
                    (m.uid(), m.gid())
                },
            }),
            Err(_) => None,
        };
        keep_permissions(tmp.path(), existing.as_ref()).map_err(|e| self.fail(&e))?;
        tmp.persist(&self.given)
            .map_err(|e| self.fail(&io_reason(&e)))?;
        note!("wrote {} ({what})", self.given.display());
        Ok(())
    }
}

/// A file being written as a stream (see [`Output::begin`]).
pub struct Pending<'a> {
    output: &'a Output,
    tmp: Temp,
    writer: io::BufWriter<fs::File>,
}

impl Pending<'_> {
    /// Where to write.
    pub fn writer(&mut self) -> &mut io::BufWriter<fs::File> {
        &mut self.writer
    }

    /// Flushes, syncs and puts the file in place; reports `wrote PATH (WHAT)`.
    pub fn commit(self, what: &str) -> anyhow::Result<()> {
        let o = self.output;
        let file = self
            .writer
            .into_inner()
            .map_err(|e| o.fail(&io_reason(e.error())))?;
        file.sync_all().map_err(|e| o.fail(&io_reason(&e)))?;
        o.commit(self.tmp, what)
    }
}

/// The temporary files being written and the folders the run created, so that an
/// interrupted run can remove them ([`remove_unfinished`]). A temporary file is
/// created, renamed into place and removed while this is held, so the list and the
/// folder never disagree.
static UNFINISHED: Mutex<Unfinished> = Mutex::new(Unfinished {
    temporaries: Vec::new(),
    folders: Vec::new(),
});

pub struct Unfinished {
    temporaries: Vec<PathBuf>,
    folders: Vec<PathBuf>,
}

fn unfinished() -> MutexGuard<'static, Unfinished> {
    // A panic elsewhere leaves the lists usable.
    UNFINISHED.lock().unwrap_or_else(|e| e.into_inner())
}

/// Removes every temporary file of an output not yet in place, then every folder
/// the run created that is still empty. The lock is returned held, so that nothing
/// starts another temporary file before the process exits (interruption only).
pub fn remove_unfinished() -> MutexGuard<'static, Unfinished> {
    let mut u = unfinished();
    for p in u.temporaries.drain(..) {
        let _ = fs::remove_file(p);
    }
    for d in u.folders.drain(..).rev() {
        // Fails, as it should, on a folder that holds a finished file.
        let _ = fs::remove_dir(d);
    }
    u
}

/// A temporary file beside an output, registered in [`UNFINISHED`] until it is put
/// in place or removed (on drop).
struct Temp {
    file: Option<tempfile::NamedTempFile>,
}

impl Temp {
    fn new(dir: &Path, prefix: &str, suffix: &str) -> io::Result<Self> {
        let mut u = unfinished();
        let file = tempfile::Builder::new()
            .prefix(prefix)
            .suffix(suffix)
            .tempfile_in(dir)?;
        u.temporaries.push(file.path().to_path_buf());
        Ok(Self { file: Some(file) })
    }

    fn inner(&self) -> io::Result<&tempfile::NamedTempFile> {
        self.file
            .as_ref()
            .ok_or_else(|| io::Error::other("the temporary file is gone"))
    }

    fn path(&self) -> &Path {
        self.file
            .as_ref()
            .map_or(Path::new(""), tempfile::NamedTempFile::path)
    }

    fn as_file(&self) -> io::Result<&fs::File> {
        self.inner().map(tempfile::NamedTempFile::as_file)
    }

    /// Renames it over `target` (removed if that fails).
    fn persist(mut self, target: &Path) -> io::Result<()> {
        let mut u = unfinished();
        let file = self
            .file
            .take()
            .ok_or_else(|| io::Error::other("the temporary file is gone"))?;
        let path = file.path().to_path_buf();
        u.temporaries.retain(|p| *p != path);
        // On failure the returned file is dropped here, which removes it.
        file.persist(target).map(|_| ()).map_err(|e| e.error)
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        if let Some(file) = self.file.take() {
            let mut u = unfinished();
            let path = file.path().to_path_buf();
            drop(file);
            u.temporaries.retain(|p| *p != path);
        }
    }
}

/// Gives the temporary file the existing target's permissions (and owner, where
/// allowed), or the usual mode of a new file, rw-r--r-- (tempfile creates it
/// owner-only).
fn keep_permissions(tmp: &Path, existing: Option<&Existing>) -> io::Result<()> {
    match existing {
        Some(e) => {
            #[cfg(unix)]
            {
                // Only root may give a file away; others keep their own ownership.
                let _ = std::os::unix::fs::chown(tmp, Some(e.owner.0), Some(e.owner.1));
            }
            fs::set_permissions(tmp, e.permissions.clone())
        }
        None => {
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                fs::set_permissions(tmp, fs::Permissions::from_mode(0o644))
            }
            #[cfg(not(unix))]
            Ok(())
        }
    }
}

/// An I/O error without the temporary file's name that tempfile adds.
fn io_reason(e: &io::Error) -> String {
    match e.raw_os_error() {
        Some(code) => io::Error::from_raw_os_error(code).to_string(),
        None => e.kind().to_string(),
    }
}

/// Plans a folder the command writes into (created if missing): it must be a
/// folder, or not exist in a writable folder.
fn plan_folder(flag: &str, dir: &Path) -> anyhow::Result<()> {
    match fs::metadata(dir) {
        Ok(m) if m.is_dir() => Ok(()),
        Ok(_) => Err(bad(format!(
            "{flag} {}: exists and is not a folder",
            dir.display()
        ))),
        Err(_) => Output::plan(flag, dir).map(|_| ()),
    }
}

/// Creates a planned folder (registered, so that an interrupted run removes it if
/// it is still empty).
fn create_folder(flag: &str, dir: &Path) -> anyhow::Result<()> {
    let mut u = unfinished();
    if dir.is_dir() {
        return Ok(());
    }
    fs::create_dir_all(dir)
        .with_context(|| format!("{flag} {}: cannot create the folder", dir.display()))?;
    u.folders.push(dir.to_path_buf());
    Ok(())
}

/// Stdout for a command that prints as it goes: `writeln!(w, …)?` gives an error
/// naming stdout (exit 1) instead of `println!`'s panic.
pub struct Stdout(io::StdoutLock<'static>);

impl Stdout {
    /// Locks stdout for the command.
    pub fn lock() -> Self {
        Self(io::stdout().lock())
    }

    /// What `writeln!` calls; each line is flushed (stdout is line-buffered).
    pub fn write_fmt(&mut self, args: std::fmt::Arguments<'_>) -> anyhow::Result<()> {
        self.0
            .write_fmt(args)
            .and_then(|()| self.0.flush())
            .map_err(|e| anyhow!("cannot write to stdout: {e}"))
    }
}

/// Prints a run's report as `json` (`--json`) or as `table`, once its numbers are
/// known finite or absent (`optional`) on purpose, whichever way it is printed
/// (the parameters were validated).
pub fn print_report(
    json: &serde_json::Value,
    optional: &[&str],
    as_json: bool,
    table: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> anyhow::Result<()> {
    let mut numbers = json.clone();
    if let Some(o) = numbers.as_object_mut() {
        o.remove("parameters");
    }
    crate::finite::json(&numbers, optional)?;
    if as_json {
        let text = serde_json::to_string_pretty(json)?;
        stdout(|w| writeln!(w, "{text}"))
    } else {
        stdout(table)
    }
}
