//! The flow-split problem of one step: the residual `R(Q1)` with both valves open, and the
//! solver called on it.
//!
//! Each trial end flow `Q1` gives accumulator 1 the integral of its valve flow over the step,
//! `dV1 = dt [Q1_prev + w (Q1 - Q1_prev)]`, and accumulator 2 the rest of the displaced oil
//! `dV3 = A (x_k - x_{k+1})`, so that oil is conserved exactly; both accumulators are then
//! finished to their end states and `R(Q1) = [P1 + dp_V1(Q1)] - [P2 + dp_V2(Q3 - Q1)]`.
//!
//! The weight `w` is the one with which the piston flow's own end values integrate to the
//! volume the step displaces: `dV3 = dt [Q3_prev + w (Q3 - Q3_prev)]`. On smooth inputs
//! `w = 1/2 + O(dt)` and `dV1` is the trapezoidal rule (second order); across a velocity corner
//! (a triangle's reversal between two samples) `w` is the fraction of the step after the
//! reversal, so each accumulator receives the oil its valve passed on either side of it and the
//! full layout stays second order where the plain trapezoid (`w = 1/2`) sends about one step's
//! valve flow to the wrong accumulator at every corner.

use super::{solve, SplitError, SplitMethod, SplitParams};
use crate::accumulator::{AdvanceError, Finished, Prepared};
use crate::error::StepError;
use crate::strut::branch::Branch;
use crate::valve::ValveSlice;

/// The flow split of one step with both valves open.
pub(crate) struct FlowSplit<'a> {
    /// The two branches.
    pub branches: &'a [Branch; 2],
    /// Their prepared accumulator steps.
    pub prep: &'a [Prepared; 2],
    /// Their valves at this step's damping currents.
    pub slices: &'a [ValveSlice<'a>; 2],
    /// Valve flows at the end of the last step, m3/s.
    pub flow_prev: [f64; 2],
    /// Oil received by each accumulator up to the last step, m3.
    pub received_prev: [f64; 2],
    /// Piston flow at the end of the step, `Q3 = -A v`, m3/s.
    pub q3: f64,
    /// Oil volume the step sends to the accumulators, m3.
    pub dv3: f64,
    /// Weight of the end flow in a step's volume, `dV = dt [Q_prev + w (Q - Q_prev)]`.
    pub w: f64,
    /// Step, s.
    pub dt: f64,
    /// Atmospheric pressure (oil filling), Pa.
    pub p_atm: f64,
    /// Piston area, m2 (sets the smallest flow scale).
    pub area_m2: f64,
}

/// What a residual evaluation produces.
#[derive(Clone, Copy)]
pub(crate) struct Trial {
    /// The two accumulators' end states.
    pub fin: [Finished; 2],
    /// The two valves' pressure drops, Pa.
    pub dp: [f64; 2],
    /// Oil received by each accumulator, m3.
    pub received: [f64; 2],
}

/// A solved split: the flow into accumulator 1, the residual there and the trial that gave it.
pub(crate) struct Solved {
    /// Flow into accumulator 1 at the end of the step, m3/s.
    pub q1: f64,
    /// Residual there, Pa.
    pub residual_pa: f64,
    /// The states and drops there.
    pub trial: Trial,
}

