//! The full vehicle's lateral and yaw motion, in the body's (non-rolling) frame moving forward
//! at the speed `u` (held, or driven: [`super::longitudinal`]) with lateral velocity `v` and
//! yaw rate `r` (ISO 8855 axes; the axles
//! yaw with the body, locked by their radius arms, and move sideways against it by `eta_i`
//! only as far as their lateral links give):
//!
//! ```text
//! body:    m_s (v' + u r) = sum_i F_L,i              I_z r' = sum_i x_i F_L,i - sum_j y_j F_x,j
//!          roll: + sum_i d_i F_L,i + m_s g h' phi    (d_i = h - h_rc,i below the centre of gravity)
//! axle i:  m_a (v' + u r + x_i r' + eta_i'') = F_y,i - F_L,i
//!          roll: + R_i F_y,i + e_i F_L,i              (R_i its centre's height, e_i = h_rc,i - R_i)
//! link:    F_L,i = k_L D_i + c_L D_i',   D_i = eta_i - e_i phi_a,i - d_i phi
//! tyre j:  F_y,j = MF(alpha'_j, F_z,j),  sigma alpha'_j' + |V_x| alpha'_j = |V_x| alpha_j
//!          alpha_j = atan(V_wy / max(|V_wx|, 1 m/s)),  the contact's velocity in the wheel's axes
//!          (V_x, V_y) = (u - y_j r, v + x_i r + eta_i' + R_i phi_a,i'), turned by the steer delta_j
//! ```
//!
//! The tyre's side force `F_y,j` acts across its wheel: on the vehicle `F_y cos delta` sideways
//! and `-F_y sin delta` backwards (a held speed's drive takes the latter; its yaw moment acts);
//! a driven or braked wheel's longitudinal force `F_x,j` adds `F_x sin delta` sideways, `F_x
//! cos delta` forwards and its yaw moment. The roll centre is where the links act (`h_rc`), and `h'` is the centre of
//! gravity's height above the roll axis (the line through the two roll centres) where the
//! centre of gravity is: the weight's moment `m_s g h' phi` about that axis turns the body
//! further as it rolls (Gillespie 1992, ch. 8; Milliken & Milliken 1995, ch. 18). The side
//! forces take each tyre's vertical load of the step before (one step's lag); the lateral
//! coordinates step with the vertical ones (velocity Verlet, their forces explicit: the links'
//! stiffness and the tyres' slip are far from the step's stability limit).

use super::kinematics::FullData;

/// Lowest longitudinal speed of a contact in the slip angle, m/s (the Magic Formula's `VXLOW`).
pub const SPEED_LOW_M_S: f64 = 1.0;

/// The lateral state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Lateral {
    /// Lateral velocity `v` of the body's centre of gravity, m/s (left positive).
    pub v_m_s: f64,
    /// Its rate `v'`, m/s2.
    pub vd_m_s2: f64,
    /// Yaw rate `r`, rad/s (anticlockwise seen from above).
    pub r_rad_s: f64,
    /// Yaw acceleration `r'`, rad/s2.
    pub rd_rad_s2: f64,
    /// Each axle's lateral displacement from the body `eta`, m.
    pub eta_m: [f64; 2],
    /// Its rate, m/s.
    pub eta_d_m_s: [f64; 2],
    /// Its acceleration, m/s2.
    pub eta_dd_m_s2: [f64; 2],
    /// Each tyre's lagged slip angle `alpha'`, rad.
    pub alpha_rad: [f64; 4],
    /// The road wheels' steer over the step (front; the rear wheels do not steer), rad.
    pub steer_rad: f64,
    /// Heading `psi`, rad.
    pub heading_rad: f64,
    /// Position of the centre of gravity on the ground, `X` forward and `Y` left at the start, m.
    pub position_m: [f64; 2],
    /// Forward speed `u` at the step's end, m/s (the held speed, or the driven one).
    pub u_m_s: f64,
    /// Its rate `u'`, m/s2 (0 while held).
    pub ud_m_s2: f64,
    /// Distance travelled, m.
    pub distance_m: f64,
}

/// What the lateral forces give the vertical coordinates and the lateral accelerations.
#[derive(Debug, Clone, Copy, Default)]
pub struct LateralForces {
    /// Roll moment of the links on the body, N m.
    pub body_roll_n_m: f64,
    /// Roll moment on each axle: its tyres' side forces and its links', N m.
    pub axle_roll_n_m: [f64; 2],
    /// The links' forces on the body, N.
    pub link_n: [f64; 2],
    /// The links' deflections `D`, m.
    pub link_deflection_m: [f64; 2],
    /// The links' deflection rates, m/s.
    pub link_rate_m_s: [f64; 2],
    /// The tyres' side forces across the wheels, N.
    pub fy_n: [f64; 4],
    /// Their new lagged slip angles, rad.
    pub alpha_rad: [f64; 4],
    /// Sideways force of the tyres on each axle (vehicle axes), N.
    pub axle_side_n: [f64; 2],
    /// Yaw moment of the tyres' backward components, N m.
    pub yaw_n_m: f64,
    /// The tyres' longitudinal forces along the wheels (driven or braked), N.
    pub fx_n: [f64; 4],
    /// The tyres' forward force on the vehicle `F_X` (vehicle axes), N.
    pub long_n: f64,
}

