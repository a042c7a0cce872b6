//! The single-accumulator strut: one accumulator behind one valve (the paper's test layout,
//! Eq. 1).
//!
//! ```text
//! p_strut = P_1 + dp_V1(Q3),   Q3 = -A v                              (Eqs. 1, 11)
//! ```
//!
//! The oil the piston displaces over a step, `-A (x_n+1 - x_n)`, goes to the accumulator while
//! its valve is open; while it blocks, the strut-side oil is compressed and released into the
//! accumulator when the valve opens again. Where the strut pressure would fall below the
//! cavitation pressure the column separates (see `cavity`).

use super::branch::{Branch, BranchState};
use super::cavity;
use super::cylinder::{Cylinder, CylinderState};
use super::{StepOutput, StrutInput, StrutModel};
use crate::error::StepError;

/// The single-accumulator strut.
#[derive(Debug, Clone)]
pub struct SingleStrut {
    pub(crate) cylinder: Cylinder,
    pub(crate) branch: Branch,
}

/// State of a single-accumulator strut: small `Copy` data owned by the caller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleState {
    pub(crate) cylinder: CylinderState,
    /// The accumulator and its valve.
    pub branch: BranchState,
}

impl SingleState {
    /// Simulated time, s.
    pub fn time_s(&self) -> f64 {
        self.cylinder.time_s
    }
}

impl SingleStrut {
    fn check_input(&self, time_s: f64, input: &StrutInput) -> Result<(), StepError> {
        Cylinder::check_kinematics(time_s, input)?;
        self.branch.check_current(time_s, input.current_1_a)
    }

    fn output(
        &self,
        s: &SingleState,
        input: &StrutInput,
        dp: f64,
    ) -> Result<StepOutput, StepError> {
        let out = self.outputs(s, input, dp);
        out.check_finite(s.cylinder.time_s)?;
        Ok(out)
    }

    /// The outputs of a state whose pressure has been checked.
    #[inline]
    fn outputs(&self, s: &SingleState, input: &StrutInput, dp: f64) -> StepOutput {
        let mut o = self.cylinder.output(&s.cylinder, input);
        self.branch.output(
            &s.branch,
            dp,
            input.current_1_a,
            self.cylinder.p_atm,
            &mut o,
        );
        o.split_force();
        o
    }
}

impl StrutModel for SingleStrut {
    type State = SingleState;

    fn start(
        &self,
        time_s: f64,
        input: &StrutInput,
    ) -> Result<(SingleState, StepOutput), StepError> {
        self.check_input(time_s, input)?;
        let (c, b) = (&self.cylinder, &self.branch);
        let x = input.displacement_m;
        let displaced = -c.area_m2 * x;
        let id = b.valve.damping_current(input.current_1_a);
        let open = !b.is_blocked(id);
        // the displaced oil sits in the accumulator while the valve is open
        let (received, stored) = if open {
            (displaced, 0.0)
        } else {
            (0.0, displaced)
        };
        let gas = b
            .spring
            .equilibrium(received, c.p_atm)
            .map_err(|e| b.advance_error(time_s, e))?;
        let q3 = -c.area_m2 * input.velocity_m_s;
        let (flow, dp, p_strut, stored, cavity) = if open {
            let dp = b.valve.pressure_drop(q3, id);
            let p = (gas.pressure_pa + dp).max(c.p_cav_pa);
            (q3, p - gas.pressure_pa, p, stored, 0.0)
        } else {
            // blocked from the start: the strut-side oil holds the accumulator's pressure at
            // rest, compressed by the displacement (separated where it would fall below p_c)
            let (p, held, cavity) = cavity::locked_column(
                gas.pressure_pa.max(c.p_cav_pa),
                0.0,
                0.0,
                stored,
                c.kappa_strut_m3_pa,
                c.p_cav_pa,
            );
            (0.0, 0.0, p, held, cavity)
        };
        let state = SingleState {
            cylinder: CylinderState {
                time_s,
                displacement_m: x,
                oil_displaced_m3: displaced,
                oil_stored_m3: stored,
                p_strut_pa: p_strut,
                cavity_m3: cavity,
            },
            branch: BranchState::new(gas, id, flow, received),
        };
        let out = self.output(&state, input, dp)?;
        Ok((state, out))
    }

