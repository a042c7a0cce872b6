//! The evaluation a step hands to the next: the equation of state at the end of a step, moved
//! exactly along the isochore to the temperature the next step starts from.
//!
//! At fixed specific volume the BWR equation is exactly `P = alpha T + beta + gamma / T^2`, and
//! its `c_v - c_v0` and `s - s_ideal` are exactly proportional to `1 / T^3`, so pressure,
//! entropy and `c_v` move exactly; `(dP/dv)_T` and `d2P/(dT dv)`, used only by the predictor and
//! the Jacobian, to first order.

use super::{Accumulator, Finished, GasState};
use crate::gas::GasPoint;

/// What a step hands to the next (see [`GasState::carry`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Carry {
    /// Properties at the temperature after the adiabatic compression and the state's volume.
    pub(crate) point: GasPoint,
    /// `(dc_v/dT)_v` there, J/(kg K2).
    pub(crate) dcv_dt: f64,
    /// Isentrope curvature there, K kg2/m6.
    pub(crate) curvature: f64,
    /// The state temperature this belongs to, K.
    pub(crate) for_temperature_k: f64,
}

impl Carry {
    /// Whether this carry belongs to `state` and its point lies near `t_a` (K).
    #[inline]
    pub(crate) fn applies(&self, state: &GasState, t_a: f64) -> bool {
        self.for_temperature_k == state.temperature_k
            && self.point.specific_volume_m3_kg == state.specific_volume_m3_kg
            && (t_a - self.point.temperature_k).abs() < 1.0
    }
}

impl Accumulator {
    /// The end state of a step in which the accumulator neither takes nor gives oil (`prev`
    /// its state at the start, `prep` the prepared step, the gas volume and the oil's
    /// compliance as for [`Accumulator::finish`]): it exchanges heat at constant volume. At
    /// the ambient temperature it is in equilibrium, and the exact step leaves its state as it
    /// is (the Newton solve of `finish` would return it to 1e-14 at the cost of an evaluation
    /// of the equation of state): a sealed accumulator at rest costs nothing.
    #[inline]
    pub(crate) fn hold(
        &self,
        prev: &GasState,
        prep: &super::Prepared,
        v_geom_m3: f64,
        kappa_m3_pa: f64,
        p_fill_pa: f64,
    ) -> Result<GasState, crate::accumulator::AdvanceError> {
        if prev.temperature_k == self.params.ambient_temperature_k {
            return Ok(*prev);
        }
        self.finish(prep, v_geom_m3, kappa_m3_pa, p_fill_pa)
    }

    /// The carried point moved to `t_a` (K) at constant volume.
    #[inline]
    pub(crate) fn carried_point(&self, c: &Carry, t_a: f64) -> GasPoint {
        let g = &c.point;
        if t_a == g.temperature_k {
            // a state at the ambient temperature (an accumulator at rest): nothing to move
            return *g;
        }
        let (t0, t1) = (g.temperature_k, t_a);
        let d = t1 - t0;
        let (it0, it1) = (1.0 / t0, 1.0 / t1);
        let r = t0 * it1;
        let r3 = r * r * r;
        let (cv0_1, s0_1, dcv0_1) = self.ideal_at(t1);
        let s0_0 = g.s0_j_kg_k;
        let cv_res = g.cv_j_kg_k - g.cv0_j_kg_k;
        let t0_2 = t0 * t0;
        let gamma = g.d2p_dt2 * t0_2 * t0_2 * (1.0 / 6.0);
        let alpha = g.dp_dt_pa_k + 2.0 * gamma * it0 * it0 * it0;
        let beta = g.pressure_pa - alpha * t0 - gamma * it0 * it0;
        GasPoint {
            temperature_k: t1,
            specific_volume_m3_kg: g.specific_volume_m3_kg,
            pressure_pa: alpha * t1 + beta + gamma * it1 * it1,
            dp_dt_pa_k: alpha - 2.0 * gamma * it1 * it1 * it1,
            dp_dv_pa_kg_m3: g.dp_dv_pa_kg_m3 + g.d2p_dtdv * d,
            cv_j_kg_k: cv0_1 + cv_res * r3,
            cv0_j_kg_k: cv0_1,
            // s_res = A + B / T^3 with B = -cv_res T^3 / 3
            entropy_j_kg_k: g.entropy_j_kg_k + (s0_1 - s0_0) - cv_res / 3.0 * (r3 - 1.0),
            d2p_dt2: g.d2p_dt2 * r3 * r,
            d2p_dtdv: g.d2p_dtdv,
            s0_j_kg_k: s0_1,
            dcv0_dt: dcv0_1,
        }
    }

