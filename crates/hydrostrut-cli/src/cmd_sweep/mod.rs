//! `hydrostrut sweep`: a design study of the quarter car on every core. The runs come from
//! `hydrostrut_vehicle::sweep`; this reads the spec and its files, keeps a journal so that an
//! interrupted sweep resumes, splits it into shards, merges them, and writes the results and the
//! Pareto fronts.

mod journal;
mod merge;
mod pareto;
mod parquet;
mod records;
mod results;
mod summary;
mod table;

use anyhow::{bail, Result};
use clap::{Args, Subcommand};
use hydrostrut_vehicle::sweep::{execute, Sweep};
use std::path::{Path, PathBuf};

/// `hydrostrut sweep ...`.
#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SweepArgs {
    #[command(subcommand)]
    command: Option<SweepCommand>,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Subcommand, Debug)]
enum SweepCommand {
    /// Join the result files of the shards of one sweep into one, in run order.
    Merge(merge::MergeArgs),
    /// The non-dominated designs of a results file: plots and a table.
    Pareto(pareto::ParetoArgs),
    /// Means of the metrics by groups of runs (`--by controller,road`): a Markdown table.
    Summary(summary::SummaryArgs),
    /// Runs per second of the quarter car on the full strut on every core.
    Bench(BenchArgs),
}

/// Running a sweep.
#[derive(Args, Debug)]
struct RunArgs {
    /// The sweep specification (TOML).
    #[arg(long)]
    spec: Option<PathBuf>,
    /// Results, `.csv` or `.parquet`: one row per run with every factor and metric.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Run only shard K of N (runs i with i mod N = K, K from 0), as a job array does.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Threads (0, the default: every core; at most 1024, never more than runs to do).
    #[arg(long, default_value_t = 0, value_parser = threads)]
    threads: usize,
    /// Skip the Pareto plots and table written beside the results.
    #[arg(long)]
    no_pareto: bool,
}

/// `hydrostrut sweep bench`.
#[derive(Args, Debug)]
struct BenchArgs {
    /// Runs.
    #[arg(long, default_value_t = 16)]
    runs: usize,
    /// Simulated time of each run, s.
    #[arg(long, default_value_t = 60.0)]
    duration: f64,
    /// Threads (0, the default: every core; at most 1024).
    #[arg(long, default_value_t = 0, value_parser = threads)]
    threads: usize,
}

fn threads(text: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(t) if t <= hydrostrut_vehicle::sweep::MAX_THREADS => Ok(t),
        _ => Err(format!(
            "expected a whole number of threads from 0 (every core) to {}",
            hydrostrut_vehicle::sweep::MAX_THREADS
        )),
    }
}

/// The sweep of the spec at `path`, and its identity.
pub fn load(path: &Path) -> Result<(Sweep, u64)> {
    hydrostrut_vehicle::sweep::load::load(path).map_err(anyhow::Error::msg)
}

