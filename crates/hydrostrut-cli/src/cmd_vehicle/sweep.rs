//! `hydrostrut vehicle transmissibility`: body and wheel transmissibility of the levelled
//! corner by a sine sweep, with the linearised analytic response of the strut's static spring
//! rate and damping rate beside it; `transmissibility.csv` and a plot.

use super::{describe_level, Setup};
use crate::output::write_csv;
use crate::plot::{line_plot_log_x, Series};
use anyhow::{Context, Result};
use clap::Args;
use hydrostrut_vehicle::linear::LinearCorner;
use hydrostrut_vehicle::transmissibility::{
    controller_rates, log_frequencies, sweep, SweepOptions,
};
use std::path::PathBuf;

/// `hydrostrut vehicle transmissibility`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    setup: Setup,
    /// Road amplitude, m.
    #[arg(long, default_value_t = 0.005)]
    amplitude: f64,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.5)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 20.0)]
    f_max: f64,
    /// Frequencies, log-spaced.
    #[arg(long, default_value_t = 30)]
    points: usize,
    /// Velocity at which the damping rate of the linearised response is taken, m/s.
    #[arg(long, default_value_t = 0.1)]
    reference_velocity: f64,
    /// Output folder.
    #[arg(long, default_value = "hydrostrut-vehicle")]
    out: PathBuf,
    /// Plot format: png, svg, or none.
    #[arg(long, default_value = "png", value_parser = ["png", "svg", "none"])]
    plots: String,
}

pub fn run(a: SweepArgs) -> Result<()> {
    if !(a.f_min > 0.0 && a.f_max > a.f_min && a.points >= 2) {
        anyhow::bail!(
            "--f-min {} --f-max {} --points {}: need 0 < f-min < f-max and at least 2 points",
            a.f_min,
            a.f_max,
            a.points
        );
    }
    let p = a.setup.prepare()?;
    let corner = p.corner()?;
    eprintln!("{}", describe_level(&corner.level));
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("{}: cannot create", a.out.display()))?;
    let car = &corner.car;
    let control = p.setup.vehicle.controller;
    // the static rates at the first command's spring state and low current
    let i_d = control.low_current_a;
    let x = car.offset_m + car.ride_height_m();
    let (k, c) = controller_rates(&car.element, x, &control, a.reference_velocity)?;
    let lin = LinearCorner::new(&car.data, k, c);
    eprintln!(
        "linearised strut: rate {:.1} kN/m, damping {:.0} N s/m (at {} m/s, {i_d} A)",
        k / 1e3,
        c,
        a.reference_velocity
    );
    let opt = SweepOptions {
        amplitude_m: a.amplitude,
        frequencies_hz: log_frequencies(a.f_min, a.f_max, a.points),
        ..SweepOptions::default()
    };
    let bar = crate::progress::bar(opt.frequencies_hz.len() as u64, "frequencies");
    let mut points = Vec::new();
    for &f in &opt.frequencies_hz {
        let one = SweepOptions {
            frequencies_hz: vec![f],
            ..opt.clone()
        };
        points.extend(sweep(car, control, &one)?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let header = [
        "frequency_hz",
        "body_gain",
        "body_phase_deg",
        "wheel_gain",
        "wheel_phase_deg",
        "linear_body_gain",
        "linear_wheel_gain",
    ];
    write_csv(
        &a.out.join("transmissibility.csv"),
        &header,
        points.iter().map(|p| {
            let r = lin.response(p.frequency_hz);
            vec![
                p.frequency_hz,
                p.body_gain,
                p.body_phase_deg,
                p.wheel_gain,
                p.wheel_phase_deg,
                r.body.norm(),
                r.wheel.norm(),
            ]
        }),
    )?;
    let peak = points
        .iter()
        .max_by(|x, y| x.body_gain.total_cmp(&y.body_gain))
        .context("no frequencies")?;
    say!(
        "body peak {:.2} at {:.2} Hz ({} mm road amplitude)",
        peak.body_gain,
        peak.frequency_hz,
        a.amplitude * 1e3
    );
    if a.plots != "none" {
        let dense = log_frequencies(a.f_min, a.f_max, 400);
        let series = [
            Series {
                label: "body, strut",
                points: points
                    .iter()
                    .map(|p| (p.frequency_hz, p.body_gain))
                    .collect(),
                wide: false,
            },
            Series {
                label: "wheel, strut",
                points: points
                    .iter()
                    .map(|p| (p.frequency_hz, p.wheel_gain))
                    .collect(),
                wide: false,
            },
            Series {
                label: "body, linearised",
                points: dense
                    .iter()
                    .map(|&f| (f, lin.response(f).body.norm()))
                    .collect(),
                wide: true,
            },
            Series {
                label: "wheel, linearised",
                points: dense
                    .iter()
                    .map(|&f| (f, lin.response(f).wheel.norm()))
                    .collect(),
                wide: true,
            },
        ];
        line_plot_log_x(
            &a.out.join(format!("transmissibility.{}", a.plots)),
            &format!("transmissibility, {} mm road amplitude", a.amplitude * 1e3),
            "frequency, Hz (logarithmic)",
            "amplitude / road amplitude",
            &series,
        )?;
    }
    say!("wrote {}", a.out.display());
    Ok(())
}
