//! `hydrostrut characterise`: the strut's spring and damping characteristics (the paper's
//! Figures 21 and 22), as CSV and plots.

use crate::config_file;
use crate::output::write_csv;
use crate::plot::{line_plot, Series};
use anyhow::Result;
use clap::{Args, Subcommand};
use hydrostrut::strut::Strut;
use hydrostrut_lab::characterise::{self, DampingCurve, SpringCurve};
use std::path::{Path, PathBuf};

/// The characteristics.
#[derive(Subcommand, Debug)]
pub enum CharacteriseCommand {
    /// Quasi-static force against displacement for each spring characteristic (Figure 21).
    Spring(SpringArgs),
    /// Force against velocity from the valve pressure drop of a sine (Figure 22).
    Damping(DampingArgs),
    /// Valve response time: 63 % of the pressure-drop change after a current step during a
    /// constant-velocity stroke (Figure 8), simulated or from a measured recording.
    Response(ResponseArgs),
}

/// `characterise response`.
#[derive(Args, Debug)]
pub struct ResponseArgs {
    /// Compression speed of the stroke, m/s (the paper: 100 mm/s).
    #[arg(long, default_value_t = 0.1)]
    velocity: f64,
    /// Stroke length, m (the step comes half-way).
    #[arg(long, default_value_t = 0.06)]
    stroke: f64,
    /// Damping currents to step between, A, comma separated (every ordered pair).
    #[arg(long, value_delimiter = ',', default_value = "0,0.6,0.9,1.2")]
    currents: Vec<f64>,
    /// A measured recording to extract the response from instead of simulating (CSV with
    /// `time_s` and the column of --column).
    #[arg(long, requires = "step_time")]
    measured: Option<PathBuf>,
    /// Time of the current step in the recording, s.
    #[arg(long)]
    step_time: Option<f64>,
    /// Column of the recording holding the pressure drop, Pa.
    #[arg(long, default_value = "dp_valve_1_pa")]
    column: String,
    /// Averaging window before the step and at the end of the record, s.
    #[arg(long, default_value_t = 0.03)]
    window: f64,
    #[command(flatten)]
    common: Common,
}

