//! `hydrostrut config` and `hydrostrut simulate`.

use crate::config_file;
use crate::number::Row;
use crate::output::OutputFile;
use crate::plot::{line_plot, Series};
use crate::progress;
use anyhow::{Context, Result};
use clap::Args;
use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut::input::InputSeries;
use hydrostrut::io::InputStream;
use hydrostrut::simulate::simulate_samples;
use hydrostrut::strut::{
    output_columns, output_indices, StepOutput, Strut, StrutInput, StrutModel,
};
use std::io::Write;
use std::path::{Path, PathBuf};

/// `hydrostrut config`.
#[derive(Args, Debug)]
pub struct ConfigArgs {
    /// Layout to print: `single` (the paper's test layout), `full` (two accumulators, the
    /// 4S4CVD), `4s4` (its predecessor), `passive` (coil spring and stock damper) or `circuit`
    /// (a topology of one's own: the 4S4 written element by element, to edit).
    #[arg(long, default_value = "single", value_parser = ["single", "full", "4s4", "passive", "circuit"], conflicts_with = "topology")]
    layout: String,
    /// The same by the system's name: `4s4cvd` (= full), `4s4cvd-test` (= single), `4s4`,
    /// `passive`.
    #[arg(long, value_parser = ["4s4cvd", "4s4cvd-test", "4s4", "passive"])]
    topology: Option<String>,
    /// Print the layout as a described circuit (`layout = "circuit"`: its branches element by
    /// element, the same strut), the start of a topology of one's own.
    #[arg(long)]
    as_circuit: bool,
}

pub fn config(a: ConfigArgs) -> Result<()> {
    let layout = Layout::parse(a.topology.as_deref().unwrap_or(&a.layout))?;
    let mut cfg = StrutConfig::default_for(layout);
    if a.as_circuit {
        cfg = cfg.as_circuit()?;
    }
    say_part!("{}", config_file::render(&cfg)?);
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

/// Simulates `series` with the configuration and writes the outputs CSV; returns the outputs.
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
    let strut = config_file::build(cfg, dir, cfg_path)?;
    let pb = progress::bar(series.len() as u64, what);
    let mut rows = Vec::with_capacity(series.len());
    let samples = (0..series.len()).map(|k| Ok((series.time_s[k], series.input(k))));
    write_run(&strut, samples, output, what, |o| {
        rows.push(*o);
        if rows.len() % 4096 == 0 {
            pb.set_position(rows.len() as u64);
        }
    })?;
    pb.finish_and_clear();
    Ok(rows)
}

/// Steps `strut` through `samples` and writes every output column of every step to `output`
/// as the samples come (constant memory); `each` sees every row. Returns the rows written.
pub fn write_run<I>(
    strut: &Strut,
    samples: I,
    output: &Path,
    what: &str,
    each: impl FnMut(&StepOutput),
) -> Result<usize>
where
    I: Iterator<Item = Result<(f64, StrutInput)>>,
{
    let columns = output_columns(strut.accumulators());
    let mut file = OutputFile::create(output)?;
    let header: Vec<&str> = columns.iter().map(|c| c.0).collect();
    writeln!(file.writer(), "{}", header.join(","))?;
    let n = write_rows(strut, samples, file.writer(), each)
        .with_context(|| format!("simulating {what}"))?;
    file.commit()?;
    Ok(n)
}

/// The rows of a run, written to `out` as the samples come; `each` sees every row. The one
/// row loop of `simulate` and of the end-to-end benchmark.
fn write_rows<I>(
    strut: &Strut,
    samples: I,
    out: &mut impl Write,
    mut each: impl FnMut(&StepOutput),
) -> Result<usize>
where
    I: Iterator<Item = Result<(f64, StrutInput)>>,
{
    let index = output_indices(strut.accumulators());
    let mut row = Row::new(index.len());
    simulate_samples(strut, samples, |state, o: &StepOutput| -> Result<()> {
        row.clear();
        let values = strut.values(state, o);
        for k in index {
            row.push(values[*k]);
        }
        out.write_all(row.line())?;
        each(o);
        Ok(())
    })
}

/// Streams the input CSV `reader` through `strut` into `out` (no temporary file, no plot):
/// the pipeline of `hydrostrut simulate`, for the end-to-end benchmark. Returns the rows.
pub fn stream_run(
    strut: &Strut,
    reader: impl std::io::Read,
    name: &str,
    mut out: impl Write,
) -> Result<usize> {
    let stream = InputStream::new(reader, name)?;
    let samples = stream.map(|r| r.map(|s| (s.time_s, s.input)).map_err(anyhow::Error::from));
    write_rows(strut, samples, &mut out, |_| {})
}

/// At most about `4 * max` rows of a run of any length, for its plot: the rows of lowest and
/// highest force of every bucket of `stride` consecutive rows, in time order; when the buckets
/// reach `2 * max`, neighbours merge and the stride doubles. The force envelope survives any
/// length (every-n-th sampling would alias a road run's peaks away).
struct Decimated {
    max: usize,
    stride: usize,
    /// Rows of the current bucket seen so far.
    filling: usize,
    /// Finished buckets: (lowest-force row, highest-force row).
    buckets: Vec<(StepOutput, StepOutput)>,
    current: Option<(StepOutput, StepOutput)>,
}

impl Decimated {
    fn new(max: usize) -> Self {
        Self {
            max,
            stride: 1,
            filling: 0,
            buckets: Vec::new(),
            current: None,
        }
    }

