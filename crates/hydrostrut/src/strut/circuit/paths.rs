//! A circuit's velocity-dependent force over the coming step: what a vehicle model takes
//! inside its implicit solve (the two-branch model's rule, [`crate::strut::VelocityForce`]).
//!
//! ```text
//! dp(Q3) = sum_i phi_i dp_i(phi_i Q3),   d dp / dQ3 = sum_i phi_i^2 dp_i'(phi_i Q3)
//! ```
//!
//! `phi_i` is branch `i`'s share of the last step's flow (near a reversal, of the conductances
//! `1 / dp_i'` there); the actuators are advanced as the step will advance them.

use super::element::MAX_ACTUATORS;
use super::model::{CircuitState, CircuitStrut};
use super::MAX_BRANCHES;

/// The open paths of a circuit over the coming step, as the vehicle's implicit solve takes
/// them: the piston flow divided in the ratio of the last step's flows (the two-branch
/// model's rule, [`crate::strut::VelocityForce`]), each path's drop weighted by its share.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CircuitPaths<'a> {
    strut: &'a CircuitStrut,
    act: [f64; MAX_ACTUATORS],
    /// Each branch's share of the piston flow (0 for a blocked one).
    phi: [f64; MAX_BRANCHES],
    /// The share-weighted accumulator pressure, Pa.
    pub p_acc: f64,
}

impl CircuitStrut {
    /// The open paths of the coming step of `dt` under the commands `current_a`; `None` if
    /// every branch blocks.
    pub(crate) fn paths(
        &self,
        s: &CircuitState,
        dt: f64,
        current_a: [f64; 2],
    ) -> Option<CircuitPaths<'_>> {
        let n = self.branches.len();
        let mut act = s.actuators;
        for (j, a) in self.actuators.iter().enumerate() {
            act[j] = a.advance(s.actuators[j], current_a[a.control()], dt);
        }
        let open: [bool; MAX_BRANCHES] =
            std::array::from_fn(|k| k < n && !self.branches[k].path.blocked(&act));
        if !open.iter().any(|&o| o) {
            return None;
        }
        let flows: [f64; MAX_BRANCHES] = std::array::from_fn(|k| {
            if open[k] {
                s.branches[k].flow_m3_s
            } else {
                0.0
            }
        });
        let total: f64 = flows.iter().sum();
        let spread: f64 = flows.iter().map(|q| q.abs()).sum();
        let mut phi = [0.0; MAX_BRANCHES];
        if total.abs() > 0.1 * spread && total.abs() > 1e-12 {
            for k in 0..n {
                phi[k] = (flows[k] / total).clamp(0.0, 1.0);
            }
        } else {
            // near a reversal: in proportion to the conductances at the last flows
            let g: [f64; MAX_BRANCHES] = std::array::from_fn(|k| {
                if open[k] {
                    1.0 / self.branches[k].path.drop(flows[k], &act).1.max(1e-300)
                } else {
                    0.0
                }
            });
            let sum: f64 = g.iter().sum();
            for k in 0..n {
                phi[k] = g[k] / sum;
            }
        }
        let norm: f64 = phi.iter().sum();
        let mut p_acc = 0.0;
        for k in 0..n {
            phi[k] /= norm;
            p_acc += phi[k] * s.branches[k].gas.pressure_pa;
        }
        Some(CircuitPaths {
            strut: self,
            act,
            phi,
            p_acc,
        })
    }
}

impl CircuitPaths<'_> {
    /// The drop `dp(Q3)`, Pa, and its slope, Pa s/m3, at piston flow `q3` (m3/s).
    #[inline]
    pub fn drop(&self, q3: f64) -> (f64, f64) {
        let (mut dp, mut slope) = (0.0, 0.0);
        for (k, b) in self.strut.branches.iter().enumerate() {
            let phi = self.phi[k];
            if phi > 0.0 {
                let (d, s) = b.path.drop(phi * q3, &self.act);
                dp += phi * d;
                slope += phi * phi * s;
            }
        }
        (dp, slope)
    }
}
