//! The results table of a sweep: a comment line with the sweep's identity, run count and shard,
//! a header, one CSV record per run (numbers as the shortest text that reads back to the same
//! value); the journal that a running sweep appends to (and a resumed one reads), and the
//! results written in run order.

use crate::number::Row;
use crate::output::OutputFile;
use anyhow::{bail, Context, Result};
use hydrostrut_vehicle::sweep::{Sweep, SweepRow};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// What identifies a results file.
#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    /// The sweep's identity.
    pub id: u64,
    /// Runs of the whole sweep.
    pub runs: usize,
    /// Shard K of N.
    pub shard: (usize, usize),
    /// Column names.
    pub columns: Vec<String>,
}

impl Header {
    fn comment(&self) -> String {
        format!(
            "# hydrostrut sweep {:016x}: {} runs, shard {}/{}",
            self.id, self.runs, self.shard.0, self.shard.1
        )
    }

    /// The header of `text`'s first two lines.
    pub fn parse(first: &str, second: &str, source: &str) -> Result<Self> {
        let bad = || {
            anyhow::anyhow!("{source}: not a hydrostrut sweep file (its first line is `{first}`)")
        };
        let rest = first.strip_prefix("# hydrostrut sweep ").ok_or_else(bad)?;
        let (id, rest) = rest.split_once(": ").ok_or_else(bad)?;
        let (runs, shard) = rest.split_once(" runs, shard ").ok_or_else(bad)?;
        let (k, n) = shard.split_once('/').ok_or_else(bad)?;
        Ok(Self {
            id: u64::from_str_radix(id, 16).map_err(|_| bad())?,
            runs: runs.parse().map_err(|_| bad())?,
            shard: (k.parse().map_err(|_| bad())?, n.parse().map_err(|_| bad())?),
            columns: second.split(',').map(String::from).collect(),
        })
    }
}

/// The column names of a sweep's rows.
pub fn columns(s: &Sweep) -> Vec<String> {
    s.columns()
}

/// A number as the shortest text that reads back to it.
pub fn num(v: f64) -> String {
    let mut r = Row::new(1);
    r.push(v);
    let line = r.line();
    String::from_utf8_lossy(&line[..line.len() - 1]).into_owned()
}

/// One run as text fields.
pub fn record(r: &SweepRow) -> Vec<String> {
    let mut f = vec![r.run.to_string(), r.design.to_string()];
    f.extend(r.factors.iter().map(|&x| num(x)));
    f.push(r.road.clone());
    f.push(num(r.speed_kmh));
    f.push(r.seed.to_string());
    f.push(r.controller.clone());
    f.push(if r.error.is_some() { "failed" } else { "ok" }.into());
    f.push(r.error.clone().unwrap_or_default());
    f.extend(r.charge_pressure_pa.iter().map(|&x| num(x)));
    f.extend(r.metrics.iter().map(|&x| num(x)));
    f
}

/// The status column of records with `factors` factors.
pub fn status_column(columns: &[String]) -> usize {
    columns
        .iter()
        .position(|c| c == "status")
        .unwrap_or(columns.len())
}

/// Where a sweep writing `out` keeps its journal.
pub fn journal_path(out: &Path) -> PathBuf {
    let mut p = out.as_os_str().to_owned();
    p.push(".journal");
    PathBuf::from(p)
}

/// The records of a results file (CSV, or Parquet by its extension), by run index.
pub fn read_records(path: &Path) -> Result<(Header, BTreeMap<usize, Vec<String>>)> {
    if super::parquet::is_parquet(path) {
        return super::parquet::read(path);
    }
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("{}: cannot read", path.display()))?;
    let source = path.display().to_string();
    let mut lines = text.splitn(3, '\n');
    let (first, second) = (lines.next().unwrap_or(""), lines.next().unwrap_or(""));
    let header = Header::parse(first, second, &source)?;
    let body = lines.next().unwrap_or("");
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(false)
        .from_reader(body.as_bytes());
    let mut out = BTreeMap::new();
    for (k, rec) in reader.records().enumerate() {
        let rec = match rec {
            Ok(r) => r,
            // a journal cut off mid-record by an interruption: its last, partial line is dropped
            Err(_) => break,
        };
        if rec.len() != header.columns.len() {
            break;
        }
        let run: usize = rec[0]
            .parse()
            .with_context(|| format!("{source}: row {} has run `{}`", k + 3, &rec[0]))?;
        out.insert(run, rec.iter().map(String::from).collect());
    }
    Ok((header, out))
}

/// The runs a journal holds for this sweep (none when there is no journal).
pub fn read_journal(path: &Path, header: &Header) -> Result<BTreeMap<usize, Vec<String>>> {
    if !path.exists() {
        return Ok(BTreeMap::new());
    }
    let (h, records) = read_records(path)?;
    if h != *header {
        bail!(
            "{}: the journal of another sweep (or shard); remove it to start afresh",
            path.display()
        );
    }
    Ok(records)
}

/// A journal open for appending, each record flushed as it comes.
pub struct Journal {
    file: std::fs::File,
    name: String,
}

fn csv_line(fields: &[String]) -> Result<Vec<u8>> {
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    w.write_record(fields)?;
    w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))
}

impl Journal {
    /// Opens (or creates, with the header) the journal at `path`.
    pub fn open(path: &Path, header: &Header) -> Result<Self> {
        let fresh = !path.exists();
        let mut file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .with_context(|| format!("{}: cannot open the journal", path.display()))?;
        if fresh {
            writeln!(file, "{}", header.comment())?;
            writeln!(file, "{}", header.columns.join(","))?;
        }
        Ok(Self {
            file,
            name: path.display().to_string(),
        })
    }

    /// Appends one record.
    pub fn append(&mut self, record: &[String]) -> Result<()> {
        self.file
            .write_all(&csv_line(record)?)
            .with_context(|| format!("{}: cannot write", self.name))
    }
}

/// Writes the records in run order to `out` (beside it, then renamed into place): Parquet when
/// its name ends in `.parquet`, else CSV.
pub fn write_results<'a>(
    out: &Path,
    header: &Header,
    records: impl Iterator<Item = &'a Vec<String>>,
) -> Result<()> {
    if super::parquet::is_parquet(out) {
        return super::parquet::write(out, header, records);
    }
    let mut f = OutputFile::create(out)?;
    let w = f.writer();
    writeln!(w, "{}", header.comment())?;
    writeln!(w, "{}", header.columns.join(","))?;
    for r in records {
        w.write_all(&csv_line(r)?)?;
    }
    f.commit()
}