/// Options of every characterisation.
#[derive(Args, Debug)]
pub struct Common {
    /// Configuration TOML (default: the embedded layout of --layout; `hydrostrut config
    /// --layout full` prints the full layout's).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Layout when no --config is given: the test layout (one accumulator, the bench unit of
    /// the paper's Sections 3-4), as every command defaults to, or the full 4S4CVD.
    #[arg(long, default_value = "single", value_parser = ["single", "full"])]
    layout: String,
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
    /// Strut velocity of the triangle, m/s (slow: the paper's spring test ran at 1 mm/s).
    #[arg(long, visible_alias = "speed", default_value_t = 0.001)]
    velocity: f64,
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

fn load(common: &Common) -> Result<Strut> {
    std::fs::create_dir_all(&common.out)
        .map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", common.out.display()))?;
    if common.config.is_some() {
        let (cfg, _, strut) = config_file::load_strut(common.config.as_deref())?;
        config_file::require_valve_layout(&cfg, "hydrostrut characterise")?;
        return Ok(strut);
    }
    let cfg = hydrostrut::config::StrutConfig::default_for(hydrostrut::config::Layout::parse(
        &common.layout,
    )?);
    config_file::build(&cfg, Path::new("."), None)
}

/// Writes spring characteristics into `dir`: `spring_characteristics.csv` and `.png`; the
/// plot's title names `condition` (the stroke).
pub fn write_spring(
    dir: &Path,
    curves: &[SpringCurve],
    accumulators: usize,
    condition: &str,
) -> Result<()> {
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
    let series: Vec<Series> = curves
        .iter()
        .map(|c| Series {
            wide: false,
            label: c.paths.label(accumulators),
            points: c
                .displacement_m
                .iter()
                .zip(&c.force_n)
                .map(|(x, f)| (*x, *f))
                .collect(),
        })
        .collect();
    line_plot(
        &dir.join("spring_characteristics.png"),
        &format!("spring characteristics, {condition} (force without friction)"),
        "displacement (m)",
        "force (N)",
        &series,
    )?;
    say!("{:<24} {:>34}", "characteristic", "rate");
    for (k, c) in curves.iter().enumerate() {
        let rate = match characterise::spring_rate(c, -0.01, -0.02) {
            Some(r) => format!("{:.1} N/mm at -10..-20 mm", r / 1000.0),
            None => {
                // a locked strut compresses a fraction of a millimetre: its rate over the
                // middle half of its own stroke
                let lowest = c.displacement_m.iter().copied().fold(0.0, f64::min);
                let (a, b) = (0.25 * lowest, 0.75 * lowest);
                match characterise::spring_rate(c, a, b) {
                    Some(r) => format!("{:.2} N/um at {:.3}..{:.3} mm", r / 1e6, a * 1e3, b * 1e3),
                    None => "no compression".into(),
                }
            }
        };
        say!("{k}: {:<21} {rate:>34}", c.paths.label(accumulators));
    }
    Ok(())
}

/// Writes damping characteristics into `dir`: `damping_characteristics.csv` and `.png`.
pub fn write_damping(
    dir: &Path,
    curves: &[DampingCurve],
    accumulators: usize,
    condition: &str,
) -> Result<()> {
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
            format!("{spring}{} A, {} Hz", c.current_a, c.frequency_hz)
        })
        .collect();
    let series: Vec<Series> = curves
        .iter()
        .zip(&labels)
        .map(|(c, l)| {
            // near a reversal the accumulators still exchange oil through the valves: the
            // dissipated power over a vanishing piston velocity is no characteristic of the valve,
            // so the curve is broken there (the CSV keeps every point)
            let vmax = c.velocity_m_s.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            Series {
                wide: false,
                label: l,
                points: c
                    .velocity_m_s
                    .iter()
                    .zip(&c.force_n)
                    .map(|(v, f)| {
                        if v.abs() < 0.03 * vmax {
                            (f64::NAN, f64::NAN)
                        } else {
                            (*v, *f)
                        }
                    })
                    .collect(),
            }
        })
        .collect();
    line_plot(
        &dir.join("damping_characteristics.png"),
        &format!("damping characteristics, {condition}"),
        "velocity (m/s)",
        "damping force (N)",
        &series,
    )?;
    for (c, l) in curves.iter().zip(&labels) {
        let peak = c.force_n.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        let vmax = c.velocity_m_s.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let note = if c.largest_cavity_m3 > 0.0 {
            format!(
                " (cavitates even at {} Hz: {:.3} s at the plateau, largest cavity {:.2} ml)",
                c.frequency_hz,
                c.cavitating_s,
                c.largest_cavity_m3 * 1e6
            )
        } else if (c.frequency_hz - curves[0].frequency_hz).abs() > 1e-12 {
            " (frequency lowered: the faster sine cavitates)".to_string()
        } else {
            String::new()
        };
        say!("{l:<22} peak {peak:>9.0} N at up to {vmax:.3} m/s{note}");
    }
    Ok(())
}

