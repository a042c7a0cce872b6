//! Progressive bump and rebound stops in the strut: a stop touches when the strut compresses
//! (extends) more than its travel from ride height, and pushes back with
//!
//! ```text
//! F = k_1 d + k_3 d^3 + c d'   (never pulling),   E = k_1 d^2 / 2 + k_3 d^4 / 4
//! ```
//!
//! over its deflection `d`; the force has the strut's sign (the bump stop's is negative). Its
//! dissipation is the work not stored: `(F - k_1 d - k_3 d^3) d'`.

use crate::params::StrokeParams;

/// The stops' force on the strut, their energy and dissipation, and which one touches.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StopState {
    /// Force in the strut's sign convention, N.
    pub force_n: f64,
    /// Elastic energy, J.
    pub energy_j: f64,
    /// Dissipated power, W.
    pub dissipation_w: f64,
    /// `-1` on the bump stop, `1` on the rebound stop, `0` free.
    pub contact: i8,
    /// Slope `dF/dv` of the force at this velocity, N s/m.
    pub slope_n_s_m: f64,
    /// Deflection of the bump stop, m (negative: the clearance left to it).
    pub bump_m: f64,
    /// Deflection of the rebound stop, m (negative: the clearance left to it).
    pub rebound_m: f64,
}

/// The stops at travel `u` from ride height (m, negative in compression) and velocity `v`.
#[inline]
pub fn stops(p: &StrokeParams, u: f64, v: f64) -> StopState {
    let (bump_m, rebound_m) = (-p.bump_travel_m - u, u - p.rebound_travel_m);
    let (d, dd, sign) = if bump_m > 0.0 {
        (bump_m, -v, -1.0)
    } else if rebound_m > 0.0 {
        (rebound_m, v, 1.0)
    } else {
        return StopState {
            bump_m,
            rebound_m,
            ..StopState::default()
        };
    };
    let elastic = p.stop_linear_n_m * d + p.stop_cubic_n_m3 * d * d * d;
    let push_raw = elastic + p.stop_damping_n_s_m * dd;
    let push = push_raw.max(0.0);
    StopState {
        force_n: sign * push,
        energy_j: 0.5 * p.stop_linear_n_m * d * d + 0.25 * p.stop_cubic_n_m3 * d.powi(4),
        dissipation_w: (push - elastic) * dd,
        contact: sign as i8,
        slope_n_s_m: if push_raw > 0.0 {
            p.stop_damping_n_s_m
        } else {
            0.0
        },
        bump_m,
        rebound_m,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stops_push_progressively_and_balance_their_work() {
        let p = StrokeParams::default();
        assert_eq!(stops(&p, 0.0, 1.0).contact, 0);
        let b = stops(&p, -p.bump_travel_m - 0.02, -0.1);
        assert!(b.force_n < 0.0 && b.contact == -1);
        let r = stops(&p, p.rebound_travel_m + 0.02, 0.1);
        assert!(r.force_n > 0.0 && r.contact == 1);
        // progressive: twice the deflection more than twice the elastic force
        let f1 = stops(&p, -p.bump_travel_m - 0.02, 0.0).force_n;
        let f2 = stops(&p, -p.bump_travel_m - 0.04, 0.0).force_n;
        assert!(f2.abs() > 2.2 * f1.abs());
        // the work done on the stop, F v, is stored or dissipated
        let (u, v) = (-p.bump_travel_m - 0.03, -0.4);
        let s = stops(&p, u, v);
        let e = 1e-7;
        let de = (stops(&p, u + e * v, v).energy_j - stops(&p, u - e * v, v).energy_j) / (2.0 * e);
        assert!(s.dissipation_w > 0.0);
        assert!((s.force_n * v - de - s.dissipation_w).abs() < 1e-6 * s.force_n.abs());
    }
}
