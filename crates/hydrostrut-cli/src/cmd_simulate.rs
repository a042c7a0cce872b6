//! `hydrostrut config` and `hydrostrut simulate`.

use crate::config_file;
use crate::output::{num, OutputFile};
use crate::plot::{line_plot, Series};
use crate::progress;
use anyhow::{Context, Result};
use clap::Args;
use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut::input::InputSeries;
use hydrostrut::simulate::simulate;
use hydrostrut::strut::{output_columns, StepOutput};
use hydrostrut::table::Table;
use std::io::Write;
use std::path::{Path, PathBuf};

/// `hydrostrut config`.
#[derive(Args, Debug)]
pub struct ConfigArgs {
    /// Layout to print: `single` (the paper's test layout) or `full` (two accumulators).
    #[arg(long, default_value = "single", value_parser = ["single", "full"])]
    layout: String,
}

pub fn config(a: ConfigArgs) -> Result<()> {
    let layout = Layout::parse(&a.layout)?;
    print!(
        "{}",
        config_file::render(&StrutConfig::default_for(layout))?
    );
    Ok(())
}

/// `hydrostrut simulate`.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// Configuration TOML (default: the embedded test layout; see `hydrostrut config`).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Input CSV: time_s, displacement_m, current_1_a, optionally velocity_m_s.
    #[arg(long)]
    input: PathBuf,
    /// Output CSV, one row per step.
    #[arg(long)]
    output: PathBuf,
    /// Plot of force against time and displacement (.png or .svg; the second plot gets the
    /// suffix `_vs_displacement`).
    #[arg(long)]
    plot: Option<PathBuf>,
}

/// Reads an input CSV.
pub fn read_input(path: &Path) -> Result<InputSeries> {
    let file =
        std::fs::File::open(path).with_context(|| format!("{}: cannot open", path.display()))?;
    let name = path.display().to_string();
    let t = Table::read(
        std::io::BufReader::new(file),
        &name,
        &InputSeries::REQUIRED,
        &InputSeries::OPTIONAL,
    )?;
    Ok(InputSeries::from_table(&t)?)
}

/// Simulates `series` with the configuration and writes the outputs CSV atomically; returns the
/// outputs.
pub fn simulate_to_csv(
    cfg_path: Option<&Path>,
    series: &InputSeries,
    output: &Path,
    what: &str,
) -> Result<Vec<StepOutput>> {
    let (cfg, dir) = config_file::load(cfg_path)?;
    simulate_config_to_csv(&cfg, &dir, cfg_path, series, output, what)
}

/// As [`simulate_to_csv`] with a configuration in hand.
pub fn simulate_config_to_csv(
    cfg: &StrutConfig,
    dir: &Path,
    cfg_path: Option<&Path>,
    series: &InputSeries,
    output: &Path,
    what: &str,
) -> Result<Vec<StepOutput>> {
    let strut = cfg.build(dir).with_context(|| match cfg_path {
        Some(p) => format!("{}: invalid configuration", p.display()),
        None => "default configuration".into(),
    })?;
    if strut.accumulators() == 1
        && series.current_2_given
        && series.current_2_a.iter().any(|&i| i != 0.0)
    {
        eprintln!(
            "note: the single-accumulator layout has no valve 2; column current_2_a is ignored"
        );
    }
    let columns = output_columns(strut.accumulators());
    let mut file = OutputFile::create(output)?;
    let header: Vec<&str> = columns.iter().map(|c| c.0).collect();
    writeln!(file.writer(), "{}", header.join(","))?;
    let pb = progress::bar(series.len() as u64, what);
    let mut rows = Vec::with_capacity(series.len());
    let mut line = String::with_capacity(256);
    simulate(&strut, series, |o: &StepOutput| -> Result<()> {
        line.clear();
        for (k, v) in o.values().iter().take(columns.len()).enumerate() {
            if k > 0 {
                line.push(',');
            }
            line.push_str(&num(*v));
        }
        writeln!(file.writer(), "{line}")?;
        rows.push(*o);
        if rows.len() % 4096 == 0 {
            pb.set_position(rows.len() as u64);
        }
        Ok(())
    })
    .with_context(|| format!("simulating {what}"))?;
    pb.finish_and_clear();
    file.commit()?;
    Ok(rows)
}

/// Plots force against time and against displacement: `plot` and `<plot>_vs_displacement`.
pub fn plot_force(plot: &Path, title: &str, rows: &[StepOutput]) -> Result<()> {
    let every = (rows.len() / 20_000).max(1);
    let pts =
        |f: fn(&StepOutput) -> (f64, f64)| rows.iter().step_by(every).map(f).collect::<Vec<_>>();
    line_plot(
        plot,
        &format!("{title}: force against time"),
        "time (s)",
        "force (N)",
        &[Series {
            label: "",
            points: pts(|o| (o.time_s, o.force_n)),
        }],
    )?;
    let stem = plot
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default();
    let ext = plot
        .extension()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "png".into());
    let second = plot.with_file_name(format!("{stem}_vs_displacement.{ext}"));
    line_plot(
        &second,
        &format!("{title}: force against displacement"),
        "displacement (m)",
        "force (N)",
        &[Series {
            label: "",
            points: pts(|o| (o.displacement_m, o.force_n)),
        }],
    )?;
    Ok(())
}

pub fn run(a: SimulateArgs) -> Result<()> {
    let series = read_input(&a.input)?;
    if let Some(p) = &a.plot {
        // fail before the run, not after it
        let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
        if !matches!(ext.to_ascii_lowercase().as_str(), "png" | "svg") {
            anyhow::bail!("--plot {}: must end in .png or .svg", p.display());
        }
        crate::output::destination(p).context("--plot")?;
    }
    let rows = simulate_to_csv(
        a.config.as_deref(),
        &series,
        &a.output,
        &a.input.display().to_string(),
    )?;
    if let Some(p) = &a.plot {
        plot_force(p, "simulation", &rows)?;
    }
    eprintln!(
        "simulated {} steps{}; wrote {}",
        rows.len(),
        if series.velocity_given {
            ""
        } else {
            " (velocity from the displacement by central differences)"
        },
        a.output.display()
    );
    Ok(())
}
