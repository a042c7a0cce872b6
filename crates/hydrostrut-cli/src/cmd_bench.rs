//! `hydrostrut bench`: nanoseconds per step of the fixed scenario (1 kHz, 50 mm, 1.5 Hz sine,
//! damping current 0.6 A on every valve) for the single and the full strut, the CSV round trip,
//! and the quarter car on the full strut against the strut's own step.

use anyhow::Result;
use clap::Args;
use hydrostrut::config::Layout;
use hydrostrut::strut::SplitMethod;
use hydrostrut_lab::bench::{inputs, run as run_bench, strut, DT_S};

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

/// The instruction-set extensions this binary was compiled to use (a figure belongs to its
/// build: `RUSTFLAGS="-C target-cpu=native"` on a machine with them lets the compiler fuse
/// multiply-adds and widen vectors).
const FEATURES: [(&str, bool); 4] = [
    ("sse4.1", cfg!(target_feature = "sse4.1")),
    ("avx", cfg!(target_feature = "avx")),
    ("avx2", cfg!(target_feature = "avx2")),
    ("fma", cfg!(target_feature = "fma")),
];

/// The build of this binary: its architecture, profile and extensions beyond the baseline.
fn build() -> serde_json::Value {
    let on: Vec<&str> = FEATURES.iter().filter(|f| f.1).map(|f| f.0).collect();
    serde_json::json!({
        "arch": std::env::consts::ARCH,
        "profile": if cfg!(debug_assertions) { "debug" } else { "release" },
        "target_features": on,
    })
}

pub fn run(a: BenchArgs) -> Result<()> {
    if a.steps < 1_000_000 {
        anyhow::bail!("--steps {}: the benchmark runs at least 1e6 steps", a.steps);
    }
    let build = build();
    if !a.json {
        let features = build["target_features"]
            .as_array()
            .map(|f| f.iter().filter_map(|x| x.as_str()).collect::<Vec<_>>())
            .unwrap_or_default();
        say!(
            "build: {} {}, {}",
            build["arch"].as_str().unwrap_or("?"),
            build["profile"].as_str().unwrap_or("?"),
            if features.is_empty() {
                "the architecture's baseline instructions (RUSTFLAGS=\"-C target-cpu=native\" builds for this machine's)".to_string()
            } else {
                format!("with {}", features.join(", "))
            }
        );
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
            say!("{model:<6} {method:<5} {:>9.1} ns/step {:>12.0} steps/s  max equilibrium error {:.2e} Pa", r.ns_per_step, 1e9 / r.ns_per_step, r.max_equilibrium_error_pa);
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
    // end to end: the single scenario as an input CSV, read, stepped and written as
    // `hydrostrut simulate` does (to a sink: no disk), per row and against the step alone
    let s = strut(Layout::Single, SplitMethod::Brent);
    let inp = inputs(&s, a.steps);
    let mut csv = b"time_s,displacement_m,velocity_m_s,current_1_a\n".to_vec();
    let mut row = crate::number::Row::new(4);
    for (k, i) in inp.iter().enumerate() {
        row.clear();
        for v in [
            k as f64 * DT_S,
            i.displacement_m,
            i.velocity_m_s,
            i.current_1_a,
        ] {
            row.push(v);
        }
        csv.extend_from_slice(row.line());
    }
    let start = std::time::Instant::now();
    let rows = crate::cmd_simulate::stream_run(&s, &csv[..], "bench", std::io::sink())?;
    let ns_per_row = start.elapsed().as_secs_f64() * 1e9 / rows as f64;
    let single = results[0]["ns_per_step"].as_f64().unwrap_or(f64::NAN);
    // the quarter car on the full strut against the strut's own step on the same inputs
    let params = hydrostrut::config::StrutConfig::full_layout()
        .strut_params_from(std::path::Path::new("."))?;
    let scenario = hydrostrut_vehicle::bench::scenario(&params, a.steps)?;
    hydrostrut_vehicle::bench::measure(&scenario, 20_000)?;
    let v = hydrostrut_vehicle::bench::measure(&scenario, a.steps)?;
    let vehicle = serde_json::json!({
        "scenario": "Defender corner, full strut, passive 0.6 A, ISO 8608 class C at 72 km/h, 1 kHz",
        "steps": v.steps,
        "quarter_car_ns_per_step": v.car_ns,
        "run_loop_ns_per_step": v.run_ns,
        "strut_alone_ns_per_step": v.strut_ns,
        "quarter_car_times_the_strut": v.car_ns / v.strut_ns,
        "run_loop_times_the_strut": v.run_ns / v.strut_ns,
    });
    if a.json {
        say!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "build": build,
                "scenarios": results,
                "end_to_end": {"rows": rows, "ns_per_row": ns_per_row, "times_the_single_step": ns_per_row / single},
                "vehicle": vehicle,
            }))?
        );
    } else {
        say!(
            "single end to end (CSV in, CSV out) {ns_per_row:>9.1} ns/row: {:.1} times the step",
            ns_per_row / single
        );
        say!(
            "quarter car (full strut, class C at 72 km/h) {:>9.1} ns/step: {:.2} times the strut's own step on the same inputs ({:.1} ns); the run loop with metrics {:.1} ns ({:.2} times)",
            v.car_ns,
            v.car_ns / v.strut_ns,
            v.strut_ns,
            v.run_ns,
            v.run_ns / v.strut_ns
        );
        say!("the paper's MATLAB model: about 27 ms per step (27e6 ns)");
    }
    Ok(())
}
