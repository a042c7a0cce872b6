//! `hydrostrut demo`: the paper's validation scenarios for the test layout on the embedded
//! default data (Section 4: a 1 mm/s triangle without damping; a 600 mm/s triangle at 0.6 A).

use crate::cmd_input::write_series;
use crate::cmd_simulate::{plot_force, simulate_to_csv};
use anyhow::{Context, Result};
use clap::Args;
use hydrostrut::input::signal;
use std::path::PathBuf;

/// `hydrostrut demo`.
#[derive(Args, Debug)]
pub struct DemoArgs {
    /// Output directory (created if absent).
    #[arg(long, default_value_os_t = crate::default_out_dir())]
    out: PathBuf,
    /// Configuration TOML (default: the embedded test layout).
    #[arg(long)]
    config: Option<PathBuf>,
}

pub fn run(a: DemoArgs) -> Result<()> {
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("{}: cannot create", a.out.display()))?;
    let scenarios = [
        (
            "spring_1mm_s",
            "1 mm/s triangle, 0 A (spring and friction)",
            signal::triangle(0.04, 0.001, 1.0, 0.001, 0.0, None)?,
        ),
        (
            "damping_600mm_s_0.6A",
            "600 mm/s triangle, 0.6 A (damping)",
            signal::triangle(0.04, 0.6, 3.0, 0.001, 0.6, None)?,
        ),
    ];
    println!(
        "{:<22} {:>8} {:>12} {:>12} {:>12} {:>12}",
        "scenario", "steps", "F min (N)", "F max (N)", "T max (K)", "p max (MPa)"
    );
    for (name, title, series) in scenarios {
        write_series(&a.out.join(format!("{name}_input.csv")), &series)?;
        let rows = simulate_to_csv(
            a.config.as_deref(),
            &series,
            &a.out.join(format!("{name}.csv")),
            title,
        )?;
        plot_force(&a.out.join(format!("{name}.png")), title, &rows)?;
        let fmin = rows.iter().map(|o| o.force_n).fold(f64::INFINITY, f64::min);
        let fmax = rows
            .iter()
            .map(|o| o.force_n)
            .fold(f64::NEG_INFINITY, f64::max);
        let tmax = rows
            .iter()
            .map(|o| o.t_gas_1_k)
            .fold(f64::NEG_INFINITY, f64::max);
        let pmax = rows
            .iter()
            .map(|o| o.p_strut_pa)
            .fold(f64::NEG_INFINITY, f64::max);
        println!(
            "{name:<22} {:>8} {fmin:>12.1} {fmax:>12.1} {tmax:>12.2} {:>12.3}",
            rows.len(),
            pmax / 1e6
        );
    }
    println!("wrote CSVs and plots to {}", a.out.display());
    Ok(())
}
