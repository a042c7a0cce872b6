//! Output files that never clobber what they write into.
//!
//! - A regular file (or one that does not exist yet) is written to a temporary file beside it
//!   and renamed into place only when complete: it is either the old or the whole new file.
//! - A symbolic link is followed: its target is written (the temporary file beside the target),
//!   so the link stays a link.
//! - A device or FIFO is written directly (a rename would replace the device node).
//! - `-` is standard output.
//!
//! Temporary files are removed when writing fails, when the rename fails, and on SIGINT,
//! SIGTERM and SIGHUP ([`install_signal_cleanup`]).

use crate::number::Row;
use anyhow::{Context, Result};
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Temporary files being written, removed by the signal handler.
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Marks `temp` for removal by the signal handler until [`unregister`].
pub fn register(temp: &Path) {
    if let Ok(mut t) = TEMPORARIES.lock() {
        t.push(temp.to_path_buf());
    }
}

/// Ends [`register`].
pub fn unregister(temp: &Path) {
    if let Ok(mut t) = TEMPORARIES.lock() {
        t.retain(|p| p != temp);
    }
}

/// Folders made for an output, removed by the signal handler when they are still empty.
static MADE_FOLDERS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn remove_temporary(p: &Path) {
    if p.is_dir() {
        let _ = std::fs::remove_dir_all(p);
    } else {
        let _ = std::fs::remove_file(p);
    }
}

/// Removes every temporary file (and staging folder) being written and every folder made for
/// them that is still empty, and exits with 130 on SIGINT, SIGTERM or SIGHUP. A set of outputs
/// being moved into place ([`Staging::commit`]) is moved whole first: the handler waits for it.
pub fn install_signal_cleanup() {
    let _ = ctrlc::set_handler(|| {
        if let Ok(t) = TEMPORARIES.lock() {
            for p in t.iter() {
                remove_temporary(p);
            }
        }
        if let Ok(d) = MADE_FOLDERS.lock() {
            for p in d.iter() {
                let _ = std::fs::remove_dir(p);
            }
        }
        eprintln!("interrupted: no output was left half-written");
        std::process::exit(130);
    });
}

/// Where an output goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Destination {
    /// Standard output (`-`).
    Stdout,
    /// A device or FIFO, written directly.
    Direct(PathBuf),
    /// A regular file (existing or not), replaced by a rename; the path has its links resolved.
    Replace(PathBuf),
}

/// Follows `path` through symbolic links to the file they name (which may not exist yet).
fn resolve_links(path: &Path) -> Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&p)
                    .with_context(|| format!("{}: cannot read the link", p.display()))?;
                p = match p.parent() {
                    Some(dir) if target.is_relative() => dir.join(target),
                    _ => target,
                };
            }
            _ => return Ok(p),
        }
    }
    anyhow::bail!("{}: too many levels of symbolic links", path.display())
}

/// Where `target` goes; its folder must exist.
pub fn destination(target: &Path) -> Result<Destination> {
    if target.as_os_str() == "-" {
        return Ok(Destination::Stdout);
    }
    let real = resolve_links(target)?;
    if let Ok(m) = std::fs::metadata(&real) {
        if m.is_dir() {
            anyhow::bail!("{}: is a directory", target.display());
        }
        if !m.is_file() {
            return Ok(Destination::Direct(real));
        }
    }
    let dir = real
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !dir.is_dir() {
        anyhow::bail!(
            "{}: the directory {} does not exist",
            target.display(),
            dir.display()
        );
    }
    Ok(Destination::Replace(real))
}

/// Removes the temporary files (`.tmp-PID-...`) in `dir` of processes that no longer run,
/// left by a kill that no handler sees (SIGKILL, a power cut). Only where the process table
/// can be read (`/proc`); elsewhere they are left.
pub fn clean_stale(dir: &Path) {
    let proc = Path::new("/proc/self");
    if !proc.exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let Some(rest) = name.to_str().and_then(|n| n.strip_prefix(".tmp-")) else {
            continue;
        };
        let Some(pid) = rest.split('-').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if pid != std::process::id() && !Path::new("/proc").join(pid.to_string()).exists() {
            remove_temporary(&e.path());
        }
    }
}

