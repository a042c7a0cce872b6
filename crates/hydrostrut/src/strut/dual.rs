//! The two-accumulator strut: each accumulator behind its own valve, with the flow split of the
//! paper's Section 5 (the full 4S4CVD layout).
//!
//! ```text
//! p_strut = P_i + dp_Vi(Q_i)        for every open path i             (Eq. 11)
//! Q3      = -A v = Q1 + Q2                                            (Eq. 10)
//! ```
//!
//! Each step the oil displaced, `-A (x_n+1 - x_n)`, goes to the open accumulators: to one alone
//! when the other valve blocks, divided by the [flow split](super::flow_split) when both are
//! open; the oil volume each receives is the trapezoidal integral of its valve flow, and the
//! second takes the remainder, so that the oil volume is conserved exactly. With both valves
//! blocked the strut-side oil is compressed.

use super::branch::{Branch, BranchState};
use super::cavity;
use super::cylinder::{Cylinder, CylinderState};
use super::flow_split::{self, split_error, FlowSplit, SplitParams};
use super::{StepOutput, StrutInput, StrutModel};
use crate::error::StepError;
use crate::solve::{brent, BrentOptions};

/// The two-accumulator strut.
#[derive(Debug, Clone)]
pub struct DualStrut {
    pub(crate) cylinder: Cylinder,
    pub(crate) branches: [Branch; 2],
    pub(crate) split: SplitParams,
}

/// State of a two-accumulator strut: small `Copy` data owned by the caller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DualState {
    pub(crate) cylinder: CylinderState,
    /// The two accumulators with their valves.
    pub branches: [BranchState; 2],
}

impl DualState {
    /// Simulated time, s.
    pub fn time_s(&self) -> f64 {
        self.cylinder.time_s
    }
}

impl DualStrut {
    fn check_input(&self, time_s: f64, input: &StrutInput) -> Result<(), StepError> {
        Cylinder::check_kinematics(time_s, input)?;
        self.branches[0].check_current(time_s, input.current_1_a)?;
        self.branches[1].check_current(time_s, input.current_2_a)
    }

    #[inline(always)]
    fn output(
        &self,
        s: &DualState,
        input: &StrutInput,
        dp: [f64; 2],
        error_pa: f64,
    ) -> Result<StepOutput, StepError> {
        let mut o = self.cylinder.output(&s.cylinder, input);
        let p_atm = self.cylinder.p_atm;
        self.branches[0].output(&s.branches[0], dp[0], input.current_1_a, p_atm, &mut o);
        self.branches[1].output(&s.branches[1], dp[1], input.current_2_a, p_atm, &mut o);
        o.equilibrium_error_pa = error_pa;
        o.split_force();
        // every output follows from the force, the pressures and the gas states: checked every
        // step, every column named when one is not finite
        if !(o.force_n.is_finite()
            && o.p_strut_pa.is_finite()
            && o.t_gas_1_k.is_finite()
            && o.t_gas_2_k.is_finite()
            && o.v_gas_1_m3.is_finite()
            && o.v_gas_2_m3.is_finite())
        {
            o.check_finite(s.cylinder.time_s)?;
        }
        Ok(o)
    }

    /// Equilibrium at rest with both valves open: the displaced oil divided so that the two
    /// accumulators' pressures are equal.
    fn rest_split(&self, time_s: f64, displaced: f64) -> Result<f64, StepError> {
        let (b, p_atm) = (&self.branches, self.cylinder.p_atm);
        let f = |r1: f64| -> f64 {
            match (
                b[0].spring.equilibrium(r1, p_atm),
                b[1].spring.equilibrium(displaced - r1, p_atm),
            ) {
                (Ok(a), Ok(b)) => a.pressure_pa - b.pressure_pa,
                (Err(_), _) => 1e30,
                (_, Err(_)) => -1e30,
            }
        };
        let lo = displaced - 0.999 * b[1].spring.v0_m3;
        let hi = 0.999 * b[0].spring.v0_m3;
        brent(f, lo.min(hi), hi.max(lo), BrentOptions::default())
            .map(|r| r.x)
            .map_err(|_| StepError::Bottoming {
                time_s,
                accumulator: 1,
                gas_volume_m3: 0.0,
                reason: format!(
                    "no equilibrium split of the displaced oil {displaced} m3 between the accumulators"
                ),
            })
    }
}

