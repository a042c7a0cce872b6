//! The flow split of any number of branches: one bracketed scalar root in the strut pressure.
//!
//! ```text
//! T(p) = sum_{i open} Q_i(p) - Q3 = 0,       T'(p) = sum_i 1 / g_i'(Q_i) > 0
//! ```
//!
//! `Q_i(p)` is branch `i`'s end flow at strut pressure `p` (the `branch` module); every one rises
//! with `p`, so `T` is increasing and its root unique. It is found by a safeguarded Newton
//! iteration from last step's strut pressure ([`crate::solve::increasing_root`]): each trial
//! costs one inner root per open branch. With the accumulator pressures held (the start, no
//! step) the same root holds with `Q_i(p) = Q_path,i(p - P_i)`.
//!
//! For two branches this is the paper's equilibrium (Eqs. 10-14) solved in the strut pressure
//! instead of the flow into accumulator 1; the two-branch model keeps its own solver (and the
//! paper's `fminbnd` method) and the tests check that both agree.

use super::branch::{AtPressure, BuiltBranch, StepFrame};
use super::MAX_BRANCHES;
use crate::error::StepError;
use crate::solve::{increasing_root, MonotoneError, MonotoneOptions};

/// Tolerances of the outer root in the strut pressure.
fn options() -> MonotoneOptions {
    MonotoneOptions {
        xtol: 1e-5,
        rtol: 1e-14,
        ftol: 0.0,
        max_evaluations: 200,
    }
}

/// The strut pressure at which the open branches pass `q3` over the step, with each branch
/// there (`None` for a blocked one).
pub(crate) fn solve_step(
    branches: &[BuiltBranch],
    frames: &[Option<StepFrame<'_>>],
    q3: f64,
    p_start: f64,
    time_s: f64,
) -> Result<(f64, [Option<AtPressure>; MAX_BRANCHES]), StepError> {
    let mut at: [Option<AtPressure>; MAX_BRANCHES] = [None; MAX_BRANCHES];
    let mut failed: Option<StepError> = None;
    let r = increasing_root(
        |p| {
            let (mut sum, mut slope) = (-q3, 0.0);
            for (k, b) in branches.iter().enumerate() {
                if let Some(f) = &frames[k] {
                    match b.at_pressure(f, p, time_s) {
                        Ok(a) => {
                            sum += a.q;
                            slope += 1.0 / a.slope.max(1e-300);
                            at[k] = Some(a);
                        }
                        Err(e) => {
                            failed = Some(e);
                            return (f64::NAN, 0.0);
                        }
                    }
                }
            }
            (sum, slope)
        },
        p_start,
        1e4 + 1e-3 * p_start.abs(),
        options(),
    );
    match r {
        Ok(root) | Err(MonotoneError::MaxEvaluations(root)) => Ok((root.x, at)),
        Err(e) => Err(failed.unwrap_or(StepError::NoConvergence {
            time_s,
            what: "circuit flow split",
            iterations: 200,
            residual: match e {
                MonotoneError::NoBracket { g, .. } => g,
                _ => f64::NAN,
            },
        })),
    }
}

/// Every open branch at one strut pressure `p` (a separated column at `p_c`).
pub(crate) fn at_pressure(
    branches: &[BuiltBranch],
    frames: &[Option<StepFrame<'_>>],
    p: f64,
    time_s: f64,
) -> Result<[Option<AtPressure>; MAX_BRANCHES], StepError> {
    let mut at: [Option<AtPressure>; MAX_BRANCHES] = [None; MAX_BRANCHES];
    for (k, b) in branches.iter().enumerate() {
        if let Some(f) = &frames[k] {
            at[k] = Some(b.at_pressure(f, p, time_s)?);
        }
    }
    Ok(at)
}

/// The strut pressure at which the open paths pass `q3` with the accumulator pressures held at
/// `p_acc` (no step), and each path's flow.
pub(crate) fn solve_held(
    branches: &[BuiltBranch],
    act: &[f64],
    open: &[bool],
    p_acc: &[f64],
    q3: f64,
    time_s: f64,
) -> Result<(f64, [f64; MAX_BRANCHES]), StepError> {
    let mut flows = [0.0; MAX_BRANCHES];
    let p0 = branches
        .iter()
        .enumerate()
        .filter(|(k, _)| open[*k])
        .map(|(k, _)| p_acc[k])
        .fold(0.0, f64::max);
    let r = increasing_root(
        |p| {
            let (mut sum, mut slope) = (-q3, 0.0);
            for (k, b) in branches.iter().enumerate() {
                if open[k] {
                    let (q, s) = b.path.flow(p - p_acc[k], act);
                    flows[k] = q;
                    sum += q;
                    slope += s;
                }
            }
            (sum, slope)
        },
        p0,
        1e4 + 1e-3 * p0.abs(),
        options(),
    );
    match r {
        Ok(root) | Err(MonotoneError::MaxEvaluations(root)) => Ok((root.x, flows)),
        Err(_) => Err(StepError::NoConvergence {
            time_s,
            what: "circuit flow split at the start",
            iterations: 200,
            residual: q3,
        }),
    }
}
