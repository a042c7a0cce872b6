//! The circuit strut's step (see [`super::model`] for what it does) and its start at rest.

use super::branch::{AtPressure, StepFrame};
use super::element::MAX_ACTUATORS;
use super::model::{CircuitBranchState, CircuitState, CircuitStrut};
use super::split::{at_pressure, solve_held, solve_step};
use super::MAX_BRANCHES;
use crate::accumulator::GasState;
use crate::error::StepError;
use crate::strut::cavity;
use crate::strut::cylinder::{Cylinder, CylinderState};
use crate::strut::flow_split::end_flow_weight;
use crate::strut::{StepOutput, StrutInput, StrutModel};

impl StrutModel for CircuitStrut {
    type State = CircuitState;

    fn values(
        &self,
        state: &CircuitState,
        out: &StepOutput,
    ) -> [f64; crate::strut::OUTPUT_COLUMNS.len()] {
        out.values_with(&self.further_outputs(state))
    }

    fn start(
        &self,
        time_s: f64,
        input: &StrutInput,
    ) -> Result<(CircuitState, StepOutput), StepError> {
        let cmd = self.commands(time_s, input)?;
        let c = &self.cylinder;
        let n = self.branches.len();
        let mut act = [0.0; MAX_ACTUATORS];
        for (j, a) in self.actuators.iter().enumerate() {
            act[j] = a.settled(cmd[a.control()]);
        }
        let mut open = [false; MAX_BRANCHES];
        for k in 0..n {
            open[k] = !self.branches[k].path.blocked(&act);
        }
        let x = input.displacement_m;
        let displaced = -c.area_m2 * x;
        let any = open.iter().any(|&o| o);
        let received = if any {
            self.rest_split(time_s, &open, displaced)?
        } else {
            [0.0; MAX_BRANCHES]
        };
        let stored = if any { 0.0 } else { displaced };
        let blank = CircuitBranchState {
            gas: GasState {
                temperature_k: 0.0,
                specific_volume_m3_kg: 0.0,
                pressure_pa: 0.0,
                carry: None,
            },
            flow_m3_s: 0.0,
            oil_received_m3: 0.0,
            drop_pa: 0.0,
        };
        let mut branches = [blank; MAX_BRANCHES];
        let mut p_acc = [0.0; MAX_BRANCHES];
        for k in 0..n {
            let b = &self.branches[k];
            let gas = b
                .spring
                .equilibrium(received[k], c.p_atm)
                .map_err(|e| b.advance_error(time_s, e))?;
            p_acc[k] = gas.pressure_pa;
            branches[k] = CircuitBranchState {
                gas,
                oil_received_m3: received[k],
                ..blank
            };
        }
        let q3 = -c.area_m2 * input.velocity_m_s;
        let (p_strut, cavity_0) = if any {
            let (p, flows) = solve_held(&self.branches, &act, &open, &p_acc, q3, time_s)?;
            for k in (0..n).filter(|&k| open[k]) {
                branches[k].flow_m3_s = flows[k];
                branches[k].drop_pa = p - p_acc[k];
            }
            (p, 0.0)
        } else {
            let top = p_acc[..n].iter().copied().fold(0.0, f64::max);
            let (p, _, cav) =
                cavity::locked_column(top, 0.0, 0.0, stored, c.kappa_strut_m3_pa, c.p_cav_pa);
            (p, cav)
        };
        let state = CircuitState {
            cylinder: CylinderState {
                time_s,
                displacement_m: x,
                oil_displaced_m3: displaced,
                oil_stored_m3: stored + cavity_0,
                p_strut_pa: p_strut.max(c.p_cav_pa),
                cavity_m3: cavity_0,
            },
            branches,
            actuators: act,
            equilibrium_error_pa: 0.0,
        };
        let out = self.output(&state, input)?;
        Ok((state, out))
    }

