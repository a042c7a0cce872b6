//! The quarter car: sprung mass `M` and unsprung mass `m`, the strut between them through the
//! motion ratio `r` with its end stops, the tyre below, gravity:
//!
//! ```text
//! M z_s'' = -M g - r (F + F_stop)
//! m z_u'' = -m g + r (F + F_stop) + F_t
//! x = x_ride - r (z_u - z_s)      (strut displacement; x' = r (z_s' - z_u'))
//! ```
//!
//! `z_s`, `z_u` are measured up from the static position; `F(x, x')` is the strut's force in
//! its own sign convention (negative in compression), so at rest `F = -M g / r`.
//!
//! ## The coupling
//! Velocity Verlet (Stormer-Verlet, second order, symplectic) for the two masses, with the
//! strut evaluated once per step at the new position, the way a vehicle model drives the
//! core's step API:
//!
//! 1. half kick and drift: `w = v_n + a_n dt/2`, `z_n+1 = z_n + w dt`, the strut's new `x`;
//! 2. the velocity at `t_n+1` from `v_n+1 = w + a_n+1 dt/2`, where the forces that change
//!    steeply with velocity (the strut's friction, the tyre's and stops' damping; tyre
//!    lift-off) are taken implicitly and the strut's remaining force is extrapolated linearly
//!    in time: one monotone scalar equation in the strut velocity, solved by safeguarded Newton
//!    (its slope is at least 1, so the root is bracketed at once);
//! 3. the strut's step to `(x_n+1, x'_n+1)`; the second kick with its actual force.
//!
//! Explicit treatment of the friction (slope 285 kN s/m at rest) would need `c dt / m < 2`,
//! a step of 0.6 ms; taken implicitly it is unconditionally stable. The position-dependent
//! forces stay explicit: stable for `w dt < 2`, and with the strut locked (8 N/um) on the
//! 95 kg wheel `w dt = 0.3` at 1 kHz. The discrete kinetic energy `M (v^2 - a^2 dt^2 / 4) / 2`
//! changes by exactly the trapezoidal work of the forces, so the energy balance of a run
//! closes to the strut's own quadrature ([`crate::energy`]).

use crate::error::VehicleError;
use crate::params::{CornerParams, StrokeParams, TyreParams};
use crate::stops::{stops, StopState};
use crate::suspension::{ElementOutput, Suspension, VelocityDependent};
use crate::tyre::{tyre, TyreState};

/// The corner's data as the model reads it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CornerData {
    /// Masses, gravity, motion ratio.
    pub corner: CornerParams,
    /// The tyre.
    pub tyre: TyreParams,
    /// Ride height and stops.
    pub stroke: StrokeParams,
}

/// A quarter car on an element `S` (the strut, or a linear spring and damper).
#[derive(Debug, Clone)]
pub struct QuarterCar<S: Suspension> {
    /// The element between body and wheel.
    pub element: S,
    /// The corner.
    pub data: CornerData,
    /// Element displacement minus the vehicle's strut displacement (oil levelling), m.
    pub offset_m: f64,
    /// Time step, s.
    pub dt_s: f64,
}

/// State of a quarter car: positions (m, up from rest), velocities, accelerations, the
/// element's state.
#[derive(Debug, Clone, Copy)]
pub struct CarState<St> {
    /// Time, s.
    pub time_s: f64,
    /// Body position `z_s`, m.
    pub body_m: f64,
    /// Body velocity, m/s.
    pub body_m_s: f64,
    /// Body acceleration, m/s2.
    pub body_m_s2: f64,
    /// Wheel position `z_u`, m.
    pub wheel_m: f64,
    /// Wheel velocity, m/s.
    pub wheel_m_s: f64,
    /// Wheel acceleration, m/s2.
    pub wheel_m_s2: f64,
    /// The element's state.
    pub element: St,
    /// Static tyre deflection `d_0`, m.
    pub tyre_deflection_0_m: f64,
    f_rest: f64,
    f_rest_prev: f64,
}

/// Everything of one step.
#[derive(Debug, Clone, Copy)]
pub struct CarOutput {
    /// Time, s.
    pub time_s: f64,
    /// Road height and rate under the tyre, m and m/s.
    pub road: (f64, f64),
    /// Body position, velocity, acceleration.
    pub body: [f64; 3],
    /// Wheel position, velocity, acceleration.
    pub wheel: [f64; 3],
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
    /// Discrete kinetic energy `sum m (v^2 - a^2 dt^2 / 4) / 2` plus the potential energy of
    /// gravity, J.
    pub mechanical_j: f64,
}

