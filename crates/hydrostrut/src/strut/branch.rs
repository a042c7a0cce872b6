//! A branch of the strut: one accumulator behind its own valve (the paper's Figure 2).
//!
//! ```text
//! p_strut = P_i + dp_Vi(Q_i)                                          (Eq. 11)
//! V_gas,i = V_0,i - V_oil,in,i + kappa_i (P_i - p_atm)                (Eqs. 7-8)
//! ```
//!
//! The oil's compressibility is lumped with the accumulators as in Eq. (8): `kappa_i = V_oil /
//! beta`, shared in proportion to the charge volumes. The valve's damping current follows its
//! command with the first-order response of [`crate::valve::CurrentResponse`]; a valve whose
//! damping current reaches its blocking threshold passes no flow.

use super::BranchParams;
use crate::accumulator::{Accumulator, AdvanceError, GasSpring, GasState, Prepared};
use crate::error::{ConfigError, StepError};
use crate::valve::{SliceKey, Valve, ValveSlice};

/// An accumulator with its valve, built for a strut of piston area `A`.
#[derive(Debug, Clone)]
pub(crate) struct Branch {
    /// Branch number in messages (1 or 2).
    pub number: usize,
    /// The accumulator behind its oil.
    pub spring: GasSpring,
    /// The valve.
    pub valve: Valve,
}

/// State of a branch: the gas, the valve's effective current, the flow, the oil received.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BranchState {
    /// Gas state of the accumulator.
    pub gas: GasState,
    /// Effective damping current of the valve, A.
    pub damping_current_a: f64,
    /// Valve flow at the end of the last step, m3/s (positive into the accumulator).
    pub flow_m3_s: f64,
    /// Oil volume the accumulator has received since the start, m3.
    pub oil_received_m3: f64,
    cache: StepCache,
}

/// What a branch keeps between steps to save work: the exponentials of the step size and the
/// valve map at the last damping current.
#[derive(Debug, Clone, Copy, PartialEq)]
struct StepCache {
    /// Step for which the factors hold, s (NaN: none yet).
    dt_s: f64,
    /// Heat exchange of a half step, `exp(-dt / (2 tau))`.
    heat_decay: f64,
    /// Closing and opening factors of the valve response.
    response: (f64, f64),
    /// The valve map at the last damping current.
    slice: Option<SliceKey>,
}

impl BranchState {
    /// A branch state with nothing cached.
    pub(crate) fn new(
        gas: GasState,
        damping_current_a: f64,
        flow_m3_s: f64,
        received: f64,
    ) -> Self {
        Self {
            gas,
            damping_current_a,
            flow_m3_s,
            oil_received_m3: received,
            cache: StepCache {
                dt_s: f64::NAN,
                heat_decay: 0.0,
                response: (0.0, 0.0),
                slice: None,
            },
        }
    }
}

impl Branch {
    /// Builds branch `number` (1-based, names the `accumulator_N` and `valve_N` sections).
    pub fn new(
        number: usize,
        p: &BranchParams,
        area_m2: f64,
        kappa_m3_pa: f64,
    ) -> Result<Self, ConfigError> {
        let (acc_section, valve_section) = crate::params::branch_sections(number);
        let acc = Accumulator::with_prefix(p.accumulator, acc_section)?;
        let valve = Valve::new(p.map.clone(), p.valve.clone(), area_m2, valve_section)?;
        Ok(Self {
            number,
            spring: GasSpring::new(acc, kappa_m3_pa),
            valve,
        })
    }

    /// Renews the cached step factors when the step size changed.
    #[inline]
    pub fn refresh(&self, s: &mut BranchState, dt: f64) {
        if s.cache.dt_s != dt {
            s.cache.heat_decay = self.spring.acc.half_step_decay(dt);
            s.cache.response = self.valve.response().factors(dt);
            s.cache.dt_s = dt;
        }
    }

    /// The effective damping current after a step towards the command `current_a` (needs
    /// [`Branch::refresh`] for this step).
    #[inline]
    pub fn damping_current(&self, s: &BranchState, current_a: f64) -> f64 {
        let target = self.valve.damping_current(current_a);
        self.valve
            .response()
            .advance_with(s.damping_current_a, target, s.cache.response)
    }

