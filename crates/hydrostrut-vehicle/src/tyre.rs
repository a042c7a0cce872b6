//! The tyre: a vertical spring and damper in point contact (or on the enveloped road) that
//! pushes only while it touches the road, and never pulls:
//!
//! ```text
//! F_t = max(0, k_t d + c_t d')  for d > 0,   F_t = 0  for d <= 0
//! d = z_r - z_u + d_0,   d_0 = static deflection
//! ```
//!
//! A wheel above the road (`d <= 0`) feels no force however fast it approaches: its damper has
//! nothing to push against. Its elastic energy is `k_t max(d, 0)^2 / 2`; its dissipation the
//! rest of the work done on it: `c_t d'^2` in contact, `-k_t d d'` while it unloads faster than
//! it can follow (`F_t = 0` with `d > 0`), nothing off the ground.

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
    /// Deflection `d`, m (negative while the wheel is above the road).
    pub deflection_m: f64,
    /// `k_t d + c_t d'` in contact, `k_t d` above the road, N: the force the tyre would give if
    /// it could pull (its sign changes at lift-off and touch-down, which the metrics
    /// interpolate).
    pub push_n: f64,
}

/// The tyre's force, energy and dissipation.
#[inline]
pub fn tyre(k: f64, c: f64, d: f64, dd: f64) -> TyreState {
    // off the road only the spring's (negative) reach counts: the sign marks contact
    let push = if d > 0.0 { k * d + c * dd } else { k * d };
    let force_n = push.max(0.0);
    let energy_j = if d > 0.0 { 0.5 * k * d * d } else { 0.0 };
    let dissipation_w = if d <= 0.0 {
        0.0
    } else {
        (force_n - k * d) * dd
    };
    TyreState {
        deflection_m: d,
        force_n,
        energy_j,
        dissipation_w,
        push_n: push,
    }
}

/// The energy the tyre dissipates over a step from `a` to `b`, J: the work done on it,
/// `(F_a + F_b) (d_b - d_a) / 2` (the trapezoidal work the masses' velocity Verlet exchanges
/// with it), less the change of its elastic energy. Exact for the discrete model however the
/// contact changes within the step (touch-down, lift-off, unloading faster than it follows),
/// where the trapezoidal rule on the dissipated power is only first order.
#[inline]
pub fn step_dissipation_j(a: &TyreState, b: &TyreState) -> f64 {
    0.5 * (a.force_n + b.force_n) * (b.deflection_m - a.deflection_m) - (b.energy_j - a.energy_j)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_tension_and_the_work_is_stored_or_dissipated() {
        let (k, c) = (2e5, 300.0);
        assert_eq!(tyre(k, c, -0.01, 1.0).force_n, 0.0);
        assert_eq!(tyre(k, c, 0.001, -10.0).force_n, 0.0);
        // above the road, approaching fast: still no force (the damper touches nothing)
        assert_eq!(tyre(k, c, -0.005, 10.0).force_n, 0.0);
        assert!(tyre(k, c, -0.005, 10.0).push_n < 0.0);
        // in contact: F d' = dE/dt + D
        for (d, dd) in [(0.01, 0.3), (0.02, -0.2), (0.001, -10.0)] {
            let s = tyre(k, c, d, dd);
            let de_dt = k * d * dd;
            assert!((s.force_n * dd - de_dt - s.dissipation_w).abs() < 1e-9);
            assert!(s.dissipation_w >= 0.0);
        }
    }

    #[test]
    fn a_step_dissipates_the_work_less_the_stored_change() {
        let (k, c) = (2e5, 300.0);
        // a linear spring alone dissipates nothing over any step in contact
        let (a, b) = (tyre(k, 0.0, 0.01, 0.0), tyre(k, 0.0, 0.02, 0.0));
        assert!(step_dissipation_j(&a, &b).abs() < 1e-12);
        // with damping at a steady rate: c d'^2 dt
        let (dd, dt) = (0.5, 1e-3);
        let (a, b) = (tyre(k, c, 0.01, dd), tyre(k, c, 0.01 + dd * dt, dd));
        assert!((step_dissipation_j(&a, &b) - c * dd * dd * dt).abs() < 1e-12);
        // touching down from above: the work done after contact, never negative
        let (a, b) = (tyre(k, c, -0.001, 1.0), tyre(k, c, 0.001, 1.0));
        assert!(step_dissipation_j(&a, &b) >= 0.0);
    }
}