    fn step(
        &self,
        state: &mut SingleState,
        dt: f64,
        input: &StrutInput,
    ) -> Result<StepOutput, StepError> {
        let (c, b) = (&self.cylinder, &self.branch);
        let time_s = state.cylinder.time_s + dt;
        Cylinder::check_step(state.cylinder.time_s, dt)?;
        self.check_input(time_s, input)?;
        b.refresh(&mut state.branch, dt);
        let id = b.damping_current(&state.branch, input.current_1_a);
        let x = input.displacement_m;
        let s = state.cylinder;
        let moved = -c.area_m2 * (x - s.displacement_m);
        let prep = b.prepare(&state.branch);
        let state_gas_p = state.branch.gas.pressure_pa;
        let open = !b.is_blocked(id);
        // everything is computed before the state changes, so that an error leaves it as it was
        let (gas, received, flow, stored, cavity, p_strut, dp) = if open {
            let q3 = -c.area_m2 * input.velocity_m_s;
            // the column whole at the end of the step: the accumulator holds the displaced oil
            // (the cavity closed first, any oil compressed in the strut released)
            let received = state.branch.oil_received_m3 + (moved + s.oil_stored_m3 - s.cavity_m3);
            let gas = b
                .spring
                .finish(&prep, received, c.p_atm)
                .map_err(|e| b.advance_error(time_s, e))?;
            let slice = b.slice(&mut state.branch, id);
            let dp = slice.pressure_drop(q3);
            let whole = (gas, received, q3, 0.0, 0.0, gas.pressure_pa + dp, dp);
            if s.cavity_m3 <= 0.0 && whole.5 >= c.p_cav_pa {
                whole
            } else {
                // the column separated at p_c, or stays separated while the cavity is open
                let (cgas, crec, cq, cdp) = cavity::cavitating_branch(
                    b,
                    &state.branch,
                    &prep,
                    &slice,
                    dt,
                    c.p_cav_pa,
                    c.p_atm,
                    c.area_m2,
                )
                .map_err(|e| b.advance_error(time_s, e))?;
                let cav = crec - (s.oil_displaced_m3 + moved);
                if cav > 0.0 {
                    (cgas, crec, cq, 0.0, cav, c.p_cav_pa, cdp)
                } else {
                    // the cavity closed within the step: the column is whole again
                    let (p, d) = if whole.5 >= c.p_cav_pa {
                        (whole.5, dp)
                    } else {
                        (c.p_cav_pa, c.p_cav_pa - gas.pressure_pa)
                    };
                    (gas, received, q3, 0.0, 0.0, p, d)
                }
            }
        } else {
            // the valve blocks: the oil between piston and valve is compressed (or separates)
            let received = state.branch.oil_received_m3;
            let gas = b
                .spring
                .hold(&state.branch.gas, received, &prep, c.p_atm)
                .map_err(|e| b.advance_error(time_s, e))?;
            let (p_strut, held, cavity) = cavity::locked_column(
                s.p_strut_pa,
                s.oil_stored_m3,
                s.cavity_m3,
                moved,
                c.kappa_strut_m3_pa,
                c.p_cav_pa,
            );
            (gas, received, 0.0, held, cavity, p_strut, 0.0)
        };
        // every output follows from these and the (finite) inputs: a non-finite one is a step
        // error, named by its output column, and the state stays as it was
        if !(gas.pressure_pa.is_finite()
            && gas.temperature_k.is_finite()
            && gas.specific_volume_m3_kg.is_finite()
            && p_strut.is_finite()
            && dp.is_finite())
        {
            let mut probe = *state;
            probe.cylinder.time_s = time_s;
            probe.cylinder.p_strut_pa = p_strut;
            probe.branch.gas = gas;
            probe.branch.flow_m3_s = flow;
            self.outputs(&probe, input, dp).check_finite(time_s)?;
        }
        let next = state;
        next.cylinder = CylinderState {
            time_s,
            displacement_m: x,
            oil_displaced_m3: s.oil_displaced_m3 - c.area_m2 * (x - s.displacement_m),
            oil_stored_m3: stored,
            p_strut_pa: p_strut,
            cavity_m3: cavity,
        };
        let n = &mut next.branch;
        n.gas = gas;
        n.damping_current_a = id;
        n.flow_m3_s = flow;
        n.oil_received_m3 = received;
        let mut out = self.outputs(next, input, dp);
        if open && s.oil_stored_m3 != 0.0 {
            // the valve opened on the column shut in: its excess is throttled away this step
            let p_acc = 0.5 * (state_gas_p + gas.pressure_pa);
            out.release_power_w =
                cavity::release_energy(s.p_strut_pa, s.oil_stored_m3, c.kappa_strut_m3_pa, p_acc)
                    / dt;
        }
        Ok(out)
    }
}
