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
