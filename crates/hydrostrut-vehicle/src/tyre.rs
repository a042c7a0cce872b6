//! The tyre: a vertical spring and damper in point contact (or on the enveloped road) that
//! pushes and never pulls:
//!
//! ```text
//! F_t = max(0, k_t d + c_t d'),   d = z_r - z_u + d_0,   d_0 = static deflection
//! ```
//!
//! Its elastic energy is `k_t max(d, 0)^2 / 2`; its dissipation the rest of the work done on
//! it: `c_t d'^2` in contact, `-k_t d d'` while it unloads faster than it can follow
//! (`F_t = 0` with `d > 0`), nothing off the ground.

/// Force, elastic energy and dissipated power of the tyre at deflection `d` (m) and rate `dd`
/// (m/s) with stiffness `k` (N/m) and damping `c` (N s/m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TyreState {
    /// Vertical force on the wheel, N (never negative).
    pub force_n: f64,
    /// Elastic energy, J.
    pub energy_j: f64,
    /// Dissipated power, W.
    pub dissipation_w: f64,
    /// `k_t d + c_t d'`, N: the force the tyre would give if it could pull (its sign changes
    /// at lift-off and touch-down, which the metrics interpolate).
    pub push_n: f64,
}

/// The tyre's force, energy and dissipation.
#[inline]
pub fn tyre(k: f64, c: f64, d: f64, dd: f64) -> TyreState {
    let push = k * d + c * dd;
    let force_n = push.max(0.0);
    let energy_j = if d > 0.0 { 0.5 * k * d * d } else { 0.0 };
    let dissipation_w = if d <= 0.0 {
        0.0
    } else {
        (force_n - k * d) * dd
    };
    TyreState {
        force_n,
        energy_j,
        dissipation_w,
        push_n: push,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_tension_and_the_work_is_stored_or_dissipated() {
        let (k, c) = (2e5, 300.0);
        assert_eq!(tyre(k, c, -0.01, 1.0).force_n, 0.0);
        assert_eq!(tyre(k, c, 0.001, -10.0).force_n, 0.0);
        // in contact: F d' = dE/dt + D
        for (d, dd) in [(0.01, 0.3), (0.02, -0.2), (0.001, -10.0)] {
            let s = tyre(k, c, d, dd);
            let de_dt = k * d * dd;
            assert!((s.force_n * dd - de_dt - s.dissipation_w).abs() < 1e-9);
            assert!(s.dissipation_w >= 0.0);
        }
    }
}
