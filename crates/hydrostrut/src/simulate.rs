//! The loop that owns time: steps a strut through an input series and hands each step's outputs
//! to a sink (a CSV writer, a collector, a progress bar). The outputs carry the series' own
//! sample times (exact grid values), not the sum of the steps.

use crate::error::StepError;
use crate::input::InputSeries;
use crate::strut::{StepOutput, StrutModel};

/// Runs `strut` over `series`: the first sample starts the strut in equilibrium, each further
/// sample is one step of `t_k - t_{k-1}`. Stops at the first error, from the strut or the sink.
/// Returns the number of samples done.
pub fn simulate<S, E, F>(strut: &S, series: &InputSeries, mut sink: F) -> Result<usize, E>
where
    S: StrutModel,
    E: From<StepError>,
    F: FnMut(&StepOutput) -> Result<(), E>,
{
    if series.is_empty() {
        return Ok(0);
    }
    let (mut state, out) = strut.start(series.time_s[0], &series.input(0))?;
    sink(&out)?;
    for k in 1..series.len() {
        let dt = series.time_s[k] - series.time_s[k - 1];
        let mut out = strut.step(&mut state, dt, &series.input(k))?;
        out.time_s = series.time_s[k];
        sink(&out)?;
    }
    Ok(series.len())
}

/// Runs `strut` over `series` and collects every step's outputs.
pub fn simulate_collect<S: StrutModel>(
    strut: &S,
    series: &InputSeries,
) -> Result<Vec<StepOutput>, StepError> {
    let mut out = Vec::with_capacity(series.len());
    simulate(strut, series, |o: &StepOutput| {
        out.push(*o);
        Ok::<(), StepError>(())
    })?;
    Ok(out)
}
