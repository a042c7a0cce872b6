//! The full vehicle's data and kinematics (ISO 8855 axes: `x` forward, `y` left, `z` up;
//! roll positive when the left side rises, pitch positive nose down; small angles):
//!
//! ```text
//! q = [z, theta, phi, z_f, phi_f, z_r, phi_r],   M = diag(m_s, I_y, I_x, m_f, I_f, m_r, I_r)
//! body point of corner k:  p_b = z - x_k theta + y_k phi     (x_k = a front, -b rear; y_k = +-s/2)
//! axle point of corner k:  p_a = z_a + y_k phi_a
//! strut travel:            u_k = r (p_b - p_a)
//! wheel j of axle i:       w_j = z_a + y_j phi_a             (y_j = +-T/2)
//! Q = Q_gravity - sum_k r F_k J_b,k + sum_k r F_k J_a,k + sum_j F_t,j J_t,j + Q_bar
//! ```
//!
//! A force's generalised force is its kinematic row transposed times it.

use super::params::{AxleParams, BodyParams};
use super::side_tyre::SideTyre;
use crate::params::{StrokeParams, TyreParams};

/// Number of generalised coordinates.
pub const DOF: usize = 7;
/// Corners, in the order front left, front right, rear left, rear right.
pub const CORNERS: [&str; 4] = ["front_left", "front_right", "rear_left", "rear_right"];

/// The vehicle's data as the model reads it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullData {
    /// The body.
    pub body: BodyParams,
    /// Front and rear axle.
    pub axles: [AxleParams; 2],
    /// The tyres (all four alike).
    pub tyre: TyreParams,
    /// Ride height and stops (all four corners alike).
    pub stroke: StrokeParams,
    /// Strut travel per travel of the body point over the axle point.
    pub motion_ratio: f64,
    /// The tyres' side force law.
    pub side_tyre: SideTyre,
    /// The drive and brakes of a driven run.
    pub drive: super::params::DriveParams,
}

impl FullData {
    /// Mass matrix diagonal `M`.
    pub fn masses(&self) -> [f64; DOF] {
        let (b, [f, r]) = (&self.body, &self.axles);
        [
            b.sprung_mass_kg,
            b.pitch_inertia_kg_m2,
            b.roll_inertia_kg_m2,
            f.mass_kg,
            f.roll_inertia_kg_m2,
            r.mass_kg,
            r.roll_inertia_kg_m2,
        ]
    }

    /// Longitudinal position `x_k` of axle `i` (0 front, 1 rear) from the centre of gravity, m.
    pub fn axle_x_m(&self, i: usize) -> f64 {
        let b = &self.body;
        if i == 0 {
            b.cg_to_front_axle_m
        } else {
            b.cg_to_front_axle_m - b.wheelbase_m
        }
    }

    /// Lateral position of the strut of corner `k`, m (left positive).
    pub fn strut_y_m(&self, k: usize) -> f64 {
        side(k) * 0.5 * self.axles[k / 2].strut_spacing_m
    }

    /// Lateral position of the wheel of corner `k`, m (left positive).
    pub fn wheel_y_m(&self, k: usize) -> f64 {
        side(k) * 0.5 * self.axles[k / 2].track_m
    }

    /// The sprung mass the strut of corner `k` carries at rest, kg: the body's weight split
    /// between the axles by the lever rule, half to each side.
    pub fn corner_sprung_mass_kg(&self, k: usize) -> f64 {
        let b = &self.body;
        let a = b.cg_to_front_axle_m;
        let share = if k < 2 {
            (b.wheelbase_m - a) / b.wheelbase_m
        } else {
            a / b.wheelbase_m
        };
        0.5 * b.sprung_mass_kg * share
    }

    /// The quarter car of corner `k` (its static load, half its axle, the tyre and stroke).
    pub fn corner_data(&self, k: usize) -> crate::quarter_car::CornerData {
        crate::quarter_car::CornerData {
            corner: crate::params::CornerParams {
                sprung_mass_kg: self.corner_sprung_mass_kg(k),
                unsprung_mass_kg: 0.5 * self.axles[k / 2].mass_kg,
                motion_ratio: self.motion_ratio,
                gravity_m_s2: self.body.gravity_m_s2,
            },
            tyre: self.tyre,
            stroke: self.stroke,
        }
    }

    /// The body row `J_b,k` (heave, pitch, roll) of corner `k`.
    pub fn body_row(&self, k: usize) -> [f64; 3] {
        [1.0, -self.axle_x_m(k / 2), self.strut_y_m(k)]
    }

    /// The body point over corner `k`'s strut, `p_b = z - x_k theta + y_k phi`, of the
    /// coordinates (or their rates) `x` (the body's three first).
    pub fn body_point(&self, k: usize, x: &[f64]) -> f64 {
        let jb = self.body_row(k);
        jb[0] * x[0] + jb[1] * x[1] + jb[2] * x[2]
    }

    /// The axle point under corner `k`'s strut, `p_a = z_a + y_k phi_a`, of the coordinates
    /// (or their rates) `x` (all seven).
    pub fn axle_point(&self, k: usize, x: &[f64]) -> f64 {
        let i = 3 + 2 * (k / 2);
        x[i] + self.strut_y_m(k) * x[i + 1]
    }

    /// Strut travel of every corner at coordinates `q` from rest, m (negative in compression).
    pub fn travel(&self, q: &[f64; DOF]) -> [f64; 4] {
        std::array::from_fn(|k| self.motion_ratio * (self.body_point(k, q) - self.axle_point(k, q)))
    }

    /// Height of every wheel at coordinates `q` from rest, m.
    pub fn wheel_height(&self, q: &[f64; DOF]) -> [f64; 4] {
        std::array::from_fn(|k| {
            let i = 3 + 2 * (k / 2);
            q[i] + self.wheel_y_m(k) * q[i + 1]
        })
    }

    /// The generalised forces of strut forces `f` (N, strut convention), tyre forces `ft` (N,
    /// up on the wheel), gravity (with the weight's moment `m_s g h' phi` about the roll axis)
    /// and the anti-roll bars at coordinates `q`.
    pub fn generalised(&self, q: &[f64; DOF], f: &[f64; 4], ft: &[f64; 4]) -> [f64; DOF] {
        let g = self.body.gravity_m_s2;
        let r = self.motion_ratio;
        let mut out = [0.0; DOF];
        out[0] = -self.body.sprung_mass_kg * g;
        out[2] = self.roll_weight_moment_n_m(q[2]);
        for i in 0..2 {
            out[3 + 2 * i] = -self.axles[i].mass_kg * g;
            let bar = self.axles[i].anti_roll_n_m_rad * (q[2] - q[4 + 2 * i]);
            out[2] -= bar;
            out[4 + 2 * i] += bar;
        }
        for k in 0..4 {
            let jb = self.body_row(k);
            for (o, j) in out[..3].iter_mut().zip(jb) {
                *o -= r * f[k] * j;
            }
            let i = 3 + 2 * (k / 2);
            out[i] += r * f[k] + ft[k];
            out[i + 1] += r * f[k] * self.strut_y_m(k) + ft[k] * self.wheel_y_m(k);
        }
        out
    }
}

/// `+1` for a left corner, `-1` for a right one.
fn side(k: usize) -> f64 {
    if k % 2 == 0 {
        1.0
    } else {
        -1.0
    }
}
