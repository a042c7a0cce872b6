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

/// A progress bar over the `total` runs of a sweep, with the rate and the time left.
pub fn runs(total: u64) -> ProgressBar {
    let pb = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    pb.set_style(
        ProgressStyle::with_template("sweep [{bar:40}] {pos}/{len} runs, {per_sec}, {eta} left")
            .expect("valid template")
            .progress_chars("=> "),
    );
    pb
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
