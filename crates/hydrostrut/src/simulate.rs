//! The loop that owns time: steps a strut through an input series and hands each step's outputs
//! to a sink (a CSV writer, a collector, a progress bar). The outputs carry the series' own
//! sample times (exact grid values), not the sum of the steps.

use crate::error::StepError;
use crate::input::InputSeries;
use crate::input::StrutInput;
use crate::strut::{StepOutput, StrutModel, OUTPUT_COLUMNS};

/// Runs `strut` over `series`: the first sample starts the strut in equilibrium, each further
/// sample is one step of `t_k - t_{k-1}`. Stops at the first error, from the strut or the sink.
/// Returns the number of samples done.
pub fn simulate<S, E, F>(strut: &S, series: &InputSeries, sink: F) -> Result<usize, E>
where
    S: StrutModel,
    E: From<StepError>,
    F: FnMut(&StepOutput) -> Result<(), E>,
{
    let samples = (0..series.len()).map(|k| Ok::<_, E>((series.time_s[k], series.input(k))));
    let mut sink = sink;
    simulate_samples(strut, samples, |_: &S::State, o: &StepOutput| sink(o))
}

/// Runs `strut` over samples `(t_k, input_k)` as they come (a stream read from a file in
/// constant memory): as [`simulate`], stopping at the first error of the samples, the strut or
/// the sink, which sees the state each step's outputs left (for [`StrutModel::values`]).
pub fn simulate_samples<S, E, I, F>(strut: &S, mut samples: I, mut sink: F) -> Result<usize, E>
where
    S: StrutModel,
    E: From<StepError>,
    I: Iterator<Item = Result<(f64, StrutInput), E>>,
    F: FnMut(&S::State, &StepOutput) -> Result<(), E>,
{
    let Some(first) = samples.next() else {
        return Ok(0);
    };
    let (mut t, input) = first?;
    let (mut state, out) = strut.start(t, &input)?;
    sink(&state, &out)?;
    let mut n = 1;
    for sample in samples {
        let (time_s, input) = sample?;
        let mut out = strut.step(&mut state, time_s - t, &input)?;
        out.time_s = time_s;
        sink(&state, &out)?;
        t = time_s;
        n += 1;
    }
    Ok(n)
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

/// Runs `strut` over `series` and collects every step's values of every output column
/// ([`StrutModel::values`]: a circuit's third and fourth branches' too).
pub fn simulate_values<S: StrutModel>(
    strut: &S,
    series: &InputSeries,
) -> Result<Vec<[f64; OUTPUT_COLUMNS.len()]>, StepError> {
    let mut out = Vec::with_capacity(series.len());
    let samples =
        (0..series.len()).map(|k| Ok::<_, StepError>((series.time_s[k], series.input(k))));
    simulate_samples(strut, samples, |s: &S::State, o: &StepOutput| {
        out.push(strut.values(s, o));
        Ok::<(), StepError>(())
    })?;
    Ok(out)
}
