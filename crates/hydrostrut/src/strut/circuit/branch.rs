//! One branch of a circuit built for stepping, and its flow at a given strut pressure.
//!
//! Over a step the accumulator receives `dV_i = dt [Q_i,n + w (Q_i - Q_i,n)]` (the weight `w`
//! of the two-branch model, [`crate::strut::flow_split`]), so at a trial strut pressure `p` the
//! branch's end flow solves
//!
//! ```text
//! g_i(Q) = P_i(V_rec,n + dV_i(Q)) + dp_i(Q) - p = 0
//! g_i'(Q) = w dt dP_i/dV_rec + dp_i'(Q) > 0
//! ```
//!
//! an increasing function of `Q` (the gas stiffens as it receives oil, every restriction's drop
//! rises with its flow), solved by a safeguarded Newton root from last step's flow.

use super::element::Element;
use crate::accumulator::{AdvanceError, Finished, GasSpring, Prepared};
use crate::error::StepError;
use crate::solve::{increasing_root, MonotoneError, MonotoneOptions};

/// A branch built for stepping.
#[derive(Debug, Clone)]
pub(crate) struct BuiltBranch {
    /// Its number (1-based) in messages.
    pub number: usize,
    /// Its name.
    pub name: String,
    /// The restrictions.
    pub path: Element,
    /// The accumulator behind its oil.
    pub spring: GasSpring,
}

/// A branch's flow, oil and gas at a trial strut pressure.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AtPressure {
    /// End flow, m3/s.
    pub q: f64,
    /// Oil received in total, m3.
    pub received: f64,
    /// The accumulator's end state.
    pub fin: Finished,
    /// The restrictions' drop, Pa.
    pub drop: f64,
    /// `g'(Q)`, Pa s/m3: the inverse of the branch's `dQ/dp`.
    pub slope: f64,
}

/// What one step holds fixed for a branch.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StepFrame<'a> {
    /// Actuator states of the step.
    pub act: &'a [f64],
    /// Prepared accumulator step.
    pub prep: &'a Prepared,
    /// End flow of the last step, m3/s.
    pub flow_prev: f64,
    /// Oil received up to the last step, m3.
    pub received_prev: f64,
    /// End-flow weight.
    pub w: f64,
    /// Step, s.
    pub dt: f64,
    /// Oil filling pressure, Pa.
    pub p_atm: f64,
}

impl BuiltBranch {
    /// The branch at strut pressure `p` (Pa): the end flow that balances it.
    pub fn at_pressure(
        &self,
        f: &StepFrame<'_>,
        p: f64,
        time_s: f64,
    ) -> Result<AtPressure, StepError> {
        let mut kept: Option<AtPressure> = None;
        let mut failed: Option<AdvanceError> = None;
        let received_at = |q: f64| f.received_prev + f.dt * (f.flow_prev + f.w * (q - f.flow_prev));
        let r = increasing_root(
            |q| {
                let received = received_at(q);
                match self.spring.finish_with(f.prep, received, f.p_atm) {
                    Ok(fin) => {
                        let (drop, ds) = self.path.drop(q, f.act);
                        let slope = f.w * f.dt * (-fin.dp_dvgeom_pa_m3) + ds;
                        kept = Some(AtPressure {
                            q,
                            received,
                            fin,
                            drop,
                            slope,
                        });
                        (fin.pressure_pa + drop - p, slope)
                    }
                    // too much oil for the gas: beyond the root
                    Err(AdvanceError::Bottoming { .. }) => (f64::INFINITY, 0.0),
                    Err(e) => {
                        failed = Some(e);
                        (f64::NAN, 0.0)
                    }
                }
            },
            f.flow_prev,
            1e-6 + f.flow_prev.abs(),
            // the balance to 1e-6 Pa (3e-13 of a 3 MPa gas), the flow to 1e-13
            MonotoneOptions {
                xtol: 1e-300,
                rtol: 1e-13,
                ftol: 1e-6,
                max_evaluations: 200,
            },
        );
        match (r, kept) {
            (Ok(root), Some(k)) | (Err(MonotoneError::MaxEvaluations(root)), Some(k))
                if k.q == root.x =>
            {
                Ok(k)
            }
            _ => Err(match failed {
                Some(e) => self.advance_error(time_s, e),
                None => StepError::NoConvergence {
                    time_s,
                    what: "circuit branch flow",
                    iterations: 200,
                    residual: p,
                },
            }),
        }
    }

    /// The step error of a failed accumulator step.
    pub fn advance_error(&self, time_s: f64, e: AdvanceError) -> StepError {
        crate::strut::branch::step_error(
            time_s,
            self.number,
            &format!("in branch {} ({}) ", self.number, self.name),
            self.spring.v0_m3,
            "circuit accumulator state",
            e,
        )
    }
}
