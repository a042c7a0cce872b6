//! Reference-damper gains that scale with the corner: a damping ratio of the mode each law
//! damps, turned into N s/m for the corner that runs.
//!
//! ```text
//! c_sky = 2 zeta_sky sqrt(k_s M)            body mode (sprung mass M on the suspension)
//! c_gnd = 2 zeta_gnd sqrt((k_s + k_t) m)    wheel mode (unsprung mass m between both rates)
//! ```
//!
//! with `k_s = r^2 k` the suspension's dynamic rate at the wheel at ride height in the law's
//! spring state ([`crate::suspension::dynamic_rate`]) and `k_t` the tyre's rate. These are
//! the undamped modes' critical dampings of the two-mass corner taken apart (Gillespie,
//! *Fundamentals of Vehicle Dynamics*, 1992, ch. 6). A gain given in N s/m (above 0) is used
//! as it is.

use super::{ControlParams, ControllerKind};
use crate::error::VehicleError;
use crate::quarter_car::QuarterCar;
use crate::suspension::Suspension;
use serde::Serialize;

/// The reference-damper gains a run used, and what they were scaled by.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Gains {
    /// Skyhook damping `c_sky` at the wheel, N s/m.
    pub sky_n_s_m: f64,
    /// Groundhook damping `c_gnd` at the wheel, N s/m.
    pub ground_n_s_m: f64,
    /// Suspension rate at the wheel `k_s`, N/m (`None` when no gain needed it).
    pub suspension_rate_n_m: Option<f64>,
    /// Body mode's critical damping `2 sqrt(k_s M)`, N s/m.
    pub body_critical_n_s_m: Option<f64>,
    /// Wheel mode's critical damping `2 sqrt((k_s + k_t) m)`, N s/m.
    pub wheel_critical_n_s_m: Option<f64>,
}

impl Gains {
    /// Whether the law `kind` uses the reference dampers.
    pub fn used_by(kind: ControllerKind) -> bool {
        matches!(
            kind,
            ControllerKind::Skyhook
                | ControllerKind::Groundhook
                | ControllerKind::Hybrid
                | ControllerKind::ModalSkyhook
        )
    }

    /// The gains of `p` on `car`, whose element starts with the physical currents `open_a`
    /// and holds the law's first command `current_a` (its spring state). The rate is
    /// measured only when a law that uses the reference dampers has a gain given as a ratio.
    pub fn scaled<S: Suspension>(
        p: &ControlParams,
        car: &QuarterCar<S>,
        open_a: [f64; 2],
        current_a: [f64; 2],
    ) -> Result<Self, VehicleError> {
        let modal = p.kind == ControllerKind::ModalSkyhook
            && (p.roll_sky_n_m_s_rad == 0.0 || p.pitch_sky_n_m_s_rad == 0.0);
        let ratio = Self::used_by(p.kind) && (p.sky_n_s_m == 0.0 || p.ground_n_s_m == 0.0 || modal);
        let c = &car.data.corner;
        let k_s = if ratio {
            let x = car.offset_m + car.ride_height_m();
            let k = crate::suspension::dynamic_rate(&car.element, x, open_a, current_a)
                .map_err(|error| VehicleError::Step { time_s: 0.0, error })?;
            let k_s = c.motion_ratio * c.motion_ratio * k;
            if !(k_s.is_finite() && k_s > 0.0) {
                return Err(VehicleError::Other(format!(
                    "the suspension's rate at ride height is {k_s:e} N/m: the controller's gains cannot be scaled by it (give {}.{} and {}.{} in N s/m)",
                    super::SECTION,
                    ControlParams::KEYS.sky_n_s_m,
                    super::SECTION,
                    ControlParams::KEYS.ground_n_s_m
                )));
            }
            Some(k_s)
        } else {
            None
        };
        let body = k_s.map(|k| 2.0 * (k * c.sprung_mass_kg).sqrt());
        let wheel =
            k_s.map(|k| 2.0 * ((k + car.data.tyre.stiffness_n_m) * c.unsprung_mass_kg).sqrt());
        let pick = |given: f64, zeta: f64, critical: Option<f64>| {
            if given > 0.0 {
                given
            } else {
                critical.map_or(0.0, |c| zeta * c)
            }
        };
        Ok(Self {
            sky_n_s_m: pick(p.sky_n_s_m, p.sky_zeta, body),
            ground_n_s_m: pick(p.ground_n_s_m, p.ground_zeta, wheel),
            suspension_rate_n_m: k_s,
            body_critical_n_s_m: body,
            wheel_critical_n_s_m: wheel,
        })
    }

    /// `p` with these gains in N s/m.
    pub fn apply(&self, mut p: ControlParams) -> ControlParams {
        p.sky_n_s_m = self.sky_n_s_m;
        p.ground_n_s_m = self.ground_n_s_m;
        p
    }

    /// One line for a person: the gains and how they were scaled, for the law `kind`.
    pub fn describe(&self, kind: ControllerKind) -> Option<String> {
        if !Self::used_by(kind) {
            return None;
        }
        let part = |name: &str, c: f64, critical: Option<f64>, mode: &str| match critical {
            Some(cc) if cc > 0.0 => format!(
                "{name} {c:.0} N s/m ({:.3} of the {mode} mode's critical {cc:.0} N s/m)",
                c / cc
            ),
            _ => format!("{name} {c:.0} N s/m"),
        };
        let sky = part("c_sky", self.sky_n_s_m, self.body_critical_n_s_m, "body");
        let gnd = part(
            "c_gnd",
            self.ground_n_s_m,
            self.wheel_critical_n_s_m,
            "wheel",
        );
        let rate = self.suspension_rate_n_m.map_or(String::new(), |k| {
            format!("; k_s {:.1} kN/m at ride height", k / 1e3)
        });
        Some(match kind {
            ControllerKind::Skyhook | ControllerKind::ModalSkyhook => format!("{sky}{rate}"),
            ControllerKind::Groundhook => format!("{gnd}{rate}"),
            _ => format!("{sky}, {gnd}{rate}"),
        })
    }
}
