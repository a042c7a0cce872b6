//! Writing a results table: CSV, or Parquet by the extension, begun before the first run (so
//! that a folder, a missing directory or a full device is known before any work is done) and
//! completed by one rename (see [`crate::output`]), one record after the other.

use super::parquet;
use super::table::{csv_line, Header};
use crate::output::{Destination, OutputFile};
use anyhow::Result;
use std::io::Write;
use std::path::Path;

/// A results table being written.
pub enum Results {
    /// CSV.
    Csv(OutputFile),
    /// Parquet.
    Parquet(Box<parquet::Writer>),
}

impl Results {
    /// Starts `out` with `header`; the header of a CSV is written through at once.
    pub fn create(out: &Path, header: &Header) -> Result<Self> {
        make_folder(out)?;
        if parquet::is_parquet(out) {
            return Ok(Self::Parquet(Box::new(parquet::Writer::create(
                out, header,
            )?)));
        }
        let mut f = OutputFile::create(out)?;
        let w = f.writer();
        writeln!(w, "{}", header.comment())?;
        writeln!(w, "{}", header.columns.join(","))?;
        w.flush()?;
        Ok(Self::Csv(f))
    }

    /// Adds one record.
    pub fn push(&mut self, rec: Vec<String>) -> Result<()> {
        match self {
            Self::Csv(f) => Ok(f.writer().write_all(&csv_line(&rec)?)?),
            Self::Parquet(w) => w.push(rec),
        }
    }

    /// Completes the table.
    pub fn commit(self) -> Result<()> {
        match self {
            Self::Csv(f) => f.commit(),
            Self::Parquet(w) => w.commit(),
        }
    }
}

/// Whether `out` is a file a rename replaces (not standard output, a device or a FIFO).
pub fn is_regular(out: &Path) -> bool {
    matches!(crate::output::destination(out), Ok(Destination::Replace(_)))
}

/// Makes the missing folder of `out` (`study/` of `--out study/results.csv`); a link is left
/// to its target, which must have a folder.
fn make_folder(out: &Path) -> Result<()> {
    let is_link = std::fs::symlink_metadata(out).is_ok_and(|m| m.file_type().is_symlink());
    if out.as_os_str() == "-" || is_link {
        return Ok(());
    }
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        if !dir.exists() {
            std::fs::create_dir_all(dir).map_err(|e| {
                anyhow::anyhow!(
                    "{}: cannot make its folder {}: {e}",
                    out.display(),
                    dir.display()
                )
            })?;
        }
    }
    Ok(())
}