impl FullData {
    /// Height `h'` of the body's centre of gravity above the roll axis, m.
    pub fn roll_arm_m(&self) -> f64 {
        let b = &self.body;
        let (a, l) = (b.cg_to_front_axle_m, b.wheelbase_m);
        let [f, r] = &self.axles;
        let axis = f.roll_centre_height_m * (l - a) / l + r.roll_centre_height_m * a / l;
        b.cg_height_m - axis
    }

    /// The weight's moment about the roll axis at body roll `phi` (rad), `m_s g h' phi`, N m:
    /// it turns the body further as it rolls.
    pub fn roll_weight_moment_n_m(&self, phi: f64) -> f64 {
        self.body.sprung_mass_kg * self.body.gravity_m_s2 * self.roll_arm_m() * phi
    }

    /// The lateral forces at the vertical coordinates `q` and rates `qd`, the lateral state
    /// `lat` (with its rates those of the drift), the speed `u_m_s`, the steer `steer_rad`,
    /// the tyres' loads `fz_n` and, for a driven run, the longitudinal forces `fx_demand_n`
    /// asked of each wheel (combined slip) over step `dt_s`.
    #[allow(clippy::too_many_arguments)]
    pub fn lateral_forces(
        &self,
        q: &[f64; 7],
        qd: &[f64; 7],
        lat: &Lateral,
        u_m_s: f64,
        steer_rad: f64,
        fz_n: &[f64; 4],
        fx_demand_n: Option<&[f64; 4]>,
        dt_s: f64,
    ) -> LateralForces {
        let mut out = LateralForces::default();
        let b = &self.body;
        let (v, r) = (lat.v_m_s, lat.r_rad_s);
        for i in 0..2 {
            let ax = &self.axles[i];
            let (d, e) = (
                b.cg_height_m - ax.roll_centre_height_m,
                ax.roll_centre_height_m - ax.wheel_centre_height_m,
            );
            let defl = lat.eta_m[i] - e * q[4 + 2 * i] - d * q[2];
            let rate = lat.eta_d_m_s[i] - e * qd[4 + 2 * i] - d * qd[2];
            let fl = ax.lateral_link_stiffness_n_m * defl + ax.lateral_link_damping_n_s_m * rate;
            out.link_n[i] = fl;
            out.link_deflection_m[i] = defl;
            out.link_rate_m_s[i] = rate;
            out.body_roll_n_m += d * fl;
            out.axle_roll_n_m[i] += e * fl;
            let x = self.axle_x_m(i);
            let vy = v + x * r + lat.eta_d_m_s[i] + ax.wheel_centre_height_m * qd[4 + 2 * i];
            for k in [2 * i, 2 * i + 1] {
                let delta = if i == 0 { steer_rad } else { 0.0 };
                let vx = u_m_s - self.wheel_y_m(k) * r;
                let (s, c) = delta.sin_cos();
                let (wx, wy) = (vx * c + vy * s, -vx * s + vy * c);
                let alpha = (wy / wx.abs().max(SPEED_LOW_M_S)).atan();
                let sigma = self.side_tyre.relaxation_length_m(fz_n[k]);
                let lagged = if sigma > 0.0 {
                    let f = (-wx.abs().max(SPEED_LOW_M_S) * dt_s / sigma).exp();
                    alpha + (lat.alpha_rad[k] - alpha) * f
                } else {
                    alpha
                };
                out.alpha_rad[k] = lagged;
                let (fx, fy) = match fx_demand_n {
                    Some(d) => self.side_tyre.deliver(d[k], lagged, fz_n[k]),
                    None => (0.0, self.side_tyre.force_n(lagged, fz_n[k])),
                };
                out.fy_n[k] = fy;
                out.fx_n[k] = fx;
                out.axle_side_n[i] += fy * c + fx * s;
                out.yaw_n_m += self.wheel_y_m(k) * fy * s - self.wheel_y_m(k) * fx * c;
                out.long_n += fx * c - fy * s;
            }
            out.axle_roll_n_m[i] += ax.wheel_centre_height_m * out.axle_side_n[i];
        }
        out
    }

