//! The valve's closing and opening time constants from recorded current steps (the paper's
//! Section 3.3, Figure 8).
//!
//! Each recording holds one step of valve 1's current during a stroke. Its response time `t63`
//! is extracted as `characterise response --measured` does (63 % of the change of the pressure
//! drop, [`response_time`]). The model runs on the recording's own displacement and currents, and
//! the time constant of the first-order current response (closing for steps up in damping
//! current, opening for steps down) is the one whose simulated `t63` matches the recorded ones
//! in least squares:
//!
//! `tau = argmin_tau sum_k (t63_model,k(tau) - t63_measured,k)^2`,  over `ln tau` in
//! `[ln 0.1 ms, ln 2 s]` by bounded Brent minimisation ([`fminbnd`]).

use super::{missing, read_recording, FitError};
use crate::characterise::response_time;
use hydrostrut::config::{StrutConfig, StrutData};
use hydrostrut::input::InputSeries;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::solve::{fminbnd, FminbndOptions};
use hydrostrut::strut::{output_columns, output_indices};

/// One recorded current step and its fit.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseStep {
    /// The recording.
    pub source: String,
    /// Damping current before and after the step, A.
    pub from_a: f64,
    /// Damping current after the step, A.
    pub to_a: f64,
    /// Time of the step in the recording, s.
    pub step_time_s: f64,
    /// Recorded 63 % response time, s.
    pub measured_s: f64,
    /// The model's 63 % response time with the fitted constant, s.
    pub model_s: f64,
}

impl ResponseStep {
    /// Whether the damping current rises (the valve closes).
    pub fn closing(&self) -> bool {
        self.to_a > self.from_a
    }
}

/// Fitted time constants (`None` for a kind without steps) and the steps behind them.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseFit {
    /// Closing time constant, s.
    pub closing_time_constant_s: Option<f64>,
    /// Opening time constant, s.
    pub opening_time_constant_s: Option<f64>,
    /// Every step, in the order of the recordings.
    pub steps: Vec<ResponseStep>,
}

struct Prepared {
    source: String,
    series: InputSeries,
    from_a: f64,
    to_a: f64,
    step_time_s: f64,
    measured_s: f64,
}

