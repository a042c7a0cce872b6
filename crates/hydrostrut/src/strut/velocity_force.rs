//! The part of the strut's force that changes steeply with its velocity over one step, as a
//! function of the velocity alone: what a vehicle model takes inside its implicit solve.
//!
//! ```text
//! F_vel(v) = F_f(v) - A dp(Q3),   Q3 = -A v                          (Eqs. 1, 11, 13)
//! dF_vel/dv = F_f'(v) + A^2 dp'(Q3)
//! ```
//!
//! `dp` is the pressure drop of the open paths at the damping currents the coming step will
//! reach (the valves' response advanced exactly as [`super::StrutModel::step`] advances it):
//!
//! - one open valve: its map slice, `dp = dp_V(Q3)`, exact;
//! - two open valves (the flow split): the piston flow divided in the ratio of the last step,
//!   `Q1 = phi Q3`, `Q2 = (1 - phi) Q3`, and the two drops weighted by the same fractions,
//!   `dp = phi dp_1(Q1) + (1 - phi) dp_2(Q2)`, whose slope `phi^2 dp_1' + (1 - phi)^2 dp_2'` is
//!   that of two conductances `g_i = 1 / dp_i'` in parallel, `1 / (g1 + g2)`, wherever the flow
//!   divides as the conductances do (`phi = g1 / (g1 + g2)`; near a flow reversal `phi` is
//!   taken from the conductances at the last flows); the exact drop for equal valves at equal
//!   pressures;
//! - every valve blocked: no velocity dependence but the friction (the locked column's
//!   stiffness depends on position).
//!
//! The drop is floored where the strut pressure would reach the oil's cavitation pressure
//! `p_c` with the accumulator pressure of the last step (`dp >= p_c - P`): there the column
//! separates and the force no longer rises with the velocity.
//!
//! Near lock-up the valve's slope `A^2 dp'` reaches 1e6 N s/m (1.2 A, 0.3 m/s); explicit in a
//! 1 ms step on an 81 kg reduced mass it would need less than 1.6e5 N s/m. The rest of the
//! force (the gas spring, the flow split's small pressure difference between the accumulators)
//! changes smoothly with time and can be extrapolated.

use super::branch::Branch;
use super::{Strut, StrutState};
use crate::friction::FrictionCurve;
use crate::valve::ValveSlice;

