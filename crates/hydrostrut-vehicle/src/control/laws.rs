//! The control laws: what each demands from one measurement of the corner.
//!
//! With the strut force `F` (its sign convention) acting on the body as `-r F` and on the
//! wheel as `r F`, a reference damper becomes a demanded strut damping force:
//!
//! ```text
//! skyhook     F = c_sky z_s' / r                 (body force -c_sky z_s')
//! groundhook  F = -c_gnd z_u' / r                (wheel force -c_gnd z_u')
//! hybrid      F = alpha F_sky + (1 - alpha) F_gnd
//! ```
//!
//! tracked through the valve map ([`super::tracking`]). The on-off laws choose between the low
//! and high damping currents: skyhook on-off high when `z_s' (z_s' - z_u') > 0` (Karnopp
//! 1974), the acceleration-driven damper high when `z_s'' (z_s' - z_u') > 0` (Savaresi et al.
//! 2005). The modal skyhook tracks the body force its vehicle demands at the corner
//! (`F = -f_k / r`, [`crate::full::modal_skyhook`]), the corner's skyhook on a quarter car.
//! The 4S4 switch goes to handling mode (its spring state, the high current) when
//! `|signal|` rises above `handling_on` and back to ride mode (the configured spring state,
//! the low current) when it falls below `handling_off`.

use super::{ControlParams, ControllerKind, SpringState};

/// What a law sees of the corner at a sample (ideal sensors).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measurement {
    /// Time, s.
    pub time_s: f64,
    /// Body velocity `z_s'`, m/s (up positive).
    pub body_m_s: f64,
    /// Body acceleration `z_s''`, m/s2.
    pub body_m_s2: f64,
    /// Wheel velocity `z_u'`, m/s.
    pub wheel_m_s: f64,
    /// Strut velocity, m/s (negative in compression).
    pub strut_m_s: f64,
    /// Motion ratio `r`.
    pub motion_ratio: f64,
    /// The handling signal (lateral acceleration, for example).
    pub handling: f64,
    /// The body force a vehicle-level law demands at this corner, at the wheel, N (up
    /// positive; `None` on a quarter car).
    pub vehicle_force_n: Option<f64>,
}

/// What a law asks of the valves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Demand {
    /// Damping currents `i_d` of valves 1 and 2, A.
    Currents([f64; 2]),
    /// A strut damping force, N (strut sign convention).
    Force(f64),
}

/// The spring state and demand of the law `p` for `m`; `handling` is the switch's mode.
pub fn demand(p: &ControlParams, m: &Measurement, handling: &mut bool) -> (SpringState, Demand) {
    let (lo, hi) = (p.low_current_a, p.high_current_a);
    let r = m.motion_ratio;
    let sky = p.sky_n_s_m * m.body_m_s / r;
    let ground = -p.ground_n_s_m * m.wheel_m_s / r;
    let relative = m.body_m_s - m.wheel_m_s;
    let on_off = |on: bool| Demand::Currents(if on { [hi; 2] } else { [lo; 2] });
    let spring = p.spring_state;
    match p.kind {
        ControllerKind::Passive | ControllerKind::FailSafe => (spring, Demand::Currents([lo; 2])),
        ControllerKind::Skyhook => (spring, Demand::Force(sky)),
        ControllerKind::ModalSkyhook => (
            spring,
            Demand::Force(m.vehicle_force_n.map_or(sky, |f| -f / r)),
        ),
        ControllerKind::Groundhook => (spring, Demand::Force(ground)),
        ControllerKind::Hybrid => (
            spring,
            Demand::Force(p.hybrid_alpha * sky + (1.0 - p.hybrid_alpha) * ground),
        ),
        ControllerKind::SkyhookOnOff => (spring, on_off(m.body_m_s * relative > 0.0)),
        ControllerKind::Add => (spring, on_off(m.body_m_s2 * relative > 0.0)),
        ControllerKind::Switch => {
            let s = m.handling.abs();
            if s > p.handling_on {
                *handling = true;
            } else if s < p.handling_off {
                *handling = false;
            }
            if *handling {
                (p.handling_spring_state, Demand::Currents([hi; 2]))
            } else {
                (spring, Demand::Currents([lo; 2]))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn laws_follow_their_definitions() {
        let mut p = ControlParams::default();
        let m = Measurement {
            body_m_s: 0.2,
            body_m_s2: -1.0,
            wheel_m_s: -0.1,
            motion_ratio: 0.8,
            ..Default::default()
        };
        let mut h = false;
        p.kind = ControllerKind::Skyhook;
        assert_eq!(
            demand(&p, &m, &mut h).1,
            Demand::Force(p.sky_n_s_m * 0.2 / 0.8)
        );
        p.sky_n_s_m = 3000.0;
        p.kind = ControllerKind::ModalSkyhook; // a quarter car: the corner's skyhook
        assert_eq!(demand(&p, &m, &mut h).1, Demand::Force(3000.0 * 0.2 / 0.8));
        let asked = Measurement {
            vehicle_force_n: Some(-400.0),
            ..m
        };
        // the body pushed down by 400 N at the wheel: the strut pulls, 500 N in extension
        assert_eq!(demand(&p, &asked, &mut h).1, Demand::Force(500.0));
        p.kind = ControllerKind::SkyhookOnOff;
        assert_eq!(
            demand(&p, &m, &mut h).1,
            Demand::Currents([p.high_current_a; 2])
        );
        p.kind = ControllerKind::Add; // z_s'' (z_s' - z_u') < 0: low
        assert_eq!(
            demand(&p, &m, &mut h).1,
            Demand::Currents([p.low_current_a; 2])
        );
        p.kind = ControllerKind::Switch;
        let at = |s: f64, h: &mut bool| demand(&p, &Measurement { handling: s, ..m }, h).0;
        assert_eq!(at(2.5, &mut h), SpringState::Both);
        assert_eq!(at(-3.5, &mut h), p.handling_spring_state);
        assert_eq!(
            at(2.5, &mut h),
            p.handling_spring_state,
            "hysteresis holds the mode"
        );
        assert_eq!(at(1.5, &mut h), SpringState::Both);
    }
}
