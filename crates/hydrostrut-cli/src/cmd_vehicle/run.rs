//! `hydrostrut vehicle run`: the quarter car over a road; the time history streamed to
//! `history.csv`, the metrics to `metrics.json`, plots of body and weighted acceleration,
//! travel, tyre force and currents against time, and the weighted acceleration's spectral
//! density.

use super::{describe_level, Setup, PLOT_POINTS};
use crate::number::Row;
use crate::output::{OutputFile, Staging};
use crate::plot::{line_plot, line_plot_log_x, Series};
use anyhow::{Context, Result};
use clap::Args;
use hydrostrut_vehicle::control::ControllerKind;
use hydrostrut_vehicle::history::{values, HISTORY_COLUMNS};
use hydrostrut_vehicle::psd::StreamingWelch;
use hydrostrut_vehicle::road::spec::parse_event;
use hydrostrut_vehicle::run::Signal;
use hydrostrut_vehicle::scenario::{Course, Scenario};
use std::io::Write;
use std::path::{Path, PathBuf};

/// `hydrostrut vehicle run`.
#[derive(Args, Debug)]
pub struct RunArgs {
    #[command(flatten)]
    pub(crate) setup: Setup,
    /// The vehicle model: `quarter` (one corner) or `full` (the body on two beam axles, a
    /// strut at each corner, two tracks; `--vehicle` then names a full-vehicle TOML, see
    /// `hydrostrut vehicle config --model full`).
    #[arg(long, default_value = "quarter", value_parser = ["quarter", "full"])]
    pub(crate) model: String,
    /// Road: `iso:CLASS[:SEED]` (ISO 8608, A-H), `flat`, or `profile:FILE.csv` (columns
    /// distance_m, elevation_m).
    #[arg(long, default_value = "iso:C")]
    pub(crate) road: String,
    /// An event on the road, `KIND:START,HEIGHT,LENGTH` in metres (KIND bump, pothole or step);
    /// repeatable. With `--model full` it lies across both tracks, or with a `left:` or `right:`
    /// prefix under one side's wheels only.
    #[arg(long = "event")]
    pub(crate) events: Vec<String>,
    /// Speed, km/h.
    #[arg(long, default_value_t = 72.0)]
    pub(crate) speed_kmh: f64,
    /// Simulated time, s.
    #[arg(long, default_value_t = 20.0)]
    pub(crate) duration: f64,
    /// Controller (overrides [controller] kind).
    #[arg(long, value_parser = clap::builder::PossibleValuesParser::new(ControllerKind::names()))]
    pub(crate) controller: Option<String>,
    /// The switch's handling signal: CSV with columns time_s and the signal (lateral
    /// acceleration, say), named by --handling-column.
    #[arg(long)]
    pub(crate) handling: Option<PathBuf>,
    /// Column of the handling CSV.
    #[arg(long, default_value = "lateral_acceleration_m_s2")]
    pub(crate) handling_column: String,
    /// The full vehicle's manoeuvre: `none` (straight ahead), `dlc` (ISO 3888-1 double lane
    /// change under the preview driver), `step-steer` (ISO 7401), `circle` (ISO 4138 at
    /// constant speed: the steering wheel turned at a constant rate), `circle-radius` (ISO 4138
    /// on a constant radius: the driver on a circle of --radius-m, the driven speed raised from
    /// --speed-kmh at --speed-ramp-m-s2 from 3 s), `steer-file` (the steering-wheel angle of
    /// --steer-file).
    #[arg(long, default_value = "none", value_parser = ["none", "dlc", "step-steer", "circle", "circle-radius", "steer-file"])]
    pub(crate) manoeuvre: String,
    /// Steering-wheel angle of the step steer, degrees (left positive).
    #[arg(long, default_value_t = 60.0, allow_negative_numbers = true)]
    pub(crate) steer_deg: f64,
    /// Steering-wheel rate of the step steer or the circle's ramp, degrees per second
    /// (default: 400 for the step, 5 for the ramp).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) steer_rate_deg_s: Option<f64>,
    /// Radius of the circle of `--manoeuvre circle-radius`, m (default 40).
    #[arg(long)]
    pub(crate) radius_m: Option<f64>,
    /// Rate at which `--manoeuvre circle-radius` raises the speed, m/s2 (default 0.05).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) speed_ramp_m_s2: Option<f64>,
    /// Steering-wheel angle against time for `--manoeuvre steer-file`: CSV with columns
    /// time_s and steering_wheel_rad.
    #[arg(long)]
    pub(crate) steer_file: Option<PathBuf>,
    /// Drive the full vehicle: its forward speed follows from the tyres' longitudinal forces,
    /// which the driver asks for to hold --speed-kmh (or the target of --speed-file); without
    /// it the speed is held exactly.
    #[arg(long)]
    pub(crate) driven: bool,
    /// Target speed against time of a driven run (implies --driven): CSV with columns time_s
    /// and speed_m_s; the vehicle starts at the first row's speed.
    #[arg(long)]
    pub(crate) speed_file: Option<PathBuf>,
    /// The tyres' Magic Formula coefficients from a TNO .tir property file (replaces
    /// [magic_formula]).
    #[arg(long)]
    pub(crate) tir: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "hydrostrut-vehicle")]
    pub(crate) out: PathBuf,
    /// Plot format: png, svg, or none.
    #[arg(long, default_value = "png", value_parser = ["png", "svg", "none"])]
    pub(crate) plots: String,
}