/// Fits valve 1's closing and opening time constants of `cfg` (data tables in `data`) to the
/// recordings `(name, CSV text)`: `time_s`, `displacement_m` (and `velocity_m_s`), `current_1_a`
/// with one step, and the pressure-drop channel `column` (a model output name such as
/// `dp_valve_1_pa`); `window` (s) is the averaging window of the extraction.
pub fn fit_response(
    cfg: &StrutConfig,
    data: &StrutData,
    recordings: &[(String, String)],
    column: &str,
    window: f64,
) -> Result<ResponseFit, FitError> {
    if recordings.is_empty() {
        return Err(FitError::Refused("no recordings given".into()));
    }
    let strut = cfg.build_with(data)?;
    if strut.circuit().is_some() {
        return Err(FitError::Refused(format!(
            "a response fit covers the 4S4CVD's proportional valve (layouts single, full), not layout \"{}\"",
            cfg.layout_name()
        )));
    }
    let names: Vec<&str> = output_columns(strut.accumulators())
        .iter()
        .map(|c| c.0)
        .collect();
    let Some(index) = names
        .iter()
        .position(|n| *n == column)
        .map(|k| output_indices(strut.accumulators())[k])
    else {
        return Err(FitError::Refused(format!(
            "--column {column}: not an output of the model (one of {})",
            names.join(", ")
        )));
    };
    let valve = strut.valve(0);
    let mut prepared = Vec::new();
    for (name, text) in recordings {
        let t = read_recording(text, name, &["time_s", "displacement_m", column], &[])?;
        let current = t
            .column("current_1_a")
            .ok_or_else(|| missing(&t, "current_1_a"))?;
        let changes: Vec<usize> = (1..current.len())
            .filter(|&k| current[k] != current[k - 1])
            .collect();
        if changes.len() != 1 {
            return Err(FitError::Refused(format!(
                "{name}: current_1_a changes {} times: a response recording holds one current step",
                changes.len()
            )));
        }
        let k = changes[0];
        let time = t.column("time_s").unwrap_or(&[]);
        let step_time_s = time[k];
        let measured = response_time(time, t.column(column).unwrap_or(&[]), step_time_s, window)
            .ok_or_else(|| {
                FitError::Refused(format!(
                    "{name}: `{column}` does not change by more than 1 % after the step at {step_time_s} s"
                ))
            })?;
        if !measured.settled {
            return Err(FitError::Refused(format!(
                "{name}: `{column}` has not settled by the end of the record: its response time would be too short (record longer after the step)"
            )));
        }
        prepared.push(Prepared {
            source: name.clone(),
            series: InputSeries::from_table(&t)?,
            from_a: valve.damping_current(current[k - 1]),
            to_a: valve.damping_current(current[k]),
            step_time_s,
            measured_s: measured.response_time_s,
        });
    }
    // the model's t63 of one recording with the constant of its kind set to tau
    let model = |p: &Prepared, tau: f64| -> Result<f64, FitError> {
        let mut c = cfg.clone();
        if p.to_a > p.from_a {
            c.valve_1.closing_time_constant_s = tau;
        } else {
            c.valve_1.opening_time_constant_s = tau;
        }
        let s = c.build_with(data)?;
        let rows = simulate_collect(&s, &p.series)?;
        let y: Vec<f64> = rows.iter().map(|o| o.values()[index]).collect();
        Ok(response_time(&p.series.time_s, &y, p.step_time_s, window)
            .map_or(f64::NAN, |r| r.response_time_s))
    };
    let mut fitted = [None, None];
    for (kind, closing) in [(0, true), (1, false)] {
        let group: Vec<&Prepared> = prepared
            .iter()
            .filter(|p| (p.to_a > p.from_a) == closing)
            .collect();
        if group.is_empty() {
            continue;
        }
        let mut error = None;
        let cost = |ln_tau: f64| -> f64 {
            let mut sum = 0.0;
            for p in &group {
                match model(p, ln_tau.exp()) {
                    Ok(t) if t.is_finite() => sum += (t - p.measured_s).powi(2),
                    Ok(_) => return f64::MAX,
                    Err(e) => {
                        error.get_or_insert(e);
                        return f64::MAX;
                    }
                }
            }
            sum
        };
        let m = fminbnd(
            cost,
            1e-4f64.ln(),
            2f64.ln(),
            FminbndOptions {
                xatol: 1e-5,
                max_evaluations: 200,
                fstop: 0.0,
            },
        );
        if let Some(e) = error {
            return Err(e);
        }
        let tau = m.x.exp();
        if m.f >= f64::MAX || m.f.is_nan() || tau <= 1.01e-4 || tau >= 1.98 {
            return Err(FitError::Refused(format!(
                "the {} time constant runs to the bound of 0.1 ms .. 2 s ({tau:.4e} s): the recorded steps do not determine it",
                if closing { "closing" } else { "opening" }
            )));
        }
        fitted[kind] = Some(tau);
    }
    let mut steps = Vec::new();
    for p in &prepared {
        let tau = if p.to_a > p.from_a {
            fitted[0]
        } else {
            fitted[1]
        };
        steps.push(ResponseStep {
            source: p.source.clone(),
            from_a: p.from_a,
            to_a: p.to_a,
            step_time_s: p.step_time_s,
            measured_s: p.measured_s,
            model_s: model(p, tau.unwrap_or(f64::NAN))?,
        });
    }
    Ok(ResponseFit {
        closing_time_constant_s: fitted[0],
        opening_time_constant_s: fitted[1],
        steps,
    })
}
