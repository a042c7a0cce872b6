//! What a controller needs of an element's valves, apart from the element's mechanics (the
//! Modelica Standard Library's split of a flange from its signal inputs): how many there are,
//! the physical command of a damping current, the current that blocks a valve, the highest
//! characterised damping current, and each valve's map with the piston area through which the
//! map's pressure drop `dp(v, i_d)` becomes the damping force `F_d = -A dp`.
//!
//! The strut has its valves; a linear spring and damper has none.

use crate::suspension::LinearSuspension;
use hydrostrut::strut::Strut;
use hydrostrut::valve::ValveMap;

/// An element's valves, as a controller commands them.
pub trait Valves {
    /// Number of valves the commands address.
    fn valves(&self) -> usize;

    /// The physical command of valve `k` (0-based) for the damping current `i_d` (A), A.
    fn command(&self, k: usize, damping_current_a: f64) -> f64;

    /// The damping current at which valve `k` blocks, A.
    fn blocking_current(&self, k: usize) -> f64;

    /// The highest characterised damping current of valve `k`, A.
    fn max_damping_current(&self, k: usize) -> f64;

    /// The map of valve `k`: pressure drop against velocity and damping current.
    fn map(&self, k: usize) -> &ValveMap;

    /// The piston area the valves' drop acts on, m2.
    fn area_m2(&self) -> f64;

    /// The physical currents that leave every valve open at the damping current `i_d` (A).
    fn open_at(&self, damping_current_a: f64) -> [f64; 2] {
        let mut c = [0.0; 2];
        for (k, ck) in c.iter_mut().enumerate().take(self.valves()) {
            *ck = self.command(k, damping_current_a);
        }
        c
    }
}

/// A circuit's commands stand for its valves: command 1 its damping (the 4S4's bypasses),
/// command 2 its spring (the 4S4's shut-off valve), each read through the circuit's own
/// valves; the map is that of its proportional valves (the controllers' continuous laws, which
/// a switched valve quantises at its pull-in current).
impl Valves for Strut {
    fn valves(&self) -> usize {
        match self.circuit() {
            Some(c) => c.controls(),
            None => self.accumulators(),
        }
    }

    fn command(&self, k: usize, damping_current_a: f64) -> f64 {
        match self.circuit() {
            Some(c) => c.command_for(k, damping_current_a),
            None => self.valve(k).physical_current(damping_current_a),
        }
    }

    fn blocking_current(&self, k: usize) -> f64 {
        match self.circuit() {
            Some(c) => c.max_command_a(k),
            None => self.valve(k).params().max_current_a,
        }
    }

    fn max_damping_current(&self, k: usize) -> f64 {
        match self.circuit() {
            Some(c) => c.max_damping_current_a(k),
            None => self.valve(k).map().current_range().1,
        }
    }

    fn map(&self, k: usize) -> &ValveMap {
        match self.circuit() {
            Some(c) => c.map(),
            None => self.valve(k).map(),
        }
    }

    fn area_m2(&self) -> f64 {
        Strut::area_m2(self)
    }
}

/// No valves: every command is ignored.
impl Valves for LinearSuspension {
    fn valves(&self) -> usize {
        0
    }

    fn command(&self, _: usize, _: f64) -> f64 {
        0.0
    }

    fn blocking_current(&self, _: usize) -> f64 {
        0.0
    }

    fn max_damping_current(&self, _: usize) -> f64 {
        0.0
    }

    fn map(&self, k: usize) -> &ValveMap {
        panic!("a linear element has no valve {k}")
    }

    fn area_m2(&self) -> f64 {
        0.0
    }
}