impl FlowSplit<'_> {
    /// The oil each accumulator has received at the end of the step for a trial end flow `q1`
    /// into accumulator 1, m3.
    #[inline]
    fn received_at(&self, q1: f64) -> [f64; 2] {
        let d1 = (self.flow_prev[0] + self.w * (q1 - self.flow_prev[0])) * self.dt;
        [
            self.received_prev[0] + d1,
            self.received_prev[1] + self.dv3 - d1,
        ]
    }

    /// Residual of the flow split for a trial end flow `q1` into accumulator 1.
    #[inline]
    fn residual(&self, q1: f64) -> Result<(f64, Trial), (usize, AdvanceError)> {
        let received = self.received_at(q1);
        let fin = |k: usize| {
            self.branches[k]
                .spring
                .finish_with(&self.prep[k], received[k], self.p_atm)
                .map_err(|e| (k, e))
        };
        let (f1, f2) = (fin(0)?, fin(1)?);
        let d1 = self.slices[0].pressure_drop(q1);
        let d2 = self.slices[1].pressure_drop(self.q3 - q1);
        let r = (f1.pressure_pa + d1) - (f2.pressure_pa + d2);
        Ok((
            r,
            Trial {
                fin: [f1, f2],
                dp: [d1, d2],
                received,
            },
        ))
    }

    /// Solves the split. The default (`brent`) is [`FlowSplit::solve_predicted`]: Newton's
    /// method on the residual with the accumulators' predicted end pressures, each root checked
    /// on the exact residual. The paper's method, and Brent's should that model not be solved,
    /// run on the exact residual throughout.
    pub fn solve(&self, p: &SplitParams, time_s: f64) -> Result<Solved, StepError> {
        let err = |(k, e): (usize, AdvanceError)| self.branches[k].advance_error(time_s, e);
        let q3 = self.q3;
        // previous flow into accumulator 1, moved with the change of the piston flow
        let q3_prev = self.flow_prev[0] + self.flow_prev[1];
        let fraction = if q3_prev != 0.0 {
            (self.flow_prev[0] / q3_prev).clamp(0.0, 1.0)
        } else {
            0.5
        };
        let guess = self.flow_prev[0] + fraction * (q3 - q3_prev);
        let scale = (1e-3 * q3.abs())
            .max(1e-3 * self.flow_prev[0].abs())
            .max(self.area_m2 * 1e-6);
        if p.method == SplitMethod::Brent {
            if let Some(solved) = self.solve_predicted(guess, scale, p) {
                return Ok(solved);
            }
        }
        // the exact residual throughout
        let mut failure = None;
        let residual = |q1: f64| match self.residual(q1) {
            Ok((r, _)) => Some(r),
            Err(e) => {
                failure = Some(e);
                None
            }
        };
        let split = solve(residual, q3, guess, scale, p);
        if let Some(e) = failure {
            return Err(err(e));
        }
        let split = split.map_err(|e| split_error(time_s, e))?;
        let (r, t) = self.residual(split.q1).map_err(err)?;
        Ok(Solved {
            q1: split.q1,
            residual_pa: r,
            trial: t,
        })
    }

    /// The default split: Newton's method on a model of the residual in which each
    /// accumulator's end pressure is its [predictor](crate::accumulator::Predictor) (no
    /// evaluation of the equation of state), with the valve slices' analytic slopes, from
    /// `guess`. Each root is checked with the exact residual; while that misses the tolerance
    /// the predictors are shifted by the errors the check measured and the root found again
    /// (the bench strut's first root always passes; the quarter car on its class C road, with
    /// compressions up to 1 % of the gas volume a step, needs a second in 6 % of its steps).
    /// Brent's bracketed search on the model should Newton not settle in six iterations;
    /// `None` (the caller then solves the exact residual) if the model cannot be solved or an
    /// exact trial fails.
    fn solve_predicted(&self, guess: f64, scale: f64, p: &SplitParams) -> Option<Solved> {
        let (b, vs, q3) = (self.branches, self.slices, self.q3);
        let tol = p.tolerance_pa;
        let pred = [
            b[0].spring.predictor(&self.prep[0], self.p_atm),
            b[1].spring.predictor(&self.prep[1], self.p_atm),
        ];
        // d(received_1)/dQ1 = -d(received_2)/dQ1
        let half = self.w * self.dt;
        let predicted = |q: f64| {
            let rc = self.received_at(q);
            (
                b[0].spring.predict(&pred[0], rc[0]),
                b[1].spring.predict(&pred[1], rc[1]),
            )
        };
        let mut offset = [0.0; 2];
        let mut q = guess;
        for _ in 0..6 {
            let model = |q: f64| {
                let ((p1, k1), (p2, k2)) = predicted(q);
                let (d1, s1) = vs[0].pressure_drop_with_slope(q);
                let (d2, s2) = vs[1].pressure_drop_with_slope(q3 - q);
                (
                    (p1 + offset[0] + d1) - (p2 + offset[1] + d2),
                    (k1 + k2) * half + s1 + s2,
                )
            };
            let start = q;
            let mut newton = None;
            for _ in 0..6 {
                let (v, s) = model(q);
                if v.abs() <= 0.1 * tol {
                    newton = Some(q);
                    break;
                }
                if !(v.is_finite() && s > 0.0 && s.is_finite()) {
                    break;
                }
                q -= v / s;
                if v.abs() <= 1e3 * tol {
                    // Newton converges quadratically: from a residual this small (10 Pa at the
                    // default tolerance, against drops of kPa to MPa) the update lands inside
                    // the tolerance, and the exact check below says if not (taking the update
                    // from 0.1 Pa, 10 Pa or 100 Pa: 7 365, 7 077 and 7 114 instructions per
                    // full-strut step)
                    newton = Some(q);
                    break;
                }
            }
            q = match newton {
                Some(q) => q,
                None => {
                    let value = |q: f64| Some(model(q).0);
                    let inner = SplitParams {
                        tolerance_pa: 0.1 * tol,
                        ..*p
                    };
                    solve(value, q3, start, scale, &inner).ok()?.q1
                }
            };
            let (r, t) = self.residual(q).ok()?;
            if r.abs() <= tol {
                return Some(Solved {
                    q1: q,
                    residual_pa: r,
                    trial: t,
                });
            }
            let ((p1, _), (p2, _)) = predicted(q);
            offset = [t.fin[0].pressure_pa - p1, t.fin[1].pressure_pa - p2];
        }
        None
    }
}

/// The step error of a failed split.
pub(crate) fn split_error(time_s: f64, e: SplitError) -> StepError {
    match e {
        SplitError::NotBracketed { residual_pa, .. } => StepError::NoConvergence {
            time_s,
            what: "flow split (no sign change of the equilibrium residual: is a valve map not monotonic in velocity?)",
            iterations: 80,
            residual: residual_pa.abs(),
        },
        SplitError::Evaluation => StepError::NoConvergence {
            time_s,
            what: "flow split (an accumulator left its domain)",
            iterations: 0,
            residual: f64::NAN,
        },
    }
}

/// The weight `w` of the end flow with which the piston flow integrates to the displaced volume
/// (module docs): `dV3 = dt [Q3_prev + w (Q3 - Q3_prev)]`, clamped to `[0, 1]`; `1/2` (the
/// trapezoid) when the piston flow hardly changes over the step.
#[inline]
pub(crate) fn end_flow_weight(q3_prev: f64, q3: f64, displaced_m3: f64, dt: f64) -> f64 {
    let dq = q3 - q3_prev;
    if dq.abs() <= 1e-9 * (q3.abs() + q3_prev.abs()) || dq == 0.0 {
        return 0.5;
    }
    ((displaced_m3 / dt - q3_prev) / dq).clamp(0.0, 1.0)
}
