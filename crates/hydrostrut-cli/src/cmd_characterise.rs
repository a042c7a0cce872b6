//! `hydrostrut characterise`: the strut's spring and damping characteristics (the paper's
//! Figures 21 and 22), as CSV and plots.

use crate::config_file;
use crate::output::write_csv;
use crate::plot::{line_plot, Series};
use anyhow::Result;
use clap::{Args, Subcommand};
use hydrostrut::characterise::{self, DampingCurve, SpringCurve};
use hydrostrut::config::StrutConfig;
use std::path::{Path, PathBuf};

/// The characteristics.
#[derive(Subcommand, Debug)]
pub enum CharacteriseCommand {
    /// Quasi-static force against displacement for each spring characteristic (Figure 21).
    Spring(SpringArgs),
    /// Force against velocity from the valve pressure drop of a sine (Figure 22).
    Damping(DampingArgs),
}

/// Options of both.
#[derive(Args, Debug)]
pub struct Common {
    /// Configuration TOML (default: the embedded test layout; `hydrostrut config --layout full`
    /// prints the full layout's).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Output directory (created if absent).
    #[arg(long, default_value = "hydrostrut-characteristics")]
    out: PathBuf,
    /// Time step, s.
    #[arg(long, default_value_t = 0.001)]
    dt: f64,
}

/// `characterise spring`.
#[derive(Args, Debug)]
pub struct SpringArgs {
    /// Amplitude of the triangle, m.
    #[arg(long, default_value_t = 0.04)]
    amplitude: f64,
    /// Speed, m/s (slow: the paper's spring test ran at 1 mm/s).
    #[arg(long, default_value_t = 0.001)]
    speed: f64,
    #[command(flatten)]
    common: Common,
}

/// `characterise damping`.
#[derive(Args, Debug)]
pub struct DampingArgs {
    /// Amplitude of the sine, m (the paper: a 100 mm sine).
    #[arg(long, default_value_t = 0.05)]
    amplitude: f64,
    /// Frequency of the sine, Hz.
    #[arg(long, default_value_t = 1.5)]
    frequency: f64,
    /// Damping currents of the open valves, A, comma separated.
    #[arg(long, value_delimiter = ',', default_value = "0,0.3,0.6,0.9,1.2")]
    currents: Vec<f64>,
    #[command(flatten)]
    common: Common,
}

fn load(common: &Common) -> Result<(StrutConfig, PathBuf)> {
    std::fs::create_dir_all(&common.out)
        .map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", common.out.display()))?;
    config_file::load(common.config.as_deref())
}

/// Writes spring characteristics into `dir`: `spring_characteristics.csv` and `.png`.
pub fn write_spring(dir: &Path, curves: &[SpringCurve], accumulators: usize) -> Result<()> {
    let csv = dir.join("spring_characteristics.csv");
    let mut rows = Vec::new();
    for (k, c) in curves.iter().enumerate() {
        for (x, f) in c.displacement_m.iter().zip(&c.force_n) {
            rows.push(vec![k as f64, *x, *f]);
        }
    }
    write_csv(
        &csv,
        &["characteristic", "displacement_m", "spring_force_n"],
        rows.into_iter(),
    )?;
    let every = |n: usize| (n / 4000).max(1);
    let series: Vec<Series> = curves
        .iter()
        .map(|c| Series {
            label: c.paths.label(accumulators),
            points: c
                .displacement_m
                .iter()
                .zip(&c.force_n)
                .step_by(every(c.force_n.len()))
                .map(|(x, f)| (*x, *f))
                .collect(),
        })
        .collect();
    line_plot(
        &dir.join("spring_characteristics.png"),
        "spring characteristics (force without friction)",
        "displacement (m)",
        "force (N)",
        &series,
    )?;
    println!("{:<24} {:>22}", "characteristic", "rate at -10..-20 mm");
    for (k, c) in curves.iter().enumerate() {
        let rate = characterise::spring_rate(c, -0.01, -0.02)
            .map(|r| format!("{:.1} N/mm", r / 1000.0))
            .unwrap_or_else(|| "-".into());
        println!("{k}: {:<21} {rate:>22}", c.paths.label(accumulators));
    }
    Ok(())
}

/// Writes damping characteristics into `dir`: `damping_characteristics.csv` and `.png`.
pub fn write_damping(dir: &Path, curves: &[DampingCurve], accumulators: usize) -> Result<()> {
    let csv = dir.join("damping_characteristics.csv");
    let mut rows = Vec::new();
    for c in curves {
        let spring = if c.paths == characterise::Paths::Both {
            0.0
        } else {
            1.0
        };
        for (v, f) in c.velocity_m_s.iter().zip(&c.force_n) {
            rows.push(vec![spring, c.current_a, c.frequency_hz, *v, *f]);
        }
    }
    write_csv(
        &csv,
        &[
            "stiff_spring",
            "damping_current_a",
            "frequency_hz",
            "velocity_m_s",
            "damping_force_n",
        ],
        rows.into_iter(),
    )?;
    let labels: Vec<String> = curves
        .iter()
        .map(|c| {
            let spring = if accumulators == 1 {
                ""
            } else if c.paths == characterise::Paths::Both {
                "soft "
            } else {
                "stiff "
            };
            format!("{spring}{} A", c.current_a)
        })
        .collect();
    let series: Vec<Series> = curves
        .iter()
        .zip(&labels)
        .map(|(c, l)| Series {
            label: l,
            points: c
                .velocity_m_s
                .iter()
                .zip(&c.force_n)
                .map(|(v, f)| (*v, *f))
                .collect(),
        })
        .collect();
    line_plot(
        &dir.join("damping_characteristics.png"),
        "damping characteristics (from the valve pressure drop)",
        "velocity (m/s)",
        "damping force (N)",
        &series,
    )?;
    for (c, l) in curves.iter().zip(&labels) {
        let peak = c.force_n.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        let vmax = c.velocity_m_s.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let note = if (c.frequency_hz - curves[0].frequency_hz).abs() > 1e-12 {
            " (frequency lowered: the faster sine cavitates)"
        } else {
            ""
        };
        println!(
            "{l:<14} peak {peak:>9.0} N at up to {vmax:.3} m/s, {} Hz{note}",
            c.frequency_hz
        );
    }
    Ok(())
}

pub fn run(c: CharacteriseCommand) -> Result<()> {
    match c {
        CharacteriseCommand::Spring(a) => {
            let (cfg, dir) = load(&a.common)?;
            let n = cfg.build(&dir)?.accumulators();
            let curves = characterise::spring(&cfg, &dir, a.amplitude, a.speed, a.common.dt)?;
            write_spring(&a.common.out, &curves, n)?;
        }
        CharacteriseCommand::Damping(a) => {
            let (cfg, dir) = load(&a.common)?;
            let n = cfg.build(&dir)?.accumulators();
            let curves = characterise::damping(
                &cfg,
                &dir,
                a.amplitude,
                a.frequency,
                &a.currents,
                a.common.dt,
            )?;
            write_damping(&a.common.out, &curves, n)?;
        }
    }
    Ok(())
}