impl StrutModel for DualStrut {
    type State = DualState;

    fn start(&self, time_s: f64, input: &StrutInput) -> Result<(DualState, StepOutput), StepError> {
        self.check_input(time_s, input)?;
        let (c, b) = (&self.cylinder, &self.branches);
        let x = input.displacement_m;
        let displaced = -c.area_m2 * x;
        let id = [
            b[0].valve.damping_current(input.current_1_a),
            b[1].valve.damping_current(input.current_2_a),
        ];
        let open = [!b[0].is_blocked(id[0]), !b[1].is_blocked(id[1])];
        // the displaced oil sits in the open accumulators, in pressure equilibrium at rest
        let (received, stored) = match open {
            [true, true] => {
                let r1 = self.rest_split(time_s, displaced)?;
                ([r1, displaced - r1], 0.0)
            }
            [true, false] => ([displaced, 0.0], 0.0),
            [false, true] => ([0.0, displaced], 0.0),
            [false, false] => ([0.0, 0.0], displaced),
        };
        let equilibrium = |k: usize| {
            b[k].spring
                .equilibrium(received[k], c.p_atm)
                .map_err(|e| b[k].advance_error(time_s, e))
        };
        let gas = [equilibrium(0)?, equilibrium(1)?];
        let q3 = -c.area_m2 * input.velocity_m_s;
        let mut flow = [0.0; 2];
        let mut dp = [0.0; 2];
        let mut error = 0.0;
        let mut cavity_0 = 0.0;
        let p_strut = match open {
            [true, false] => {
                flow[0] = q3;
                dp[0] = b[0].valve.pressure_drop(q3, id[0]);
                gas[0].pressure_pa + dp[0]
            }
            [false, true] => {
                flow[1] = q3;
                dp[1] = b[1].valve.pressure_drop(q3, id[1]);
                gas[1].pressure_pa + dp[1]
            }
            [false, false] => {
                // every valve blocked from the start: the strut-side oil holds the pressure of
                // the accumulators at rest, compressed by the displacement
                let (p, _, cav) = cavity::locked_column(
                    gas[0].pressure_pa.max(gas[1].pressure_pa),
                    0.0,
                    0.0,
                    stored,
                    c.kappa_strut_m3_pa,
                    c.p_cav_pa,
                );
                cavity_0 = cav;
                p
            }
            [true, true] => {
                // split the piston flow with the accumulators' pressures held (no step yet)
                let r = |q1: f64| {
                    let d = [
                        b[0].valve.pressure_drop(q1, id[0]),
                        b[1].valve.pressure_drop(q3 - q1, id[1]),
                    ];
                    Some((gas[0].pressure_pa + d[0]) - (gas[1].pressure_pa + d[1]))
                };
                let scale = (q3.abs() + c.area_m2 * 1e-3).max(1e-12);
                let s = flow_split::solve(
                    r,
                    q3,
                    0.5 * q3,
                    scale,
                    &SplitParams {
                        method: flow_split::SplitMethod::Brent,
                        ..self.split
                    },
                )
                .map_err(|e| split_error(time_s, e))?;
                flow = [s.q1, q3 - s.q1];
                dp = [
                    b[0].valve.pressure_drop(flow[0], id[0]),
                    b[1].valve.pressure_drop(flow[1], id[1]),
                ];
                error = s.residual_pa.abs();
                gas[0].pressure_pa + dp[0]
            }
        };
        let state = DualState {
            cylinder: CylinderState {
                time_s,
                displacement_m: x,
                oil_displaced_m3: displaced,
                oil_stored_m3: stored + cavity_0,
                p_strut_pa: p_strut.max(c.p_cav_pa),
                cavity_m3: cavity_0,
            },
            branches: [
                BranchState::new(gas[0], id[0], flow[0], received[0]),
                BranchState::new(gas[1], id[1], flow[1], received[1]),
            ],
        };
        let out = self.output(&state, input, dp, error)?;
        Ok((state, out))
    }

    fn step(
        &self,
        state: &mut DualState,
        dt: f64,
        input: &StrutInput,
    ) -> Result<StepOutput, StepError> {
        Cylinder::check_step(state.cylinder.time_s, dt)?;
        self.check_input(state.cylinder.time_s + dt, input)?;
        // the step works on the state in place; an error puts back the state it started from
        let start = *state;
        let out = self.advance(&start, state, dt, input);
        if out.is_err() {
            *state = start;
        }
        out
    }
}

