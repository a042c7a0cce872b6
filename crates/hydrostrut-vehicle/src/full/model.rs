//! The full vehicle's ride model: the body (heave `z`, pitch `theta`, roll `phi` about its
//! centre of gravity) on two beam axles (heave `z_a`, roll `phi_a`), an element at each corner
//! between body and axle, a tyre under each wheel. Axes after ISO 8855: `x` forward, `y` left,
//! `z` up; roll positive when the left side rises, pitch positive nose down. Small angles.
//!
//! ```text
//! q = [z, theta, phi, z_f, phi_f, z_r, phi_r],   M = diag(m_s, I_y, I_x, m_f, I_f, m_r, I_r)
//! body point of corner k:  p_b = z - x_k theta + y_k phi     (x_k = a front, -b rear; y_k = +-s/2)
//! axle point of corner k:  p_a = z_a + y_k phi_a
//! strut travel:            u_k = r (p_b - p_a)                 (negative in compression)
//! wheel j of axle i:       w_j = z_a + y_j phi_a,  d_j = z_r,j - w_j + d_0,j   (y_j = +-T/2)
//! M q'' = Q_gravity - sum_k r F_k J_b,k + sum_k r F_k J_a,k + sum_j F_t,j J_t,j + Q_bar
//! ```
//!
//! with `F_k` the element's force plus its stops' (negative in compression) and `F_t` the
//! tyre's ([`crate::tyre`]); `J` the rows of the kinematics above (a force's generalised
//! force is its row transposed times it). An anti-roll bar adds `K_arb (phi - phi_a)` to the
//! axle's roll and takes it from the body's.
//!
//! ## The coupling
//! The quarter car's scheme ([`crate::quarter_car`]) with four struts: velocity Verlet for the
//! seven coordinates; in the second kick the steep velocity-dependent forces (each element's
//! friction and valves, the stops' and tyres' damping, tyre lift-off) are implicit, the
//! elements' remaining force extrapolated linearly in time; where an element's step then
//! gives a remaining force off that extrapolation by more than 1e-3 (a stiff spring: an oil
//! column shut in, a valve at lock-up), the velocities are solved again from the states
//! before the step with the force it gave (a fixed point, at most eight times), so that the
//! force the body and axles feel is the force the element worked with. The four end-of-step strut
//! velocities solve `R(v) = v - r (J_b u_b(F(v)) - J_a u_a(F(v))) = 0`, whose Jacobian
//! `I + h r^2 G diag(dF/dv)` has `G = J_b M_b^-1 J_b^T + J_a A^-1 J_a^T` symmetric positive
//! definite (`A` the axle's mass matrix with its tyres' implicit damping): damped Newton on
//! four unknowns, allocation-free. Each axle's tyres touch or not as the quarter car's: in
//! contact while `d > 0` and the tyre pushes at the implicit wheel velocity.

use super::kick::{AxleSolve, MAX_CORRECTIONS, REST_FLOOR_N, REST_TOLERANCE};
use super::kinematics::{FullData, DOF};
use super::lateral::LateralForces;
use super::newton::solve_newton;
pub use super::vehicle::{CornerOutput, FullOutput, FullState, FullVehicle};
use crate::error::VehicleError;
use crate::stops::stops;
use crate::suspension::{Suspension, VelocityDependent};
use crate::tyre::tyre;
use nalgebra::{Matrix4, Vector4};

impl<S: Suspension> FullVehicle<S> {
    pub(super) fn ride_height_m(&self) -> f64 {
        self.data.stroke.ride_height_m
    }

    pub(super) fn mechanical(&self, s: &FullState<S::State>, links_m: [f64; 2]) -> f64 {
        let m = self.data.masses();
        let h = 0.5 * self.dt_s;
        let g = self.data.body.gravity_m_s2;
        let mut e = 0.0;
        for i in 0..DOF {
            e += 0.5 * m[i] * (s.qd[i] * s.qd[i] - h * h * s.qdd[i] * s.qdd[i]);
        }
        e += g * (m[0] * s.q[0] + m[3] * s.q[3] + m[5] * s.q[5]);
        e -= 0.5 * self.data.roll_weight_moment_n_m(s.q[2]) * s.q[2];
        e += self.data.lateral_energy_j(&s.lateral, links_m, self.dt_s);
        for i in 0..2 {
            let t = s.q[2] - s.q[4 + 2 * i];
            e += 0.5 * self.data.axles[i].anti_roll_n_m_rad * t * t;
        }
        e
    }

