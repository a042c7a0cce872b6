//! The first law over a full-vehicle run, as over the quarter car's ([`crate::energy`]), summed
//! over the four corners:
//!
//! ```text
//! W_road + W_side = sum_k F_t,k dz_r,k + int P_side dt = D_tyre + D_stop + D_strut + D_link + Q + dE
//! ```
//!
//! `W_side` the work of the tyres' side forces and of the drive holding the speed
//! ([`FullData::side_work_j`](super::FullData::side_work_j)), `D_link` the lateral links'
//! bushes'; `E` is the masses' discrete kinetic energy (the lateral and yaw motion's too),
//! gravity's, the anti-roll bars' and the links' potential energy, the tyres', stops' and elements' stored energy; each corner's dissipation is kept
//! too (the energy per strut).

use super::model::FullOutput;
use super::vehicle::CornerOutput;
use crate::energy::{CornerEnergy, EnergyBalance};

/// What corner output `c` holds of a corner's energy.
fn corner_energy(c: &CornerOutput) -> CornerEnergy {
    CornerEnergy::new(c.tyre, c.road, &c.stop, &c.element)
}

/// Accumulates the balance step by step, in constant memory.
#[derive(Debug, Clone)]
pub struct FullEnergyAccount {
    balance: EnergyBalance,
    per_strut_j: [f64; 4],
    first_stored_j: f64,
    /// The last output's time, s, and what its corners' integrals read.
    last_time_s: f64,
    last: [CornerEnergy; 4],
}

fn stored(o: &FullOutput) -> f64 {
    o.mechanical_j
        + o.corners
            .iter()
            .map(|c| c.tyre.energy_j + c.stop.energy_j + c.element.stored_j)
            .sum::<f64>()
}

impl FullEnergyAccount {
    /// The account from the run's first output.
    pub fn new(first: &FullOutput) -> Self {
        Self {
            balance: EnergyBalance::default(),
            per_strut_j: [0.0; 4],
            first_stored_j: stored(first),
            last_time_s: first.time_s,
            last: first.corners.each_ref().map(corner_energy),
        }
    }

    /// Adds the step that ends with `o`.
    pub fn push(&mut self, o: &FullOutput) {
        let dt = o.time_s - self.last_time_s;
        let e = &mut self.balance;
        for (k, (a, b)) in self.last.iter_mut().zip(&o.corners).enumerate() {
            let next = corner_energy(b);
            self.per_strut_j[k] += a.integrate(&next, dt, e);
            *a = next;
        }
        e.side_work_j += o.side_work_j;
        e.link_dissipated_j += o.link_dissipated_j;
        e.stored_change_j = stored(o) - self.first_stored_j;
        self.last_time_s = o.time_s;
    }

    /// The balance so far.
    pub fn balance(&self) -> EnergyBalance {
        self.balance
    }

    /// What each strut dissipated so far (valves and friction), J, front left first.
    pub fn per_strut_j(&self) -> [f64; 4] {
        self.per_strut_j
    }
}