/// The open paths of one step.
#[derive(Debug, Clone)]
enum Paths<'a> {
    /// Every valve blocks.
    None,
    /// One valve open: its slice and the accumulator pressure `P`, Pa.
    One(ValveSlice<'a>, f64),
    /// Two valves open: slices, the flow fraction `phi` of valve 1, the flow-weighted
    /// accumulator pressure, Pa.
    Two([ValveSlice<'a>; 2], f64, f64),
    /// A circuit's open paths.
    Circuit(super::circuit::CircuitPaths<'a>),
}

/// The velocity-dependent force of one coming step (friction and the open valves), from
/// [`Strut::velocity_force`].
#[derive(Debug, Clone)]
pub struct VelocityForce<'a> {
    friction: &'a FrictionCurve,
    paths: Paths<'a>,
    area_m2: f64,
    /// Cavitation pressure `p_c`, Pa (absolute).
    p_cav_pa: f64,
}

impl VelocityForce<'_> {
    /// The force `F_vel(v)`, N, and its slope `dF_vel/dv`, N s/m (never negative for a
    /// friction curve that rises), at strut velocity `v` (m/s).
    #[inline]
    pub fn eval(&self, v_m_s: f64) -> (f64, f64) {
        let (ff, dff) = self.friction.pchip().eval_with_derivative(v_m_s);
        let a = self.area_m2;
        let q3 = -a * v_m_s;
        let (dp, slope, p_acc) = match &self.paths {
            Paths::None => return (ff, dff),
            Paths::One(s, p) => {
                let (dp, s) = s.pressure_drop_with_slope(q3);
                (dp, s, *p)
            }
            Paths::Two(s, phi, p) => {
                let psi = 1.0 - phi;
                let (d1, s1) = s[0].pressure_drop_with_slope(phi * q3);
                let (d2, s2) = s[1].pressure_drop_with_slope(psi * q3);
                (phi * d1 + psi * d2, phi * phi * s1 + psi * psi * s2, *p)
            }
            Paths::Circuit(c) => {
                let (d, s) = c.drop(q3);
                (d, s, c.p_acc)
            }
        };
        let floor = self.p_cav_pa - p_acc;
        if dp < floor {
            (ff - a * floor, dff)
        } else {
            (ff - a * dp, dff + a * a * slope)
        }
    }
}

/// The conductance `1 / dp'` of a slice at flow `q`, 1/(Pa s/m3) (large where the slope
/// vanishes).
fn conductance(s: &ValveSlice<'_>, q: f64) -> f64 {
    1.0 / s.pressure_drop_with_slope(q).1.max(1e-300)
}

impl Strut {
    /// The velocity-dependent force of the coming step of `dt` (s) under the physical current
    /// commands `current_a` (A): friction and the open valves' pressure drop at the damping
    /// currents the step will reach. Renews the state's cached step factors and valve slices
    /// (as the step itself would); changes nothing else.
    ///
    /// ```
    /// use hydrostrut::config::StrutConfig;
    /// use hydrostrut::strut::{StrutInput, StrutModel};
    /// let strut = StrutConfig::test_layout().build(std::path::Path::new(".")).unwrap();
    /// let rest = StrutInput { current_1_a: 1.2, ..StrutInput::default() };
    /// let (mut state, _) = strut.start(0.0, &rest).unwrap();
    /// let f = strut.velocity_force(&mut state, 1e-3, [1.2, 0.0]);
    /// let (soft, slope) = f.eval(-0.05);
    /// let (hard, _) = f.eval(-0.3);
    /// assert!(hard < soft && slope > 0.0); // a damper: more compression, more force
    /// ```
    pub fn velocity_force(
        &self,
        state: &mut StrutState,
        dt: f64,
        current_a: [f64; 2],
    ) -> VelocityForce<'_> {
        let cyl = self.cylinder();
        let paths = match (self, state) {
            (Strut::Single(m), StrutState::Single(s)) => {
                one_path(&m.branch, &mut s.branch, dt, current_a[0])
                    .map_or(Paths::None, |(sl, p)| Paths::One(sl, p))
            }
            (Strut::Dual(m), StrutState::Dual(s)) => {
                let [s0, s1] = &mut s.branches;
                let flows = [s0.flow_m3_s, s1.flow_m3_s];
                let p0 = s0.gas.pressure_pa;
                let p1 = s1.gas.pressure_pa;
                let a = one_path(&m.branches[0], s0, dt, current_a[0]);
                let b = one_path(&m.branches[1], s1, dt, current_a[1]);
                match (a, b) {
                    (None, None) => Paths::None,
                    (Some((sl, p)), None) | (None, Some((sl, p))) => Paths::One(sl, p),
                    (Some((sa, _)), Some((sb, _))) => {
                        let total = flows[0] + flows[1];
                        let phi = if total.abs() > 0.1 * (flows[0].abs() + flows[1].abs())
                            && total.abs() > 1e-12
                        {
                            (flows[0] / total).clamp(0.0, 1.0)
                        } else {
                            // near a reversal (or a circulation between the accumulators)
                            let g = [conductance(&sa, flows[0]), conductance(&sb, flows[1])];
                            g[0] / (g[0] + g[1])
                        };
                        Paths::Two([sa, sb], phi, phi * p0 + (1.0 - phi) * p1)
                    }
                }
            }
            (Strut::Circuit(m), StrutState::Circuit(s)) => m
                .paths(s, dt, current_a)
                .map_or(Paths::None, Paths::Circuit),
            // a state of the other layout: the step will refuse it
            _ => Paths::None,
        };
        VelocityForce {
            friction: &cyl.friction,
            paths,
            area_m2: cyl.area_m2,
            p_cav_pa: cyl.p_cav_pa,
        }
    }
}

/// The slice of an open branch at the damping current the step reaches, with the
/// accumulator's last pressure; `None` if it blocks.
#[inline]
fn one_path<'a>(
    b: &'a Branch,
    s: &mut super::BranchState,
    dt: f64,
    current_a: f64,
) -> Option<(ValveSlice<'a>, f64)> {
    b.refresh(s, dt);
    let id = b.damping_current(s, current_a);
    if b.is_blocked(id) {
        None
    } else {
        Some((b.slice(s, id), s.gas.pressure_pa))
    }
}