    fn step(
        &self,
        state: &mut CircuitState,
        dt: f64,
        input: &StrutInput,
    ) -> Result<StepOutput, StepError> {
        let c = &self.cylinder;
        let n = self.branches.len();
        Cylinder::check_step(state.cylinder.time_s, dt)?;
        let time_s = state.cylinder.time_s + dt;
        let cmd = self.commands(time_s, input)?;
        let mut next = *state;
        for (j, a) in self.actuators.iter().enumerate() {
            next.actuators[j] = a.advance(state.actuators[j], cmd[a.control()], dt);
        }
        let act = next.actuators;
        let mut open = [false; MAX_BRANCHES];
        for k in 0..n {
            open[k] = !self.branches[k].path.blocked(&act);
        }
        let any = open[..n].iter().any(|&o| o);
        let s = &state.cylinder;
        let prev = &state.branches;
        let x = input.displacement_m;
        let q3 = -c.area_m2 * input.velocity_m_s;
        let moved = -c.area_m2 * (x - s.displacement_m);
        let displaced = s.oil_displaced_m3 + moved;
        let (p_cav, p_atm) = (c.p_cav_pa, c.p_atm);
        let prep: [_; MAX_BRANCHES] = std::array::from_fn(|k| {
            self.branches
                .get(k)
                .map(|b| b.spring.acc.prepare(&prev[k].gas, dt))
        });
        next.cylinder.time_s = time_s;
        next.cylinder.displacement_m = x;
        next.cylinder.oil_displaced_m3 = displaced;
        next.cylinder.cavity_m3 = 0.0;
        next.equilibrium_error_pa = 0.0;
        // the blocked branches keep their oil; their gas exchanges heat
        for k in (0..n).filter(|&k| !open[k]) {
            let b = &self.branches[k];
            next.branches[k].gas = b
                .spring
                .hold(
                    &prev[k].gas,
                    prev[k].oil_received_m3,
                    prep[k].as_ref().unwrap(),
                    p_atm,
                )
                .map_err(|e| b.advance_error(time_s, e))?;
            next.branches[k].flow_m3_s = 0.0;
            next.branches[k].drop_pa = 0.0;
        }
        if any {
            // the weight with which the open branches' end flows integrate to the displaced
            // volume (a branch that has just blocked no longer takes its share)
            let total_prev: f64 = (0..n).filter(|&k| open[k]).map(|k| prev[k].flow_m3_s).sum();
            let frames_with = |w: f64| -> [Option<StepFrame<'_>>; MAX_BRANCHES] {
                std::array::from_fn(|k| {
                    (k < n && open[k]).then(|| StepFrame {
                        act: &act,
                        prep: prep[k].as_ref().unwrap(),
                        flow_prev: prev[k].flow_m3_s,
                        received_prev: prev[k].oil_received_m3,
                        w,
                        dt,
                        p_atm,
                    })
                })
            };
            let blocked_oil: f64 = (0..n)
                .filter(|&k| !open[k])
                .map(|k| prev[k].oil_received_m3)
                .sum();
            // the column separated at p_c: each branch delivers what its restrictions pass
            let separated = |next: &mut CircuitState| -> Result<bool, StepError> {
                let frames = frames_with(0.5);
                let at = at_pressure(&self.branches, &frames, p_cav, time_s)?;
                let held: f64 = at.iter().flatten().map(|a| a.received).sum();
                let cav = held + blocked_oil - displaced;
                if cav <= 0.0 {
                    return Ok(false);
                }
                self.take(next, &at, p_cav, false);
                next.cylinder.cavity_m3 = cav;
                next.cylinder.p_strut_pa = p_cav;
                Ok(true)
            };
            let mut done = s.cavity_m3 > 0.0 && separated(&mut next)?;
            if !done {
                // the volume the open branches receive: the piston's, the oil released from a
                // shut-in column, less the cavity closing first
                let dv = moved + s.oil_stored_m3 - s.cavity_m3;
                let frames = frames_with(end_flow_weight(total_prev, q3, dv, dt));
                let single = single_open(&open[..n]);
                let (p, at) = match single {
                    // one open branch: it passes the piston's flow and receives the rest of
                    // the displaced oil (the single layout's step: no split to solve)
                    Some(j) => {
                        let b = &self.branches[j];
                        let others: f64 = (0..n)
                            .filter(|&k| k != j)
                            .map(|k| prev[k].oil_received_m3)
                            .sum();
                        let received = displaced - others;
                        let fin = b
                            .spring
                            .finish_with(prep[j].as_ref().unwrap(), received, p_atm)
                            .map_err(|e| b.advance_error(time_s, e))?;
                        let (drop, ds) = b.path.drop(q3, &act);
                        let mut at = [None; MAX_BRANCHES];
                        at[j] = Some(AtPressure {
                            q: q3,
                            received,
                            fin,
                            drop,
                            slope: ds,
                        });
                        (fin.pressure_pa + drop, at)
                    }
                    None => solve_step(&self.branches, &frames, q3, s.p_strut_pa, time_s)?,
                };
                if p < p_cav && s.cavity_m3 <= 0.0 && separated(&mut next)? {
                    done = true;
                }
                if !done {
                    let mut at = at;
                    if single.is_none() {
                        // the last open branch takes the rest of the displaced oil (a single
                        // open branch received it exactly above)
                        let last = (0..n).rev().find(|&k| open[k]).unwrap();
                        let others: f64 = (0..n)
                            .filter(|&k| k != last)
                            .map(|k| at[k].map_or(prev[k].oil_received_m3, |a| a.received))
                            .sum();
                        let mut a = at[last].unwrap();
                        let b = &self.branches[last];
                        a.received = displaced - others;
                        a.fin = b
                            .spring
                            .finish_with(prep[last].as_ref().unwrap(), a.received, p_atm)
                            .map_err(|e| b.advance_error(time_s, e))?;
                        next.equilibrium_error_pa = (a.fin.pressure_pa + a.drop - p).abs();
                        at[last] = Some(a);
                    }
                    let p_end = p.max(p_cav);
                    self.take(&mut next, &at, p_end, p >= p_cav);
                    next.cylinder.p_strut_pa = p_end;
                }
            }
            next.cylinder.oil_stored_m3 = 0.0;
        } else {
            next.cylinder.lock(
                (s.p_strut_pa, s.oil_stored_m3, s.cavity_m3),
                moved,
                c.kappa_strut_m3_pa,
                p_cav,
            );
        }
        let mut out = self.output(&next, input)?;
        if any && s.oil_stored_m3 != 0.0 {
            // a branch opened on the column shut in: its excess is throttled away this step
            let j = (0..n).find(|&k| open[k]).unwrap();
            let p_acc = 0.5 * (prev[j].gas.pressure_pa + next.branches[j].gas.pressure_pa);
            out.release_power_w =
                cavity::release_energy(s.p_strut_pa, s.oil_stored_m3, c.kappa_strut_m3_pa, p_acc)
                    / dt;
        }
        *state = next;
        Ok(out)
    }
}

impl CircuitStrut {
    /// Takes the open branches' trial results into `next` at strut pressure `p`: their drops
    /// are the restrictions' (`own_drop`) or what `p` leaves over the gas (a floored or
    /// separated column).
    fn take(
        &self,
        next: &mut CircuitState,
        at: &[Option<AtPressure>; MAX_BRANCHES],
        p: f64,
        own_drop: bool,
    ) {
        for (k, a) in at.iter().enumerate() {
            if let Some(a) = a {
                let b = &self.branches[k];
                let n = &mut next.branches[k];
                n.gas = b.spring.acc.with_carry(&a.fin);
                n.oil_received_m3 = a.received;
                n.flow_m3_s = a.q;
                n.drop_pa = if own_drop {
                    a.drop
                } else {
                    p - a.fin.pressure_pa
                };
            }
        }
    }
}

/// The one open branch, if exactly one is open.
#[inline]
fn single_open(open: &[bool]) -> Option<usize> {
    let mut it = open.iter().enumerate().filter(|(_, &o)| o);
    match (it.next(), it.next()) {
        (Some((j, _)), None) => Some(j),
        _ => None,
    }
}
