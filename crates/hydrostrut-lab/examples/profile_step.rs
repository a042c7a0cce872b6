//! Runs the benchmark scenario for profiling (`valgrind --tool=callgrind` or `perf`).
//!
//! Run: `cargo run --release -p hydrostrut-lab --example profile_step -- single|full|paper [steps]`

use hydrostrut::config::Layout;
use hydrostrut::strut::SplitMethod;
use hydrostrut_lab::bench::{inputs, run, strut};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (layout, method) = match args.get(1).map(String::as_str) {
        Some("full") => (Layout::Full, SplitMethod::Brent),
        Some("paper") => (Layout::Full, SplitMethod::Paper),
        _ => (Layout::Single, SplitMethod::Brent),
    };
    let steps = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(200_000);
    let s = strut(layout, method);
    let inp = inputs(&s, steps);
    let r = run(&s, &inp).expect("runs");
    println!(
        "{:.1} ns per step, max equilibrium error {:.3e} Pa",
        r.ns_per_step, r.max_equilibrium_error_pa
    );
}