    fn merge(a: (StepOutput, StepOutput), b: (StepOutput, StepOutput)) -> (StepOutput, StepOutput) {
        let lo = if b.0.force_n < a.0.force_n { b.0 } else { a.0 };
        let hi = if b.1.force_n > a.1.force_n { b.1 } else { a.1 };
        (lo, hi)
    }

    fn push(&mut self, o: &StepOutput) {
        self.current = Some(match self.current {
            None => (*o, *o),
            Some(c) => Self::merge(c, (*o, *o)),
        });
        self.filling += 1;
        if self.filling == self.stride {
            self.buckets.extend(self.current.take());
            self.filling = 0;
            if self.buckets.len() >= 2 * self.max {
                let merged = self
                    .buckets
                    .chunks(2)
                    .map(|p| {
                        if p.len() == 2 {
                            Self::merge(p[0], p[1])
                        } else {
                            p[0]
                        }
                    })
                    .collect();
                self.buckets = merged;
                self.stride *= 2;
            }
        }
    }

    /// The kept rows in time order.
    fn rows(&self) -> Vec<StepOutput> {
        let mut out = Vec::with_capacity(2 * self.buckets.len() + 2);
        for (a, b) in self.buckets.iter().chain(self.current.iter()) {
            let (first, second) = if a.time_s <= b.time_s { (a, b) } else { (b, a) };
            out.push(*first);
            if second.time_s != first.time_s {
                out.push(*second);
            }
        }
        out
    }
}

/// Plots force against time and against displacement: `plot` and `<plot>_vs_displacement`.
pub fn plot_force(plot: &Path, title: &str, rows: &[StepOutput]) -> Result<()> {
    // every row: the plot keeps the envelope of dense curves (plot::runs)
    let pts = |f: fn(&StepOutput) -> (f64, f64)| rows.iter().map(f).collect::<Vec<_>>();
    line_plot(
        plot,
        &format!("{title}: force against time"),
        "time (s)",
        "force (N)",
        &[Series {
            wide: false,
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
            wide: false,
            label: "",
            points: pts(|o| (o.displacement_m, o.force_n)),
        }],
    )?;
    Ok(())
}

pub fn run(a: SimulateArgs) -> Result<()> {
    if let Some(p) = &a.plot {
        // fail before the run, not after it
        let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
        if !matches!(ext.to_ascii_lowercase().as_str(), "png" | "svg") {
            anyhow::bail!("--plot {}: must end in .png or .svg", p.display());
        }
        crate::output::destination(p).context("--plot")?;
    }
    let (_, _, strut) = config_file::load_strut(a.config.as_deref())?;
    let name = a.input.display().to_string();
    let file = std::fs::File::open(&a.input).with_context(|| format!("{name}: cannot open"))?;
    let size = file.metadata().map(|m| m.len()).unwrap_or(0);
    let mut stream = InputStream::new(std::io::BufReader::new(file), &name)?;
    let (velocity_given, current_2_given) = (stream.velocity_given(), stream.current_2_given());
    let pb = progress::bytes(size, &name);
    let mut current_2_used = false;
    let mut count = 0u64;
    let samples = std::iter::from_fn(|| {
        let next = stream.next()?;
        count += 1;
        if count % 4096 == 0 {
            pb.set_position(stream.bytes_read());
        }
        Some(next.map(|s| {
            current_2_used |= s.input.current_2_a != 0.0;
            (s.time_s, s.input)
        }))
    })
    .map(|r| r.map_err(anyhow::Error::from));
    let mut plot = a.plot.as_ref().map(|_| Decimated::new(5_000));
    let rows = write_run(&strut, samples, &a.output, &name, |o| {
        if let Some(p) = plot.as_mut() {
            p.push(o);
        }
    })?;
    pb.finish_and_clear();
    if strut.accumulators() == 1 && current_2_given && current_2_used {
        eprintln!(
            "note: the single-accumulator layout has no valve 2; column current_2_a was ignored"
        );
    }
    if let (Some(p), Some(d)) = (&a.plot, &plot) {
        plot_force(p, "simulation", &d.rows())?;
    }
    eprintln!(
        "simulated {rows} steps{}; wrote {}",
        if velocity_given {
            ""
        } else {
            " (velocity from the displacement by central differences)"
        },
        a.output.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::Decimated;
    use hydrostrut::strut::StepOutput;

    #[test]
    fn the_plot_of_a_long_run_keeps_every_force_peak_in_bounded_memory() {
        let mut d = Decimated::new(500);
        let n = 1_000_003;
        for k in 0..n {
            let o = StepOutput {
                time_s: k as f64 * 1e-3,
                // a slow wave with single-sample spikes that every-n-th sampling would miss
                force_n: (k as f64 * 1e-4).sin()
                    + match k {
                        123_457 => 50.0,
                        876_543 => -70.0,
                        _ => 0.0,
                    },
                ..Default::default()
            };
            d.push(&o);
        }
        let rows = d.rows();
        assert!(rows.len() <= 4 * 500 + 2, "{}", rows.len());
        assert!(rows.windows(2).all(|w| w[1].time_s > w[0].time_s));
        let max = rows.iter().map(|o| o.force_n).fold(f64::MIN, f64::max);
        let min = rows.iter().map(|o| o.force_n).fold(f64::MAX, f64::min);
        let spike = |k: usize, s: f64| s + (k as f64 * 1e-4).sin();
        assert_eq!(max, spike(123_457, 50.0));
        assert_eq!(min, spike(876_543, -70.0));
        assert_eq!(rows.last().unwrap().time_s, (n - 1) as f64 * 1e-3);
    }
}
