//! The strut: the sub-models of the paper's Figure 6 combined and stepped in time.
//!
//! - [`Strut`]: one accumulator behind one valve (the test layout, the paper's Eq. 1) or two
//!   accumulators behind two valves with the flow split of Section 5 (the full layout).
//! - [`flow_split`]: the equilibrium of the two flow paths.
//!
//! A strut is built once from its parameters (every configuration error is found then) and is
//! immutable; its state is small `Copy` data that the caller owns and passes to
//! [`StrutModel::step`], so that a vehicle model, an FMU or a design sweep can run many struts
//! and keep, copy or reset their states freely. A step allocates nothing.

pub mod flow_split;
mod io;
#[allow(clippy::module_inception)]
mod strut;

pub use flow_split::{SplitMethod, SplitParams};
pub use io::{output_columns, StepOutput, StrutInput, OUTPUT_COLUMNS, SINGLE_COLUMNS};
pub use strut::{BranchParams, OilParams, Strut, StrutParams, StrutState};

use crate::error::StepError;

/// A strut model that can be stepped in time.
pub trait StrutModel {
    /// The state carried from step to step.
    type State: Copy + std::fmt::Debug;

    /// The state at time `time_s` in thermal equilibrium (gas at ambient temperature) at the
    /// input's displacement, with the valve current settled at the input's command, and the
    /// outputs there.
    fn start(
        &self,
        time_s: f64,
        input: &StrutInput,
    ) -> Result<(Self::State, StepOutput), StepError>;

    /// Advances `state` by `dt` (s) to the input's displacement and velocity, with the current
    /// commands held over the step, and returns the outputs at the end of the step.
    fn step(
        &self,
        state: &mut Self::State,
        dt: f64,
        input: &StrutInput,
    ) -> Result<StepOutput, StepError>;
}