fn shard(text: &Option<String>) -> Result<(usize, usize)> {
    let Some(t) = text else { return Ok((0, 1)) };
    let bad = || anyhow::anyhow!("--shard {t}: expected K/N with 0 <= K < N");
    let (k, n) = t.split_once('/').ok_or_else(bad)?;
    let (k, n): (usize, usize) = (
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || k >= n {
        return Err(bad());
    }
    Ok((k, n))
}

pub fn run(a: SweepArgs) -> Result<()> {
    match a.command {
        Some(SweepCommand::Merge(m)) => merge::run(m),
        Some(SweepCommand::Pareto(p)) => pareto::run(p),
        Some(SweepCommand::Summary(s)) => summary::run(s),
        Some(SweepCommand::Bench(b)) => bench(b),
        None => sweep(a.run),
    }
}

fn sweep(a: RunArgs) -> Result<()> {
    let (Some(spec_path), Some(out)) = (&a.spec, &a.out) else {
        bail!("hydrostrut sweep needs --spec FILE and --out FILE.csv (or a subcommand: merge, pareto, bench)");
    };
    let (sweep, id) = load(spec_path)?;
    let (k, n) = shard(&a.shard)?;
    if k >= sweep.len() {
        bail!(
            "--shard {k}/{n}: the sweep has {} runs, so shard {k} has none",
            sweep.len()
        );
    }
    let header = table::Header {
        id,
        runs: sweep.len(),
        shard: (k, n),
        columns: table::columns(&sweep),
    };
    // the output first: a folder, a missing directory, a full device is an error before any run
    let regular = results::is_regular(out);
    let mut table = results::Results::create(out, &header)?;
    let journal_path = if regular {
        journal::path_beside(out)
    } else {
        // standard output, a device or a FIFO has no "beside": the journal of this sweep's
        // shard lives in the temporary folder, where a rerun finds it
        std::env::temp_dir().join(format!(
            "hydrostrut-sweep-{id:016x}-shard-{k}-of-{n}.journal"
        ))
    };
    let mut journal = journal::Journal::open(&journal_path, &header)?;
    let todo = header.shard_runs() - journal.resumed();
    if journal.resumed() > 0 {
        eprintln!(
            "resuming from {}: {} runs done, {todo} to go",
            journal_path.display(),
            journal.resumed()
        );
    }
    let done = journal.done_set();
    let mut bar = crate::progress::runs(todo as u64);
    let mut failure: Option<anyhow::Error> = None;
    execute(
        &sweep,
        (k, n),
        |i| done.contains(i),
        a.threads,
        |row| {
            if let Err(e) = journal.append(row.run, &table::record(&row)) {
                failure = Some(e);
                return false;
            }
            bar.inc();
            true
        },
    )
    .map_err(anyhow::Error::msg)?;
    bar.finish_and_clear();
    if let Some(e) = failure {
        return Err(e);
    }
    let status = table::status_column(&header.columns);
    let mut failed = 0;
    for rec in journal.records() {
        let rec = rec?;
        failed += usize::from(rec[status] != "ok");
        table.push(rec)?;
    }
    table.commit()?;
    let summary = format!(
        "{} runs ({failed} failed) of {} steps each: {}",
        journal.count(),
        sweep.steps_per_run(),
        out.display()
    );
    if out.as_os_str() == "-" {
        eprintln!("{summary}");
    } else {
        say!("{summary}");
    }
    if !a.no_pareto && n == 1 {
        if regular {
            pareto::write_from(
                &header,
                || Ok(journal.records()),
                &journal_path.display().to_string(),
                &pareto::stem(out),
                &pareto::dir_beside(out),
            )?;
        } else {
            eprintln!("no Pareto plots for {}: not a file to write beside (run `hydrostrut sweep pareto --results FILE` on a saved copy)", out.display());
        }
    }
    // only now: a rerun after an interruption anywhere above finds every run done
    journal.remove();
    Ok(())
}

fn bench(b: BenchArgs) -> Result<()> {
    let text = format!(
        "[run]\nduration_s = {}\nroads = [\"iso:C\"]\nspeeds_kmh = [72.0]\nseeds = [{}]\n",
        b.duration,
        (1..=b.runs)
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    let dir = tempfile_dir()?;
    let path = dir.join("bench.toml");
    std::fs::write(&path, &text)?;
    let (sweep, _) = load(&path)?;
    std::fs::remove_dir_all(&dir).ok();
    let start = std::time::Instant::now();
    let mut failed = 0;
    execute(
        &sweep,
        (0, 1),
        |_| false,
        b.threads,
        |r| {
            failed += usize::from(r.error.is_some());
            true
        },
    )
    .map_err(anyhow::Error::msg)?;
    let s = start.elapsed().as_secs_f64();
    let threads = if b.threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        b.threads
    };
    let steps = (sweep.len() * sweep.steps_per_run()) as f64;
    say!(
        "{} runs of {} s (full strut, class C at 72 km/h, 1 kHz) on {threads} threads in {s:.2} s: {:.2} runs/s, {:.3e} steps/s ({:.3e} per thread); 10 000 such runs would take {:.1} min{}",
        sweep.len(),
        b.duration,
        sweep.len() as f64 / s,
        steps / s,
        steps / s / threads as f64,
        10_000.0 * s / sweep.len() as f64 / 60.0,
        if failed > 0 { format!(" ({failed} failed)") } else { String::new() }
    );
    Ok(())
}

fn tempfile_dir() -> Result<PathBuf> {
    let d = std::env::temp_dir().join(format!("hydrostrut-sweep-bench-{}", std::process::id()));
    std::fs::create_dir_all(&d)?;
    Ok(d)
}
