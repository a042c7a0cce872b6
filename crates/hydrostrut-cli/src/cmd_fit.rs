//! `hydrostrut fit`: the valve map and the friction table from test-bench recordings.

use crate::config_file;
use crate::output::OutputFile;
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use hydrostrut_lab::fit::{
    friction_points, friction_table_points, read_recording, valve_map_points, valve_points,
    SegmentOptions,
};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The fits.
#[derive(Subcommand, Debug)]
pub enum FitCommand {
    /// The valve map from constant-velocity triangular tests at several currents: one point
    /// (mean velocity, current, mean pressure drop) per constant-velocity segment.
    Valve(FitArgs),
    /// The friction table from slow tests: force less the pressure force, per segment.
    Friction(FitArgs),
    /// The uncertain physical parameters (charge volume, oil volume or bulk modulus, thermal
    /// time constant) from a slow spring test, by least squares on the force.
    Spring(SpringArgs),
    /// Valve 1's closing and opening time constants from recordings of one current step each:
    /// the model's 63 % response times matched to the recorded ones in least squares.
    Response(ResponseArgs),
}

/// `fit response`.
#[derive(Args, Debug)]
pub struct ResponseArgs {
    /// Folder of recordings (every `*.csv`): time_s, displacement_m (velocity_m_s),
    /// current_1_a with one step, and the pressure-drop column.
    #[arg(long)]
    recordings: PathBuf,
    /// Starting configuration (default: the embedded test layout).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Column holding the pressure drop (a model output name).
    #[arg(long, default_value = "dp_valve_1_pa")]
    column: String,
    /// Averaging window before the step and at the end of each record, s.
    #[arg(long, default_value_t = 0.03)]
    window: f64,
    /// Print the fit as JSON.
    #[arg(long)]
    json: bool,
    /// Write the configuration with the fitted constants (TOML) to this file.
    #[arg(long)]
    output: Option<PathBuf>,
}

fn response(a: ResponseArgs) -> Result<()> {
    let (mut cfg, dir) = config_file::load(a.config.as_deref())?;
    config_file::require_valve_layout(&cfg, "hydrostrut fit")?;
    let data = hydrostrut::io::load_data(&cfg, &dir)?;
    let recs = read_dir(&a.recordings)?;
    let fit = hydrostrut_lab::fit::fit_response(&cfg, &data, &recs, &a.column, a.window)?;
    if let Some(t) = fit.closing_time_constant_s {
        cfg.valve_1.closing_time_constant_s = t;
    }
    if let Some(t) = fit.opening_time_constant_s {
        cfg.valve_1.opening_time_constant_s = t;
    }
    if a.json {
        let steps: Vec<_> = fit
            .steps
            .iter()
            .map(|s| serde_json::json!({"recording": s.source, "from_a": s.from_a, "to_a": s.to_a, "step_time_s": s.step_time_s, "measured_s": s.measured_s, "model_s": s.model_s}))
            .collect();
        say!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "closing_time_constant_s": fit.closing_time_constant_s,
                "opening_time_constant_s": fit.opening_time_constant_s,
                "steps": steps,
            }))?
        );
    } else {
        let show =
            |t: Option<f64>| t.map_or("(no steps)".to_string(), |t| format!("{:.2} ms", 1e3 * t));
        say!(
            "closing_time_constant_s  {}",
            show(fit.closing_time_constant_s)
        );
        say!(
            "opening_time_constant_s  {}",
            show(fit.opening_time_constant_s)
        );
        say!(
            "{:<40} {:>14} {:>12} {:>12}",
            "recording",
            "step",
            "63 % (ms)",
            "model (ms)"
        );
        for s in &fit.steps {
            say!(
                "{:<40} {:>14} {:>12.1} {:>12.1}",
                s.source,
                format!("{} -> {} A", s.from_a, s.to_a),
                1e3 * s.measured_s,
                1e3 * s.model_s
            );
        }
    }
    if let Some(out) = &a.output {
        let mut file = OutputFile::create(out)?;
        file.writer()
            .write_all(config_file::render(&cfg)?.as_bytes())?;
        file.commit()?;
        eprintln!("wrote the fitted configuration to {}", out.display());
    }
    Ok(())
}

