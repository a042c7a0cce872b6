//! The linear two-degree-of-freedom quarter car, analytically: the reference for the time
//! stepping, and the linearised response drawn beside the strut's.
//!
//! With the strut's rate `k` and damping `c` at the wheel (`k_s = r^2 k`, `c_s = r^2 c`) and
//! `Z = z / z_r` at angular frequency `w`:
//!
//! ```text
//! (k_s + i w c_s - w^2 M) Z_s - (k_s + i w c_s) Z_u = 0
//! -(k_s + i w c_s) Z_s + (k_s + k_t + i w (c_s + c_t) - w^2 m) Z_u = k_t + i w c_t
//! ```
//!
//! A random road of one-sided displacement spectral density `G_d(n)` (m3) driven at `V`
//! gives the temporal spectral density `G(f) = G_d(f / V) / V` (m2/Hz), and every response
//! its variance `sigma^2 = integral |H(f)|^2 G(f) df`.

use crate::quarter_car::CornerData;
use nalgebra::Complex;
use std::f64::consts::TAU;

/// The responses to a unit road amplitude at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// Body displacement over road displacement.
    pub body: Complex<f64>,
    /// Wheel displacement over road displacement.
    pub wheel: Complex<f64>,
    /// Body acceleration over road displacement, 1/s2.
    pub body_acceleration: Complex<f64>,
    /// Strut travel over road displacement (strut coordinate).
    pub travel: Complex<f64>,
    /// Dynamic tyre force over road displacement, N/m.
    pub tyre_force: Complex<f64>,
}

/// A linear corner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearCorner {
    /// Sprung mass, kg.
    pub sprung_kg: f64,
    /// Unsprung mass, kg.
    pub unsprung_kg: f64,
    /// Suspension rate at the wheel, N/m.
    pub k_s: f64,
    /// Suspension damping at the wheel, N s/m.
    pub c_s: f64,
    /// Tyre rate, N/m.
    pub k_t: f64,
    /// Tyre damping, N s/m.
    pub c_t: f64,
    /// Motion ratio.
    pub r: f64,
}

impl LinearCorner {
    /// The corner `d` on a strut of rate `k` (N/m) and damping `c` (N s/m).
    pub fn new(d: &CornerData, k: f64, c: f64) -> Self {
        let r = d.corner.motion_ratio;
        Self {
            sprung_kg: d.corner.sprung_mass_kg,
            unsprung_kg: d.corner.unsprung_mass_kg,
            k_s: r * r * k,
            c_s: r * r * c,
            k_t: d.tyre.stiffness_n_m,
            c_t: d.tyre.damping_n_s_m,
            r,
        }
    }

    /// The responses at `f_hz`.
    pub fn response(&self, f_hz: f64) -> Response {
        let w = TAU * f_hz;
        let s = Complex::new(self.k_s, w * self.c_s);
        let t = Complex::new(self.k_t, w * self.c_t);
        let a11 = s - w * w * self.sprung_kg;
        let a22 = s + t - w * w * self.unsprung_kg;
        // Cramer's rule on [[a11, -s], [-s, a22]] [Zs, Zu] = [0, t]
        let det = a11 * a22 - s * s;
        let zs = s * t / det;
        let zu = a11 * t / det;
        Response {
            body: zs,
            wheel: zu,
            body_acceleration: zs * (-w * w),
            travel: (zu - zs) * (-self.r),
            tyre_force: t * (Complex::new(1.0, 0.0) - zu),
        }
    }

    /// `sqrt(integral_{f_lo}^{f_hi} |H(f)|^2 G(f) df)` for the response `h` on a road of
    /// `G_d(n0) = gd_n0` (m3), waviness `w`, at `speed_m_s` (4000 log-spaced intervals,
    /// trapezoidal: 1e-5 relative on these smooth integrands).
    pub fn spectral_rms(
        &self,
        h: impl Fn(&Response) -> Complex<f64>,
        gd_n0: f64,
        waviness: f64,
        speed_m_s: f64,
        f_lo: f64,
        f_hi: f64,
    ) -> f64 {
        let n = 4000;
        let g = |f: f64| {
            let nn = f / speed_m_s;
            gd_n0 * (nn / hydrostrut::input::road::N0).powf(-waviness) / speed_m_s
                * h(&self.response(f)).norm_sqr()
        };
        let (a, b) = (f_lo.ln(), f_hi.ln());
        let mut sum = 0.0;
        for k in 0..=n {
            let u = a + (b - a) * k as f64 / n as f64;
            let f = u.exp();
            // df = f du
            let wgt = if k == 0 || k == n { 0.5 } else { 1.0 };
            sum += wgt * g(f) * f;
        }
        (sum * (b - a) / n as f64).sqrt()
    }
}
