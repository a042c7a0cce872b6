//! The body's modal skyhook: Karnopp's skyhook (Karnopp, Crosby & Harwood 1974) on each of
//! the body's heave, pitch and roll, through the four struts' valves.
//!
//! ```text
//! v = [z', theta', phi']                  the body's absolute velocities (kinematics' q')
//! Q = -C v,  C = diag(c_z, c_theta, c_phi) the demanded modal force and moments
//! f = -J (J^T J)^-1 C v                   the body force at each corner (at the wheel)
//! ```
//!
//! `J` has the four corners' body rows `J_k = [1, -x_k, y_k]`; `f` is the least-norm set of
//! corner forces whose generalised force is exactly `Q` (`J^T f = Q`), so one mode's damping
//! does not leak into another's. With `C = c J^T J` the split is every corner's own skyhook
//! `-c J_k v`: the corner law is the special case of equal corners. The gains:
//!
//! ```text
//! c_z     = sum_k c_sky,k                          (the corners' skyhook gains, sky_zeta)
//! c_theta = 2 zeta_theta sqrt(K_theta I_y),        K_theta = sum_k k_s,k x_k^2
//! c_phi   = 2 zeta_phi sqrt(K_phi I_phi),          K_phi   = sum_k k_s,k y_k^2
//! ```
//!
//! with `k_s,k` each corner's rate at the wheel at ride height ([`Gains`]) and `I_phi = I_x +
//! m_s h'^2` the body's roll inertia about its roll axis (as in [`super::modes`]). Each corner's
//! force is tracked through its valve map like the corner skyhook's: a valve only dissipates,
//! so where `f_k` and the strut's velocity disagree the low current is the nearest it gets.

use super::kinematics::{FullData, DOF};
use crate::control::{ControlParams, Gains};
use crate::error::VehicleError;
use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

/// The modal skyhook's gains and what they were scaled by.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct ModalGains {
    /// Heave skyhook `c_z`, N s/m.
    pub heave_n_s_m: f64,
    /// Pitch skyhook `c_theta`, N m s/rad.
    pub pitch_n_m_s_rad: f64,
    /// Roll skyhook `c_phi`, N m s/rad.
    pub roll_n_m_s_rad: f64,
    /// The struts' pitch stiffness `K_theta` at ride height, N m/rad (`None` when no ratio
    /// needed it).
    pub pitch_stiffness_n_m_rad: Option<f64>,
    /// The struts' roll stiffness `K_phi` at ride height, N m/rad.
    pub roll_stiffness_n_m_rad: Option<f64>,
}

/// The modal skyhook of one vehicle: its gains and the split of modal forces to corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalSkyhook {
    /// The gains.
    pub gains: ModalGains,
    /// `J (J^T J)^-1`, one row per corner.
    split: [[f64; 3]; 4],
}

impl ModalSkyhook {
    /// The modal skyhook of `data` under `p`, whose corners' gains are `corners` (the heave
    /// gain is their skyhook gains' sum; the corners' rates scale the pitch and roll ratios).
    pub fn new(
        data: &FullData,
        p: &ControlParams,
        corners: &[Gains; 4],
    ) -> Result<Self, VehicleError> {
        let rows: [[f64; 3]; 4] = std::array::from_fn(|k| data.body_row(k));
        let jtj = Matrix3::from_fn(|i, j| rows.iter().map(|r| r[i] * r[j]).sum::<f64>());
        let inv = jtj.try_inverse().ok_or_else(|| {
            VehicleError::Other(
                "the struts' positions do not span heave, pitch and roll: no modal skyhook".into(),
            )
        })?;
        let split = rows.map(|r| {
            let s = inv * Vector3::from(r);
            [s[0], s[1], s[2]]
        });
        let rates: Option<Vec<f64>> = corners.iter().map(|g| g.suspension_rate_n_m).collect();
        let stiffness = |arm: &dyn Fn(usize) -> f64| {
            rates
                .as_ref()
                .map(|k| (0..4).map(|c| k[c] * arm(c) * arm(c)).sum::<f64>())
        };
        let k_theta = stiffness(&|c| data.axle_x_m(c / 2));
        let k_phi = stiffness(&|c| data.strut_y_m(c));
        let b = &data.body;
        let hp = data.roll_arm_m();
        let i_phi = b.roll_inertia_kg_m2 + b.sprung_mass_kg * hp * hp;
        let pick = |given: f64, zeta: f64, k: Option<f64>, inertia: f64, name: &str| {
            if given > 0.0 {
                Ok(given)
            } else {
                match k {
                    Some(k) if k.is_finite() && k > 0.0 => Ok(2.0 * zeta * (k * inertia).sqrt()),
                    _ => Err(VehicleError::Other(format!(
                        "the struts' {name} stiffness at ride height is not positive: give {}.{name}_sky_n_m_s_rad in N m s/rad",
                        crate::control::SECTION
                    ))),
                }
            }
        };
        let gains = ModalGains {
            heave_n_s_m: corners.iter().map(|g| g.sky_n_s_m).sum(),
            pitch_n_m_s_rad: pick(
                p.pitch_sky_n_m_s_rad,
                p.pitch_sky_zeta,
                k_theta,
                b.pitch_inertia_kg_m2,
                "pitch",
            )?,
            roll_n_m_s_rad: pick(p.roll_sky_n_m_s_rad, p.roll_sky_zeta, k_phi, i_phi, "roll")?,
            pitch_stiffness_n_m_rad: k_theta,
            roll_stiffness_n_m_rad: k_phi,
        };
        Ok(Self { gains, split })
    }

