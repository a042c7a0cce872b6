//! `hydrostrut input`: write displacement and current profiles.

use crate::output::write_csv;
use anyhow::Result;
use clap::{Args, Subcommand};
use hydrostrut::input::{signal, InputSeries};
use std::path::{Path, PathBuf};

/// The profiles.
#[derive(Subcommand, Debug)]
pub enum InputCommand {
    /// Constant-velocity triangle: 0, -amplitude, +amplitude, 0 (compresses first).
    Triangle(TriangleArgs),
    /// Sine x = -amplitude sin(2 pi f t) (compresses first).
    Sine(SineArgs),
    /// Current step during a constant-velocity compression stroke (response-time test).
    Steps(StepsArgs),
}

/// Options common to every profile.
#[derive(Args, Debug)]
pub struct Common {
    /// Sample interval, s.
    #[arg(long, default_value_t = 0.001)]
    dt: f64,
    /// Output CSV (time_s,displacement_m,velocity_m_s,current_1_a).
    #[arg(long)]
    output: PathBuf,
}

/// `input triangle`.
#[derive(Args, Debug)]
pub struct TriangleArgs {
    /// Amplitude, m.
    #[arg(long)]
    amplitude: f64,
    /// Speed, m/s.
    #[arg(long)]
    velocity: f64,
    /// Number of cycles.
    #[arg(long, default_value_t = 1.0)]
    cycles: f64,
    /// Valve 1 current, A.
    #[arg(long, default_value_t = 0.0)]
    current: f64,
    /// Valve 2 current, A (adds a `current_2_a` column).
    #[arg(long)]
    current_2: Option<f64>,
    #[command(flatten)]
    common: Common,
}

/// `input sine`.
#[derive(Args, Debug)]
pub struct SineArgs {
    /// Amplitude, m.
    #[arg(long)]
    amplitude: f64,
    /// Frequency, Hz.
    #[arg(long)]
    frequency: f64,
    /// Number of cycles.
    #[arg(long, default_value_t = 1.0)]
    cycles: f64,
    /// Valve 1 current, A.
    #[arg(long, default_value_t = 0.0)]
    current: f64,
    /// Valve 2 current, A (adds a `current_2_a` column).
    #[arg(long)]
    current_2: Option<f64>,
    #[command(flatten)]
    common: Common,
}

/// `input steps`.
#[derive(Args, Debug)]
pub struct StepsArgs {
    /// Stroke length, m.
    #[arg(long, default_value_t = 0.06)]
    stroke: f64,
    /// Compression speed, m/s.
    #[arg(long, default_value_t = 0.1)]
    velocity: f64,
    /// Current before the step, A.
    #[arg(long)]
    from: f64,
    /// Current after the step, A.
    #[arg(long)]
    to: f64,
    /// Time of the step, s (default: half-way through the stroke).
    #[arg(long)]
    at: Option<f64>,
    /// Valve 2 current, A, held constant (adds a `current_2_a` column).
    #[arg(long)]
    current_2: Option<f64>,
    #[command(flatten)]
    common: Common,
}

/// Writes a series as an input CSV.
pub fn write_series(path: &Path, s: &InputSeries) -> Result<()> {
    let mut header = vec!["time_s", "displacement_m", "velocity_m_s", "current_1_a"];
    if s.current_2_given {
        header.push("current_2_a");
    }
    let two = s.current_2_given;
    write_csv(
        path,
        &header,
        (0..s.len()).map(|k| {
            let mut r = vec![
                s.time_s[k],
                s.displacement_m[k],
                s.velocity_m_s[k],
                s.current_1_a[k],
            ];
            if two {
                r.push(s.current_2_a[k]);
            }
            r
        }),
    )
}

pub fn run(c: InputCommand) -> Result<()> {
    let (series, out) = match c {
        InputCommand::Triangle(a) => (
            signal::triangle(
                a.amplitude,
                a.velocity,
                a.cycles,
                a.common.dt,
                a.current,
                a.current_2,
            )?,
            a.common.output,
        ),
        InputCommand::Sine(a) => (
            signal::sine(
                a.amplitude,
                a.frequency,
                a.cycles,
                a.common.dt,
                a.current,
                a.current_2,
            )?,
            a.common.output,
        ),
        InputCommand::Steps(a) => {
            let mut s =
                signal::current_step(a.stroke, a.velocity, a.from, a.to, a.at, a.common.dt)?;
            if let Some(c) = a.current_2 {
                if !(0.0..=1.5).contains(&c) {
                    anyhow::bail!("--current-2 {c}: must be between 0 and 1.5 A");
                }
                s.current_2_a = vec![c; s.len()];
                s.current_2_given = true;
            }
            (s, a.common.output)
        }
    };
    write_series(&out, &series)?;
    eprintln!(
        "wrote {} samples ({} s) to {}",
        series.len(),
        series.time_s.last().unwrap_or(&0.0),
        out.display()
    );
    Ok(())
}