fn response(a: ResponseArgs) -> Result<()> {
    std::fs::create_dir_all(&a.common.out)
        .map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", a.common.out.display()))?;
    if let Some(path) = &a.measured {
        let text = std::fs::read_to_string(path)
            .map_err(|e| anyhow::anyhow!("{}: cannot read: {e}", path.display()))?;
        let t = hydrostrut::table::Table::read(
            text.as_bytes(),
            &path.display().to_string(),
            &["time_s", a.column.as_str()],
            &[],
        )?;
        t.require_increasing("time_s")?;
        let step = a.step_time.unwrap_or_default();
        let r = characterise::response_time(
            t.column("time_s").unwrap_or(&[]),
            t.column(&a.column).unwrap_or(&[]),
            step,
            a.window,
        )
        .ok_or_else(|| {
            anyhow::anyhow!(
                "{}: `{}` does not change by more than 1 % after {step} s",
                path.display(),
                a.column
            )
        })?;
        say!(
            "{}: {} from {:.4e} to {:.4e}: response time (63 %) {:.1} ms{}",
            path.display(),
            a.column,
            r.before,
            r.after,
            1e3 * r.response_time_s,
            if r.settled {
                ""
            } else {
                " (not settled: the record ends before the signal does, so the time is too short)"
            }
        );
        return Ok(());
    }
    let strut = load(&a.common)?;
    let tests = characterise::response(&strut, a.velocity, a.stroke, &a.currents, a.common.dt)?;
    let rows = tests.iter().map(|t| {
        let (before, after, rt, settled) = t
            .response
            .map(|r| {
                (
                    r.before,
                    r.after,
                    r.response_time_s,
                    f64::from(u8::from(r.settled)),
                )
            })
            .unwrap_or((f64::NAN, f64::NAN, f64::NAN, f64::NAN));
        vec![
            t.from_a,
            t.to_a,
            if t.to_a > t.from_a { 1.0 } else { 0.0 },
            before,
            after,
            rt,
            settled,
        ]
    });
    write_csv(
        &a.common.out.join("response_times.csv"),
        &[
            "from_a",
            "to_a",
            "closing",
            "dp_before_pa",
            "dp_after_pa",
            "response_time_s",
            "settled",
        ],
        rows,
    )?;
    let labels: Vec<String> = tests
        .iter()
        .map(|t| format!("{} -> {} A", t.from_a, t.to_a))
        .collect();
    let series: Vec<Series> = tests
        .iter()
        .zip(&labels)
        .filter(|(t, _)| t.response.is_some())
        .map(|(t, l)| {
            let r = t.response.expect("filtered");
            let span = r.after - r.before;
            Series {
                wide: false,
                label: l,
                points: t
                    .time_s
                    .iter()
                    .zip(&t.dp_valve_pa)
                    .filter(|(x, _)| **x >= t.step_time_s - 0.05)
                    .map(|(x, y)| (x - t.step_time_s, (y - r.before) / span))
                    .collect(),
            }
        })
        .collect();
    line_plot(
        &a.common.out.join("response_times.png"),
        &format!(
            "valve response at {} m/s: pressure-drop change after the current step",
            a.velocity
        ),
        "time after the step (s)",
        "fraction of the change",
        &series,
    )?;
    say!(
        "{:<14} {:>8} {:>14} {:>14} {:>12}",
        "step",
        "kind",
        "dp before (Pa)",
        "dp after (Pa)",
        "63 % (ms)"
    );
    let mut unsettled = 0;
    for (t, l) in tests.iter().zip(&labels) {
        let kind = if t.to_a > t.from_a {
            "closing"
        } else {
            "opening"
        };
        match t.response {
            Some(r) => {
                unsettled += usize::from(!r.settled);
                say!(
                    "{l:<14} {kind:>8} {:>14.0} {:>14.0} {:>12.1}{}",
                    r.before,
                    r.after,
                    1e3 * r.response_time_s,
                    if r.settled { "" } else { "  not settled" }
                )
            }
            None => say!(
                "{l:<14} {kind:>8} {:>14} {:>14} {:>12}",
                "-",
                "-",
                "no change"
            ),
        }
    }
    if unsettled > 0 {
        eprintln!(
            "note: {unsettled} record(s) end before the pressure drop settles ({} s after the step at {} m/s): their times are too short; lengthen --stroke or lower --velocity",
            0.5 * a.stroke / a.velocity,
            a.velocity
        );
    }
    Ok(())
}

pub fn run(c: CharacteriseCommand) -> Result<()> {
    match c {
        CharacteriseCommand::Response(a) => response(a)?,
        CharacteriseCommand::Spring(a) => {
            let strut = load(&a.common)?;
            let n = strut.accumulators();
            let curves = characterise::spring(&strut, a.amplitude, a.velocity, a.common.dt)?;
            let condition = format!("{} mm/s, +-{} mm", 1e3 * a.velocity, 1e3 * a.amplitude);
            write_spring(&a.common.out, &curves, n, &condition)?;
        }
        CharacteriseCommand::Damping(a) => {
            let strut = load(&a.common)?;
            let n = strut.accumulators();
            let curves =
                characterise::damping(&strut, a.amplitude, a.frequency, &a.currents, a.common.dt)?;
            write_damping(
                &a.common.out,
                &curves,
                n,
                &format!("sine of {} mm", 1e3 * a.amplitude),
            )?;
        }
    }
    Ok(())
}