    /// The body force demanded at each corner, at the wheel, N (up positive), for the
    /// vehicle's velocities `qd`.
    pub fn forces(&self, qd: &[f64; DOF]) -> [f64; 4] {
        let g = &self.gains;
        let q = [
            -g.heave_n_s_m * qd[0],
            -g.pitch_n_m_s_rad * qd[1],
            -g.roll_n_m_s_rad * qd[2],
        ];
        self.split.map(|s| s[0] * q[0] + s[1] * q[1] + s[2] * q[2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::full::config::FullConfig;

    fn data() -> FullData {
        FullConfig::default().data()
    }

    fn skyhook(c: [f64; 3]) -> ModalSkyhook {
        let p = ControlParams {
            pitch_sky_n_m_s_rad: c[1],
            roll_sky_n_m_s_rad: c[2],
            ..Default::default()
        };
        let corner = Gains {
            sky_n_s_m: c[0] / 4.0,
            ..Default::default()
        };
        ModalSkyhook::new(&data(), &p, &[corner; 4]).unwrap()
    }

    #[test]
    fn the_corner_forces_give_exactly_the_demanded_modal_force_and_moments() {
        let d = data();
        let c = [6000.0, 9000.0, 7000.0];
        let sky = skyhook(c);
        for v in [
            [0.1, 0.0, 0.0],
            [0.0, 0.2, 0.0],
            [0.0, 0.0, -0.3],
            [0.05, -0.1, 0.2],
        ] {
            let mut qd = [0.0; DOF];
            qd[..3].copy_from_slice(&v);
            qd[3] = 0.7; // the axles' motion is not the body's
            let f = sky.forces(&qd);
            for (i, ci) in c.iter().enumerate() {
                let q: f64 = (0..4).map(|k| d.body_row(k)[i] * f[k]).sum();
                assert!(
                    (q + ci * v[i]).abs() < 1e-9 * ci,
                    "mode {i}: {q} against {}",
                    -ci * v[i]
                );
            }
        }
    }

    #[test]
    fn with_the_corners_own_modal_gains_it_is_each_corners_skyhook() {
        // C = c J^T J: f_k = -c J_k v
        let d = data();
        let c = 2500.0;
        let rows: Vec<[f64; 3]> = (0..4).map(|k| d.body_row(k)).collect();
        let jtj = |i: usize, j: usize| c * rows.iter().map(|r| r[i] * r[j]).sum::<f64>();
        // roll is its own block of J^T J (the struts symmetric about the centre line), so a
        // diagonal C matches c J^T J there
        let sky = skyhook([jtj(0, 0), jtj(1, 1), jtj(2, 2)]);
        let mut qd = [0.0; DOF];
        qd[2] = 0.4;
        let f = sky.forces(&qd);
        for k in 0..4 {
            let own = -c * rows[k][2] * 0.4;
            assert!(
                (f[k] - own).abs() < 1e-9 * c,
                "corner {k}: {} against {own}",
                f[k]
            );
        }
    }
}
