//! `hydrostrut vehicle run --model full` and `hydrostrut vehicle modes`: the full vehicle (the
//! body on two beam axles, a strut at each corner) over two tracks, and its linearised modes.
//! The physics is in `hydrostrut_vehicle::full`; this reads the files, applies the settings
//! and writes the outputs.

use super::full_plots;
use super::run::RunArgs;
use super::{data_files, input, input_read, Input};
use crate::number::Row;
use crate::output::{OutputFile, Staging};
use anyhow::{Context, Result};
use clap::Args;
use hydrostrut::config::StrutConfig;
use hydrostrut::strut::StrutParams;
use hydrostrut_vehicle::control::ControllerKind;
use hydrostrut_vehicle::full::config::{self as fconfig, is_full_section, FullConfig};
use hydrostrut_vehicle::full::history::{column_count, column_names, values_into};
use hydrostrut_vehicle::full::longitudinal::{SpeedPlan, SPEED_MAX_M_S};
use hydrostrut_vehicle::full::manoeuvre::steer::ManoeuvreSpec;
use hydrostrut_vehicle::full::manoeuvre::Manoeuvre;
use hydrostrut_vehicle::full::modes::{strut_modes, Mode};
use hydrostrut_vehicle::full::scenario::FullScenario;
use hydrostrut_vehicle::full::CORNERS;
use hydrostrut_vehicle::level::LevelReport;
use hydrostrut_vehicle::magic_formula::read_tir;
use hydrostrut_vehicle::psd::StreamingWelch;
use hydrostrut_vehicle::road::spec::split_track_events;
use hydrostrut_vehicle::scenario::{set_strut, Course};
use hydrostrut_vehicle::weighting::WkFilter;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The full vehicle and strut of a run, settings applied.
pub struct FullPrepared {
    /// The vehicle.
    pub vehicle: FullConfig,
    /// The strut at every corner.
    pub strut: StrutConfig,
    /// Its parameters.
    pub params: StrutParams,
    /// The files read.
    pub inputs: Vec<Input>,
}

/// Reads the full vehicle (`vehicle`, or the default Defender 110), the strut and the
/// `section.key=value` settings.
pub fn prepare(
    vehicle: Option<&Path>,
    strut: Option<&Path>,
    sets: &[String],
) -> Result<FullPrepared> {
    let mut v = match vehicle {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("{}: cannot read", p.display()))?;
            fconfig::parse(&text, &p.display().to_string())?
        }
        None => FullConfig::default(),
    };
    let (mut s, dir) = match strut {
        Some(p) => crate::config_file::load(Some(p))?,
        None => (StrutConfig::full_layout(), PathBuf::from(".")),
    };
    for set in sets {
        let (name, value) = set
            .split_once('=')
            .filter(|(name, _)| name.contains('.'))
            .with_context(|| format!("--set {set}: expected SECTION.KEY=VALUE"))?;
        let section = name.split('.').next().unwrap_or_default();
        let r = if is_full_section(section) {
            v.set(name, value)
        } else {
            set_strut(&mut s, name, value)
        };
        r.map_err(|e| anyhow::anyhow!("--set {set}: {e}"))?;
    }
    v.validate().context("the full-vehicle configuration")?;
    s.validate().context("the strut configuration")?;
    let params = s.strut_params_from(&dir).with_context(|| match strut {
        Some(p) => format!("{}: invalid configuration", p.display()),
        None => "the default full-layout strut".into(),
    })?;
    let mut inputs = Vec::new();
    if let Some(p) = vehicle {
        inputs.push(input("vehicle", p)?);
    }
    if let Some(p) = strut {
        inputs.push(input("strut", p)?);
    }
    inputs.extend(data_files(&s, &dir)?);
    Ok(FullPrepared {
        vehicle: v,
        strut: s,
        params,
        inputs,
    })
}

/// One line per corner on how it rests.
fn describe_corners(level: &[LevelReport; 4]) -> Vec<String> {
    CORNERS
        .iter()
        .zip(level)
        .map(|(name, r)| format!("{name:>11}: {}", super::describe_level(r)))
        .collect()
}

