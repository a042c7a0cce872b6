//! `hydrostrut sweep merge`: the shards' results joined into the results of the whole sweep,
//! in run order, by one pass over all of them at once (each in run order, one record of each
//! held): shards of different sweeps, a row of another shard, a run given twice with
//! different results, or a missing run are errors; nothing is sized by a header.

use super::records::{open, Records};
use super::results::Results;
use anyhow::{bail, Result};
use clap::Args;
use std::path::PathBuf;

/// `hydrostrut sweep merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The merged results, `.csv` or `.parquet`.
    #[arg(long)]
    out: PathBuf,
    /// The shards' results files (CSV or Parquet).
    #[arg(required = true)]
    shards: Vec<PathBuf>,
}

pub fn run(a: MergeArgs) -> Result<()> {
    let mut shards: Vec<Records> = Vec::new();
    for path in &a.shards {
        let r = open(path)?;
        if let Some(f) = shards.first() {
            let (f, h) = (f.header(), r.header());
            if (f.id, f.runs, &f.columns) != (h.id, h.runs, &h.columns) {
                bail!(
                    "{}: a shard of another sweep than {}",
                    path.display(),
                    a.shards[0].display()
                );
            }
        }
        shards.push(r);
    }
    let mut header = shards[0].header().clone();
    header.shard = (0, 1);
    // the next record of each shard
    let mut heads: Vec<Option<(usize, Vec<String>)>> = Vec::with_capacity(shards.len());
    for s in shards.iter_mut() {
        heads.push(s.next().transpose()?);
    }
    let mut out = Results::create(&a.out, &header)?;
    let (mut expected, mut missing, mut first_missing) = (0usize, 0usize, Vec::new());
    while let Some(run) = heads.iter().flatten().map(|(r, _)| *r).min() {
        let mut record: Option<(usize, Vec<String>)> = None;
        for (k, h) in heads.iter_mut().enumerate() {
            if h.as_ref().is_some_and(|(r, _)| *r == run) {
                let (_, rec) = h.take().expect("a head");
                if let Some((j, old)) = &record {
                    if *old != rec {
                        bail!(
                            "{}: run {run} differs from the same run in {}",
                            a.shards[k].display(),
                            a.shards[*j].display()
                        );
                    }
                } else {
                    record = Some((k, rec));
                }
                *h = shards[k].next().transpose()?;
            }
        }
        if run > expected {
            missing += run - expected;
            first_missing.extend((expected..run).take(10 - first_missing.len().min(10)));
        }
        expected = run + 1;
        out.push(record.expect("a record of the smallest run").1)?;
    }
    if expected < header.runs {
        missing += header.runs - expected;
        first_missing.extend((expected..header.runs).take(10 - first_missing.len().min(10)));
    }
    if missing > 0 {
        bail!(
            "{missing} of {} runs are in no shard (the first: {first_missing:?}): run the missing shards, then merge",
            header.runs
        );
    }
    out.commit()?;
    say!(
        "{} runs from {} shards: {}",
        header.runs,
        a.shards.len(),
        a.out.display()
    );
    Ok(())
}
