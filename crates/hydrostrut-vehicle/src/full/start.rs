//! The full vehicle at rest: each corner's element settled at ride height under its first
//! command, the tyres' static loads from each axle's heave and roll balance, the lateral
//! motion still.

use super::kinematics::{CORNERS, DOF};
use super::lateral::{Lateral, SideLoads};
use super::model::{accelerations, CornerOutput, FullOutput, FullState, FullVehicle};
use crate::error::VehicleError;
use crate::stops::stops;
use crate::suspension::{ElementOutput, Suspension, VelocityDependent};
use crate::tyre::tyre;

impl<S: Suspension> FullVehicle<S> {
    /// The vehicle at rest at `t = 0`: each element started at ride height at `-settle_s` with
    /// every valve open (`open_a`), then held at rest for `settle_s` under the first command
    /// `current_a`; the tyres' static deflections carry what the elements then carry.
    pub fn start(
        &self,
        open_a: [[f64; 2]; 4],
        current_a: [[f64; 2]; 4],
        settle_s: f64,
    ) -> Result<(FullState<S::State>, FullOutput), VehicleError> {
        let steps = (settle_s / self.dt_s).round() as usize;
        let t0 = -(steps as f64) * self.dt_s;
        let err = |time_s: f64| move |error| VehicleError::Step { time_s, error };
        let mut states = Vec::with_capacity(4);
        let mut outs = [ElementOutput::default(); 4];
        let mut f_rest = [0.0; 4];
        for k in 0..4 {
            let x = self.offsets_m[k] + self.ride_height_m();
            let e = &self.elements[k];
            let (mut st, mut out) = e.start(t0, x, open_a[k]).map_err(err(t0))?;
            for n in 0..steps {
                out = e
                    .step(&mut st, self.dt_s, x, 0.0, current_a[k])
                    .map_err(err(t0 + (n + 1) as f64 * self.dt_s))?;
            }
            f_rest[k] = out.force_n
                - e.velocity_force(&mut st, self.dt_s, current_a[k])
                    .eval(0.0)
                    .0;
            outs[k] = out;
            states.push(st);
        }
        let elements: [S::State; 4] = std::array::from_fn(|k| states[k]);
        // the tyres' static loads: each axle's heave and roll balance
        let (r, g) = (self.data.motion_ratio, self.data.body.gravity_m_s2);
        let mut d0 = [0.0; 4];
        for i in 0..2 {
            let (l, rt) = (2 * i, 2 * i + 1);
            let (fl, fr) = (outs[l].force_n, outs[rt].force_n);
            let total = self.data.axles[i].mass_kg * g - r * (fl + fr);
            let yw = self.data.wheel_y_m(l);
            let ys = self.data.strut_y_m(l);
            let diff = -r * ys * (fl - fr) / yw;
            let loads = [0.5 * (total + diff), 0.5 * (total - diff)];
            for (k, load) in [l, rt].into_iter().zip(loads) {
                if load.is_nan() || load <= 0.0 {
                    return Err(VehicleError::Level(format!(
                        "{}: the struts leave the wheel a load of {load:.1} N: no static tyre load",
                        CORNERS[k]
                    )));
                }
                d0[k] = load / self.data.tyre.stiffness_n_m;
            }
        }
        let q = [0.0; DOF];
        let forces: [f64; 4] = std::array::from_fn(|k| outs[k].force_n);
        let ft: [f64; 4] = std::array::from_fn(|k| d0[k] * self.data.tyre.stiffness_n_m);
        let qdd = accelerations(&self.data, &self.data.generalised(&q, &forces, &ft));
        let state = FullState {
            time_s: 0.0,
            q,
            qd: [0.0; DOF],
            qdd,
            elements,
            tyre_deflection_0_m: d0,
            lateral: Lateral {
                u_m_s: self.speed_m_s,
                ..Lateral::default()
            },
            tyre_load_n: ft,
            side_prev: SideLoads::default(),
            link_prev: [(0.0, 0.0); 2],
            f_rest,
            f_rest_prev: f_rest,
        };
        let corners = std::array::from_fn(|k| CornerOutput {
            road: (0.0, 0.0),
            travel_m: 0.0,
            strut_displacement_m: self.offsets_m[k] + self.ride_height_m(),
            strut_velocity_m_s: 0.0,
            element: outs[k],
            stop: stops(&self.data.stroke, 0.0, 0.0),
            tyre: tyre(self.data.tyre.stiffness_n_m, 0.0, d0[k], 0.0),
            current_cmd_a: current_a[k],
            side_force_n: 0.0,
            longitudinal_force_n: 0.0,
            slip_angle_rad: 0.0,
        });
        let out = FullOutput {
            time_s: 0.0,
            q: [q, [0.0; DOF], qdd],
            corners,
            lateral: state.lateral,
            link_n: [0.0; 2],
            lateral_acceleration_m_s2: 0.0,
            side_work_j: 0.0,
            link_dissipated_j: 0.0,
            mechanical_j: self.mechanical(&state, [0.0; 2]),
        };
        Ok((state, out))
    }
}