/// The modes as a table.
fn describe_modes(modes: &[Mode], rates: &[(f64, f64); 4]) -> Vec<String> {
    let mut out = vec![format!(
        "linearised struts (rate kN/m, damping N s/m): {}",
        CORNERS
            .iter()
            .zip(rates)
            .map(|(n, (k, c))| format!("{n} {:.1} / {c:.0}", k / 1e3))
            .collect::<Vec<_>>()
            .join(", ")
    )];
    out.push(format!(
        "{:<22} {:>10} {:>9}",
        "mode", "frequency", "damping"
    ));
    for m in modes {
        out.push(format!(
            "{:<22} {:>7.3} Hz {:>9.3}",
            m.name, m.frequency_hz, m.damping_ratio
        ));
    }
    out
}

/// `hydrostrut vehicle modes`.
#[derive(Args, Debug)]
pub struct ModesArgs {
    /// Full-vehicle TOML (default: the Defender 110; see `hydrostrut vehicle config --model
    /// full`).
    #[arg(long)]
    vehicle: Option<PathBuf>,
    /// Strut TOML (default: the embedded full layout, the 4S4CVD), at every corner.
    #[arg(long)]
    strut: Option<PathBuf>,
    /// Set a parameter, `section.key=value`, of the vehicle (body, front_axle, rear_axle,
    /// tyre, stroke, controller, run) or the strut; repeatable.
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    sets: Vec<String>,
    /// Velocity at which the struts' damping is linearised, m/s.
    #[arg(long, default_value_t = 0.1)]
    reference_velocity: f64,
}

/// Prints the levelled static state of every corner and the linearised vehicle's modes.
pub fn modes(a: ModesArgs) -> Result<()> {
    let p = prepare(a.vehicle.as_deref(), a.strut.as_deref(), &a.sets)?;
    let v = &p.vehicle;
    let (car, level) = hydrostrut_vehicle::full::level::level_struts(
        &p.params,
        v.data(),
        v.run.leveling,
        v.run.dt_s,
    )?;
    for l in describe_corners(&level) {
        say!("{l}");
    }
    let (modes, rates) = strut_modes(&car, &v.controller, a.reference_velocity)?;
    for l in describe_modes(&modes, &rates) {
        say!("{l}");
    }
    Ok(())
}

/// The manoeuvre of `--manoeuvre` and its options.
fn manoeuvre(a: &RunArgs, v: &FullConfig, inputs: &mut Vec<Input>) -> Result<Manoeuvre> {
    let mut spec = ManoeuvreSpec {
        name: a.manoeuvre.clone(),
        steer_deg: Some(a.steer_deg),
        steer_rate_deg_s: a.steer_rate_deg_s,
        radius_m: a.radius_m,
        speed_ramp_m_s2: a.speed_ramp_m_s2,
        ..Default::default()
    };
    if let Some(path) = &a.steer_file {
        let bytes =
            std::fs::read(path).with_context(|| format!("{}: cannot read", path.display()))?;
        let name = path.display().to_string();
        let t = hydrostrut::table::Table::read(
            &bytes[..],
            &name,
            &["time_s", "steering_wheel_rad"],
            &[],
        )?;
        t.require_rows(2)?;
        t.require_increasing("time_s")?;
        t.require_range("steering_wheel_rad", -100.0, 100.0, "rad")?;
        inputs.push(input_read("steering-wheel angle", path, &bytes));
        let (ts, angle) = (
            t.column("time_s").unwrap_or_default(),
            t.column("steering_wheel_rad").unwrap_or_default(),
        );
        spec.series = Some(ts.iter().copied().zip(angle.iter().copied()).collect());
        spec.series_source = name;
    }
    Ok(spec.build(v.body.width_m, a.speed_kmh / 3.6)?)
}