/// The velocity equation's root: safeguarded Newton on a function increasing with slope at
/// least 1 (`g(v) = v - r (u_s(v) - u_u(v))` when the friction curve rises), so the root lies
/// within `|g(v0)|` of `v0`; a slope below 1 anywhere (a friction table that falls) makes it
/// check and widen that bracket first. Stops when the Newton step is below 1e-10 (1 + |v|) m/s
/// (a force error under 3e-5 N on the steepest friction), or when the error after it,
/// estimated from the quadratic convergence of the last two Newton steps `d_k ~ C d_k-1^2`
/// (`|d_k|^3 / d_k-1^2`), is below 1e-12 (1 + |v|) m/s with the step itself below
/// 1e-7 (1 + |v|) m/s: one evaluation fewer in most steps, whose second Newton step is 1e-10 to
/// 1e-8 m/s after a first of 1e-4 to 1e-3 m/s.
#[inline]
fn solve_monotone(mut g: impl FnMut(f64) -> (f64, f64), v0: f64) -> f64 {
    let (mut gv, mut dg) = g(v0);
    if gv == 0.0 {
        return v0;
    }
    let (mut lo, mut hi) = if gv > 0.0 {
        (v0 - gv, v0)
    } else {
        (v0, v0 - gv)
    };
    let mut checked = dg >= 1.0;
    let mut v = v0;
    // the last Newton step, m/s (0: none, or a bisection since)
    let mut last_newton = 0.0f64;
    for _ in 0..80 {
        if !checked && dg < 1.0 {
            // widen until the bracket holds a sign change
            for _ in 0..60 {
                let (a, b) = (g(lo).0, g(hi).0);
                if a <= 0.0 && b >= 0.0 {
                    break;
                }
                let w = hi - lo;
                if a > 0.0 {
                    lo -= w;
                }
                if b < 0.0 {
                    hi += w;
                }
            }
            checked = true;
        }
        if gv > 0.0 {
            hi = hi.min(v);
        } else {
            lo = lo.max(v);
        }
        let newton = v - gv / dg;
        let is_newton = dg > 0.0 && newton > lo && newton < hi;
        let next = if is_newton { newton } else { 0.5 * (lo + hi) };
        let step = (next - v).abs();
        let scale = 1.0 + v.abs();
        if step <= 1e-10 * scale || hi - lo <= 1e-15 {
            return next;
        }
        if is_newton
            && last_newton > 0.0
            && step <= 1e-7 * scale
            && step * step * step <= 1e-12 * scale * last_newton * last_newton
        {
            return next;
        }
        last_newton = if is_newton { step } else { 0.0 };
        v = next;
        (gv, dg) = g(v);
        if gv == 0.0 {
            return v;
        }
    }
    v
}

impl<S: Suspension> QuarterCar<S> {
    /// The vehicle's strut displacement at rest, m.
    pub fn ride_height_m(&self) -> f64 {
        self.data.stroke.ride_height_m
    }

    /// The corner at rest at `t = 0`: the element started at ride height at `-settle_s` with
    /// every valve open (`open_a`), then held at rest for `settle_s` under the first command
    /// `current_a`; the tyre's static deflection carries what the element then carries.
    pub fn start(
        &self,
        open_a: [f64; 2],
        current_a: [f64; 2],
        settle_s: f64,
    ) -> Result<(CarState<S::State>, CarOutput), VehicleError> {
        let c = &self.data.corner;
        let x = self.offset_m + self.ride_height_m();
        let steps = (settle_s / self.dt_s).round() as usize;
        let t0 = -(steps as f64) * self.dt_s;
        let err = |time_s: f64| move |error| VehicleError::Step { time_s, error };
        let (mut st, mut out) = self.element.start(t0, x, open_a).map_err(err(t0))?;
        for k in 0..steps {
            out = self
                .element
                .step(&mut st, self.dt_s, x, 0.0, current_a)
                .map_err(err(t0 + (k + 1) as f64 * self.dt_s))?;
        }
        let (r, g) = (c.motion_ratio, c.gravity_m_s2);
        let wheel_load = c.unsprung_mass_kg * g - r * out.force_n;
        if wheel_load.is_nan() || wheel_load <= 0.0 {
            return Err(VehicleError::Level(format!(
                "the strut pulls the wheel up with {:.1} N more than the wheel weighs: no static tyre load",
                -wheel_load
            )));
        }
        let f_rest = out.force_n
            - self
                .element
                .velocity_force(&mut st, self.dt_s, current_a)
                .eval(0.0)
                .0;
        let state = CarState {
            time_s: 0.0,
            body_m: 0.0,
            body_m_s: 0.0,
            body_m_s2: -g - r * out.force_n / c.sprung_mass_kg,
            wheel_m: 0.0,
            wheel_m_s: 0.0,
            wheel_m_s2: 0.0,
            element: st,
            tyre_deflection_0_m: wheel_load / self.data.tyre.stiffness_n_m,
            f_rest,
            f_rest_prev: f_rest,
        };
        let output = CarOutput {
            time_s: 0.0,
            road: (0.0, 0.0),
            body: [0.0, 0.0, state.body_m_s2],
            wheel: [0.0; 3],
            travel_m: 0.0,
            strut_displacement_m: x,
            strut_velocity_m_s: 0.0,
            element: out,
            stop: stops(&self.data.stroke, 0.0, 0.0),
            tyre: tyre(
                self.data.tyre.stiffness_n_m,
                0.0,
                state.tyre_deflection_0_m,
                0.0,
            ),
            current_cmd_a: current_a,
            mechanical_j: self.mechanical(&state),
        };
        Ok((state, output))
    }

