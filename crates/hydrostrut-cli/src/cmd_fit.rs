//! `hydrostrut fit`: the valve map and the friction table from test-bench recordings.

use crate::config_file;
use crate::output::AtomicFile;
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use hydrostrut::fit::{friction_points, valve_points, SegmentOptions};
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
    /// Parameters to fit, comma separated: charge_volume_m3, volume_m3 (oil), bulk_modulus_pa,
    /// thermal_time_constant_s. The oil volume and bulk modulus enter only as their ratio: fit
    /// one of them.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "charge_volume_m3,volume_m3,thermal_time_constant_s"
    )]
    parameters: Vec<String>,
    /// Print the fitted values as JSON under their configuration field names.
    #[arg(long)]
    json: bool,
    /// Write the fitted configuration (TOML) to this file.
    #[arg(long)]
    output: Option<PathBuf>,
}

fn spring(a: SpringArgs) -> Result<()> {
    use hydrostrut::fit::{fit_spring, SpringParameter as P};
    let (cfg, dir) = config_file::load(a.config.as_deref())?;
    let mut params = Vec::new();
    for name in &a.parameters {
        params.push(match name.as_str() {
            "charge_volume_m3" => P::ChargeVolume,
            "volume_m3" | "oil.volume_m3" => P::OilVolume,
            "bulk_modulus_pa" | "oil.bulk_modulus_pa" => P::BulkModulus,
            "thermal_time_constant_s" => P::ThermalTimeConstant,
            other => bail!("--parameters: unknown parameter `{other}` (charge_volume_m3, volume_m3, bulk_modulus_pa, thermal_time_constant_s)"),
        });
    }
    let text = std::fs::read_to_string(&a.recording)
        .with_context(|| format!("{}: cannot read", a.recording.display()))?;
    let fit = fit_spring(
        &cfg,
        &dir,
        &text,
        &a.recording.display().to_string(),
        &params,
    )
    .map_err(anyhow::Error::msg)?;
    if a.json {
        let mut m = serde_json::Map::new();
        for f in &fit.parameters {
            m.insert(
                f.parameter.field().to_string(),
                serde_json::json!({"value": f.value, "sigma": f.sigma}),
            );
        }
        m.insert("rms_error_n".into(), serde_json::json!(fit.rms_n));
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::Value::Object(m))?
        );
    } else {
        for f in &fit.parameters {
            println!(
                "{:<26} {:>14.6e} +- {:.2e}",
                f.parameter.field(),
                f.value,
                f.sigma
            );
        }
        println!(
            "remaining RMS force error {:.3} N after {} iterations",
            fit.rms_n, fit.iterations
        );
    }
    if let Some(out) = &a.output {
        let mut file = AtomicFile::create(out)?;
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
    };
    let (cfg, dir) = config_file::load(a.config.as_deref())?;
    let recs = read_dir(&a.recordings)?;
    let opts = SegmentOptions {
        velocity_tolerance: a.velocity_tolerance,
        min_duration_s: a.min_duration,
        ..SegmentOptions::default()
    };
    let mut file = AtomicFile::create(&a.output)?;
    let header = format!(
        "# Fitted by `hydrostrut fit {}` from {} recordings in {}.\n",
        if valve { "valve" } else { "friction" },
        recs.len(),
        a.recordings.display()
    );
    if valve {
        let mut pts = valve_points(&recs, &opts)?;
        if pts.len() < 3 {
            bail!(
                "{}: found {} constant-velocity segments, at least 3 needed",
                a.recordings.display(),
                pts.len()
            );
        }
        // no flow, no drop: a zero point per current
        let mut currents: Vec<f64> = pts.iter().map(|p| p[1]).collect();
        currents.sort_by(|x, y| x.total_cmp(y));
        currents.dedup();
        for &i in &currents {
            pts.push([0.0, i, 0.0]);
        }
        pts.sort_by(|x, y| x[1].total_cmp(&y[1]).then(x[0].total_cmp(&y[0])));
        // merge repeated (velocity, current) points
        pts.dedup_by(|x, y| {
            if (x[0] - y[0]).abs() < 1e-9 && x[1] == y[1] {
                y[2] = 0.5 * (x[2] + y[2]);
                true
            } else {
                false
            }
        });
        let w = file.writer();
        w.write_all(header.as_bytes())?;
        writeln!(w, "velocity_m_s,current_a,pressure_drop_pa")?;
        for [v, i, dp] in &pts {
            writeln!(w, "{v},{i},{dp}")?;
        }
        file.commit()?;
        // check that it makes a map
        let mut check = cfg.valve_1.clone();
        check.map_file = a.output.canonicalize()?.display().to_string();
        let map = hydrostrut::config::StrutConfig::valve_map(&check, &dir).with_context(|| {
            format!(
                "{}: the fitted points do not make a valve map",
                a.output.display()
            )
        })?;
        let mono = if map.monotonicity_violation().is_some() {
            " (not monotonic in velocity: add data or use map_transform = \"asinh\")"
        } else {
            ""
        };
        println!(
            "wrote {} points at currents {:?} A to {}{mono}",
            pts.len(),
            currents,
            a.output.display()
        );
    } else {
        let area = std::f64::consts::PI * cfg.strut.piston_diameter_m.powi(2) / 4.0;
        let mut pts = friction_points(&recs, area, cfg.strut.atmospheric_pressure_pa, &opts)?;
        if pts.len() < 2 {
            bail!(
                "{}: found {} constant-velocity segments, at least 2 needed",
                a.recordings.display(),
                pts.len()
            );
        }
        if !pts.iter().any(|p| p[0] == 0.0) {
            pts.push([0.0, 0.0]);
            pts.sort_by(|x, y| x[0].total_cmp(&y[0]));
        }
        let w = file.writer();
        w.write_all(header.as_bytes())?;
        writeln!(w, "velocity_m_s,friction_n")?;
        for [v, f] in &pts {
            writeln!(w, "{v},{f}")?;
        }
        file.commit()?;
        let text = std::fs::read_to_string(&a.output)?;
        hydrostrut::friction::FrictionCurve::from_csv(&text, &a.output.display().to_string())
            .with_context(|| {
                format!(
                    "{}: the fitted points do not make a friction table",
                    a.output.display()
                )
            })?;
        println!(
            "wrote {} friction points to {}",
            pts.len(),
            a.output.display()
        );
    }
    Ok(())
}
