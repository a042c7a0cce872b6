//! The full vehicle's data types: the vehicle on its four elements, its state from step to
//! step, and what one step gives (per corner and whole); the equations that step them are in
//! [`super::model`].

use super::kinematics::{FullData, DOF};
use super::lateral::{Lateral, SideLoads};
use crate::stops::StopState;
use crate::suspension::{ElementOutput, Suspension};
use crate::tyre::TyreState;

/// A full vehicle on four elements `S`.
#[derive(Debug, Clone)]
pub struct FullVehicle<S: Suspension> {
    /// The elements, front left, front right, rear left, rear right.
    pub elements: [S; 4],
    /// The vehicle.
    pub data: FullData,
    /// Each element's displacement minus the vehicle's strut displacement (oil levelling), m.
    pub offsets_m: [f64; 4],
    /// Time step, s.
    pub dt_s: f64,
    /// Forward speed `u`, m/s: held, or the start of a driven run.
    pub speed_m_s: f64,
}

/// State of the full vehicle: coordinates from rest, their rates and accelerations, the
/// elements' states.
#[derive(Debug, Clone, Copy)]
pub struct FullState<St> {
    /// Time, s.
    pub time_s: f64,
    /// Coordinates `q` from rest (m, rad).
    pub q: [f64; DOF],
    /// Rates `q'`.
    pub qd: [f64; DOF],
    /// Accelerations `q''`.
    pub qdd: [f64; DOF],
    /// The elements' states.
    pub elements: [St; 4],
    /// Static tyre deflections `d_0`, m.
    pub tyre_deflection_0_m: [f64; 4],
    /// The lateral and yaw motion.
    pub lateral: Lateral,
    /// Each tyre's vertical load at the end of the last step, N.
    pub tyre_load_n: [f64; 4],
    pub(super) side_prev: SideLoads,
    /// Each link's damping force and deflection at the last step.
    pub(super) link_prev: [(f64, f64); 2],
    pub(super) f_rest: [f64; 4],
    pub(super) f_rest_prev: [f64; 4],
}

/// One corner of a step.
#[derive(Debug, Clone, Copy, Default)]
pub struct CornerOutput {
    /// Road height and rate under the tyre, m and m/s.
    pub road: (f64, f64),
    /// Strut travel from ride height, m (negative in compression).
    pub travel_m: f64,
    /// Strut displacement as the element sees it, m.
    pub strut_displacement_m: f64,
    /// Strut velocity, m/s.
    pub strut_velocity_m_s: f64,
    /// The element.
    pub element: ElementOutput,
    /// The stops.
    pub stop: StopState,
    /// The tyre.
    pub tyre: TyreState,
    /// Physical currents commanded over the step, A.
    pub current_cmd_a: [f64; 2],
    /// The tyre's side force across its wheel over the step, N (ISO-W).
    pub side_force_n: f64,
    /// The tyre's longitudinal force along its wheel over the step, N (positive: driving; 0
    /// while the speed is held).
    pub longitudinal_force_n: f64,
    /// The tyre's slip angle after its relaxation, rad (ISO-W).
    pub slip_angle_rad: f64,
}

/// Everything of one step.
#[derive(Debug, Clone, Copy, Default)]
pub struct FullOutput {
    /// Time, s.
    pub time_s: f64,
    /// Coordinates, rates, accelerations.
    pub q: [[f64; DOF]; 3],
    /// The corners.
    pub corners: [CornerOutput; 4],
    /// The lateral and yaw motion at the step's end.
    pub lateral: Lateral,
    /// The lateral links' forces on the body over the step, front and rear, N.
    pub link_n: [f64; 2],
    /// Lateral acceleration of the body's centre of gravity, `v' + u r`, m/s2.
    pub lateral_acceleration_m_s2: f64,
    /// Work of the tyres' side forces and of the drive holding the speed over the step, J.
    pub side_work_j: f64,
    /// Dissipated in the lateral links' bushes over the step, J.
    pub link_dissipated_j: f64,
    /// Discrete kinetic energy `sum M_i (q_i'^2 - q_i''^2 dt^2 / 4) / 2` (the lateral motion's
    /// too), gravity's potential energy (with the weight's about the roll axis), the anti-roll
    /// bars' and lateral links' elastic energy, J.
    pub mechanical_j: f64,
}

impl FullOutput {
    /// Height of the body over corner `k`'s strut, m, from rest.
    pub fn body_point_m(&self, data: &FullData, k: usize) -> f64 {
        data.body_point(k, &self.q[0])
    }
}
