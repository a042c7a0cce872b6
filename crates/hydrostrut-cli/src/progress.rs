//! Progress bars for long runs, on standard error, hidden when it is not a terminal.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// Runs shorter than this many steps show no progress bar.
const MIN_STEPS: u64 = 200_000;

/// A progress bar over `total` steps named `what`, or a hidden one for short runs.
pub fn bar(total: u64, what: &str) -> ProgressBar {
    if total < MIN_STEPS {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    pb.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} steps ({eta} left)")
            .expect("valid template")
            .progress_chars("=> "),
    );
    pb.set_message(what.to_string());
    pb
}

/// The progress of a sweep's runs: a bar with the rate and the time left on a terminal; where
/// standard error is not one (a batch job's log, a pipe), a line each 5 % of the runs (and at
/// least each minute), so that a long sweep shows it is alive.
pub struct Runs {
    bar: ProgressBar,
    lines: Option<Lines>,
}

struct Lines {
    total: u64,
    done: u64,
    next: u64,
    start: std::time::Instant,
    last: std::time::Instant,
}

/// The progress over the `total` runs of a sweep.
pub fn runs(total: u64) -> Runs {
    use std::io::IsTerminal;
    if !std::io::stderr().is_terminal() {
        let now = std::time::Instant::now();
        return Runs {
            bar: ProgressBar::hidden(),
            lines: Some(Lines {
                total,
                done: 0,
                next: total.div_ceil(20).max(1),
                start: now,
                last: now,
            }),
        };
    }
    let pb = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    pb.set_style(
        ProgressStyle::with_template("sweep [{bar:40}] {pos}/{len} runs, {per_sec}, {eta} left")
            .expect("valid template")
            .progress_chars("=> "),
    );
    Runs {
        bar: pb,
        lines: None,
    }
}

impl Runs {
    /// One more run done.
    pub fn inc(&mut self) {
        self.bar.inc(1);
        if let Some(l) = &mut self.lines {
            l.done += 1;
            let now = std::time::Instant::now();
            if l.done >= l.next
                || l.done == l.total
                || now - l.last >= std::time::Duration::from_secs(60)
            {
                while l.next <= l.done {
                    l.next += l.total.div_ceil(20).max(1);
                }
                l.last = now;
                let s = (now - l.start).as_secs_f64();
                let rate = l.done as f64 / s.max(1e-9);
                let left = (l.total - l.done) as f64 / rate.max(1e-9);
                eprintln!(
                    "sweep: {}/{} runs ({:.0} %), {rate:.2} runs/s, {} left",
                    l.done,
                    l.total,
                    100.0 * l.done as f64 / l.total.max(1) as f64,
                    duration(left)
                );
            }
        }
    }

    /// Removes the bar.
    pub fn finish_and_clear(&self) {
        self.bar.finish_and_clear();
    }
}

/// A duration as `1 h 05 min`, `3 min 20 s` or `12 s`.
fn duration(s: f64) -> String {
    let s = s.max(0.0).round() as u64;
    match s {
        0..=59 => format!("{s} s"),
        60..=3599 => format!("{} min {:02} s", s / 60, s % 60),
        _ => format!("{} h {:02} min", s / 3600, s % 3600 / 60),
    }
}

/// Files smaller than this show no progress bar.
const MIN_BYTES: u64 = 10_000_000;

/// A progress bar over the `total` bytes of the input file `what`, or a hidden one for small
/// files.
pub fn bytes(total: u64, what: &str) -> ProgressBar {
    if total < MIN_BYTES {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    pb.set_style(
        ProgressStyle::with_template(
            "{msg} [{bar:40}] {bytes}/{total_bytes} read ({binary_bytes_per_sec}, {eta} left)",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    pb.set_message(what.to_string());
    pb
}
