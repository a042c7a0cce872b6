//! `hydrostrut input`: write displacement and current profiles.

use crate::output::write_csv;
use anyhow::Context;
use anyhow::Result;
use clap::{Args, Subcommand};
use hydrostrut::input::{road, signal, InputSeries};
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
    /// A random ISO 8608 road profile (harmonic superposition) driven at a speed.
    Road(RoadArgs),
}

/// `input road`.
#[derive(Args, Debug)]
pub struct RoadArgs {
    /// ISO 8608 class A..H (geometric-mean roughness).
    #[arg(long, conflicts_with = "gd_n0")]
    class: Option<char>,
    /// Displacement spectral density at 0.1 cycles/m, m3 (instead of --class).
    #[arg(long)]
    gd_n0: Option<f64>,
    /// Road length, m.
    #[arg(long)]
    length: f64,
    /// Vehicle speed, km/h.
    #[arg(long)]
    speed_kmh: f64,
    /// Seed of the random phases (the same seed gives the same road).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Factor on the displacement (the paper scaled its class D road by 0.44).
    #[arg(long, default_value_t = 1.0)]
    scale: f64,
    /// Waviness w of G_d(n) = G_d(n0) (n/n0)^-w.
    #[arg(long, default_value_t = 2.0)]
    waviness: f64,
    /// Highest spatial frequency, cycles/m: by default the top of the ISO 8608 classification
    /// range (2.83 cycles/m, wavelengths down to 0.35 m; shorter ones a tyre envelopes); at most
    /// the sampling's Nyquist frequency 1 / (2 speed dt).
    #[arg(long, default_value_t = 2.83)]
    n_max: f64,
    /// Valve 1 current, A.
    #[arg(long, default_value_t = 0.0)]
    current: f64,
    /// Valve 2 current, A (adds a `current_2_a` column).
    #[arg(long)]
    current_2: Option<f64>,
    #[command(flatten)]
    common: Common,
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
        InputCommand::Road(a) => {
            let gd = match (a.class, a.gd_n0) {
                (Some(c), None) => road::class_gd_n0(c)
                    .with_context(|| format!("--class {c}: ISO 8608 classes are A to H"))?,
                (None, Some(g)) => g,
                _ => anyhow::bail!("give --class or --gd-n0"),
            };
            signal::check_current("current", a.current)?;
            if !(a.speed_kmh.is_finite() && a.speed_kmh > 0.0 && a.speed_kmh <= 1000.0) {
                anyhow::bail!(
                    "--speed-kmh {}: must be positive and at most 1000 km/h",
                    a.speed_kmh
                );
            }
            let speed = a.speed_kmh / 3.6;
            let r = road::Road::generate(
                gd,
                a.waviness,
                a.length,
                speed * a.common.dt,
                a.n_max,
                a.seed,
            )
            .map_err(anyhow::Error::msg)?;
            (
                match a.current_2 {
                    Some(c) => signal::with_current_2(
                        r.to_series(speed, a.common.dt, a.scale, a.current, None)
                            .map_err(anyhow::Error::msg)?,
                        c,
                    )?,
                    None => r
                        .to_series(speed, a.common.dt, a.scale, a.current, None)
                        .map_err(anyhow::Error::msg)?,
                },
                a.common.output,
            )
        }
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
            let s = signal::current_step(a.stroke, a.velocity, a.from, a.to, a.at, a.common.dt)?;
            let s = match a.current_2 {
                Some(c) => signal::with_current_2(s, c)?,
                None => s,
            };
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
