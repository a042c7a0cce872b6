//! The strut: the sub-models of the paper's Figure 6 combined and stepped in time.
//!
//! - [`SingleStrut`]: the test layout (one accumulator behind one valve), the paper's Eq. (1):
//!   `F = -A (dp_valve + P_accu) + F_f`.
//!
//! A strut is built once from its parameters (every configuration error is found then) and is
//! immutable; its state is small `Copy` data that the caller owns and passes to
//! [`StrutModel::step`], so that a vehicle model, an FMU or a design sweep can run many struts
//! and keep, copy or reset their states freely. A step allocates nothing.

mod io;
mod single;

pub use io::{StepOutput, StrutInput, OUTPUT_COLUMNS};
pub use single::{OilParams, SingleState, SingleStrut, SingleStrutParams};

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
