//! The first law over a vehicle run: the work the road does on the tyre against what the
//! tyre, stops, valves and friction dissipate, the heat the gas gives off and the change of the
//! stored energy (motion and height of the masses, tyre and stops, the strut's gas and oil):
//!
//! ```text
//! W_road = sum F_t dz_r = D_tyre + D_stop + D_strut + Q + dE
//! ```
//!
//! Work by the trapezoidal rule on the road's displacement; the tyre's dissipation as the rest
//! of the work done on it over each step ([`crate::tyre::step_dissipation_j`]); the other
//! dissipation and heat by the trapezoidal rule on their rates in time. The masses' discrete kinetic energy
//! ([`crate::quarter_car`]) balances the trapezoidal work exactly, so the gap left is the
//! quadrature of the tyre, stops and strut: second order in the step.

use crate::quarter_car::CarOutput;
use crate::stops::StopState;
use crate::suspension::ElementOutput;
use crate::tyre::TyreState;
use serde::Serialize;

/// The balance's terms so far, J.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct EnergyBalance {
    /// Work done by the road on the tyre.
    pub road_work_j: f64,
    /// Dissipated by the tyre's damping.
    pub tyre_dissipated_j: f64,
    /// Dissipated by the end stops.
    pub stop_dissipated_j: f64,
    /// Dissipated by the valves and friction of the strut (or a linear damper).
    pub strut_dissipated_j: f64,
    /// Heat given off by the gas.
    pub heat_j: f64,
    /// Change of the stored energy.
    pub stored_change_j: f64,
    /// `sum |F_t dz_r|`: the scale of the balance.
    pub road_work_done_j: f64,
    /// Work of the tyres' side forces and of the drive holding the speed (the full vehicle's
    /// lateral and yaw motion; absent for the quarter car).
    #[serde(skip_serializing_if = "is_zero")]
    pub side_work_j: f64,
    /// Dissipated by the lateral links' bushes (the full vehicle; absent for the quarter car).
    #[serde(skip_serializing_if = "is_zero")]
    pub link_dissipated_j: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl EnergyBalance {
    /// What the terms leave unexplained, J.
    pub fn gap_j(&self) -> f64 {
        self.road_work_j + self.side_work_j
            - self.tyre_dissipated_j
            - self.link_dissipated_j
            - self.stop_dissipated_j
            - self.strut_dissipated_j
            - self.heat_j
            - self.stored_change_j
    }

    /// The energy turnover, J: the magnitude of every term,
    /// `sum |F_t dz_r| + D_tyre + D_stop + D_strut + |Q| + |dE|`. A step down releases far more
    /// gravity than the road does work (650 J against 51 J for a 100 mm step), so the road's
    /// work alone is no scale.
    pub fn turnover_j(&self) -> f64 {
        self.road_work_done_j
            + self.tyre_dissipated_j.abs()
            + self.stop_dissipated_j.abs()
            + self.strut_dissipated_j.abs()
            + self.heat_j.abs()
            + self.stored_change_j.abs()
            + self.side_work_j.abs()
            + self.link_dissipated_j.abs()
    }

    /// The gap relative to the energy turnover ([`EnergyBalance::turnover_j`]).
    pub fn relative_gap(&self) -> f64 {
        self.gap_j() / self.turnover_j()
    }

    /// What a user should know when the first law closes worse than [`GAP_WARNING`] of the
    /// turnover on a run of steps `dt_s`: a stiff force the step under-resolves (measured: the
    /// hardest current's lock-up over a 100 mm step, 4.6e-2 at 1 ms and 2.5e-3 at 0.5 ms).
    /// A gap below [`GAP_FLOOR_J`] is rounding (a car at rest turns over 1e-9 J) and is not.
    pub fn warning(&self, dt_s: f64) -> Option<String> {
        let gap = self.relative_gap();
        (gap.abs() > GAP_WARNING && self.gap_j().abs() > GAP_FLOOR_J).then(|| {
            format!(
                "the first law closes only to {gap:.1e} of the energy turnover (within {GAP_WARNING:.0e} expected): a stiff force (a valve at lock-up, the hardest current, a stop) is under-resolved at run.dt_s = {dt_s} s; halve the step and compare the results"
            )
        })
    }
}

/// The energy gap, relative to the turnover, above which a run is warned about.
pub const GAP_WARNING: f64 = 1e-3;

/// The energy gap below which a run is not warned about whatever the turnover, J: a millijoule
/// (a 50 kg wheel at 6 mm/s), far above the rounding of energies of 1e3-1e4 J.
pub const GAP_FLOOR_J: f64 = 1e-3;

