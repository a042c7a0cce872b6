//! The first-law balance of a run: the work done on the strut against what the valves and
//! friction dissipate, the heat the gas gives off and the change of the stored energy:
//!
//! `W = sum F v dt = D + Q + dE`,  `E = U_1 + U_2 + p_atm (V_gas,1 + V_gas,2) + E_oil`
//!
//! (pressures are absolute and the rod force uses the gauge pressure, so the atmosphere's share
//! `p_atm V_gas` belongs to the stored energy). Integrals of the step outputs (end-of-step
//! rates) by the trapezoidal rule: second order on smooth inputs (sines, roads: the balance
//! closes to 1e-7 of the work done); at a velocity jump (a triangle's corner) the rates jump
//! between samples and the quadrature leaves a gap of the order of the step (1e-3 of the work
//! done at 1 ms).

use hydrostrut::strut::StepOutput;

/// The terms of the balance, J.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyBalance {
    /// Work done on the strut, `sum F v dt`.
    pub work_j: f64,
    /// Dissipated by the valves and friction.
    pub dissipated_j: f64,
    /// Heat given off by the gas.
    pub heat_j: f64,
    /// Change of the stored energy.
    pub stored_change_j: f64,
    /// `sum |F v| dt`, the scale of the balance.
    pub work_done_j: f64,
}

impl EnergyBalance {
    /// What the terms leave unexplained, J.
    pub fn gap_j(&self) -> f64 {
        self.work_j - self.dissipated_j - self.heat_j - self.stored_change_j
    }
}

/// The balance of the rows of a run with atmospheric pressure `p_atm` (Pa).
pub fn balance(rows: &[StepOutput], p_atm: f64) -> EnergyBalance {
    let stored = |o: &StepOutput| {
        o.gas_internal_energy_1_j
            + o.gas_internal_energy_2_j
            + p_atm * (o.v_gas_1_m3 + o.v_gas_2_m3)
            + o.oil_energy_j
    };
    let mut b = EnergyBalance {
        work_j: 0.0,
        dissipated_j: 0.0,
        heat_j: 0.0,
        stored_change_j: 0.0,
        work_done_j: 0.0,
    };
    for p in rows.windows(2) {
        let (x, y) = (&p[0], &p[1]);
        let dt = y.time_s - x.time_s;
        let trap = |f: &dyn Fn(&StepOutput) -> f64| 0.5 * (f(x) + f(y)) * dt;
        b.work_j += trap(&|o| o.force_n * o.velocity_m_s);
        b.work_done_j += trap(&|o| (o.force_n * o.velocity_m_s).abs());
        b.dissipated_j += trap(&|o| {
            o.valve_power_1_w + o.valve_power_2_w + o.friction_power_w + o.release_power_w
        });
        b.heat_j += trap(&|o| o.heat_loss_1_w + o.heat_loss_2_w);
    }
    if let (Some(first), Some(last)) = (rows.first(), rows.last()) {
        b.stored_change_j = stored(last) - stored(first);
    }
    b
}