    /// The end state of `fin` with the evaluation carried to the next step (see
    /// `GasState::carry`).
    pub(crate) fn with_carry(&self, fin: &Finished) -> GasState {
        let gb = &fin.last;
        let (dt_b, dv) = fin.update;
        let (t_b, v) = (gb.temperature_k + dt_b, gb.specific_volume_m3_kg + dv);
        // the properties at the converged (t_b, v), to first order in the update
        let dcv0 = gb.dcv0_dt;
        let it = 1.0 / gb.temperature_k;
        let dcv_dt = dcv0 - 3.0 * (gb.cv_j_kg_k - gb.cv0_j_kg_k) * it;
        let point = GasPoint {
            temperature_k: t_b,
            specific_volume_m3_kg: v,
            pressure_pa: gb.pressure_pa + gb.dp_dt_pa_k * dt_b + gb.dp_dv_pa_kg_m3 * dv,
            dp_dt_pa_k: gb.dp_dt_pa_k + gb.d2p_dt2 * dt_b + gb.d2p_dtdv * dv,
            dp_dv_pa_kg_m3: gb.dp_dv_pa_kg_m3 + gb.d2p_dtdv * dt_b,
            cv_j_kg_k: gb.cv_j_kg_k + dcv_dt * dt_b + gb.temperature_k * gb.d2p_dt2 * dv,
            cv0_j_kg_k: gb.cv0_j_kg_k + dcv0 * dt_b,
            entropy_j_kg_k: gb.entropy_j_kg_k + gb.cv_j_kg_k * it * dt_b + gb.dp_dt_pa_k * dv,
            d2p_dt2: gb.d2p_dt2,
            d2p_dtdv: gb.d2p_dtdv,
            s0_j_kg_k: gb.s0_j_kg_k + gb.cv0_j_kg_k * it * dt_b,
            dcv0_dt: dcv0,
        };
        let carry = Carry {
            point,
            dcv_dt,
            curvature: self.gas.isentrope_curvature(&point),
            for_temperature_k: fin.temperature_k,
        };
        GasState {
            carry: Some(carry),
            ..fin.state()
        }
    }

    /// The state at the point `g` of the equation of state, carrying `g` itself (a state
    /// evaluated anew, such as an equilibrium: its next step and its energy then read `g`
    /// instead of evaluating the equation of state again).
    pub(crate) fn state_at_point(&self, g: GasPoint) -> GasState {
        let dcv_dt = g.dcv0_dt - 3.0 * (g.cv_j_kg_k - g.cv0_j_kg_k) / g.temperature_k;
        GasState {
            temperature_k: g.temperature_k,
            specific_volume_m3_kg: g.specific_volume_m3_kg,
            pressure_pa: g.pressure_pa,
            carry: Some(Carry {
                point: g,
                dcv_dt,
                curvature: self.gas.isentrope_curvature(&g),
                for_temperature_k: g.temperature_k,
            }),
        }
    }

    /// `(c_v0, integral c_v0/T dT, dc_v0/dT)` of the gas at `t` (K).
    #[inline]
    fn ideal_at(&self, t: f64) -> (f64, f64, f64) {
        match self.gas.ideal_table {
            Some(table) => table.eval3(t),
            None => (
                self.gas.ideal.cv0(t),
                self.gas.ideal.entropy_integral(t),
                (self.gas.ideal.cv0(t + 1e-3) - self.gas.ideal.cv0(t - 1e-3)) / 2e-3,
            ),
        }
    }

    /// The gas's internal energy `U = m u(T, v)`, J, and the heat flow from the gas to the
    /// surroundings `m c_v (T - T_s) / tau`, W (0 for `tau = inf`; for `tau = 0`, where the
    /// gas is held at `T_s`, the heat flow follows the work and is reported as 0). The real-gas
    /// `c_v` comes from the state's carried evaluation when it has one.
    pub fn energy(&self, s: &GasState) -> (f64, f64) {
        let (t, v) = (s.temperature_k, s.specific_volume_m3_kg);
        let (cv0, u0) = match self.gas.ideal_table {
            Some(table) => table.cv0_and_energy(t),
            None => (self.gas.ideal.cv0(t), self.gas.ideal.energy_integral(t)),
        };
        let cv_res = match &s.carry {
            Some(c) if c.point.specific_volume_m3_kg == v => {
                let g = &c.point;
                let r = g.temperature_k / t;
                (g.cv_j_kg_k - g.cv0_j_kg_k) * r * r * r
            }
            _ => self.gas.bwr.eval(t, v).cv_residual,
        };
        let m = self.mass_kg;
        let u = m * (u0 + self.gas.bwr.u_residual_athermal(v) - 0.5 * cv_res * t);
        let tau = self.params.thermal_time_constant_s;
        let heat = if tau > 0.0 && tau.is_finite() {
            m * (cv0 + cv_res) * (t - self.params.ambient_temperature_k) / tau
        } else {
            0.0
        };
        (u, heat)
    }
}