/// A driven run's target speed: `--speed-file`'s rows, or `--speed-kmh` held by the driver
/// (`--driven`); `None` holds the speed exactly.
fn speed_plan(a: &RunArgs, inputs: &mut Vec<Input>) -> Result<Option<SpeedPlan>> {
    let Some(path) = &a.speed_file else {
        return Ok(if a.driven {
            Some(SpeedPlan::constant(a.speed_kmh / 3.6)?)
        } else {
            None
        });
    };
    let bytes = std::fs::read(path).with_context(|| format!("{}: cannot read", path.display()))?;
    let name = path.display().to_string();
    let t = hydrostrut::table::Table::read(&bytes[..], &name, &["time_s", "speed_m_s"], &[])?;
    t.require_rows(1)?;
    t.require_increasing("time_s")?;
    t.require_range("speed_m_s", 0.0, SPEED_MAX_M_S, "m/s")?;
    inputs.push(input_read("target speed", path, &bytes));
    let (ts, u) = (
        t.column("time_s").unwrap_or_default(),
        t.column("speed_m_s").unwrap_or_default(),
    );
    Ok(Some(SpeedPlan::new(
        ts.iter().copied().zip(u.iter().copied()).collect(),
        &name,
    )?))
}

/// `hydrostrut vehicle run --model full`.
pub fn run(a: RunArgs) -> Result<()> {
    let s = &a.setup;
    let mut p = prepare(s.vehicle.as_deref(), s.strut.as_deref(), &s.sets)?;
    let mut inputs = p.inputs.clone();
    if let Some(k) = &a.controller {
        p.vehicle.controller.kind =
            ControllerKind::from_name(k).map_err(|e| anyhow::anyhow!("--controller: {e}"))?;
    }
    if a.handling.is_some() {
        anyhow::bail!("--handling: the full vehicle's switch signal is not read from a file yet; run the quarter car (--model quarter) for it");
    }
    let (base, profile) = hydrostrut_vehicle::road::profile_file::base(&a.road, Path::new("."))
        .map_err(anyhow::Error::msg)?;
    if let Some(bytes) = &profile {
        let file = a
            .road
            .trim_start_matches(hydrostrut_vehicle::road::profile_file::PREFIX);
        inputs.push(input_read("road profile", Path::new(file), bytes));
    }
    let (events, track_events) = split_track_events(&a.events)?;
    if let Some(path) = &a.tir {
        let (tir, bytes) = read_tir(path).map_err(anyhow::Error::msg)?;
        for w in &tir.warnings {
            eprintln!("warning: {w}");
        }
        p.vehicle.magic_formula = tir.params;
        inputs.push(input_read("tyre property file", path, &bytes));
    }
    let manoeuvre = manoeuvre(&a, &p.vehicle, &mut inputs)?;
    let scenario = FullScenario {
        vehicle: p.vehicle,
        strut: p.strut.clone(),
        course: Course {
            base,
            events,
            speed_m_s: a.speed_kmh / 3.6,
            duration_s: a.duration,
        },
        manoeuvre,
        track_events,
        speed: speed_plan(&a, &mut inputs)?,
    };
    let built = scenario.build(&p.params)?;
    for w in &built.warnings {
        eprintln!("warning: {w}");
    }
    for l in describe_corners(&built.level) {
        eprintln!("{l}");
    }
    let stage = Staging::create(&a.out)?;
    let mut csv = OutputFile::create(&stage.path("history.csv"))?;
    writeln!(csv.writer(), "{}", column_names().join(","))?;
    let steps = built.steps();
    let every = steps.div_ceil(super::PLOT_POINTS).max(1);
    let mut kept: Vec<Vec<f64>> = Vec::new();
    let mut values = Vec::with_capacity(column_count());
    let mut row = Row::new(column_count());
    let mut failure: Option<std::io::Error> = None;
    let bar = crate::progress::bar(steps as u64, "steps");
    let mut n = 0usize;
    // the W_k-weighted vertical acceleration at both seats, for their spectral densities
    let dt = built.car.dt_s;
    let b = &p.vehicle.body;
    let seats = [
        (b.driver_x_m, b.driver_y_m),
        (b.passenger_x_m, b.passenger_y_m),
    ];
    let mut wk = seats.map(|_| WkFilter::new(dt));
    // 4 s segments (0.25 Hz resolution), shorter for a short run: two segments at least
    let counted = (built.options.duration_s - built.options.metrics_from_s).max(0.0) / dt;
    let mut segment = ((4.0 / dt) as usize).next_power_of_two().min(1 << 16);
    while segment > 16 && segment as f64 > 0.5 * counted {
        segment /= 2;
    }
    let mut welch = seats.map(|_| StreamingWelch::new(segment, dt));
    let from_s = built.options.metrics_from_s;
    let summary = built.run(|o| {
        for ((f, w), (x, y)) in wk.iter_mut().zip(welch.iter_mut()).zip(seats) {
            let a = f.step(o.body_acceleration_at(x, y));
            if o.time_s >= from_s {
                w.push(a);
            }
        }
        values_into(o, &mut values);
        row.clear();
        for &x in &values {
            row.push(x);
        }
        if let Err(e) = csv.writer().write_all(row.line()) {
            failure = Some(e);
            return false;
        }
        if n % every == 0 {
            kept.push(values.clone());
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
    let (modes, rates) = strut_modes(&built.car, &p.vehicle.controller, 0.1)?;
    let json = serde_json::json!({
        "metrics": summary,
        "energy": {
            "balance": summary.energy,
            "gap_j": summary.energy.gap_j(),
            "relative_gap": summary.energy.relative_gap(),
        },
        "static": built.level,
        "modes": modes,
        "linearised_struts": rates.map(|(k, c)| serde_json::json!({"rate_n_m": k, "damping_n_s_m": c})),
        "iso2631_comfort": {
            "driver_weighted_rms_m_s2": summary.driver.weighted_rms_m_s2,
            "driver_annex_c_reaction": hydrostrut_vehicle::comfort::reaction(summary.driver.weighted_rms_m_s2),
            "passenger_weighted_rms_m_s2": summary.passenger.weighted_rms_m_s2,
            "passenger_annex_c_reaction": hydrostrut_vehicle::comfort::reaction(summary.passenger.weighted_rms_m_s2),
        },
        "provenance": {
            "hydrostrut_version": env!("CARGO_PKG_VERSION"),
            "model": "full",
            "vehicle": p.vehicle,
            "strut": p.strut,
            "inputs": inputs,
        },
        "run": {
            "road": a.road,
            "events": a.events,
            "speed_m_s": a.speed_kmh / 3.6,
            "duration_s": a.duration,
            "dt_s": p.vehicle.run.dt_s,
            "steps": summary.steps,
            "controller": p.vehicle.controller,
        },
    });
    let mut f = OutputFile::create(&stage.path("metrics.json"))?;
    writeln!(f.writer(), "{}", serde_json::to_string_pretty(&json)?)?;
    f.commit()?;
    for l in describe_modes(&modes, &rates) {
        say!("{l}");
    }
    say!(
        "ISO 2631-1 W_k weighted RMS: driver {:.3} m/s2 ({}), rear passenger {:.3} m/s2; VDV {:.3} / {:.3} m/s1.75",
        summary.driver.weighted_rms_m_s2,
        hydrostrut_vehicle::comfort::reaction(summary.driver.weighted_rms_m_s2),
        summary.passenger.weighted_rms_m_s2,
        summary.driver.vdv_m_s1_75,
        summary.passenger.vdv_m_s1_75
    );
    say!(
        "roll: largest {:.2} deg, RMS {:.2} deg, rate RMS {:.2} deg/s; pitch: largest {:.2} deg",
        summary
            .roll_rad
            .max
            .abs()
            .max(summary.roll_rad.min.abs())
            .to_degrees(),
        summary.roll_rad.rms.to_degrees(),
        summary.roll_rate_rad_s.rms.to_degrees(),
        summary
            .pitch_rad
            .max
            .abs()
            .max(summary.pitch_rad.min.abs())
            .to_degrees()
    );
    for (name, m) in CORNERS.iter().zip(&summary.corners) {
        say!(
            "{name:>11}: dynamic tyre load {:.3}, {:.3} s off the ground, travel RMS {:.1} mm, {:.3} s on the bump stop, strut dissipated {:.0} J",
            m.dynamic_tyre_load_ratio,
            m.time_off_ground_s,
            m.travel_m.rms * 1e3,
            m.time_on_bump_stop_s,
            m.strut_dissipated_j
        );
    }
    let h = &summary.handling;
    say!(
        "lateral acceleration: largest {:.2} m/s2; yaw rate largest {:.1} deg/s; load transfer ratio front {:.2}, rear {:.2}; wheel lift front {:.3} s, rear {:.3} s, two wheels of a side {:.3} s",
        h.lateral_acceleration_m_s2.max.max(-h.lateral_acceleration_m_s2.min),
        h.yaw_rate_rad_s.max.max(-h.yaw_rate_rad_s.min).to_degrees(),
        h.load_transfer_ratio_max[0],
        h.load_transfer_ratio_max[1],
        h.wheel_lift_s[0],
        h.wheel_lift_s[1],
        h.two_wheel_lift_s
    );
    if let Some(lc) = &summary.manoeuvre.lane_change {
        say!(
            "lane change: {} of {} cones hit, path deviation largest {:.2} m, RMS {:.2} m{}",
            lc.cones_hit,
            lc.cones,
            lc.path_deviation_max_m,
            lc.path_deviation_rms_m,
            if lc.completed {
                ""
            } else {
                "; the run ended before lane C's end"
            }
        );
    }
    if let Some(r) = &summary.manoeuvre.step_steer {
        say!(
            "step steer: steady yaw rate {:.2} deg/s (gain {:.3} 1/s), overshoot {:.1} %, response time {:.3} s, peak at {:.3} s; steady lateral acceleration {:.2} m/s2",
            r.yaw_rate_steady_rad_s.to_degrees(),
            r.yaw_rate_gain_1_s,
            100.0 * r.yaw_rate_overshoot,
            r.yaw_rate_response_time_s,
            r.yaw_rate_peak_time_s,
            r.lateral_acceleration_steady_m_s2
        );
    }
    if let Some(r) = &summary.manoeuvre.circle {
        let method = if summary.manoeuvre.name == "circle" {
            "constant speed"
        } else {
            "constant radius"
        };
        say!(
            "steady-state circle ({method}, 0.1-0.3 g): understeer gradient {:.2} deg/g, roll gradient {:.2} deg/g ({} samples)",
            r.understeer_gradient_deg_g,
            r.roll_gradient_deg_g,
            r.samples
        );
    } else if summary.manoeuvre.name.starts_with("circle") {
        eprintln!("warning: the steer ramp never held 0.1-0.3 g for two steps: no gradients (a longer --duration or a faster --steer-rate-deg-s)");
    }
    if h.beyond_small_angles {
        eprintln!(
            "warning: the body rolled beyond {:.0} deg: the vehicle was rolling over and the model's small angles no longer hold; the results after that mean nothing",
            hydrostrut_vehicle::full::handling::SMALL_ANGLE_RAD.to_degrees()
        );
    }
    say!(
        "energy balance gap {:.1e} of the energy turnover",
        summary.energy.relative_gap()
    );
    if let Some(w) = summary.energy.warning(built.car.dt_s) {
        eprintln!("warning: {w}");
    }
    if a.plots != "none" {
        full_plots::plots(&a, &stage.path(""), &kept)?;
        full_plots::seat_psd_plot(&a, &stage.path(""), &welch)?;
        if let Manoeuvre::LaneChange(lc) = &built.scenario.manoeuvre {
            full_plots::plan_plot(&a, &stage.path(""), &kept, lc, &p.vehicle)?;
        }
    }
    stage.commit()?;
    say!("wrote {}", a.out.display());
    Ok(())
}
