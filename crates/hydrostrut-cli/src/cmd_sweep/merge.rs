//! `hydrostrut sweep merge`: the shards' results joined into the results of the whole sweep,
//! in run order; shards of different sweeps, a run given twice with different results, or a
//! missing run are errors.

use super::table::{read_records, write_results, Header};
use anyhow::{bail, Result};
use clap::Args;
use std::collections::BTreeMap;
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
    let mut all: BTreeMap<usize, Vec<String>> = BTreeMap::new();
    let mut first: Option<Header> = None;
    for path in &a.shards {
        let (h, records) = read_records(path)?;
        if let Some(f) = &first {
            if (f.id, f.runs, &f.columns) != (h.id, h.runs, &h.columns) {
                bail!(
                    "{}: a shard of another sweep than {}",
                    path.display(),
                    a.shards[0].display()
                );
            }
        }
        for (run, r) in records {
            if let Some(old) = all.get(&run) {
                if *old != r {
                    bail!(
                        "{}: run {run} differs from the same run in an earlier shard",
                        path.display()
                    );
                }
            }
            all.insert(run, r);
        }
        first.get_or_insert(h);
    }
    let Some(mut header) = first else {
        bail!("no shards")
    };
    let missing: Vec<usize> = (0..header.runs).filter(|i| !all.contains_key(i)).collect();
    if !missing.is_empty() {
        bail!(
            "{} of {} runs are in no shard (the first: {:?}): run the missing shards, then merge",
            missing.len(),
            header.runs,
            &missing[..missing.len().min(10)]
        );
    }
    header.shard = (0, 1);
    write_results(&a.out, &header, all.values())?;
    println!(
        "{} runs from {} shards: {}",
        all.len(),
        a.shards.len(),
        a.out.display()
    );
    Ok(())
}
