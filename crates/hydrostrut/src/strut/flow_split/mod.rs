//! The flow split of the two-accumulator strut (the paper's Section 5, Eqs. 10-14).
//!
//! The piston displaces `Q3 = -A dx/dt` (positive in compression); it divides into the flows
//! `Q1`, `Q2` through the two valves so that the strut pressure is the same along both paths:
//!
//! ```text
//! Q3 = Q1 + Q2                                   (Eq. 10)
//! R(Q1) = [P1 + dp_V1(Q1)] - [P2 + dp_V2(Q3 - Q1)] = 0     (Eqs. 11-12)
//! ```
//!
//! where each accumulator pressure `P_i` is the one at the end of the step with the oil it
//! received. `R` increases strictly with `Q1` (more flow into accumulator 1 raises its pressure
//! and its valve's drop and lowers both of the other path), so its root is unique.
//!
//! - [`SplitMethod::Brent`] (default): Brent's method on the signed residual for `Q1`, not
//!   restricted to the piston's flow, so that the inter-accumulator flow of Section 5.2 follows
//!   from the same equation, also when the piston stands still.
//! - [`SplitMethod::Paper`]: the paper's scheme, for comparison: bounded minimisation of `|R|`
//!   over the flow fraction `Q1 = f Q3`, `f` in `[0, 1]` (MATLAB `fminbnd` semantics, at most 500
//!   evaluations, first trial at 0.5), then, if `|R|` stays above the threshold (10 Pa), a second
//!   minimisation over the inter-accumulator flow `Q2to1` of Eq. (14): `Q1 = f Q3 + Q2to1`. The
//!   second stage also runs when the first ends on a bound of `[0, 1]` above the tolerance: the
//!   equilibrium then needs flow between the accumulators, whatever the size of the residual,
//!   and without it the paper's scheme would accept errors up to its 10 Pa threshold.

mod problem;
mod solver;

pub(crate) use problem::{end_flow_weight, split_error, FlowSplit};
pub use solver::{solve, Split, SplitError, SplitKeys, SplitMethod, SplitParams};