    /// The lateral accelerations `(v', r', eta'')` under forces `f` at yaw rate `r_rad_s`.
    pub fn lateral_accelerations(
        &self,
        f: &LateralForces,
        u_m_s: f64,
        r_rad_s: f64,
    ) -> (f64, f64, [f64; 2]) {
        let b = &self.body;
        let ay = (f.link_n[0] + f.link_n[1]) / b.sprung_mass_kg;
        let rd = (self.axle_x_m(0) * f.link_n[0] + self.axle_x_m(1) * f.link_n[1] + f.yaw_n_m)
            / b.yaw_inertia_kg_m2;
        let vd = ay - u_m_s * r_rad_s;
        let eta = std::array::from_fn(|i| {
            (f.axle_side_n[i] - f.link_n[i]) / self.axles[i].mass_kg - ay - self.axle_x_m(i) * rd
        });
        (vd, rd, eta)
    }

    /// Kinetic energy of the lateral and yaw motion (absolute lateral velocities; discrete as
    /// the vertical's, `M (x'^2 - x''^2 dt^2 / 4) / 2` with the accelerations the integrator
    /// steps, so that it changes by exactly the trapezoidal work of the forces) and the
    /// links' elastic energy at deflections `links_m`, J.
    pub fn lateral_energy_j(&self, lat: &Lateral, links_m: [f64; 2], dt_s: f64) -> f64 {
        let b = &self.body;
        let h2 = 0.25 * dt_s * dt_s;
        let (v, r) = (lat.v_m_s, lat.r_rad_s);
        let (vd, rd) = (lat.vd_m_s2, lat.rd_rad_s2);
        let mut e = 0.5 * b.sprung_mass_kg * (v * v - h2 * vd * vd)
            + 0.5 * b.yaw_inertia_kg_m2 * (r * r - h2 * rd * rd);
        for i in 0..2 {
            let ax = &self.axles[i];
            let x = self.axle_x_m(i);
            let va = v + x * r + lat.eta_d_m_s[i];
            let aa = vd + x * rd + lat.eta_dd_m_s2[i];
            e += 0.5 * ax.mass_kg * (va * va - h2 * aa * aa);
            e += 0.5 * ax.lateral_link_stiffness_n_m * links_m[i] * links_m[i];
        }
        e
    }

    /// The external lateral loads of a step (the tyres' side forces, their yaw moment, the
    /// yaw rate and speed the frame's turning was taken at, the longitudinal forces' pitch
    /// moment `pitch_n_m` on the body) for the work account.
    pub fn side_loads(
        &self,
        f: &LateralForces,
        r_rad_s: f64,
        u_m_s: f64,
        pitch_n_m: f64,
    ) -> SideLoads {
        SideLoads {
            axle_side_n: f.axle_side_n,
            yaw_n_m: f.yaw_n_m,
            r_rad_s,
            u_m_s,
            pitch_n_m,
        }
    }

    /// The work over a step of the tyres' side forces, of the drive holding the speed (the
    /// frame's turning, `-m u r`) and of the longitudinal forces' pitch moment, J: the
    /// trapezoid of the loads `a` (step start) and `b` (step end) over the step's
    /// displacements, velocity Verlet's own work, so that the discrete energy balances it
    /// exactly. `w` holds the step's drift velocities: lateral `v`, yaw `r`, each axle's
    /// `eta'` and roll rate, the body's pitch rate.
    pub fn side_work_j(&self, a: &SideLoads, b: &SideLoads, w: [f64; 7], dt_s: f64) -> f64 {
        let [wv, wr, we0, we1, wp0, wp1, wt] = w;
        let (we, wp) = ([we0, we1], [wp0, wp1]);
        let mut work = 0.0;
        for l in [a, b] {
            let u_m_s = l.u_m_s;
            let mut p = l.yaw_n_m * wr - self.body.sprung_mass_kg * u_m_s * l.r_rad_s * wv;
            for i in 0..2 {
                let ax = &self.axles[i];
                let va = wv + self.axle_x_m(i) * wr + we[i];
                p += (l.axle_side_n[i] - ax.mass_kg * u_m_s * l.r_rad_s) * va;
                p += l.axle_side_n[i] * ax.wheel_centre_height_m * wp[i];
            }
            p += l.pitch_n_m * wt;
            work += 0.5 * p * dt_s;
        }
        work
    }
}

/// The external lateral loads of a step ([`FullData::side_loads`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SideLoads {
    /// Sideways force of the tyres on each axle, N.
    pub axle_side_n: [f64; 2],
    /// Yaw moment of the tyres' backward components, N m.
    pub yaw_n_m: f64,
    /// The yaw rate of the frame's turning term, rad/s.
    pub r_rad_s: f64,
    /// The forward speed of the frame's turning term, m/s.
    pub u_m_s: f64,
    /// The longitudinal forces' pitch moment on the body, N m.
    pub pitch_n_m: f64,
}