/// `fit spring`.
#[derive(Args, Debug)]
pub struct SpringArgs {
    /// The spring test: time_s, displacement_m (velocity_m_s), current_1_a, force_n.
    #[arg(long)]
    recording: PathBuf,
    /// Starting configuration (default: the embedded test layout).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Parameters to fit, comma separated, by field name or `section.field`: the charge volume
    /// and thermal time constant of accumulator 1, the oil volume or bulk modulus (they enter
    /// only as their ratio: fit one of them). Default: charge volume, oil volume, thermal time
    /// constant.
    #[arg(long, value_delimiter = ',')]
    parameters: Vec<String>,
    /// Print the fitted values as JSON under their configuration field names.
    #[arg(long)]
    json: bool,
    /// Write the fitted configuration (TOML) to this file.
    #[arg(long)]
    output: Option<PathBuf>,
}

fn spring(a: SpringArgs) -> Result<()> {
    use hydrostrut_lab::fit::{fit_spring_with, SpringParameter as P};
    let (cfg, dir) = config_file::load(a.config.as_deref())?;
    config_file::require_valve_layout(&cfg, "hydrostrut fit")?;
    let params = if a.parameters.is_empty() {
        P::DEFAULT.to_vec()
    } else {
        a.parameters
            .iter()
            .map(|n| P::parse(n))
            .collect::<Result<Vec<_>, _>>()
            .context("--parameters")?
    };
    let text = std::fs::read_to_string(&a.recording)
        .with_context(|| format!("{}: cannot read", a.recording.display()))?;
    let recording = read_recording(
        &text,
        &a.recording.display().to_string(),
        &["time_s", "displacement_m", "force_n"],
        &["velocity_m_s"],
    )?;
    let data = hydrostrut::io::load_data(&cfg, &dir)?;
    // progress on standard error: the fit runs the model a few dozen times
    let pb =
        indicatif::ProgressBar::with_draw_target(None, indicatif::ProgressDrawTarget::stderr());
    pb.set_style(
        indicatif::ProgressStyle::with_template("{spinner} fit spring: {msg} ({elapsed})")
            .expect("valid template"),
    );
    pb.set_message("starting");
    pb.enable_steady_tick(std::time::Duration::from_millis(200));
    let fit = fit_spring_with(&cfg, &data, &recording, &params, |k, rms| {
        pb.set_message(format!("iteration {k}, RMS force error {rms:.3} N"));
    });
    pb.finish_and_clear();
    let fit = fit?;
    if a.json {
        let mut m = serde_json::Map::new();
        for f in &fit.parameters {
            m.insert(
                f.parameter.field().to_string(),
                serde_json::json!({"value": f.value, "sigma": f.sigma}),
            );
        }
        m.insert("rms_error_n".into(), serde_json::json!(fit.rms_n));
        say!(
            "{}",
            serde_json::to_string_pretty(&serde_json::Value::Object(m))?
        );
    } else {
        for f in &fit.parameters {
            say!(
                "{:<26} {:>14.6e} +- {:.2e}",
                f.parameter.field(),
                f.value,
                f.sigma
            );
        }
        say!(
            "remaining RMS force error {:.3} N after {} iterations",
            fit.rms_n,
            fit.iterations
        );
    }
    if let Some(out) = &a.output {
        let mut file = OutputFile::create(out)?;
        file.writer()
            .write_all(config_file::render(&fit.config)?.as_bytes())?;
        file.commit()?;
        eprintln!("wrote the fitted configuration to {}", out.display());
    }
    Ok(())
}

