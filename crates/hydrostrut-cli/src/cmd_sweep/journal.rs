//! The journal a running sweep appends each finished run to, so that an interrupted sweep
//! resumes, and from which the results are written in run order at the end.
//!
//! Its first two lines are the results table's header (written beside and renamed into
//! place, so that a journal is never seen without them); then one line per run: the run's CSV
//! record, a comma, and the FNV-1a hash of the record's bytes as 16 hex digits. A record proves
//! itself whole by its hash: one cut short by a full disk, a file-size limit or a crash is
//! dropped (and its run done again), and the file is cut back to its last whole record before
//! anything is appended. The runs done are indexed by the byte offset of their record (8
//! bytes a run of the shard), so that memory does not grow with the records.

use super::table::{csv_fields, csv_line, Header};
use anyhow::{bail, Context, Result};
use hydrostrut_vehicle::sweep::load::fnv1a_bytes;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// The most runs one shard may hold (its index: 8 bytes a run).
pub const MAX_SHARD_RUNS: usize = 10_000_000;

const NOT_DONE: u64 = u64::MAX;

/// Where a sweep writing `out` keeps its journal.
pub fn path_beside(out: &Path) -> PathBuf {
    let mut p = out.as_os_str().to_owned();
    p.push(".journal");
    PathBuf::from(p)
}

/// A record line: the CSV record, a comma, its hash, a line end.
pub fn line(record: &[String]) -> Result<Vec<u8>> {
    let mut l = csv_line(record)?;
    l.pop(); // the line end
    let h = fnv1a_bytes(&l);
    l.extend_from_slice(format!(",{h:016x}\n").as_bytes());
    Ok(l)
}

/// The record of a line (without its line end) when its hash proves it whole.
pub fn whole(line: &[u8]) -> Option<Vec<String>> {
    let comma = line.iter().rposition(|&b| b == b',')?;
    let (body, hash) = (&line[..comma], &line[comma + 1..]);
    let h = u64::from_str_radix(std::str::from_utf8(hash).ok()?, 16).ok()?;
    if hash.len() != 16 || h != fnv1a_bytes(body) {
        return None;
    }
    csv_fields(body).ok()
}

/// An open journal: the file, its header, and where each run's record starts.
pub struct Journal {
    file: File,
    path: PathBuf,
    header: Header,
    offsets: Vec<u64>,
    end: u64,
    resumed: usize,
}

impl Journal {
    /// Opens the journal at `path` for the sweep of `header`, creating it when there is none
    /// (or only a header cut short at its creation); a journal of another sweep or shard is
    /// refused. Torn records are dropped and the file cut back to the last whole one.
    pub fn open(path: &Path, header: &Header) -> Result<Self> {
        let name = path.display().to_string();
        let count = header.shard_runs();
        if count > MAX_SHARD_RUNS {
            bail!(
                "shard {}/{} has {count} runs, at most {MAX_SHARD_RUNS}: split the sweep into more shards (--shard K/N)",
                header.shard.0,
                header.shard.1
            );
        }
        let head = format!("{}\n{}\n", header.comment(), header.columns.join(","));
        let existing = match File::open(path) {
            Ok(f) => Some(f),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
            Err(e) => return Err(e).with_context(|| format!("{name}: cannot open the journal")),
        };
        let mut offsets = vec![NOT_DONE; count];
        let mut end = head.len() as u64;
        let mut fresh = true;
        if let Some(f) = existing {
            let mut r = BufReader::new(f);
            let mut first = Vec::new();
            r.by_ref().take(head.len() as u64).read_to_end(&mut first)?;
            if first.as_slice() != head.as_bytes() {
                // a header cut short at the journal's creation is this sweep's, and replaced;
                // anything else is another sweep's, and kept
                if !head.as_bytes().starts_with(&first) {
                    bail!(
                        "{name}: the journal of another sweep (or shard, or of the same spec before its files changed); remove it to start afresh"
                    );
                }
            } else {
                fresh = false;
                r.seek(SeekFrom::Start(end))?;
                let (k, n) = header.shard;
                let mut buf = Vec::new();
                let mut at = end;
                loop {
                    buf.clear();
                    let got = r.read_until(b'\n', &mut buf)?;
                    if got == 0 {
                        break;
                    }
                    let start = at;
                    at += got as u64;
                    if buf.last() != Some(&b'\n') {
                        break; // the last line, cut short
                    }
                    let Some(rec) = whole(&buf[..buf.len() - 1]) else {
                        continue;
                    };
                    let run = rec.first().and_then(|r| r.parse::<usize>().ok());
                    let ok = rec.len() == header.columns.len()
                        && run.is_some_and(|i| i < header.runs && i % n == k)
                        && super::table::check_cells(&header.columns, &rec).is_ok();
                    if let (true, Some(i)) = (ok, run) {
                        let slot = &mut offsets[(i - k) / n];
                        if *slot == NOT_DONE {
                            *slot = start;
                        }
                        end = at;
                    }
                }
            }
        }
        if fresh {
            // the header beside, then renamed into place: never a journal without it
            let tmp = crate::output::temp_beside(path)?;
            crate::output::register(&tmp);
            let written =
                std::fs::write(&tmp, head.as_bytes()).and_then(|_| std::fs::rename(&tmp, path));
            let _ = std::fs::remove_file(&tmp);
            crate::output::unregister(&tmp);
            written.with_context(|| format!("{name}: cannot create the journal"))?;
        }
        let file = OpenOptions::new()
            .read(true)
            .write(true)
            .open(path)
            .with_context(|| format!("{name}: cannot open the journal"))?;
        // whatever follows the last whole record goes before anything is appended
        file.set_len(end)
            .with_context(|| format!("{name}: cannot cut back the journal"))?;
        let resumed = offsets.iter().filter(|&&o| o != NOT_DONE).count();
        Ok(Self {
            file,
            path: path.to_path_buf(),
            header: header.clone(),
            offsets,
            end,
            resumed,
        })
    }

