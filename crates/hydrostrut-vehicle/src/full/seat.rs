//! ISO 2631-1 at a seat of the full vehicle, every axis: the seat surface's translational
//! accelerations as an accelerometer fixed to the body reads them (the body's motion at the
//! seat's position `(x_s, y_s, h_s)` from the centre of gravity, with gravity's share as the
//! body tilts) and the body's rotational accelerations:
//!
//! ```text
//! a_x = u' - v r - r' y_s - r^2 x_s + h_s theta'' - g theta    (W_d; u' = 0 while held)
//! a_y = (v' + u r) + r' x_s - r^2 y_s - h_s phi'' + g phi      (W_d)
//! a_z = z'' - x_s theta'' + y_s phi''                          (W_k)
//! roll phi'', pitch theta'', yaw r'                            (W_e, rad/s2)
//! ```
//!
//! and the point vibration total value (ISO 2631-1:1997, 8.2.3, comfort, seated): `a_v =
//! sqrt(sum k^2 a_w^2)` with `k = 1` on the seat surface's x, y, z and `k = 0.63, 0.4, 0.2` m/rad
//! on roll, pitch and yaw; and the health-guidance sum with `k_x = k_y = 1.4`, `k_z = 1`
//! (7.2.3).

use super::model::FullOutput;
use crate::vibration::{Vibration, VibrationAccount};
use crate::weighting::Weighting;
use serde::Serialize;

/// Every axis at one seat.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeatVibration {
    /// Fore-aft, `W_d`, m/s2.
    pub longitudinal: Vibration,
    /// Lateral, `W_d`, m/s2.
    pub lateral: Vibration,
    /// Vertical, `W_k`, m/s2.
    pub vertical: Vibration,
    /// Roll, `W_e`, rad/s2.
    pub roll: Vibration,
    /// Pitch, `W_e`, rad/s2.
    pub pitch: Vibration,
    /// Yaw, `W_e`, rad/s2.
    pub yaw: Vibration,
    /// Point vibration total value (comfort, seated: six axes), m/s2.
    pub vector_sum_m_s2: f64,
    /// Health-guidance sum of the seat surface's axes (`k_x = k_y = 1.4`, `k_z = 1`), m/s2.
    pub health_sum_m_s2: f64,
}

/// Accumulates [`SeatVibration`] at one seat.
#[derive(Debug, Clone)]
pub struct SeatAccount {
    at: [f64; 3],
    axes: [VibrationAccount; 6],
}

impl SeatAccount {
    /// An account at `(x, y, h)` from the centre of gravity (forward, left, up), for samples
    /// `dt` (s) apart.
    pub fn new(at: [f64; 3], dt: f64) -> Self {
        let d = |w: Weighting| VibrationAccount::weighted(w, dt);
        Self {
            at,
            axes: [
                d(Weighting::Wd),
                d(Weighting::Wd),
                d(Weighting::Wk),
                d(Weighting::We),
                d(Weighting::We),
                d(Weighting::We),
            ],
        }
    }

    /// The six accelerations at the seat of the step `o` (see the module docs), gravity `g`.
    pub fn accelerations(&self, o: &FullOutput, g: f64) -> [f64; 6] {
        let [x, y, h] = self.at;
        let (q, a) = (&o.q[0], &o.q[2]);
        let l = &o.lateral;
        let (r, rd) = (l.r_rad_s, l.rd_rad_s2);
        [
            l.ud_m_s2 - l.v_m_s * r - rd * y - r * r * x + h * a[1] - g * q[1],
            o.lateral_acceleration_m_s2 + rd * x - r * r * y - h * a[2] + g * q[2],
            o.body_acceleration_at(x, y),
            a[2],
            a[1],
            rd,
        ]
    }

    /// Adds a step (`counted`: inside the metrics window).
    pub fn push(&mut self, o: &FullOutput, g: f64, counted: bool) {
        let a = self.accelerations(o, g);
        for (acc, v) in self.axes.iter_mut().zip(a) {
            acc.push(v, counted);
        }
    }

    /// The measures so far.
    pub fn vibration(&self) -> SeatVibration {
        let v: [Vibration; 6] = std::array::from_fn(|i| self.axes[i].vibration());
        let k = [1.0, 1.0, 1.0, 0.63, 0.4, 0.2];
        let sum = |k: &[f64]| {
            k.iter()
                .zip(&v)
                .map(|(k, v)| (k * v.weighted_rms_m_s2).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        SeatVibration {
            longitudinal: v[0],
            lateral: v[1],
            vertical: v[2],
            roll: v[3],
            pitch: v[4],
            yaw: v[5],
            vector_sum_m_s2: sum(&k),
            health_sum_m_s2: sum(&[1.4, 1.4, 1.0]),
        }
    }
}
