//! Design studies: many quarter-car or full-vehicle runs over a design of the configuration's
//! parameters.
//!
//! - [`spec`]: the sweep specification (TOML);
//! - [`vehicle`]: what a sweep runs, the quarter car or the full vehicle (and its manoeuvre);
//! - [`columns`]: the metrics by name and a row's cells in column order;
//! - [`design`]: its points, a full grid or a Latin hypercube;
//! - [`runner`]: [`Sweep`], run `i` from its index alone, failures recorded as rows;
//! - [`execute`]: runs on every core (rayon), rows to a callback as they finish;
//! - [`pareto`]: the non-dominated designs of two objectives;
//! - `load` (feature `io`): a sweep from its files, and its identity.

pub mod columns;
pub mod design;
#[cfg(feature = "io")]
pub mod load;
pub mod pareto;
pub mod runner;
pub mod spec;
pub mod vehicle;

pub use runner::{Sweep, SweepRow};
pub use vehicle::SweepVehicle;

use rayon::prelude::*;

/// The most threads [`execute`] starts.
pub const MAX_THREADS: usize = 1024;

/// Runs shard `k` of `n` of `sweep` (runs `i` with `i mod n = k`) but those `skip` names, on
/// `threads` threads (0: every core; never more than runs to do, at most [`MAX_THREADS`]),
/// handing each row to `row` as it finishes (in no particular order) on the calling thread;
/// `row` returns `false` to stop (runs already started finish and are handed over). Nothing
/// is allocated per run beyond the row.
pub fn execute(
    sweep: &Sweep,
    (k, n): (usize, usize),
    skip: impl Fn(usize) -> bool + Sync,
    threads: usize,
    mut row: impl FnMut(SweepRow) -> bool,
) -> Result<(), String> {
    if n == 0 || k >= n {
        return Err(format!("shard {k}/{n}: expected 0 <= K < N"));
    }
    if threads > MAX_THREADS {
        return Err(format!("threads = {threads}: at most {MAX_THREADS}"));
    }
    let count = sweep.len().saturating_sub(k).div_ceil(n);
    let threads = if threads == 0 {
        std::thread::available_parallelism().map_or(1, |t| t.get())
    } else {
        threads
    }
    .clamp(1, count.max(1));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| e.to_string())?;
    let stop = std::sync::atomic::AtomicBool::new(false);
    let (tx, rx) = std::sync::mpsc::channel::<SweepRow>();
    std::thread::scope(|scope| {
        let (stop, skip) = (&stop, &skip);
        scope.spawn(move || {
            pool.install(|| {
                (0..count).into_par_iter().for_each_with(tx, |tx, j| {
                    let i = k + j * n;
                    if !skip(i) && !stop.load(std::sync::atomic::Ordering::Relaxed) {
                        let _ = tx.send(sweep.run(i));
                    }
                })
            })
        });
        for r in rx {
            if !row(r) {
                stop.store(true, std::sync::atomic::Ordering::Relaxed);
            }
        }
    });
    Ok(())
}