impl DualStrut {
    /// One step from `start` into `next` (which holds `start` on entry; partly written when
    /// it fails).
    fn advance(
        &self,
        start: &DualState,
        next: &mut DualState,
        dt: f64,
        input: &StrutInput,
    ) -> Result<StepOutput, StepError> {
        let (c, b) = (&self.cylinder, &self.branches);
        let time_s = start.cylinder.time_s + dt;
        let currents = [input.current_1_a, input.current_2_a];
        let mut id = [0.0; 2];
        let mut open = [false; 2];
        for k in 0..2 {
            b[k].refresh(&mut next.branches[k], dt);
            id[k] = b[k].damping_current(&next.branches[k], currents[k]);
            open[k] = !b[k].is_blocked(id[k]);
        }
        let s = &start.cylinder;
        let prev = &start.branches;
        let x = input.displacement_m;
        let q3 = -c.area_m2 * input.velocity_m_s;
        // oil displaced this step, plus any oil released from compression in the strut
        let mut dv3 = -c.area_m2 * (x - s.displacement_m);
        let mut stored = s.oil_stored_m3;
        if open[0] || open[1] {
            dv3 += stored;
            stored = 0.0;
        }
        let prep = [
            b[0].prepare(&next.branches[0]),
            b[1].prepare(&next.branches[1]),
        ];
        next.cylinder.time_s = time_s;
        next.cylinder.displacement_m = x;
        next.cylinder.oil_displaced_m3 = s.oil_displaced_m3 - c.area_m2 * (x - s.displacement_m);
        for k in 0..2 {
            next.branches[k].damping_current_a = id[k];
        }
        let finish = |k: usize, received: f64| {
            b[k].spring
                .finish(&prep[k], received, c.p_atm)
                .map_err(|e| b[k].advance_error(time_s, e))
        };
        let mut dp = [0.0; 2];
        let mut error = 0.0;
        let moved = -c.area_m2 * (x - s.displacement_m);
        let displaced = next.cylinder.oil_displaced_m3;
        let (p_cav, p_atm) = (c.p_cav_pa, c.p_atm);
        // the cavity closes first as the piston returns
        dv3 -= s.cavity_m3;
        next.cylinder.cavity_m3 = 0.0;
        match open {
            [true, true] => {
                let slices = {
                    let [n0, n1] = &mut next.branches;
                    [b[0].slice(n0, id[0]), b[1].slice(n1, id[1])]
                };
                // the column separated at p_c: each accumulator delivers what its valve passes
                let separated = |next: &mut DualState| -> Result<bool, StepError> {
                    let mut got = [(prev[0].gas, 0.0, 0.0, 0.0); 2];
                    for k in 0..2 {
                        got[k] = cavity::cavitating_branch(
                            &b[k], &prev[k], &prep[k], &slices[k], dt, p_cav, p_atm, c.area_m2,
                        )
                        .map_err(|e| b[k].advance_error(time_s, e))?;
                    }
                    let cav = got[0].1 + got[1].1 - displaced;
                    if cav <= 0.0 {
                        return Ok(false);
                    }
                    for k in 0..2 {
                        let n = &mut next.branches[k];
                        (n.gas, n.oil_received_m3, n.flow_m3_s) = (got[k].0, got[k].1, got[k].2);
                    }
                    next.cylinder.cavity_m3 = cav;
                    next.cylinder.p_strut_pa = p_cav;
                    Ok(true)
                };
                let mut done = false;
                if s.cavity_m3 > 0.0 {
                    done = separated(next)?;
                    if done {
                        for k in 0..2 {
                            dp[k] = p_cav - next.branches[k].gas.pressure_pa;
                        }
                    }
                }
                if !done {
                    let problem = FlowSplit {
                        branches: b,
                        prep: &prep,
                        slices: &slices,
                        flow_prev: [prev[0].flow_m3_s, prev[1].flow_m3_s],
                        received_prev: [prev[0].oil_received_m3, prev[1].oil_received_m3],
                        q3,
                        dv3,
                        w: super::flow_split::end_flow_weight(
                            prev[0].flow_m3_s + prev[1].flow_m3_s,
                            q3,
                            moved,
                            dt,
                        ),
                        dt,
                        p_atm,
                        area_m2: c.area_m2,
                    };
                    let solved = problem.solve(&self.split, time_s)?;
                    let t = &solved.trial;
                    let p_whole = t.fin[0].pressure_pa + t.dp[0];
                    if p_whole < p_cav && s.cavity_m3 <= 0.0 && separated(next)? {
                        for k in 0..2 {
                            dp[k] = p_cav - next.branches[k].gas.pressure_pa;
                        }
                    } else {
                        let flows = [solved.q1, q3 - solved.q1];
                        for k in 0..2 {
                            let n = &mut next.branches[k];
                            n.gas = b[k].spring.acc.with_carry(&t.fin[k]);
                            n.oil_received_m3 = t.received[k];
                            n.flow_m3_s = flows[k];
                        }
                        dp = if p_whole >= p_cav {
                            t.dp
                        } else {
                            [p_cav - t.fin[0].pressure_pa, p_cav - t.fin[1].pressure_pa]
                        };
                        error = solved.residual_pa.abs();
                        next.cylinder.p_strut_pa = p_whole.max(p_cav);
                    }
                }
            }
            [a, _] if a || open[1] => {
                let (j, o) = if a { (0, 1) } else { (1, 0) };
                let received = prev[j].oil_received_m3 + dv3;
                let gas_j = finish(j, received)?;
                next.branches[o].gas = b[o]
                    .spring
                    .hold(&prev[o].gas, prev[o].oil_received_m3, &prep[o], p_atm)
                    .map_err(|e| b[o].advance_error(time_s, e))?;
                next.branches[o].flow_m3_s = 0.0;
                let slice = b[j].slice(&mut next.branches[j], id[j]);
                let dp_whole = slice.pressure_drop(q3);
                let p_whole = gas_j.pressure_pa + dp_whole;
                let mut whole = true;
                if s.cavity_m3 > 0.0 || p_whole < p_cav {
                    let (g, r, q, d) = cavity::cavitating_branch(
                        &b[j], &prev[j], &prep[j], &slice, dt, p_cav, p_atm, c.area_m2,
                    )
                    .map_err(|e| b[j].advance_error(time_s, e))?;
                    let cav = r + prev[o].oil_received_m3 - displaced;
                    if cav > 0.0 {
                        whole = false;
                        let n = &mut next.branches[j];
                        (n.gas, n.oil_received_m3, n.flow_m3_s) = (g, r, q);
                        dp[j] = d;
                        next.cylinder.cavity_m3 = cav;
                        next.cylinder.p_strut_pa = p_cav;
                    }
                }
                if whole {
                    let n = &mut next.branches[j];
                    (n.gas, n.oil_received_m3, n.flow_m3_s) = (gas_j, received, q3);
                    if p_whole >= p_cav {
                        dp[j] = dp_whole;
                        next.cylinder.p_strut_pa = p_whole;
                    } else {
                        dp[j] = p_cav - gas_j.pressure_pa;
                        next.cylinder.p_strut_pa = p_cav;
                    }
                }
            }
            _ => {
                // every valve blocked: the oil between piston and valves is compressed (or
                // separates)
                for k in 0..2 {
                    next.branches[k].gas = b[k]
                        .spring
                        .hold(&prev[k].gas, prev[k].oil_received_m3, &prep[k], p_atm)
                        .map_err(|e| b[k].advance_error(time_s, e))?;
                    next.branches[k].flow_m3_s = 0.0;
                }
                next.cylinder.lock(
                    (s.p_strut_pa, stored, s.cavity_m3),
                    moved,
                    c.kappa_strut_m3_pa,
                    p_cav,
                );
            }
        }
        if open[0] || open[1] {
            next.cylinder.oil_stored_m3 = 0.0;
        }
        // every result is checked (an error puts the step's start back)
        let mut out = self.output(next, input, dp, error)?;
        if (open[0] || open[1]) && s.oil_stored_m3 != 0.0 {
            // a valve opened on the column shut in: its excess is throttled away this step
            let j = if open[0] { 0 } else { 1 };
            let p_acc = 0.5 * (prev[j].gas.pressure_pa + next.branches[j].gas.pressure_pa);
            out.release_power_w =
                cavity::release_energy(s.p_strut_pa, s.oil_stored_m3, c.kappa_strut_m3_pa, p_acc)
                    / dt;
        }
        Ok(out)
    }
}
