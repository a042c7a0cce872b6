//! The longitudinal slip that delivers a demanded longitudinal force, for a wheel whose spin is
//! taken as quasi-steady (its slip settles within `I_w V / (R^2 K_x)`, a few milliseconds at
//! road speeds, far below the body's periods):
//!
//! ```text
//! find kappa in [0, kappa_pk] (driving) or [-kappa_pk, 0] (braking) with
//!     F_x(kappa, alpha, F_z) = G_x,alpha(kappa) F_x0(kappa) = F_demand
//! kappa_pk: the pure-slip peak, B_x (kappa_pk + S_Hx) = y*,  (1 - E_x) y* + E_x atan(y*) = tan(pi / (2 C_x))
//! ```
//!
//! `F_x` rises monotonically with `|kappa|` up to the pure peak (`F_x0` rises and the weighting
//! `G_x,alpha` grows towards 1 as `B_x,alpha` falls), so the root is bracketed and found by the
//! Illinois method. A demand beyond what the tyre gives at its peak is a physical limit, not an
//! error: the wheel runs at the peak's slip and delivers the peak's force (the combined peak may
//! lie a little beyond the pure one; the pure peak is the limit taken). The side force then
//! follows from the same slip through `G_y,kappa` (Pacejka 2006, eqs. 4.E50-4.E67).

use super::coefficients::MfParams;
use super::forces::TyreForces;

/// Slip beyond which no peak is sought (a shape factor `C_x <= 1` rises for ever), -.
const KAPPA_CAP: f64 = 1.0;

impl MfParams {
    /// The pure-slip peak's slip `kappa_pk > 0` on the driving (`sign = 1`) or braking
    /// (`sign = -1`) side at load `fz_n`, as a magnitude.
    pub fn peak_slip(&self, sign: f64, fz_n: f64) -> f64 {
        let dfz = (fz_n - self.fnomin) / self.fnomin;
        let c = self.pcx1;
        let d = (self.pdx1 + self.pdx2 * dfz) * fz_n;
        if c <= 1.0 || c * d == 0.0 {
            return KAPPA_CAP;
        }
        let b = self.slip_stiffness_n(fz_n) / (c * d);
        let e = ((self.pex1 + self.pex2 * dfz + self.pex3 * dfz * dfz) * (1.0 - self.pex4 * sign))
            .min(1.0);
        let target = (std::f64::consts::FRAC_PI_2 / c).tan();
        let g = |y: f64| (1.0 - e) * y + e * y.atan();
        // g rises monotonically for E < 1 (g' = 1 - E y^2 / (1 + y^2)); bracket and bisect
        let (mut lo, mut hi) = (0.0, 1.0);
        while g(hi) < target && hi < 1e12 {
            lo = hi;
            hi *= 2.0;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if g(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let shift = self.phx1 + self.phx2 * dfz;
        let k = (0.5 * (lo + hi)) / b.abs() - sign * shift;
        if k.is_finite() && k > 0.0 {
            k.min(KAPPA_CAP)
        } else {
            KAPPA_CAP
        }
    }

    /// The slip `kappa` and the forces with which the tyre at slip angle `alpha_rad` and load
    /// `fz_n` delivers the longitudinal force `fx_demand_n` (positive: driving), or its peak if
    /// it cannot. No load, no force.
    pub fn deliver(&self, fx_demand_n: f64, alpha_rad: f64, fz_n: f64) -> (f64, TyreForces) {
        if fz_n <= 0.0 {
            return (0.0, TyreForces::default());
        }
        let sign = if fx_demand_n >= 0.0 { 1.0 } else { -1.0 };
        let f = |k: f64| self.forces(k, alpha_rad, fz_n);
        let edge = sign * self.peak_slip(sign, fz_n);
        let at_edge = f(edge);
        if sign * (at_edge.fx_n - fx_demand_n) <= 0.0 {
            return (edge, at_edge);
        }
        let at_zero = f(0.0);
        if sign * (at_zero.fx_n - fx_demand_n) >= 0.0 {
            return (0.0, at_zero);
        }
        // Illinois on [0, edge]: r(0) < 0 < r(edge) in the demand's direction
        let (mut a, mut ra) = (0.0, sign * (at_zero.fx_n - fx_demand_n));
        let (mut b, mut rb) = (edge, sign * (at_edge.fx_n - fx_demand_n));
        let tol = 1e-9 * fz_n;
        let mut best = (b, at_edge);
        let mut side = 0;
        for _ in 0..100 {
            let k = (a * rb - b * ra) / (rb - ra);
            let t = f(k);
            let r = sign * (t.fx_n - fx_demand_n);
            best = (k, t);
            if r.abs() <= tol || (b - a).abs() <= 1e-15 {
                break;
            }
            if r > 0.0 {
                b = k;
                rb = r;
                if side == 1 {
                    ra *= 0.5;
                }
                side = 1;
            } else {
                a = k;
                ra = r;
                if side == -1 {
                    rb *= 0.5;
                }
                side = -1;
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_peak_slip_is_where_the_pure_force_stops_rising() {
        let p = MfParams::default();
        for fz in [1500.0, 5600.0, 12000.0] {
            for sign in [1.0, -1.0] {
                let k = sign * p.peak_slip(sign, fz);
                let f = |x: f64| sign * p.pure_longitudinal_n(x, fz);
                let h = 1e-4 * k.abs();
                assert!(f(k) >= f(k - h) && f(k) >= f(k + h), "{fz} N, {sign}: {k}");
                assert!(f(k) > 0.8 * p.pdx1 * fz, "{fz} N: peak {} N", f(k));
            }
        }
    }

    #[test]
    fn a_demand_within_the_grip_is_delivered_and_one_beyond_it_gives_the_peak() {
        let p = MfParams::default();
        let fz = 5600.0;
        for alpha in [0.0, 0.03, -0.08] {
            for demand in [-3000.0, -100.0, 50.0, 2500.0] {
                let (k, t) = p.deliver(demand, alpha, fz);
                assert!(
                    (t.fx_n - demand).abs() <= 1e-6 * fz,
                    "{alpha} {demand}: {t:?}"
                );
                assert_eq!(t, p.forces(k, alpha, fz));
                // driving or braking takes side force away (combined slip)
                let pure = p.forces(0.0, alpha, fz).fy_n;
                assert!(t.fy_n.abs() <= pure.abs() + 1e-9, "{alpha} {demand}");
            }
            let (k, t) = p.deliver(1e6, alpha, fz);
            assert_eq!(k, p.peak_slip(1.0, fz));
            assert!(t.fx_n < 1e6 && t.fx_n > 0.5 * p.pdx1 * fz);
        }
        assert_eq!(p.deliver(1000.0, 0.1, 0.0), (0.0, TyreForces::default()));
    }
}