    /// Whether the valve is blocked at damping current `i_d`.
    #[inline]
    pub fn is_blocked(&self, i_d: f64) -> bool {
        self.valve.is_blocked(i_d)
    }

    /// The volume-independent part of the accumulator's step (needs [`Branch::refresh`]).
    #[inline]
    pub fn prepare(&self, s: &BranchState) -> Prepared {
        self.spring.acc.prepare_with(&s.gas, s.cache.heat_decay)
    }

    /// The valve at damping current `i_d`, through the state's cache.
    #[inline]
    pub fn slice<'a>(&'a self, s: &mut BranchState, i_d: f64) -> ValveSlice<'a> {
        self.valve.at_cached(i_d, &mut s.cache.slice)
    }

    /// The step error of a failed accumulator step.
    pub fn advance_error(&self, time_s: f64, e: AdvanceError) -> StepError {
        let what = if self.number == 1 {
            "accumulator 1 state"
        } else {
            "accumulator 2 state"
        };
        step_error(time_s, self.number, "", self.spring.v0_m3, what, e)
    }

    /// The branch's columns of a step's outputs (branch 1 or 2).
    #[inline]
    pub fn output(
        &self,
        s: &BranchState,
        dp_pa: f64,
        current_cmd_a: f64,
        p_atm: f64,
        o: &mut super::StepOutput,
    ) {
        let gas = &s.gas;
        let v_gas = self.spring.acc.gas_volume_m3(gas);
        let i_eff = self.valve.physical_current(s.damping_current_a);
        let (internal, heat) = self.spring.acc.energy(gas);
        let dp_oil = gas.pressure_pa - p_atm;
        o.oil_energy_j += 0.5 * self.spring.kappa_m3_pa * dp_oil * dp_oil;
        if self.number == 1 {
            o.p_gas_1_pa = gas.pressure_pa;
            o.t_gas_1_k = gas.temperature_k;
            o.v_gas_1_m3 = v_gas;
            o.dp_valve_1_pa = dp_pa;
            o.current_cmd_1_a = current_cmd_a;
            o.current_eff_1_a = i_eff;
            o.q_1_m3_s = s.flow_m3_s;
            o.oil_received_1_m3 = s.oil_received_m3;
            o.gas_internal_energy_1_j = internal;
            o.heat_loss_1_w = heat;
        } else {
            o.p_gas_2_pa = gas.pressure_pa;
            o.t_gas_2_k = gas.temperature_k;
            o.v_gas_2_m3 = v_gas;
            o.dp_valve_2_pa = dp_pa;
            o.current_cmd_2_a = current_cmd_a;
            o.current_eff_2_a = i_eff;
            o.q_2_m3_s = s.flow_m3_s;
            o.oil_received_2_m3 = s.oil_received_m3;
            o.gas_internal_energy_2_j = internal;
            o.heat_loss_2_w = heat;
        }
    }
}

impl Branch {
    /// A current command must lie in the valve's range `0..=max_current_a`.
    #[inline]
    pub fn check_current(&self, time_s: f64, current_a: f64) -> Result<(), StepError> {
        let max = self.valve.params().max_current_a;
        if current_a >= 0.0 && current_a <= max {
            Ok(())
        } else {
            Err(StepError::CurrentOutOfRange {
                time_s,
                valve: self.number,
                current_a,
                max_a: max,
            })
        }
    }
}

/// The step error of accumulator `number`'s failed step at `time_s`: `place` (`""`, or `in
/// branch 3 (soft) `) says where it is, `what` names its state in a convergence failure.
pub(crate) fn step_error(
    time_s: f64,
    number: usize,
    place: &str,
    v0_m3: f64,
    what: &'static str,
    e: AdvanceError,
) -> StepError {
    match e {
        AdvanceError::Bottoming { gas_volume_m3 } => StepError::Bottoming {
            time_s,
            accumulator: number,
            gas_volume_m3,
            reason: format!(
                "no gas volume left {place}that the equation of state covers (charge volume {v0_m3} m3)"
            ),
        },
        AdvanceError::NotFinite { quantity, value } => StepError::NonFinite {
            time_s,
            quantity: format!("accumulator {number} {quantity}"),
            value,
        },
        AdvanceError::NoConvergence {
            residual_m3,
            iterations,
        } => StepError::NoConvergence {
            time_s,
            what,
            iterations,
            residual: residual_m3,
        },
    }
}
