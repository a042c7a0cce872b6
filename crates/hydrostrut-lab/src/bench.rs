//! The fixed benchmark scenario of `hydrostrut bench` and the criterion benchmarks: 1 kHz steps
//! of a 50 mm, 1.5 Hz sine with a damping current of 0.6 A on every valve.

use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut::error::StepError;
use hydrostrut::strut::{SplitMethod, Strut, StrutInput, StrutModel};
use std::time::Instant;

/// Step of the scenario, s (1 kHz).
pub const DT_S: f64 = 1e-3;

/// The scenario's inputs for a strut: `steps + 1` samples of a 50 mm, 1.5 Hz sine with damping
/// current 0.6 A on each valve (physical currents follow each valve's convention).
pub fn inputs(strut: &Strut, steps: usize) -> Vec<StrutInput> {
    let w = std::f64::consts::TAU * 1.5;
    let i1 = strut.valve(0).physical_current(0.6);
    let i2 = if strut.accumulators() == 2 {
        strut.valve(1).physical_current(0.6)
    } else {
        0.0
    };
    (0..=steps)
        .map(|k| {
            let t = k as f64 * DT_S;
            StrutInput {
                displacement_m: -0.05 * (w * t).sin(),
                velocity_m_s: -0.05 * w * (w * t).cos(),
                current_1_a: i1,
                current_2_a: i2,
            }
        })
        .collect()
}

/// The default strut of a layout with a flow-split method.
pub fn strut(layout: Layout, method: SplitMethod) -> Strut {
    let mut c = StrutConfig::default_for(layout);
    c.flow_split.method = method;
    c.build(std::path::Path::new("."))
        .expect("default configuration builds")
}

/// Result of one benchmark run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BenchResult {
    /// Steps timed.
    pub steps: usize,
    /// Wall time per step, ns.
    pub ns_per_step: f64,
    /// Largest flow-split equilibrium error of the run, Pa.
    pub max_equilibrium_error_pa: f64,
    /// Sum of the forces (keeps the work observable), N.
    pub force_sum_n: f64,
}

/// Steps `strut` through `inputs` and times it (the inputs are prepared beforehand).
pub fn run(strut: &Strut, inputs: &[StrutInput]) -> Result<BenchResult, StepError> {
    let (mut state, _) = strut.start(0.0, &inputs[0])?;
    let mut max_err: f64 = 0.0;
    let mut sum = 0.0;
    let start = Instant::now();
    for input in &inputs[1..] {
        let o = strut.step(&mut state, DT_S, input)?;
        max_err = max_err.max(o.equilibrium_error_pa);
        sum += o.force_n;
    }
    let elapsed = start.elapsed().as_secs_f64();
    let steps = inputs.len() - 1;
    Ok(BenchResult {
        steps,
        ns_per_step: elapsed * 1e9 / steps as f64,
        max_equilibrium_error_pa: max_err,
        force_sum_n: sum,
    })
}