/// What one step's integrals read of a corner's output at its start: the tyre, the road height
/// under it, the stops' and the element's dissipation and the element's heat flow (not the
/// whole output, which a copy every step would move through memory). The quarter car's account
/// and each corner of the full vehicle's keep one.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CornerEnergy {
    /// The tyre's state.
    tyre: TyreState,
    /// Road height under the tyre, m.
    road_m: f64,
    /// Power dissipated by the stops, W.
    stop_dissipation_w: f64,
    /// Power dissipated inside the element, W.
    dissipation_w: f64,
    /// Heat flow the element gives off, W.
    heat_loss_w: f64,
}

impl CornerEnergy {
    /// Adds the step of `dt` (s) from `self` to `next` to the balance `e`; returns what the
    /// element dissipated over it, J.
    pub(crate) fn integrate(&self, next: &Self, dt: f64, e: &mut EnergyBalance) -> f64 {
        let (a, b) = (self, next);
        let trap = |x: f64, y: f64| 0.5 * (x + y) * dt;
        let w = 0.5 * (a.tyre.force_n + b.tyre.force_n) * (b.road_m - a.road_m);
        e.road_work_j += w;
        e.road_work_done_j += w.abs();
        e.tyre_dissipated_j += crate::tyre::step_dissipation_j(&a.tyre, &b.tyre);
        e.stop_dissipated_j += trap(a.stop_dissipation_w, b.stop_dissipation_w);
        let strut = trap(a.dissipation_w, b.dissipation_w);
        e.strut_dissipated_j += strut;
        e.heat_j += trap(a.heat_loss_w, b.heat_loss_w);
        strut
    }

    /// What a corner's output holds of it: its tyre, the road `(z_r, z_r')` under it (m, m/s),
    /// its stops and its element (the quarter car's output and each of the full vehicle's
    /// corners hold these four).
    pub(crate) fn new(
        tyre: TyreState,
        road: (f64, f64),
        stop: &StopState,
        element: &ElementOutput,
    ) -> Self {
        Self {
            tyre,
            road_m: road.0,
            stop_dissipation_w: stop.dissipation_w,
            dissipation_w: element.dissipation_w,
            heat_loss_w: element.heat_loss_w,
        }
    }

    /// What the quarter car's output `o` holds of it.
    fn of(o: &CarOutput) -> Self {
        Self::new(o.tyre, o.road, &o.stop, &o.element)
    }
}

/// Accumulates the balance step by step, in constant memory.
#[derive(Debug, Clone)]
pub struct EnergyAccount {
    balance: EnergyBalance,
    first_stored_j: f64,
    /// The last output's time, s, and what the next step's integrals read of it.
    last_time_s: f64,
    last: CornerEnergy,
}

fn stored(o: &CarOutput) -> f64 {
    o.mechanical_j + o.tyre.energy_j + o.stop.energy_j + o.element.stored_j
}

impl EnergyAccount {
    /// The account from the run's first output.
    pub fn new(first: &CarOutput) -> Self {
        Self {
            balance: EnergyBalance::default(),
            first_stored_j: stored(first),
            last_time_s: first.time_s,
            last: CornerEnergy::of(first),
        }
    }

    /// Adds the step that ends with `o`.
    pub fn push(&mut self, o: &CarOutput) {
        let next = CornerEnergy::of(o);
        let e = &mut self.balance;
        self.last.integrate(&next, o.time_s - self.last_time_s, e);
        e.stored_change_j = stored(o) - self.first_stored_j;
        (self.last_time_s, self.last) = (o.time_s, next);
    }

    /// The balance so far.
    pub fn balance(&self) -> EnergyBalance {
        self.balance
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn balance(strut_dissipated_j: f64) -> EnergyBalance {
        EnergyBalance {
            road_work_j: 1000.0,
            road_work_done_j: 1000.0,
            strut_dissipated_j,
            tyre_dissipated_j: 200.0,
            ..Default::default()
        }
    }

    #[test]
    fn a_first_law_that_does_not_close_is_warned_about_with_the_step() {
        // closed: 1000 J in, 800 + 200 J out
        assert!(balance(800.0).warning(1e-3).is_none());
        assert!(balance(800.0 * (1.0 + 1e-3)).warning(1e-3).is_none());
        // 1 % more dissipated than came in: 10 J of 2010 J
        let w = balance(810.0).warning(1e-3).expect("a gap of 5e-3");
        assert!(
            w.contains("-5.0e-3") && w.contains("run.dt_s = 0.001"),
            "{w}"
        );
    }
}