/// A temporary file name beside `real` that keeps its extension (plot backends choose the
/// format by it); stale ones of dead processes there are removed first.
pub fn temp_beside(real: &Path) -> Result<PathBuf> {
    let name = real
        .file_name()
        .with_context(|| format!("{}: not a file name", real.display()))?;
    let dir = real
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    clean_stale(dir);
    Ok(dir.join(format!(
        ".tmp-{}-{}",
        std::process::id(),
        name.to_string_lossy()
    )))
}

enum Sink {
    Stdout(BufWriter<std::io::Stdout>),
    File(BufWriter<File>),
}

/// A sink whose errors name the output.
struct Named {
    name: String,
    sink: Sink,
}

impl Named {
    fn name_error(&self, e: std::io::Error) -> std::io::Error {
        std::io::Error::new(e.kind(), format!("{}: {e}", self.name))
    }
}

impl Write for Named {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.sink {
            Sink::Stdout(w) => w.write(buf),
            Sink::File(w) => w.write(buf),
        }
        .map_err(|e| self.name_error(e))
    }
    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.sink {
            Sink::Stdout(w) => w.flush(),
            Sink::File(w) => w.flush(),
        }
        .map_err(|e| self.name_error(e))
    }
}

/// An output being written; [`OutputFile::commit`] completes it, dropping it uncommitted
/// removes any temporary file.
pub struct OutputFile {
    target: PathBuf,
    destination: Destination,
    temp: Option<PathBuf>,
    writer: Option<Named>,
}

impl OutputFile {
    /// Starts writing `target` (see the module docs).
    pub fn create(target: &Path) -> Result<Self> {
        let destination = destination(target)?;
        let (temp, sink) = match &destination {
            Destination::Stdout => (None, Sink::Stdout(BufWriter::new(std::io::stdout()))),
            Destination::Direct(p) => {
                let f = OpenOptions::new()
                    .write(true)
                    .open(p)
                    .with_context(|| format!("{}: cannot open", target.display()))?;
                (None, Sink::File(BufWriter::new(f)))
            }
            Destination::Replace(real) => {
                let temp = temp_beside(real)?;
                register(&temp);
                let f = File::create(&temp).with_context(|| {
                    unregister(&temp);
                    format!("{}: cannot create", temp.display())
                })?;
                (Some(temp), Sink::File(BufWriter::new(f)))
            }
        };
        Ok(Self {
            target: target.to_path_buf(),
            destination,
            temp,
            writer: Some(Named {
                name: target.display().to_string(),
                sink,
            }),
        })
    }

    /// The writer.
    pub fn writer(&mut self) -> &mut impl Write {
        self.writer.as_mut().expect("not yet committed")
    }

    /// Flushes, and renames a replaced file into place.
    pub fn commit(mut self) -> Result<()> {
        let mut w = self.writer.take().expect("not yet committed");
        w.flush()
            .with_context(|| format!("{}: cannot write", self.target.display()))?;
        if let Sink::File(f) = &w.sink {
            if self.temp.is_some() {
                f.get_ref().sync_all().ok();
            }
        }
        drop(w);
        if let (Destination::Replace(real), Some(temp)) = (&self.destination, &self.temp) {
            let moved = std::fs::rename(temp, real);
            let _ = std::fs::remove_file(temp); // gone already after a successful rename
            unregister(temp);
            moved.with_context(|| format!("{}: cannot move into place", self.target.display()))?;
        }
        self.temp = None;
        Ok(())
    }
}

impl Drop for OutputFile {
    fn drop(&mut self) {
        self.writer = None;
        if let Some(temp) = self.temp.take() {
            let _ = std::fs::remove_file(&temp);
            unregister(&temp);
        }
    }
}

/// A file that a library writes by path (a plot): written to a temporary path beside the real
/// target (or the target itself for standard output, a device or a FIFO, through a temporary
/// copy), then moved or copied into place by [`PathOutput::commit`].
pub struct PathOutput {
    target: PathBuf,
    destination: Destination,
    temp: PathBuf,
    done: bool,
}

impl PathOutput {
    /// Prepares writing `target`.
    pub fn create(target: &Path) -> Result<Self> {
        let destination = destination(target)?;
        let temp = match &destination {
            Destination::Replace(real) => temp_beside(real)?,
            _ => std::env::temp_dir().join(format!(
                ".tmp-{}-{}",
                std::process::id(),
                target
                    .file_name()
                    .map(|n| n.to_string_lossy().to_string())
                    .unwrap_or_else(|| "out".into())
            )),
        };
        register(&temp);
        Ok(Self {
            target: target.to_path_buf(),
            destination,
            temp,
            done: false,
        })
    }