fn controller_kind(name: &str) -> Result<ControllerKind> {
    ControllerKind::from_name(name).map_err(|e| anyhow::anyhow!("--controller: {e}"))
}

fn read_table(path: &PathBuf, columns: &[&str]) -> Result<hydrostrut::table::Table> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("{}: cannot read", path.display()))?;
    Ok(hydrostrut::table::Table::read(
        text.as_bytes(),
        &path.display().to_string(),
        columns,
        &[],
    )?)
}

pub fn run(a: RunArgs) -> Result<()> {
    if a.manoeuvre != "none" || a.steer_file.is_some() || a.tir.is_some() {
        anyhow::bail!(
            "--manoeuvre, --steer-file and --tir steer the full vehicle: add --model full (the quarter car has no lateral motion)"
        );
    }
    if a.driven || a.speed_file.is_some() {
        anyhow::bail!(
            "--driven and --speed-file drive the full vehicle: add --model full (the quarter car's speed is the road's)"
        );
    }
    let mut p = a.setup.prepare()?;
    let mut inputs = p.inputs.clone();
    if let Some(k) = &a.controller {
        p.setup.vehicle.controller.kind = controller_kind(k)?;
    }
    let speed = a.speed_kmh / 3.6;
    let (base, profile) = hydrostrut_vehicle::road::profile_file::base(&a.road, Path::new("."))
        .map_err(anyhow::Error::msg)?;
    // hashed from the bytes the profile was read from (not read again)
    if let Some(bytes) = &profile {
        let file = a
            .road
            .trim_start_matches(hydrostrut_vehicle::road::profile_file::PREFIX);
        inputs.push(super::input_read("road profile", Path::new(file), bytes));
    }
    let events = a
        .events
        .iter()
        .map(|e| parse_event(e))
        .collect::<Result<Vec<_>, _>>()?;
    let handling = match &a.handling {
        Some(path) => {
            let t = read_table(path, &["time_s", a.handling_column.as_str()])?;
            inputs.push(super::input("handling signal", path)?);
            Some(Signal::new(
                t.column("time_s").unwrap_or_default().to_vec(),
                t.column(&a.handling_column).unwrap_or_default().to_vec(),
                &path.display().to_string(),
            )?)
        }
        None => None,
    };
    let scenario = Scenario {
        setup: p.setup.clone(),
        course: Course {
            base,
            events,
            speed_m_s: speed,
            duration_s: a.duration,
        },
        handling,
    };
    let built = scenario.build(&p.params)?;
    for w in &built.corner.warnings {
        eprintln!("warning: {w}");
    }
    let dt = p.setup.vehicle.run.dt_s;
    // every output staged, then moved into the folder together
    let stage = Staging::create(&a.out)?;
    eprintln!("{}", describe_level(&built.corner.level));

    let mut csv = OutputFile::create(&stage.path("history.csv"))?;
    let header: Vec<&str> = HISTORY_COLUMNS.iter().map(|c| c.0).collect();
    writeln!(csv.writer(), "{}", header.join(","))?;
    let steps = (a.duration / dt).round().max(1.0) as usize;
    let every = steps.div_ceil(PLOT_POINTS).max(1);
    let mut kept: Vec<[f64; HISTORY_COLUMNS.len()]> = Vec::new();
    // 4 s segments: 0.25 Hz resolution
    let mut welch = StreamingWelch::new(((4.0 / dt) as usize).next_power_of_two().min(1 << 16), dt);
    let mut row = Row::new(HISTORY_COLUMNS.len());
    let mut failure: Option<std::io::Error> = None;
    let bar = crate::progress::bar(steps as u64, "steps");
    let mut n = 0usize;
    let metrics_from_s = built.options.metrics_from_s;
    let summary = built.run(|r| {
        let v = values(r);
        row.clear();
        for x in v {
            row.push(x);
        }
        if let Err(e) = csv.writer().write_all(row.line()) {
            failure = Some(e);
            return false;
        }
        if r.out.time_s >= metrics_from_s {
            welch.push(r.weighted_m_s2);
        }
        if n % every == 0 {
            kept.push(v);
        }
        n += 1;
        if n % 4096 == 0 {
            bar.set_position(n as u64);
        }
        true
    })?;
    bar.finish_and_clear();
    if let Some(e) = failure {
        return Err(e)
            .with_context(|| format!("{}: cannot write", a.out.join("history.csv").display()));
    }
    csv.commit()?;

    let m = &summary.metrics;
    let json = serde_json::json!({
        "metrics": m,
        "energy": {
            "balance": summary.energy,
            "gap_j": summary.energy.gap_j(),
            "relative_gap": summary.energy.relative_gap(),
        },
        "static": built.corner.level,
        "iso2631_comfort": {
            "weighted_rms_m_s2": m.weighted_rms_m_s2,
            "annex_c_reaction": hydrostrut_vehicle::comfort::reaction(m.weighted_rms_m_s2),
        },
        "provenance": {
            "hydrostrut_version": env!("CARGO_PKG_VERSION"),
            "vehicle": p.setup.vehicle,
            "strut": p.setup.strut,
            "inputs": inputs,
        },
        "run": {
            "road": a.road,
            "events": a.events,
            "speed_m_s": speed,
            "duration_s": a.duration,
            "dt_s": dt,
            "steps": summary.steps,
            "controller": p.setup.vehicle.controller,
            "controller_gains": summary.gains,
        },
    });
    let mut f = OutputFile::create(&stage.path("metrics.json"))?;
    writeln!(f.writer(), "{}", serde_json::to_string_pretty(&json)?)?;
    f.commit()?;

    if let Some(g) = summary.gains.describe(p.setup.vehicle.controller.kind) {
        say!("controller {}: {g}", p.setup.vehicle.controller.kind.name());
    }
    say!(
        "ISO 2631-1 W_k weighted RMS {:.3} m/s2 ({} by Annex C), VDV {:.3} m/s1.75, crest factor {:.2}, MTVV {:.3} m/s2",
        m.weighted_rms_m_s2,
        hydrostrut_vehicle::comfort::reaction(m.weighted_rms_m_s2),
        m.vdv_m_s1_75,
        m.crest_factor,
        m.running_rms_max_m_s2
    );
    say!(
        "dynamic tyre load {:.3} of {:.0} N static, least {:.0} N, {:.3} s off the ground",
        m.dynamic_tyre_load_ratio,
        m.static_tyre_load_n,
        m.min_tyre_load_n,
        m.time_off_ground_s
    );
    say!(
        "travel RMS {:.1} mm ({:.1} to {:.1} mm), {:.3} s on the bump stop, {:.3} s on the rebound stop",
        m.travel_m.rms * 1e3,
        m.travel_m.min * 1e3,
        m.travel_m.max * 1e3,
        m.time_on_bump_stop_s,
        m.time_on_rebound_stop_s
    );
    say!(
        "dissipated: strut {:.0} J, tyre {:.0} J, stops {:.0} J; peak gas {:.1} K; energy balance gap {:.1e} of the energy turnover",
        m.strut_dissipated_j,
        m.tyre_dissipated_j,
        m.stop_dissipated_j,
        m.peak_gas_temperature_k,
        summary.energy.relative_gap()
    );
    if let Some(w) = summary.energy.warning(p.setup.vehicle.run.dt_s) {
        eprintln!("warning: {w}");
    }
    say!(
        "cavitation: {:.3} s with the oil column separated, largest cavity {:.2} ml",
        m.cavitating_s,
        m.largest_cavity_m3 * 1e6
    );
    if a.plots != "none" {
        plots(
            &a,
            &stage.path(""),
            &built.corner.car.element,
            &kept,
            &welch,
        )?;
    }
    stage.commit()?;
    say!("wrote {}", a.out.display());
    Ok(())
}

