//! The coupled step's kicks: the end-of-step velocities of the body and of each axle under
//! given strut forces ([`super::model`]'s second kick), each axle's tyres implicit while they
//! touch and push.

use super::kinematics::DOF;
use super::lateral::LateralForces;
use super::vehicle::{CornerOutput, FullState, FullVehicle};
use crate::error::VehicleError;
use crate::stops::stops;
use crate::suspension::Suspension;
use crate::tyre::TyreState;
use nalgebra::{Matrix2, Vector2, Vector4};

/// Largest relative mismatch between an element's force without its velocity part and the
/// extrapolation the step was solved with, before the step is solved again with the force it
/// gave ([`FullVehicle::step`]).
pub(super) const REST_TOLERANCE: f64 = 1e-3;
/// Force below which the mismatch is measured absolutely (times [`REST_TOLERANCE`]), N.
pub(super) const REST_FLOOR_N: f64 = 1e3;
/// Most re-solves of one step.
pub(super) const MAX_CORRECTIONS: usize = 8;

/// The end-of-step velocities of one axle and its tyres' contact, from the first kick's `w`
/// and the forces on it.
pub(super) struct AxleSolve {
    pub(super) u: Vector2<f64>,
    /// `A^-1`, A the axle's mass matrix with its touching tyres' implicit damping.
    pub(super) a_inv: Matrix2<f64>,
}

impl<S: Suspension> FullVehicle<S> {
    /// The end-of-step body velocities (heave, pitch, roll) under the strut forces `f`, the
    /// longitudinal forces' pitch moment `pitch` and the roll moment `roll` of the links and
    /// the weight.
    pub(super) fn body_velocity(
        &self,
        w: &[f64; DOF],
        f: &[f64; 4],
        pitch: f64,
        roll: f64,
    ) -> [f64; 3] {
        let (m, h, r) = (self.data.masses(), 0.5 * self.dt_s, self.data.motion_ratio);
        let g = self.data.body.gravity_m_s2;
        let mut q = [-m[0] * g, pitch, roll];
        for k in 0..4 {
            let j = self.data.body_row(k);
            for d in 0..3 {
                q[d] -= r * f[k] * j[d];
            }
        }
        std::array::from_fn(|d| w[d] + h * q[d] / m[d])
    }

    /// The end-of-step velocities of axle `i` under its struts' forces `f` (both sides), the
    /// bar's moment `bar` (N m, on the axle), the tyres' deflections `d` and road rates `vr`,
    /// each tyre implicit while it touches and pushes.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn axle_velocity(
        &self,
        i: usize,
        w: &[f64; DOF],
        f: [f64; 2],
        bar: f64,
        d: [f64; 2],
        vr: [f64; 2],
    ) -> AxleSolve {
        let (h, r) = (0.5 * self.dt_s, self.data.motion_ratio);
        let (kt, ct) = (self.data.tyre.stiffness_n_m, self.data.tyre.damping_n_s_m);
        let ax = &self.data.axles[i];
        let m = Matrix2::new(ax.mass_kg, 0.0, 0.0, ax.roll_inertia_kg_m2);
        let (l, rt) = (2 * i, 2 * i + 1);
        let ys = [self.data.strut_y_m(l), self.data.strut_y_m(rt)];
        let yw = [self.data.wheel_y_m(l), self.data.wheel_y_m(rt)];
        let g = self.data.body.gravity_m_s2;
        let load = Vector2::new(
            -ax.mass_kg * g + r * (f[0] + f[1]),
            r * (f[0] * ys[0] + f[1] * ys[1]) + bar,
        );
        let wv = Vector2::new(w[3 + 2 * i], w[4 + 2 * i]);
        let mut touch = [d[0] > 0.0, d[1] > 0.0];
        loop {
            let mut a = m;
            let mut rhs = m * wv + h * load;
            for j in 0..2 {
                if touch[j] {
                    let jt = Vector2::new(1.0, yw[j]);
                    a += h * ct * jt * jt.transpose();
                    rhs += h * (kt * d[j] + ct * vr[j]) * jt;
                }
            }
            let a_inv = a.try_inverse().unwrap_or_else(Matrix2::zeros);
            let u = a_inv * rhs;
            let mut changed = false;
            for j in 0..2 {
                let uw = u[0] + yw[j] * u[1];
                if touch[j] && kt * d[j] + ct * (vr[j] - uw) <= 0.0 {
                    touch[j] = false;
                    changed = true;
                }
            }
            if !changed {
                return AxleSolve { u, a_inv };
            }
        }
    }

    /// Steps each element to its travel `travel` at velocity `v` under `current_a`: each
    /// corner's output (its road, stops, side and longitudinal forces from `lf`; the tyre left
    /// for the caller) and the element's force with its stops'.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn step_elements(
        &self,
        s: &mut FullState<S::State>,
        travel: &[f64; 4],
        v: &Vector4<f64>,
        road: [(f64, f64); 4],
        current_a: [[f64; 2]; 4],
        lf: &LateralForces,
        time_s: f64,
        corners: &mut [CornerOutput; 4],
    ) -> Result<[f64; 4], VehicleError> {
        let mut f = [0.0; 4];
        for k in 0..4 {
            let x = self.offsets_m[k] + self.ride_height_m() + travel[k];
            let e = self.elements[k]
                .step(&mut s.elements[k], self.dt_s, x, v[k], current_a[k])
                .map_err(|error| VehicleError::Step { time_s, error })?;
            let stop = stops(&self.data.stroke, travel[k], v[k]);
            f[k] = e.force_n + stop.force_n;
            // in place: the corner's fields one by one (a new corner would be moved in whole)
            let c = &mut corners[k];
            c.road = road[k];
            c.travel_m = travel[k];
            c.strut_displacement_m = x;
            c.strut_velocity_m_s = v[k];
            c.element = e;
            c.stop = stop;
            c.tyre = TyreState::default();
            c.current_cmd_a = current_a[k];
            c.side_force_n = lf.fy_n[k];
            c.longitudinal_force_n = lf.fx_n[k];
            c.slip_angle_rad = lf.alpha_rad[k];
        }
        Ok(f)
    }
}
