//! Output files that are either complete or absent: written to a temporary file beside the
//! target and renamed into place only when complete.

use anyhow::{Context, Result};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// A file being written; [`AtomicFile::commit`] moves it into place, dropping it removes it.
pub struct AtomicFile {
    target: PathBuf,
    temp: PathBuf,
    writer: Option<BufWriter<File>>,
}

impl AtomicFile {
    /// Starts writing `target` (through a temporary file in the same directory).
    pub fn create(target: &Path) -> Result<Self> {
        let temp = temp_path(target)?;
        let file =
            File::create(&temp).with_context(|| format!("{}: cannot create", temp.display()))?;
        Ok(Self {
            target: target.to_path_buf(),
            temp,
            writer: Some(BufWriter::new(file)),
        })
    }

    /// The writer.
    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.writer.as_mut().expect("not yet committed")
    }

    /// Flushes and renames the file into place.
    pub fn commit(mut self) -> Result<()> {
        let mut w = self.writer.take().expect("not yet committed");
        w.flush()
            .with_context(|| format!("{}: cannot write", self.temp.display()))?;
        w.get_ref().sync_all().ok();
        drop(w);
        std::fs::rename(&self.temp, &self.target)
            .with_context(|| format!("{}: cannot move into place", self.target.display()))?;
        Ok(())
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.writer.is_some() {
            self.writer = None;
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

/// A temporary file name beside `target` that keeps its extension (plot backends choose the
/// format by it); the directory must exist.
pub fn temp_path(target: &Path) -> Result<PathBuf> {
    let dir = target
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
    let name = target
        .file_name()
        .with_context(|| format!("{}: not a file name", target.display()))?;
    Ok(dir.join(format!(
        ".tmp-{}-{}",
        std::process::id(),
        name.to_string_lossy()
    )))
}

/// Formats a number for CSV: the shortest representation that reads back to the same value.
pub fn num(v: f64) -> String {
    format!("{v}")
}

/// Writes a CSV with `header` and `rows` atomically.
pub fn write_csv(path: &Path, header: &[&str], rows: impl Iterator<Item = Vec<f64>>) -> Result<()> {
    let mut f = AtomicFile::create(path)?;
    {
        let w = f.writer();
        writeln!(w, "{}", header.join(","))?;
        for row in rows {
            let line: Vec<String> = row.iter().map(|v| num(*v)).collect();
            writeln!(w, "{}", line.join(","))?;
        }
    }
    f.commit()
}