fn column(name: &str) -> usize {
    HISTORY_COLUMNS
        .iter()
        .position(|c| c.0 == name)
        .expect("a history column")
}

fn plots(
    a: &RunArgs,
    dir: &Path,
    strut: &hydrostrut::strut::Strut,
    kept: &[[f64; HISTORY_COLUMNS.len()]],
    welch: &StreamingWelch,
) -> Result<()> {
    let ext = &a.plots;
    let t = column("time_s");
    // the files hold SI; the plots the units an engineer reads (mm, kN)
    let scaled = |label: &'static str, name: &str, scale: f64| Series {
        label,
        points: kept
            .iter()
            .map(|r| (r[t], scale * r[column(name)]))
            .collect(),
        wide: false,
    };
    let curve = |label: &'static str, name: &str| scaled(label, name, 1.0);
    let title = format!("{} at {} km/h", a.road, a.speed_kmh);
    let plot = |file: &str, what: &str, unit: &str, series: &[Series]| {
        line_plot(
            &dir.join(format!("{file}.{ext}")),
            &format!("{what}, {title}"),
            "time, s",
            unit,
            series,
        )
    };
    plot(
        "body_acceleration",
        "body acceleration",
        "m/s2",
        &[
            curve("body", "body_acceleration_m_s2"),
            curve("W_k weighted", "weighted_acceleration_m_s2"),
        ],
    )?;
    plot(
        "travel",
        "strut travel from ride height",
        "mm",
        &[scaled("travel", "travel_m", 1e3)],
    )?;
    plot(
        "tyre_force",
        "tyre force",
        "kN",
        &[scaled("tyre", "tyre_force_n", 1e-3)],
    )?;
    // damping currents (the map's axis, the same sense for both valves) over the first 5 s,
    // where a controller's switching can be seen
    let window = kept.first().map_or(0.0, |r| r[t]) + 5.0;
    let mut currents = Vec::new();
    let labels = [
        ["valve 1 commanded", "valve 1 effective"],
        ["valve 2 commanded", "valve 2 effective"],
    ];
    // valve 2 first, its effective current wide, valve 1 thin on top: where both valves have
    // the same current (both open at one command) valve 1 is not hidden under valve 2
    let valves = strut.accumulators().min(2);
    for (k, labels) in labels.iter().enumerate().take(valves).rev() {
        for (j, name) in [
            format!("current_cmd_{}_a", k + 1),
            format!("current_eff_{}_a", k + 1),
        ]
        .iter()
        .enumerate()
        {
            let c = column(name);
            currents.push(Series {
                label: labels[j],
                points: kept
                    .iter()
                    .filter(|r| r[t] <= window)
                    .map(|r| (r[t], strut.damping_current(k, r[c])))
                    .collect(),
                wide: j == 1 && (k == 1 || valves == 1),
            });
        }
    }
    line_plot(
        &dir.join(format!("currents.{ext}")),
        &format!("valve damping currents, first 5 s, {title}"),
        "time, s",
        "damping current, A",
        &currents,
    )?;
    let (f, g) = welch.spectrum();
    if !f.is_empty() {
        let points = f
            .iter()
            .zip(&g)
            .filter(|(f, _)| **f >= 0.2 && **f <= 80.0)
            .map(|(f, g)| (*f, *g))
            .collect();
        line_plot_log_x(
            &dir.join(format!("weighted_psd.{ext}")),
            &format!("W_k-weighted body acceleration, {title}"),
            "frequency, Hz (logarithmic)",
            "PSD, (m/s2)2/Hz",
            &[Series {
                label: "Welch, Hann",
                points,
                wide: false,
            }],
        )?;
    }
    Ok(())
}