    /// Advances one step to the roads `(z_r, z_r')` under the four tyres at `t + dt`, the
    /// physical currents `current_a` of each corner and the front road wheels' steer
    /// `steer_rad` (left positive) held over the step; `drive_n` is the sum of the
    /// longitudinal forces a driven run asks of the wheels ([`super::longitudinal`]), `None`
    /// holds the speed [`FullVehicle::speed_m_s`].
    pub fn step(
        &self,
        s: &mut FullState<S::State>,
        road: [(f64, f64); 4],
        current_a: [[f64; 2]; 4],
        steer_rad: f64,
        drive_n: Option<f64>,
    ) -> Result<FullOutput, VehicleError> {
        let mut out = FullOutput::default();
        self.step_into(s, road, current_a, steer_rad, drive_n, &mut out)?;
        Ok(out)
    }

    /// As [`FullVehicle::step`], the output written into `out` in place (a run's loop keeps one
    /// output and overwrites it, instead of moving the step's through a result); `out` is partly
    /// written when the step fails.
    pub fn step_into(
        &self,
        s: &mut FullState<S::State>,
        road: [(f64, f64); 4],
        current_a: [[f64; 2]; 4],
        steer_rad: f64,
        drive_n: Option<f64>,
        out: &mut FullOutput,
    ) -> Result<(), VehicleError> {
        let data = &self.data;
        let (dt, r) = (self.dt_s, data.motion_ratio);
        let h = 0.5 * dt;
        let time_s = s.time_s + dt;
        // 1. half kick and drift
        let w: [f64; DOF] = std::array::from_fn(|i| s.qd[i] + h * s.qdd[i]);
        let q1: [f64; DOF] = std::array::from_fn(|i| s.q[i] + dt * w[i]);
        let travel = data.travel(&q1);
        let wheel = data.wheel_height(&q1);
        let d: [f64; 4] = std::array::from_fn(|k| road[k].0 - wheel[k] + s.tyre_deflection_0_m[k]);
        let vr: [f64; 4] = std::array::from_fn(|k| road[k].1);
        // the lateral half kick and drift, the lateral forces at the drift
        let u = match drive_n {
            None => self.speed_m_s,
            Some(_) => s.lateral.u_m_s,
        };
        let demands = drive_n.map(|f| data.wheel_demands_n(f));
        let l0 = s.lateral;
        let mut lw = l0;
        lw.v_m_s += h * l0.vd_m_s2;
        lw.r_rad_s += h * l0.rd_rad_s2;
        for i in 0..2 {
            lw.eta_d_m_s[i] += h * l0.eta_dd_m_s2[i];
            lw.eta_m[i] += dt * lw.eta_d_m_s[i];
        }
        let lf: LateralForces = data.lateral_forces(
            &q1,
            &w,
            &lw,
            u,
            steer_rad,
            &s.tyre_load_n,
            demands.as_ref(),
            dt,
        );
        // the longitudinal forces' pitch moment (a driven run's load transfer)
        let (ax, pitch) = match drive_n {
            None => (0.0, 0.0),
            Some(_) => {
                let ax = lf.long_n / data.total_mass_kg();
                (ax, -ax * data.mass_moment_kg_m())
            }
        };
        let body_roll = lf.body_roll_n_m + data.roll_weight_moment_n_m(q1[2]);
        let bars: [f64; 2] = std::array::from_fn(|i| {
            data.axles[i].anti_roll_n_m_rad * (q1[2] - q1[4 + 2 * i]) + lf.axle_roll_n_m[i]
        });
        let f_hat = std::cell::Cell::new(std::array::from_fn::<f64, 4, _>(|k| {
            2.0 * s.f_rest[k] - s.f_rest_prev[k]
        }));
        // 2. the strut velocities at t_n+1
        let els = &self.elements;
        // an array literal: each corner's force is made in its place (an `array::map` would
        // move each through a buffer)
        let implicit: [S::VelocityForce<'_>; 4] = {
            let [s0, s1, s2, s3] = &mut s.elements;
            [
                els[0].velocity_force(s0, dt, current_a[0]),
                els[1].velocity_force(s1, dt, current_a[1]),
                els[2].velocity_force(s2, dt, current_a[2]),
                els[3].velocity_force(s3, dt, current_a[3]),
            ]
        };
        // the strut forces at velocities `v`, their slopes, and the velocity-dependent parts
        let strut_forces = |v: &Vector4<f64>| -> ([f64; 4], [f64; 4], [f64; 4]) {
            let mut f = [0.0; 4];
            let mut df = [0.0; 4];
            let mut fv = [0.0; 4];
            for k in 0..4 {
                let (fi, dfi) = implicit[k].eval(v[k]);
                let st = stops(&data.stroke, travel[k], v[k]);
                f[k] = f_hat.get()[k] + fi + st.force_n;
                df[k] = dfi + st.slope_n_s_m;
                fv[k] = fi;
            }
            (f, df, fv)
        };
        let velocities = |f: &[f64; 4]| -> ([f64; 3], [AxleSolve; 2]) {
            let ub = self.body_velocity(&w, f, pitch, body_roll);
            let ua = [0, 1].map(|i| {
                let (l, rt) = (2 * i, 2 * i + 1);
                self.axle_velocity(
                    i,
                    &w,
                    [f[l], f[rt]],
                    bars[i],
                    [d[l], d[rt]],
                    [vr[l], vr[rt]],
                )
            });
            (ub, ua)
        };
        let rates = |ub: &[f64; 3], ua: &[AxleSolve; 2]| -> Vector4<f64> {
            Vector4::from_fn(|k, _| {
                let a = &ua[k / 2].u;
                r * (data.body_point(k, ub) - (a[0] + data.strut_y_m(k) * a[1]))
            })
        };
        let m = data.masses();
        let residual = |v: &Vector4<f64>| -> (Vector4<f64>, Matrix4<f64>, [f64; 4]) {
            let (f, df, fv) = strut_forces(v);
            let (ub, ua) = velocities(&f);
            let res = v - rates(&ub, &ua);
            let jac = Matrix4::from_fn(|k, n| {
                let (jk, jn) = (data.body_row(k), data.body_row(n));
                let mut g = jk[0] * jn[0] / m[0] + jk[1] * jn[1] / m[1] + jk[2] * jn[2] / m[2];
                if k / 2 == n / 2 {
                    let a = &ua[k / 2].a_inv;
                    let (yk, yn) = (data.strut_y_m(k), data.strut_y_m(n));
                    g += a[(0, 0)] + a[(0, 1)] * yn + a[(1, 0)] * yk + a[(1, 1)] * yk * yn;
                }
                let i = if k == n { 1.0 } else { 0.0 };
                i + h * r * r * g * df[n]
            });
            (res, jac, fv)
        };
        let next: [f64; DOF] = std::array::from_fn(|n| w[n] + h * s.qdd[n]);
        let mut v0 =
            Vector4::from_fn(|k, _| r * (data.body_point(k, &next) - data.axle_point(k, &next)));
        // 3. the elements' steps; where an element's force without its velocity part came out
        // off its extrapolation (a stiff spring: an oil column shut in, a valve at lock-up),
        // the velocities are solved again with the force it gave, from the states before
        let saved = s.elements;
        let mut corrections = 0;
        let corners = &mut out.corners;
        let (f_velocity, f) = loop {
            let (v, f_velocity) = solve_newton(&residual, v0).ok_or_else(|| {
                VehicleError::Other(format!(
                    "t = {time_s} s: the four strut velocities did not converge"
                ))
            })?;
            let f = self.step_elements(s, &travel, &v, road, current_a, &lf, time_s, corners)?;
            let rest: [f64; 4] =
                std::array::from_fn(|k| corners[k].element.force_n - f_velocity[k]);
            let off = (0..4).any(|k| {
                (rest[k] - f_hat.get()[k]).abs() > REST_TOLERANCE * rest[k].abs().max(REST_FLOOR_N)
            });
            if !off || corrections == MAX_CORRECTIONS {
                break (f_velocity, f);
            }
            f_hat.set(rest);
            s.elements = saved;
            v0 = v;
            corrections += 1;
        };
        let (_, ua) = velocities(&f);
        let (kt, ct) = (data.tyre.stiffness_n_m, data.tyre.damping_n_s_m);
        let mut ft = [0.0; 4];
        for k in 0..4 {
            let a = &ua[k / 2].u;
            let uw = a[0] + data.wheel_y_m(k) * a[1];
            corners[k].tyre = tyre(kt, ct, d[k], vr[k] - uw);
            ft[k] = corners[k].tyre.force_n;
        }
        let mut gen = data.generalised(&q1, &f, &ft);
        gen[1] += pitch;
        gen[2] += lf.body_roll_n_m;
        for i in 0..2 {
            gen[4 + 2 * i] += lf.axle_roll_n_m[i];
        }
        let qdd = accelerations(data, &gen);
        // the lateral second kick, heading and position
        let (vd, rd, eta_dd) = data.lateral_accelerations(&lf, u, lw.r_rad_s);
        let mut lat = lw;
        lat.vd_m_s2 = vd;
        lat.rd_rad_s2 = rd;
        lat.v_m_s += h * vd;
        lat.r_rad_s += h * rd;
        lat.eta_dd_m_s2 = eta_dd;
        for i in 0..2 {
            lat.eta_d_m_s[i] += h * eta_dd[i];
        }
        lat.alpha_rad = lf.alpha_rad;
        lat.steer_rad = steer_rad;
        let psi = l0.heading_rad + 0.5 * dt * lw.r_rad_s;
        let (sp, cp) = psi.sin_cos();
        lat.heading_rad = l0.heading_rad + dt * lw.r_rad_s;
        lat.position_m[0] += dt * (u * cp - lw.v_m_s * sp);
        lat.position_m[1] += dt * (u * sp + lw.v_m_s * cp);
        lat.distance_m += dt * u;
        // the forward speed: held, or driven by the tyres' longitudinal forces
        (lat.u_m_s, lat.ud_m_s2) = match drive_n {
            None => (u, 0.0),
            Some(_) => {
                let ud = ax + lw.v_m_s * lw.r_rad_s;
                ((u + dt * ud).max(0.0), ud)
            }
        };
        s.lateral = lat;
        s.tyre_load_n = ft;
        s.time_s = time_s;
        s.q = q1;
        s.qd = std::array::from_fn(|i| w[i] + h * qdd[i]);
        s.qdd = qdd;
        s.f_rest_prev = s.f_rest;
        for k in 0..4 {
            s.f_rest[k] = corners[k].element.force_n - f_velocity[k];
        }
        let loads = data.side_loads(&lf, lw.r_rad_s, u, pitch);
        let drift = [
            lw.v_m_s,
            lw.r_rad_s,
            lw.eta_d_m_s[0],
            lw.eta_d_m_s[1],
            w[4],
            w[6],
            w[1],
        ];
        let side_work_j = data.side_work_j(&s.side_prev, &loads, drift, dt);
        s.side_prev = loads;
        // the bushes' damping force over the deflection's change (trapezoid, as the step)
        let mut link_dissipated_j = 0.0;
        for i in 0..2 {
            let c = data.axles[i].lateral_link_damping_n_s_m * lf.link_rate_m_s[i];
            let d = lf.link_deflection_m[i];
            let (c0, d0) = s.link_prev[i];
            link_dissipated_j += 0.5 * (c0 + c) * (d - d0);
            s.link_prev[i] = (c, d);
        }
        out.time_s = time_s;
        out.q = [s.q, s.qd, s.qdd];
        out.lateral = lat;
        out.link_n = lf.link_n;
        out.lateral_acceleration_m_s2 = vd + u * lw.r_rad_s;
        out.side_work_j = side_work_j;
        out.link_dissipated_j = link_dissipated_j;
        out.mechanical_j = self.mechanical(s, lf.link_deflection_m);
        Ok(())
    }
}

/// `M^-1 Q`.
pub(super) fn accelerations(data: &FullData, q: &[f64; DOF]) -> [f64; DOF] {
    let m = data.masses();
    std::array::from_fn(|i| q[i] / m[i])
}
