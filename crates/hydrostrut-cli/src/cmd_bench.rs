//! `hydrostrut bench`: nanoseconds per step of the fixed scenario (1 kHz, 50 mm, 1.5 Hz sine,
//! damping current 0.6 A on every valve) for the single and the full strut.

use anyhow::Result;
use clap::Args;
use hydrostrut::config::Layout;
use hydrostrut::strut::SplitMethod;
use hydrostrut_lab::bench::{inputs, run as run_bench, strut};

/// `hydrostrut bench`.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Steps per scenario (at least 1e6).
    #[arg(long, default_value_t = 1_000_000)]
    steps: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

pub fn run(a: BenchArgs) -> Result<()> {
    if a.steps < 1_000_000 {
        anyhow::bail!("--steps {}: the benchmark runs at least 1e6 steps", a.steps);
    }
    let scenarios = [
        ("single", "none", true, Layout::Single, SplitMethod::Brent),
        ("full", "brent", true, Layout::Full, SplitMethod::Brent),
        ("full", "paper", false, Layout::Full, SplitMethod::Paper),
    ];
    let mut results = Vec::new();
    for (model, method, default, layout, m) in scenarios {
        let s = strut(layout, m);
        let steps = if m == SplitMethod::Paper {
            a.steps.min(1_000_000)
        } else {
            a.steps
        };
        let inp = inputs(&s, steps);
        // warm up (caches, frequency), then time
        run_bench(&s, &inp[..inp.len().min(20_001)])?;
        let r = run_bench(&s, &inp)?;
        if !a.json {
            println!("{model:<6} {method:<5} {:>9.1} ns/step {:>12.0} steps/s  max equilibrium error {:.2e} Pa", r.ns_per_step, 1e9 / r.ns_per_step, r.max_equilibrium_error_pa);
        }
        results.push(serde_json::json!({
            "model": model,
            "method": method,
            "default": default,
            "steps": r.steps,
            "ns_per_step": r.ns_per_step,
            "steps_per_second": 1e9 / r.ns_per_step,
            "max_equilibrium_error_pa": r.max_equilibrium_error_pa,
        }));
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({ "scenarios": results }))?
        );
    } else {
        println!("the paper's MATLAB model: about 27 ms per step (27e6 ns)");
    }
    Ok(())
}