    fn mechanical(&self, s: &CarState<S::State>) -> f64 {
        let c = &self.data.corner;
        let h = 0.5 * self.dt_s;
        let ke = |m: f64, v: f64, a: f64| 0.5 * m * (v * v - h * h * a * a);
        ke(c.sprung_mass_kg, s.body_m_s, s.body_m_s2)
            + ke(c.unsprung_mass_kg, s.wheel_m_s, s.wheel_m_s2)
            + c.gravity_m_s2 * (c.sprung_mass_kg * s.body_m + c.unsprung_mass_kg * s.wheel_m)
    }

    /// Advances one step to the road `(z_r, z_r')` at `t + dt` with the physical currents
    /// `current_a` held over the step.
    #[inline]
    pub fn step(
        &self,
        s: &mut CarState<S::State>,
        road: (f64, f64),
        current_a: [f64; 2],
    ) -> Result<CarOutput, VehicleError> {
        let (c, t, stroke) = (&self.data.corner, &self.data.tyre, &self.data.stroke);
        let (mm, mu, r, g) = (
            c.sprung_mass_kg,
            c.unsprung_mass_kg,
            c.motion_ratio,
            c.gravity_m_s2,
        );
        let (kt, ct) = (t.stiffness_n_m, t.damping_n_s_m);
        let dt = self.dt_s;
        let h = 0.5 * dt;
        let time_s = s.time_s + dt;
        // 1. half kick and drift
        let ws = s.body_m_s + h * s.body_m_s2;
        let wu = s.wheel_m_s + h * s.wheel_m_s2;
        let zs = s.body_m + dt * ws;
        let zu = s.wheel_m + dt * wu;
        let travel = -r * (zu - zs);
        let (zr, vr) = road;
        let d = zr - zu + s.tyre_deflection_0_m;
        // the wheel's velocity at t_n+1 under the strut-side force f, with the tyre implicit
        let wheel = |f: f64| -> (f64, bool) {
            let b = wu + h * (-g + r * f / mu);
            let uc = (b + h / mu * (kt * d + ct * vr)) / (1.0 + h * ct / mu);
            if d > 0.0 && kt * d + ct * (vr - uc) > 0.0 {
                (uc, true)
            } else {
                (b, false)
            }
        };
        // 2. the strut velocity at t_n+1
        let f_hat = 2.0 * s.f_rest - s.f_rest_prev;
        let implicit = self.element.velocity_force(&mut s.element, dt, current_a);
        // the last evaluation of the velocity force, for the rest force after the solve
        let last = std::cell::Cell::new((f64::NAN, 0.0, 0.0));
        let residual = |v: f64| {
            let (fi, dfi) = implicit.eval(v);
            last.set((v, fi, dfi));
            let st = stops(stroke, travel, v);
            let f = f_hat + fi + st.force_n;
            let us = ws + h * (-g - r * f / mm);
            let (uu, contact) = wheel(f);
            let kw = if contact {
                1.0 / (1.0 + h * ct / mu)
            } else {
                1.0
            };
            (
                v - r * (us - uu),
                1.0 + r * r * h * (dfi + st.slope_n_s_m) * (1.0 / mm + kw / mu),
            )
        };
        let v0 = r * ((ws + h * s.body_m_s2) - (wu + h * s.wheel_m_s2));
        let v = solve_monotone(residual, v0);
        // the root lies within the last Newton step (at most 1e-7 m/s) of the last evaluation
        let (v_last, f_last, df_last) = last.get();
        let f_velocity = if v_last == v {
            f_last
        } else if (v - v_last).abs() <= 1e-7 * (1.0 + v.abs()) {
            f_last + df_last * (v - v_last)
        } else {
            implicit.eval(v).0
        };
        // 3. the strut's step and the second kick with its force
        let x = self.offset_m + stroke.ride_height_m + travel;
        let e = self
            .element
            .step(&mut s.element, dt, x, v, current_a)
            .map_err(|error| VehicleError::Step { time_s, error })?;
        let stop = stops(stroke, travel, v);
        let f = e.force_n + stop.force_n;
        let a_s = -g - r * f / mm;
        let (uu, _) = wheel(f);
        let ty = tyre(kt, ct, d, vr - uu);
        let a_u = -g + (r * f + ty.force_n) / mu;
        s.time_s = time_s;
        s.body_m = zs;
        s.wheel_m = zu;
        s.body_m_s = ws + h * a_s;
        s.wheel_m_s = wu + h * a_u;
        s.body_m_s2 = a_s;
        s.wheel_m_s2 = a_u;
        s.f_rest_prev = s.f_rest;
        s.f_rest = e.force_n - f_velocity;
        Ok(CarOutput {
            time_s,
            road,
            body: [zs, s.body_m_s, a_s],
            wheel: [zu, s.wheel_m_s, a_u],
            travel_m: travel,
            strut_displacement_m: x,
            strut_velocity_m_s: v,
            element: e,
            stop,
            tyre: ty,
            current_cmd_a: current_a,
            mechanical_j: self.mechanical(s),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::solve_monotone;

    /// A valve-like residual `g(v) = v - r + c (v - r) |v - r| + k (v - r)` (slope at least 1,
    /// curving as a quadratic law does), its root `r`, the evaluations counted.
    fn quadratic_law(r: f64, c: f64, k: f64) -> impl FnMut(f64) -> (f64, f64) {
        move |v: f64| {
            let d = v - r;
            (d + c * d * d.abs() + k * d, 1.0 + 2.0 * c * d.abs() + k)
        }
    }

    #[test]
    fn the_velocity_root_stops_on_its_quadratic_convergence_to_1e_12() {
        // starts 1e-4 to 1e-3 m/s off, as a step's extrapolated velocity is. A mild curvature
        // (c / (1 + k) = 0.01 s/m: the first Newton step leaves 1e-5 of itself, as the quarter
        // car's do) stops after two evaluations, where a step below 1e-10 took three; a strong
        // one (c = 1e3 s/m) goes on until the estimate allows, at the same accuracy
        for &(r, off, c, most) in &[
            (-0.31, 7e-4, 0.06, 2),
            (0.05, -2e-4, 0.06, 2),
            (1.2, 1e-3, 0.06, 2),
            (-0.31, 7e-4, 1e3, 5),
            (-0.004, 1e-4, 1e4, 5),
        ] {
            let mut n = 0;
            let mut law = quadratic_law(r, c, 5.0);
            let v = solve_monotone(
                |v| {
                    n += 1;
                    law(v)
                },
                r + off,
            );
            assert!(
                (v - r).abs() <= 1e-12 * (1.0 + r.abs()),
                "root {r}, c {c}: {v} ({:e} off) after {n} evaluations",
                v - r
            );
            assert!(n <= most, "root {r}, c {c}: {n} evaluations");
        }
    }

    #[test]
    fn a_kink_at_the_root_is_found_to_the_step_tolerance() {
        // the force's slope jumps by 1000 at the root (a column separating at the cavitation
        // pressure, a tyre lifting off): Newton from either side
        for &off in &[3e-4, -3e-4, 1e-9, -1e-9] {
            let r = 0.123;
            let g = |v: f64| {
                let d = v - r;
                if d > 0.0 {
                    (1e3 * d + 50.0 * d * d, 1e3 + 100.0 * d)
                } else {
                    (d - 20.0 * d * d, 1.0 - 40.0 * d)
                }
            };
            let v = solve_monotone(g, r + off);
            assert!(
                (v - r).abs() <= 1e-10 * (1.0 + r),
                "from {off:e}: {v} ({:e})",
                v - r
            );
        }
    }
}
