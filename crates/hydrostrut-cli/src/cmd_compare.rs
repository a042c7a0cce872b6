//! `hydrostrut compare`: the model against a measured recording (the paper's Section 4).

use crate::config_file;
use crate::plot::{line_plot, Series};
use anyhow::{Context, Result};
use clap::Args;
use hydrostrut::input::VelocityFilter;
use hydrostrut_lab::compare::compare;
use std::path::PathBuf;

/// `hydrostrut compare`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// Measured CSV: time_s, displacement_m, current_1_a, force_n; optionally velocity_m_s,
    /// current_2_a and the pressures p_strut_pa, p_gas_1_pa, p_gas_2_pa, dp_valve_1_pa,
    /// dp_valve_2_pa (the model's column names; other columns are ignored).
    #[arg(long)]
    measured: PathBuf,
    /// Configuration TOML (default: the embedded test layout).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Folder for the overlay plots.
    #[arg(long, default_value = "hydrostrut-compare")]
    out: PathBuf,
    /// Print the metrics as JSON.
    #[arg(long)]
    json: bool,
    /// Derive the velocity from the displacement by a Savitzky-Golay derivative filter of this
    /// many samples (odd; e.g. 51 at 1 kHz for a noisy displacement transducer), also when the
    /// recording gives velocity_m_s. Without it: the recorded velocity, else central
    /// differences.
    #[arg(long)]
    velocity_window: Option<usize>,
    /// Polynomial order of the velocity filter.
    #[arg(long, default_value_t = 3, requires = "velocity_window")]
    velocity_order: usize,
}

pub fn run(a: CompareArgs) -> Result<()> {
    let (_, _, strut) = config_file::load_strut(a.config.as_deref())?;
    let text = std::fs::read_to_string(&a.measured)
        .with_context(|| format!("{}: cannot read", a.measured.display()))?;
    let filter = a
        .velocity_window
        .map(|w| VelocityFilter::new(w, a.velocity_order))
        .transpose()
        .context("--velocity-window / --velocity-order")?;
    let c = compare(&strut, &text, &a.measured.display().to_string(), filter)?;
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("{}: cannot create", a.out.display()))?;
    let force = &c
        .measured
        .iter()
        .find(|(n, _)| n == "force_n")
        .context("the recording has no force_n")?
        .1;
    let t = &c.inputs.time_s;
    let x = &c.inputs.displacement_m;
    let pick =
        |xs: &[f64], ys: &[f64]| xs.iter().zip(ys).map(|(a, b)| (*a, *b)).collect::<Vec<_>>();
    let model_force: Vec<f64> = c.model.iter().map(|o| o.force_n).collect();
    line_plot(
        &a.out.join("force_time.png"),
        "measured and modelled force",
        "time (s)",
        "force (N)",
        &[
            Series {
                wide: true,
                label: "measured",
                points: pick(t, force),
            },
            Series {
                wide: false,
                label: "model",
                points: pick(t, &model_force),
            },
        ],
    )?;
    line_plot(
        &a.out.join("force_displacement.png"),
        "measured and modelled force",
        "displacement (m)",
        "force (N)",
        &[
            Series {
                wide: true,
                label: "measured",
                points: pick(x, force),
            },
            Series {
                wide: false,
                label: "model",
                points: pick(x, &model_force),
            },
        ],
    )?;
    if a.json {
        let list: Vec<_> = c.metrics.iter().map(|m| serde_json::json!({"name": m.name, "rms": m.rms, "nrmse": m.nrmse, "correlation": m.correlation, "max_abs": m.max_abs})).collect();
        say!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({ "samples": t.len(), "velocity": c.velocity.to_string(), "metrics": list })
            )?
        );
    } else {
        say!("velocity: {}", c.velocity);
        say!(
            "{:<16} {:>14} {:>10} {:>12} {:>14}",
            "channel",
            "RMS error",
            "NRMSE",
            "correlation",
            "largest error"
        );
        for m in &c.metrics {
            say!(
                "{:<16} {:>14.4e} {:>9.3}% {:>12.5} {:>14.4e}",
                m.name,
                m.rms,
                100.0 * m.nrmse,
                m.correlation,
                m.max_abs
            );
        }
        say!("plots in {}", a.out.display());
    }
    Ok(())
}
