//! `hydrostrut demo`: the paper's validation scenarios for the test layout on the embedded
//! default data (Section 4: a 1 mm/s triangle without damping; a 600 mm/s triangle at 0.6 A),
//! and the full layout's (Section 5: equalisation after a stop; spring and damping
//! characteristics).

use crate::cmd_characterise::{write_damping, write_spring};
use crate::cmd_input::write_series;
use crate::cmd_simulate::{plot_force, simulate_config_to_csv, simulate_to_csv};
use crate::plot::{line_plot, Series};
use anyhow::{Context, Result};
use clap::Args;
use hydrostrut::config::StrutConfig;
use hydrostrut::input::signal;
use hydrostrut_lab::characterise;
use std::path::Path;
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
    say!(
        "{:<22} {:>8} {:>12} {:>12} {:>12} {:>12}",
        "scenario",
        "steps",
        "F min (N)",
        "F max (N)",
        "T max (K)",
        "p max (MPa)"
    );
    let p_atm = crate::config_file::load(a.config.as_deref())?
        .0
        .strut
        .atmospheric_pressure_pa;
    let mut balances = Vec::new();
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
        say!(
            "{name:<22} {:>8} {fmin:>12.1} {fmax:>12.1} {tmax:>12.2} {:>12.3}",
            rows.len(),
            pmax / 1e6
        );
        balances.push((name, hydrostrut_lab::energy::balance(&rows, p_atm)));
    }
    for (name, b) in &balances {
        print_balance(name, b);
    }
    full_layout(&a)?;
    say!("wrote CSVs and plots to {}", a.out.display());
    Ok(())
}

/// The full layout's scenarios (Section 5): the 400 mm/s triangle with damping current 0.9 A
/// on both valves, stopped at 0.25 s (20 mm extended, on its rebound stroke), to show the accumulators equalise
/// through the valves once the piston stands still (Figures 19-20); and both characteristics.
fn full_layout(a: &DemoArgs) -> Result<()> {
    let cfg = StrutConfig::full_layout();
    let dir = Path::new(".");
    let strut = cfg.build(dir)?;
    let (i1, i2) = (
        strut.valve(0).physical_current(0.9),
        strut.valve(1).physical_current(0.9),
    );
    let s = signal::stop_and_hold(
        signal::triangle(0.04, 0.4, 1.0, 0.001, i1, Some(i2))?,
        0.25,
        1.5,
        0.001,
    )?;
    let t_end = s
        .time_s
        .iter()
        .copied()
        .find(|&t| t >= 0.25)
        .unwrap_or(0.25);
    let name = "full_400mm_s_0.9A_stop";
    write_series(&a.out.join(format!("{name}_input.csv")), &s)?;
    let rows = simulate_config_to_csv(
        &cfg,
        dir,
        None,
        &s,
        &a.out.join(format!("{name}.csv")),
        "full layout, 400 mm/s, 0.9 A",
    )?;
    let p = |f: fn(&hydrostrut::strut::StepOutput) -> f64| {
        rows.iter()
            .map(|o| (o.time_s, f(o) / 1e6))
            .collect::<Vec<_>>()
    };
    line_plot(
        &a.out.join(format!("{name}.png")),
        "full layout, 400 mm/s to rest, 0.9 A: accumulator pressures",
        "time (s)",
        "pressure (MPa)",
        &[
            Series {
                wide: false,
                label: "accumulator 1 (0.11 l)",
                points: p(|o| o.p_gas_1_pa),
            },
            Series {
                wide: false,
                label: "accumulator 2 (0.16 l)",
                points: p(|o| o.p_gas_2_pa),
            },
            Series {
                wide: false,
                label: "strut",
                points: p(|o| o.p_strut_pa),
            },
        ],
    )?;
    let stop = rows
        .iter()
        .find(|o| o.time_s >= t_end + 0.01)
        .expect("rest phase");
    let end = rows.last().expect("rows");
    let worst = rows
        .iter()
        .map(|o| o.equilibrium_error_pa)
        .fold(0.0, f64::max);
    say!(
        "{name}: accumulator pressure difference {:.0} Pa just after the stop, {:.2} Pa 1.5 s later; largest equilibrium error {worst:.1e} Pa",
        stop.p_gas_1_pa - stop.p_gas_2_pa,
        end.p_gas_1_pa - end.p_gas_2_pa
    );
    print_balance(
        name,
        &hydrostrut_lab::energy::balance(&rows, cfg.strut.atmospheric_pressure_pa),
    );
    say!("full layout spring characteristics:");
    let n = strut.accumulators();
    write_spring(
        &a.out,
        &characterise::spring(&strut, 0.04, 0.001, 0.001)?,
        n,
        "1 mm/s, +-40 mm",
    )?;
    say!("full layout damping characteristics:");
    write_damping(
        &a.out,
        &characterise::damping(&strut, 0.05, 1.5, &[0.0, 0.3, 0.6, 0.9, 1.2], 0.001)?,
        n,
        "sine of 50 mm",
    )?;
    Ok(())
}

/// One line of a scenario's first-law balance.
fn print_balance(name: &str, b: &hydrostrut_lab::energy::EnergyBalance) {
    say!(
        "{name}: energy: work {:.3} J = dissipated {:.3} J + heat {:.3} J + stored {:.3} J (gap {:.1e} of the work done)",
        b.work_j,
        b.dissipated_j,
        b.heat_j,
        b.stored_change_j,
        b.gap_j().abs() / b.work_done_j.max(f64::MIN_POSITIVE)
    );
}