/// Options of both fits.
#[derive(Args, Debug)]
pub struct FitArgs {
    /// Folder of recordings (every `*.csv` in it).
    #[arg(long)]
    recordings: PathBuf,
    /// The table to write (CSV the model reads).
    #[arg(long)]
    output: PathBuf,
    /// Configuration TOML, for the piston area and atmospheric pressure (friction) and to check
    /// the fitted map builds (default: the embedded test layout).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Largest relative velocity deviation within a segment.
    #[arg(long, default_value_t = 0.02)]
    velocity_tolerance: f64,
    /// Shortest segment, s.
    #[arg(long, default_value_t = 0.05)]
    min_duration: f64,
}

fn read_dir(dir: &Path) -> Result<Vec<(String, String)>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("{}: cannot read the folder", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().and_then(|e| e.to_str()) == Some("csv"))
        .collect();
    files.sort();
    if files.is_empty() {
        bail!("{}: no .csv recordings", dir.display());
    }
    files
        .iter()
        .map(|p| {
            Ok((
                p.display().to_string(),
                std::fs::read_to_string(p)
                    .with_context(|| format!("{}: cannot read", p.display()))?,
            ))
        })
        .collect()
}

pub fn run(c: FitCommand) -> Result<()> {
    let (a, valve) = match c {
        FitCommand::Valve(a) => (a, true),
        FitCommand::Friction(a) => (a, false),
        FitCommand::Spring(a) => return spring(a),
        FitCommand::Response(a) => return response(a),
    };
    let (cfg, _) = config_file::load(a.config.as_deref())?;
    config_file::require_valve_layout(&cfg, "hydrostrut fit")?;
    let recs = read_dir(&a.recordings)?;
    let opts = SegmentOptions {
        velocity_tolerance: a.velocity_tolerance,
        min_duration_s: a.min_duration,
        ..SegmentOptions::default()
    };
    let header = format!(
        "# Fitted by `hydrostrut fit {}` from {} recordings in {}.\n",
        if valve { "valve" } else { "friction" },
        recs.len(),
        a.recordings.display()
    );
    let name = a.output.display().to_string();
    // the table is checked before it is written: a fit that cannot make a model writes nothing
    let text = if valve {
        let pts = valve_points(&recs, &opts)?;
        if pts.len() < 3 {
            bail!(
                "{}: found {} constant-velocity segments, at least 3 needed",
                a.recordings.display(),
                pts.len()
            );
        }
        let (pts, currents) = valve_map_points(pts);
        let mut text = header;
        text.push_str("velocity_m_s,current_a,pressure_drop_pa\n");
        for [v, i, dp] in &pts {
            text.push_str(&format!("{v},{i},{dp}\n"));
        }
        let map = hydrostrut::io::valve_map_from_csv(
            &text,
            &name,
            hydrostrut::valve::MapOptions::of(&cfg.valve_1),
        )
        .with_context(|| format!("{name}: the fitted points do not make a valve map"))?;
        let mono = if map.monotonicity_violation().is_some() {
            " (not monotonic in velocity: add data or use map_transform = \"asinh\")"
        } else {
            ""
        };
        say!(
            "wrote {} points at currents {:?} A to {name}{mono}",
            pts.len(),
            currents
        );
        text
    } else {
        let area = std::f64::consts::PI * cfg.strut.piston_diameter_m.powi(2) / 4.0;
        let pts = friction_points(&recs, area, cfg.strut.atmospheric_pressure_pa, &opts)?;
        if pts.len() < 2 {
            bail!(
                "{}: found {} constant-velocity segments, at least 2 needed",
                a.recordings.display(),
                pts.len()
            );
        }
        let pts = friction_table_points(pts);
        let mut text = header;
        text.push_str("velocity_m_s,friction_n\n");
        for [v, f] in &pts {
            text.push_str(&format!("{v},{f}\n"));
        }
        hydrostrut::io::friction_from_csv(&text, &name)
            .with_context(|| format!("{name}: the fitted points do not make a friction table"))?;
        say!("wrote {} points to {name}", pts.len());
        text
    };
    let mut file = OutputFile::create(&a.output)?;
    file.writer().write_all(text.as_bytes())?;
    file.commit()?;
    Ok(())
}
