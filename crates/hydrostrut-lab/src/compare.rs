//! Model against measurement (the paper's Section 4): the model runs on the measured
//! displacement and current channels, and each measured output (force, pressures) is compared
//! with the model's by RMS error, normalised RMS error, correlation and largest error.

use hydrostrut::error::{ConfigError, DataError, StepError};
use hydrostrut::input::{FilterError, InputSeries, VelocityFilter};
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::{output_columns, output_indices, StepOutput, Strut};

/// Outputs a recording may hold for comparison (the model's column names).
pub const COMPARED: [&str; 6] = [
    "force_n",
    "p_strut_pa",
    "p_gas_1_pa",
    "p_gas_2_pa",
    "dp_valve_1_pa",
    "dp_valve_2_pa",
];

/// Agreement of one channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Metric {
    /// Column name.
    pub name: String,
    /// Root-mean-square error, in the column's unit.
    pub rms: f64,
    /// RMS error over the measured range (max - min).
    pub nrmse: f64,
    /// Pearson correlation of model and measurement.
    pub correlation: f64,
    /// Largest absolute error, in the column's unit.
    pub max_abs: f64,
}

/// The agreement of `model` with `measured`.
pub fn metric(name: &str, measured: &[f64], model: &[f64]) -> Metric {
    let n = measured.len().min(model.len()).max(1) as f64;
    let (mut se, mut max_abs) = (0.0, 0.0f64);
    for (a, b) in measured.iter().zip(model) {
        se += (b - a) * (b - a);
        max_abs = max_abs.max((b - a).abs());
    }
    let rms = (se / n).sqrt();
    let lo = measured.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = measured.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let ma = measured.iter().sum::<f64>() / n;
    let mb = model.iter().sum::<f64>() / n;
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (a, b) in measured.iter().zip(model) {
        sab += (a - ma) * (b - mb);
        saa += (a - ma) * (a - ma);
        sbb += (b - mb) * (b - mb);
    }
    Metric {
        name: name.to_string(),
        rms,
        nrmse: rms / (hi - lo).max(f64::MIN_POSITIVE),
        correlation: sab / (saa * sbb).sqrt(),
        max_abs,
    }
}

/// Why a comparison failed.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    /// The configuration cannot make a strut.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The recording is not usable.
    #[error(transparent)]
    Data(#[from] DataError),
    /// The model met a state it does not cover.
    #[error("model on the recording: {0}")]
    Step(#[from] StepError),
    /// The velocity filter cannot be applied.
    #[error(transparent)]
    Filter(#[from] FilterError),
}

/// Where the model's velocity input came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VelocitySource {
    /// The recording's `velocity_m_s` column.
    Recorded,
    /// Central differences of the displacement (the recording has no velocity).
    CentralDifferences,
    /// The Savitzky-Golay derivative of the displacement (asked for; a recorded velocity is
    /// then not used).
    Filtered(VelocityFilter),
}

impl std::fmt::Display for VelocitySource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Recorded => write!(f, "the recording's velocity_m_s"),
            Self::CentralDifferences => write!(
                f,
                "derived from the displacement by central differences (no velocity_m_s; noisy displacement wants a filter)"
            ),
            Self::Filtered(v) => write!(
                f,
                "derived from the displacement by a Savitzky-Golay filter ({} samples, order {})",
                v.window, v.order
            ),
        }
    }
}

/// The model's run on a recording and the agreement per measured channel.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// The model's outputs, one per recorded sample.
    pub model: Vec<StepOutput>,
    /// The recording's inputs.
    pub inputs: InputSeries,
    /// The measured channels `(name, values)`.
    pub measured: Vec<(String, Vec<f64>)>,
    /// The agreement per channel.
    pub metrics: Vec<Metric>,
    /// Where the model's velocity came from.
    pub velocity: VelocitySource,
}

/// Reads a recording (CSV text; `time_s, displacement_m, current_1_a, force_n` required,
/// `velocity_m_s, current_2_a` and the pressures of [`COMPARED`] optional, other columns
/// ignored; the model's own output, which names the currents `current_cmd_1_a`, also serves),
/// runs the model of `config` on it and compares. The velocity is the recording's, else by
/// central differences of the displacement, or, with `filter`, the Savitzky-Golay derivative of
/// the displacement (see [`VelocitySource`]).
pub fn compare(
    strut: &Strut,
    recording: &str,
    source: &str,
    filter: Option<VelocityFilter>,
) -> Result<Comparison, CompareError> {
    let required = ["time_s", "displacement_m", "force_n"];
    let mut optional: Vec<&str> = InputSeries::OPTIONAL.to_vec();
    let names: Vec<&str> = output_columns(strut.accumulators())
        .iter()
        .map(|c| c.0)
        .collect();
    optional.extend(COMPARED.iter().skip(1).filter(|c| names.contains(c)));
    let table = crate::fit::read_recording(recording, source, &required, &optional)?;
    if table.column("current_1_a").is_none() {
        return Err(crate::fit::missing(&table, "current_1_a").into());
    }
    let mut inputs = InputSeries::from_table(&table)?;
    let velocity = match filter {
        Some(f) => {
            inputs.velocity_m_s = f.velocity(&inputs.time_s, &inputs.displacement_m)?;
            inputs.velocity_given = false;
            VelocitySource::Filtered(f)
        }
        None if inputs.velocity_given => VelocitySource::Recorded,
        None => VelocitySource::CentralDifferences,
    };
    let model = simulate_collect(strut, &inputs)?;
    let mut measured = Vec::new();
    let mut metrics = Vec::new();
    for name in COMPARED {
        if let (Some(col), Some(k)) = (table.column(name), names.iter().position(|c| *c == name)) {
            // the compared columns are the strut's and its first two branches', a step's own
            let k = output_indices(strut.accumulators())[k];
            let m: Vec<f64> = model.iter().map(|o| o.values()[k]).collect();
            metrics.push(metric(name, col, &m));
            measured.push((name.to_string(), col.to_vec()));
        }
    }
    Ok(Comparison {
        model,
        inputs,
        measured,
        metrics,
        velocity,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_of_known_signals() {
        let a: Vec<f64> = (0..1000).map(|k| (k as f64 * 0.01).sin()).collect();
        let m = metric("x", &a, &a);
        assert_eq!(m.rms, 0.0);
        assert!((m.correlation - 1.0).abs() < 1e-12);
        let b: Vec<f64> = a.iter().map(|x| x + 0.1).collect();
        let m = metric("x", &a, &b);
        assert!((m.rms - 0.1).abs() < 1e-12 && (m.max_abs - 0.1).abs() < 1e-12);
        assert!((m.correlation - 1.0).abs() < 1e-12);
        let neg: Vec<f64> = a.iter().map(|x| -x).collect();
        assert!((metric("x", &a, &neg).correlation + 1.0).abs() < 1e-12);
    }
}
