//! Design studies: many quarter-car runs over a design of the configuration's parameters.
//!
//! - [`spec`]: the sweep specification (TOML);
//! - [`design`]: its points, a full grid or a Latin hypercube;
//! - [`runner`]: [`Sweep`], run `i` from its index alone, failures recorded as rows;
//! - [`execute`]: runs on every core (rayon), rows to a callback as they finish;
//! - [`pareto`]: the non-dominated designs of two objectives;
//! - `load` (feature `io`): a sweep from its files, and its identity.

pub mod design;
#[cfg(feature = "io")]
pub mod load;
pub mod pareto;
pub mod runner;
pub mod spec;

pub use runner::{Sweep, SweepRow};

use rayon::prelude::*;

/// Runs `indices` of `sweep` on `threads` threads (0: every core), handing each row to `row`
/// as it finishes (in no particular order) on the calling thread; `row` returns `false` to stop
/// (runs already started finish and are handed over).
pub fn execute(
    sweep: &Sweep,
    indices: &[usize],
    threads: usize,
    mut row: impl FnMut(SweepRow) -> bool,
) -> Result<(), String> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| e.to_string())?;
    let stop = std::sync::atomic::AtomicBool::new(false);
    let (tx, rx) = std::sync::mpsc::channel::<SweepRow>();
    std::thread::scope(|scope| {
        let stop = &stop;
        scope.spawn(move || {
            pool.install(|| {
                indices.par_iter().for_each_with(tx, |tx, &i| {
                    if !stop.load(std::sync::atomic::Ordering::Relaxed) {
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