    /// Runs the journal held when it was opened.
    pub fn resumed(&self) -> usize {
        self.resumed
    }

    /// The runs of the shard done now, one bit each (run `k + j n` is bit `j`).
    pub fn done_set(&self) -> Done {
        let mut bits = vec![0u64; self.offsets.len().div_ceil(64)];
        for (j, &o) in self.offsets.iter().enumerate() {
            if o != NOT_DONE {
                bits[j / 64] |= 1 << (j % 64);
            }
        }
        Done {
            bits,
            shard: self.header.shard,
        }
    }

    /// Runs of the shard done.
    pub fn count(&self) -> usize {
        self.offsets.iter().filter(|&&o| o != NOT_DONE).count()
    }

    /// Appends run `run`'s record (one write of one line).
    pub fn append(&mut self, run: usize, record: &[String]) -> Result<()> {
        let l = line(record)?;
        self.file.seek(SeekFrom::Start(self.end))?;
        self.file
            .write_all(&l)
            .with_context(|| format!("{}: cannot write", self.path.display()))?;
        let (k, n) = self.header.shard;
        self.offsets[(run - k) / n] = self.end;
        self.end += l.len() as u64;
        Ok(())
    }

    /// The records of the runs done, in run order, each proved whole again as it is read.
    pub fn records(&self) -> impl Iterator<Item = Result<Vec<String>>> + '_ {
        let mut buf = Vec::new();
        self.offsets
            .iter()
            .filter(|&&o| o != NOT_DONE)
            .map(move |&o| {
                buf.clear();
                let mut r = BufReader::with_capacity(4096, &self.file);
                r.seek(SeekFrom::Start(o))?;
                r.read_until(b'\n', &mut buf)?;
                let body = buf.strip_suffix(b"\n").unwrap_or(&buf);
                whole(body).with_context(|| {
                    format!(
                        "{}: the record at byte {o} changed on disk while the sweep ran",
                        self.path.display()
                    )
                })
            })
    }

    /// Removes the journal.
    pub fn remove(self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

/// The runs of a shard that a journal held, one bit a run.
pub struct Done {
    bits: Vec<u64>,
    shard: (usize, usize),
}

impl Done {
    /// Whether run `i` is done (a run of another shard never is).
    pub fn contains(&self, i: usize) -> bool {
        let (k, n) = self.shard;
        if i < k || (i - k) % n != 0 {
            return false;
        }
        let j = (i - k) / n;
        self.bits
            .get(j / 64)
            .is_some_and(|w| w & (1 << (j % 64)) != 0)
    }
}
