//! The results table of a sweep: a comment line with the sweep's identity, run count and shard,
//! a header, one CSV record per run (numbers as the shortest text that reads back to the same
//! value, an empty cell where a failed run has none), and the checks every record read back
//! passes: its length, its run (in range, in this shard, after the one before) and its numbers.

use crate::number::Row;
use anyhow::{bail, Result};
use hydrostrut_vehicle::sweep::{runner::MAX_RUNS, Sweep, SweepRow};

/// The columns holding text.
pub const TEXT: [&str; 5] = hydrostrut_vehicle::sweep::columns::TEXT_COLUMNS;
/// The columns holding whole numbers.
pub const INTEGER: [&str; 3] = hydrostrut_vehicle::sweep::columns::INTEGER_COLUMNS;

/// What a column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Text.
    Text,
    /// A whole number (never empty).
    Integer,
    /// A number, or empty where a failed run has none.
    Number,
}

/// What the column `name` holds.
pub fn kind(name: &str) -> Kind {
    if TEXT.contains(&name) {
        Kind::Text
    } else if INTEGER.contains(&name) {
        Kind::Integer
    } else {
        Kind::Number
    }
}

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
    /// The first line of a results file.
    pub fn comment(&self) -> String {
        format!(
            "# hydrostrut sweep {:016x}: {} runs, shard {}/{}",
            self.id, self.runs, self.shard.0, self.shard.1
        )
    }

    /// The runs of this shard (counted, never allocated by).
    pub fn shard_runs(&self) -> usize {
        let (k, n) = self.shard;
        self.runs.saturating_sub(k).div_ceil(n)
    }

    /// The header of `text`'s first two lines, checked: a shard `K/N` with `K < N`, at most
    /// [`MAX_RUNS`] runs, the columns of a sweep (`run` first, `status` among them, none empty
    /// or twice).
    pub fn parse(first: &str, second: &str, source: &str) -> Result<Self> {
        let bad = || {
            anyhow::anyhow!("{source}: not a hydrostrut sweep file (its first line is `{first}`)")
        };
        let rest = first.strip_prefix("# hydrostrut sweep ").ok_or_else(bad)?;
        let (id, rest) = rest.split_once(": ").ok_or_else(bad)?;
        let (runs, shard) = rest.split_once(" runs, shard ").ok_or_else(bad)?;
        let (k, n) = shard.split_once('/').ok_or_else(bad)?;
        let h = Self {
            id: u64::from_str_radix(id, 16).map_err(|_| bad())?,
            runs: runs.parse().map_err(|_| bad())?,
            shard: (k.parse().map_err(|_| bad())?, n.parse().map_err(|_| bad())?),
            columns: second.split(',').map(String::from).collect(),
        };
        h.check(source)?;
        Ok(h)
    }

    /// Checks the claims of a header read from `source` before anything is sized by them.
    pub fn check(&self, source: &str) -> Result<()> {
        let (k, n) = self.shard;
        if n == 0 || k >= n {
            bail!("{source}: shard {k}/{n} in its header: expected K/N with 0 <= K < N");
        }
        if self.runs == 0 || self.runs > MAX_RUNS {
            bail!(
                "{source}: {} runs in its header: a sweep has 1 to {MAX_RUNS}",
                self.runs
            );
        }
        let c = &self.columns;
        if c.first().map(String::as_str) != Some("run") || !c.iter().any(|x| x == "status") {
            bail!("{source}: its columns are not a sweep's (`run` first, `status` among them)");
        }
        if let Some((i, x)) = c
            .iter()
            .enumerate()
            .find(|(i, x)| x.is_empty() || c[..*i].contains(x))
        {
            bail!("{source}: column {} (`{x}`) is empty or named twice", i + 1);
        }
        Ok(())
    }

    /// Checks one record of this table: as many cells as columns, its run in range, in this
    /// shard and after `last` (the rows are in run order), every number a number. `row` is
    /// its line (1-based) or position in `source`.
    pub fn check_record(
        &self,
        rec: &[String],
        last: Option<usize>,
        source: &str,
        row: usize,
    ) -> Result<usize> {
        if rec.len() != self.columns.len() {
            bail!(
                "{source}, row {row}: {} cells where the header has {} columns",
                rec.len(),
                self.columns.len()
            );
        }
        let run: usize = rec[0]
            .parse()
            .map_err(|_| anyhow::anyhow!("{source}, row {row}: run `{}` is not a run", rec[0]))?;
        let (k, n) = self.shard;
        if run >= self.runs || run % n != k {
            bail!(
                "{source}, row {row}: run {run} is not a run of shard {k}/{n} of a sweep of {} runs",
                self.runs
            );
        }
        if last.is_some_and(|l| run <= l) {
            bail!(
                "{source}, row {row}: run {run} after run {} (rows are in run order, each once)",
                last.unwrap_or(0)
            );
        }
        check_cells(&self.columns, rec).map_err(|e| anyhow::anyhow!("{source}, row {row}: {e}"))?;
        Ok(run)
    }
}

/// Every cell of `rec` of the kind its column holds.
pub fn check_cells(columns: &[String], rec: &[String]) -> Result<()> {
    for (c, x) in columns.iter().zip(rec) {
        let ok = match kind(c) {
            Kind::Text => true,
            Kind::Integer => x.parse::<i64>().is_ok(),
            Kind::Number => x.is_empty() || x.parse::<f64>().is_ok(),
        };
        if !ok {
            bail!("column {c} holds `{x}`, not a number");
        }
    }
    Ok(())
}

/// The column names of a sweep's rows.
pub fn columns(s: &Sweep) -> Vec<String> {
    s.columns()
}

/// A number as the shortest text that reads back to it; empty for a value a run does not have
/// (NaN).
pub fn num(v: f64) -> String {
    if v.is_nan() {
        return String::new();
    }
    let mut r = Row::new(1);
    r.push(v);
    let line = r.line();
    String::from_utf8_lossy(&line[..line.len() - 1]).into_owned()
}

/// One run as text fields (an error's line breaks as spaces: one record, one line).
pub fn record(r: &SweepRow) -> Vec<String> {
    use hydrostrut_vehicle::sweep::columns::Cell;
    r.cells()
        .into_iter()
        .map(|c| match c {
            Cell::Integer(n) => n.to_string(),
            Cell::Number(x) => num(x),
            Cell::Text(t) => t.replace(['\n', '\r'], " "),
        })
        .collect()
}

/// The status column of records with `factors` factors.
pub fn status_column(columns: &[String]) -> usize {
    columns
        .iter()
        .position(|c| c == "status")
        .unwrap_or(columns.len())
}

/// One CSV record, its line ended.
pub fn csv_line(fields: &[String]) -> Result<Vec<u8>> {
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    w.write_record(fields)?;
    w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))
}

/// The fields of one CSV line (without its line end).
pub fn csv_fields(line: &[u8]) -> Result<Vec<String>> {
    let mut r = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(line);
    match r.records().next() {
        Some(Ok(rec)) => Ok(rec.iter().map(String::from).collect()),
        Some(Err(e)) => bail!("{e}"),
        None => Ok(vec![String::new()]),
    }
}