    /// The path to write to.
    pub fn path(&self) -> &Path {
        &self.temp
    }

    /// Moves (or copies) the written file into place.
    pub fn commit(mut self) -> Result<()> {
        let result = match &self.destination {
            Destination::Replace(real) => std::fs::rename(&self.temp, real).map_err(Into::into),
            Destination::Direct(_) | Destination::Stdout => {
                let bytes = std::fs::read(&self.temp)?;
                let mut out = OutputFile::create(&self.target)?;
                out.writer().write_all(&bytes)?;
                out.commit()
            }
        };
        self.done = true;
        let _ = std::fs::remove_file(&self.temp);
        unregister(&self.temp);
        result.with_context(|| format!("{}: cannot move into place", self.target.display()))
    }
}

impl Drop for PathOutput {
    fn drop(&mut self) {
        if !self.done {
            let _ = std::fs::remove_file(&self.temp);
            unregister(&self.temp);
        }
    }
}

/// Writes a CSV with `header` and `rows` (see [`OutputFile`]).
pub fn write_csv(path: &Path, header: &[&str], rows: impl Iterator<Item = Vec<f64>>) -> Result<()> {
    let mut f = OutputFile::create(path)?;
    {
        let w = f.writer();
        writeln!(w, "{}", header.join(","))?;
        let mut line = Row::new(header.len());
        for row in rows {
            line.clear();
            for v in row {
                line.push(v);
            }
            w.write_all(line.line())?;
        }
    }
    f.commit()
}

/// The outputs of one run written into a staging folder inside their folder, and moved into
/// place together by [`Staging::commit`] (the signal handler waits for the move), so that a
/// folder never holds one run's history beside another's metrics. The folder is made when
/// missing and removed again, if still empty, when the run fails.
pub struct Staging {
    dir: PathBuf,
    stage: PathBuf,
    made: bool,
    done: bool,
}

impl Staging {
    /// Starts the outputs of `dir`.
    pub fn create(dir: &Path) -> Result<Self> {
        let made = !dir.exists();
        std::fs::create_dir_all(dir)
            .with_context(|| format!("{}: cannot create", dir.display()))?;
        if made {
            if let Ok(mut d) = MADE_FOLDERS.lock() {
                d.push(dir.to_path_buf());
            }
        }
        clean_stale(dir);
        let stage = dir.join(format!(".tmp-{}-run", std::process::id()));
        register(&stage);
        let s = Self {
            dir: dir.to_path_buf(),
            stage,
            made,
            done: false,
        };
        std::fs::create_dir_all(&s.stage)
            .with_context(|| format!("{}: cannot create", s.stage.display()))?;
        Ok(s)
    }

    /// Where the output `name` is written until the commit.
    pub fn path(&self, name: &str) -> PathBuf {
        self.stage.join(name)
    }

    /// Moves every staged output into the folder, the signal handler held off meanwhile.
    pub fn commit(mut self) -> Result<()> {
        let mut names: Vec<PathBuf> = std::fs::read_dir(&self.stage)?
            .map(|e| e.map(|e| e.path()))
            .collect::<std::io::Result<_>>()?;
        names.sort();
        let guard = TEMPORARIES.lock();
        let mut result = Ok(());
        for p in &names {
            if let Some(name) = p.file_name() {
                if let Err(e) = std::fs::rename(p, self.dir.join(name)) {
                    result = Err(e).with_context(|| {
                        format!("{}: cannot move into place", self.dir.join(name).display())
                    });
                    break;
                }
            }
        }
        let _ = std::fs::remove_dir_all(&self.stage);
        if let Ok(mut t) = guard {
            t.retain(|p| *p != self.stage);
        }
        self.done = true;
        self.forget_made();
        result
    }

    fn forget_made(&self) {
        if let Ok(mut d) = MADE_FOLDERS.lock() {
            d.retain(|p| *p != self.dir);
        }
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.done {
            let _ = std::fs::remove_dir_all(&self.stage);
            unregister(&self.stage);
            if self.made {
                let _ = std::fs::remove_dir(&self.dir);
            }
            self.forget_made();
        }
    }
}
