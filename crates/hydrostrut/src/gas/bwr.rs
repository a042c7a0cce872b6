//! The Benedict-Webb-Rubin (BWR) equation of state, per unit mass.
//!
//! Governing equation (Benedict, Webb & Rubin 1940; the paper's Eq. 2 with the `a*alpha/v^6`
//! term that its transcription drops):
//!
//! ```text
//! P(T, v) = R T / v + (B0 R T - A0 - C0 / T^2) / v^2 + (b R T - a) / v^3 + a alpha / v^6
//!         + c (1 + gamma / v^2) exp(-gamma / v^2) / (v^3 T^2)
//! ```
//!
//! with `T` in K, `v` in m3/kg and `P` in Pa. From it follow, by differentiation and by the
//! identity `c_v(T, v) = c_v0(T) + T * integral_inf^v (d2P/dT2)_v dv'`:
//!
//! ```text
//! (dP/dT)_v = R / v + (B0 R + 2 C0 / T^3) / v^2 + b R / v^3 - 2 c (1 + g) e / (v^3 T^3)
//! c_v - c_v0 = 6 / T^3 (C0 / v - c / gamma) + 3 c / T^3 (2 / gamma + 1 / v^2) e
//! s - s_ideal = -(B0 R + 2 C0 / T^3) / v - b R / (2 v^2) - 2 c / T^3 I(v)
//! I(v) = -(1 - e) / gamma + e / (2 v^2)
//! u - u_ideal = integral_inf^v (T (dP/dT)_v - P) dv'
//!             = -A0 / v - a / (2 v^2) + a alpha / (5 v^5) - 3 C0 / (T^2 v) - 3 c / T^2 I(v)
//! ```
//!
//! where `g = gamma / v^2` and `e = exp(-g)`. The paper's Eq. (4) prints `(2/gamma - 1/v^2)`; the
//! derivation gives `(2/gamma + 1/v^2)` (see `NOTES.md`), and the tests check it against finite
//! differences of the pressure and against the reference equation of state.

/// Constants of the BWR equation in per-kilogram SI units (Pa, m3/kg, K).
///
/// Build a set from the molar constants in which they are usually printed with
/// [`BwrConstants::from_molar`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BwrConstants {
    /// `a`, Pa m9/kg3.
    pub a: f64,
    /// `A0`, Pa m6/kg2.
    pub a0: f64,
    /// `b`, m6/kg2.
    pub b: f64,
    /// `B0`, m3/kg.
    pub b0: f64,
    /// `c`, Pa m9 K2/kg3.
    pub c: f64,
    /// `C0`, Pa m6 K2/kg2.
    pub c0: f64,
    /// `alpha`, m9/kg3.
    pub alpha: f64,
    /// `gamma`, m6/kg2.
    pub gamma: f64,
    /// Specific gas constant `R`, J/(kg K).
    pub r: f64,
}

/// Molar BWR constants of nitrogen (Cooper & Goldfrank 1967, as printed by Cengel & Boles):
/// kPa, m3/kmol, K.
pub mod nitrogen_molar {
    /// `a`, kPa (m3/kmol)^3.
    pub const A: f64 = 2.54;
    /// `A0`, kPa (m3/kmol)^2.
    pub const A0: f64 = 106.73;
    /// `b`, (m3/kmol)^2.
    pub const B: f64 = 0.002328;
    /// `B0`, m3/kmol.
    pub const B0: f64 = 0.04074;
    /// `c`, kPa (m3/kmol)^3 K^2.
    pub const C: f64 = 7.379e4;
    /// `C0`, kPa (m3/kmol)^2 K^2.
    pub const C0: f64 = 8.164e5;
    /// `alpha`, (m3/kmol)^3.
    pub const ALPHA: f64 = 1.272e-4;
    /// `gamma`, (m3/kmol)^2.
    pub const GAMMA: f64 = 0.0053;
    /// Universal gas constant, kJ/(kmol K), as used with this set.
    pub const R_UNIVERSAL: f64 = 8.314;
    /// Molar mass of nitrogen, kg/kmol.
    pub const MOLAR_MASS: f64 = 28.013;
}

impl BwrConstants {
    /// Converts molar constants (kPa, m3/kmol, K, kJ/(kmol K)) of a gas of molar mass
    /// `molar_mass` (kg/kmol) to per-kilogram SI units.
    ///
    /// `A0, C0` scale by `1/M^2`, `B0` by `1/M`, `a, c, alpha` by `1/M^3`, `b, gamma` by
    /// `1/M^2`, pressures from kPa to Pa.
    #[allow(clippy::too_many_arguments)]
    pub fn from_molar(
        a: f64,
        a0: f64,
        b: f64,
        b0: f64,
        c: f64,
        c0: f64,
        alpha: f64,
        gamma: f64,
        r_universal: f64,
        molar_mass: f64,
    ) -> Self {
        let m = molar_mass;
        let kpa = 1000.0;
        Self {
            a: a * kpa / m.powi(3),
            a0: a0 * kpa / m.powi(2),
            b: b / m.powi(2),
            b0: b0 / m,
            c: c * kpa / m.powi(3),
            c0: c0 * kpa / m.powi(2),
            alpha: alpha / m.powi(3),
            gamma: gamma / m.powi(2),
            r: r_universal * kpa / m,
        }
    }

    /// The nitrogen set of Cooper & Goldfrank (1967), per kilogram.
    pub fn nitrogen() -> Self {
        use nitrogen_molar as n;
        Self::from_molar(
            n::A,
            n::A0,
            n::B,
            n::B0,
            n::C,
            n::C0,
            n::ALPHA,
            n::GAMMA,
            n::R_UNIVERSAL,
            n::MOLAR_MASS,
        )
    }

    /// Pressure `P`, Pa, at temperature `t` (K) and specific volume `v` (m3/kg).
    ///
    /// ```
    /// use hydrostrut::gas::BwrConstants;
    /// // Cengel's textbook check point: 175 K, 0.00375 m3/kg gives about 10 009 kPa.
    /// let p = BwrConstants::nitrogen().pressure(175.0, 0.00375);
    /// assert!((p / 1e3 - 10_009.0).abs() < 5.0);
    /// ```
    pub fn pressure(&self, t: f64, v: f64) -> f64 {
        self.eval(t, v).pressure
    }

    /// Evaluates the equation of state and all its derivatives used by the model at once.
    #[inline]
    pub fn eval(&self, t: f64, v: f64) -> BwrPoint {
        // reciprocals once: the hot loop then multiplies instead of dividing
        let k = self;
        let iv = 1.0 / v;
        let it = 1.0 / t;
        let iv2 = iv * iv;
        let iv3 = iv2 * iv;
        let iv4 = iv2 * iv2;
        let it2 = it * it;
        let it3 = it2 * it;
        let g = k.gamma * iv2;
        let e = (-g).exp();
        let rt = k.r * t;
        let exp_term = k.c * (1.0 + g) * e * iv3;
        let x = k.b0 * rt - k.a0 - k.c0 * it2;
        let y = k.b * rt - k.a;
        let aa = k.a * k.alpha * iv3 * iv3;
        let pressure = rt * iv + x * iv2 + y * iv3 + aa + exp_term * it2;
        let dp_dt = k.r * iv + (k.b0 * k.r + 2.0 * k.c0 * it3) * iv2 + k.b * k.r * iv3
            - 2.0 * exp_term * it3;
        let shape = k.c * e * iv4 * (2.0 * g * g - 3.0 - 3.0 * g);
        let dp_dv = -rt * iv2 - 2.0 * x * iv3 - 3.0 * y * iv4 - 6.0 * aa * iv + shape * it2;
        let ig = 1.0 / k.gamma;
        let cv_residual =
            6.0 * it3 * (k.c0 * iv - k.c * ig) + 3.0 * k.c * it3 * (2.0 * ig + iv2) * e;
        let integral = -(1.0 - e) * ig + 0.5 * e * iv2;
        let s_residual = -(k.b0 * k.r + 2.0 * k.c0 * it3) * iv
            - 0.5 * k.b * k.r * iv2
            - 2.0 * k.c * it3 * integral;
        let d2p_dt2 = (-6.0 * k.c0 * iv2 + 6.0 * exp_term) * it3 * it;
        let d2p_dtdv = -k.r * iv2
            - 2.0 * (k.b0 * k.r + 2.0 * k.c0 * it3) * iv3
            - 3.0 * k.b * k.r * iv4
            - 2.0 * shape * it3;
        BwrPoint {
            pressure,
            dp_dt,
            dp_dv,
            cv_residual,
            s_residual,
            d2p_dt2,
            d2p_dtdv,
        }
    }
}

impl BwrConstants {
    /// Real-gas part of the specific internal energy, `u - u_ideal`, J/kg, at `t` (K) and `v`
    /// (m3/kg): zero in the dilute limit.
    pub fn u_residual(&self, t: f64, v: f64) -> f64 {
        let iv = 1.0 / v;
        let iv2 = iv * iv;
        let e = (-self.gamma * iv2).exp();
        let i = -(1.0 - e) / self.gamma + 0.5 * e * iv2;
        let it2 = 1.0 / (t * t);
        self.u_residual_athermal(v) - 3.0 * self.c0 * it2 * iv - 3.0 * self.c * it2 * i
    }

    /// The part of [`BwrConstants::u_residual`] that does not depend on temperature, J/kg: the
    /// rest is `-(c_v - c_v0) T / 2` (both scale as `1/T^2` at fixed `v`).
    #[inline]
    pub fn u_residual_athermal(&self, v: f64) -> f64 {
        let iv = 1.0 / v;
        let iv2 = iv * iv;
        -self.a0 * iv - 0.5 * self.a * iv2 + 0.2 * self.a * self.alpha * iv2 * iv2 * iv
    }

    /// `(d2P/dv2)_T`, Pa kg2/m6: `2 R T / v^3 + 6 X / v^4 + 12 Y / v^5 + 42 a alpha / v^8 +
    /// c e (4 g^3 - 22 g^2 + 12 g + 12) / (v^5 T^2)` with `X = B0 R T - A0 - C0 / T^2`,
    /// `Y = b R T - a`, `g = gamma / v^2`, `e = exp(-g)` (the second volume
    /// derivative of [`BwrConstants::eval`]'s pressure, for the flow split's predictor).
    #[inline]
    pub fn d2p_dv2(&self, t: f64, v: f64) -> f64 {
        let k = self;
        let iv = 1.0 / v;
        let iv2 = iv * iv;
        let iv4 = iv2 * iv2;
        let it2 = 1.0 / (t * t);
        let g = k.gamma * iv2;
        let e = (-g).exp();
        let rt = k.r * t;
        let x = k.b0 * rt - k.a0 - k.c0 * it2;
        let y = k.b * rt - k.a;
        let poly = ((4.0 * g - 22.0) * g + 12.0) * g + 12.0;
        iv2 * iv * (2.0 * rt + iv * (6.0 * x + iv * (12.0 * y + k.c * e * poly * it2)))
            + 42.0 * k.a * k.alpha * iv4 * iv4
    }

    /// `(d2P/dT2)_v`, Pa/K2: `-6 C0 / (T^4 v^2) + 6 c (1 + g) e / (v^3 T^4)`.
    #[inline]
    pub fn d2p_dt2(&self, t: f64, v: f64) -> f64 {
        let v2 = v * v;
        let g = self.gamma / v2;
        let t4 = (t * t) * (t * t);
        (-6.0 * self.c0 / v2 + 6.0 * self.c * (1.0 + g) * (-g).exp() / (v2 * v)) / t4
    }
}

/// The equation of state and its derivatives at one `(T, v)` point, from [`BwrConstants::eval`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BwrPoint {
    /// Pressure `P`, Pa.
    pub pressure: f64,
    /// `(dP/dT)_v`, Pa/K.
    pub dp_dt: f64,
    /// `(dP/dv)_T`, Pa kg/m3.
    pub dp_dv: f64,
    /// Real-gas part of the isochoric heat capacity, `c_v - c_v0`, J/(kg K).
    pub cv_residual: f64,
    /// Real-gas part of the specific entropy at the same `T` and `v`, `s - s_ideal`, J/(kg K).
    pub s_residual: f64,
    /// `(d2P/dT2)_v`, Pa/K2.
    pub d2p_dt2: f64,
    /// `d2P/(dT dv)`, Pa kg/(m3 K).
    pub d2p_dtdv: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_kg_constants_match_the_printed_conversion() {
        let k = BwrConstants::nitrogen();
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        assert!(rel(k.a0, 136.009) < 1e-5);
        assert!(rel(k.b0, 1.45432e-3) < 1e-5);
        assert!(rel(k.c0, 1.04036e6) < 1e-5);
        assert!(rel(k.a, 0.115546) < 1e-5);
        assert!(rel(k.b, 2.96663e-6) < 1e-5);
        assert!(rel(k.c, 3356.75) < 1e-5);
        assert!(rel(k.alpha, 5.7864e-9) < 1e-4);
        assert!(rel(k.gamma, 6.75393e-6) < 1e-5);
        assert!(rel(k.r, 296.80) < 1e-4);
    }

    #[test]
    fn second_volume_derivative_equals_finite_differences() {
        let k = BwrConstants::nitrogen();
        // from the dilute gas to the densest the accumulators reach, cold and hot
        for &(t, rho) in &[
            (233.0, 10.0),
            (293.15, 80.0),
            (330.0, 240.0),
            (420.0, 400.0),
        ] {
            let v = 1.0 / rho;
            let h = v * 1e-5;
            let fd = (k.eval(t, v + h).dp_dv - k.eval(t, v - h).dp_dv) / (2.0 * h);
            let exact = k.d2p_dv2(t, v);
            assert!(
                (exact - fd).abs() <= 1e-7 * fd.abs(),
                "{t} K {rho} kg/m3: {exact} vs {fd}"
            );
        }
    }

    #[test]
    fn textbook_check_point() {
        // Cengel & Boles, example 3-13: N2 at 175 K, 0.00375 m3/kg: BWR gives 10 009 kPa.
        let p = BwrConstants::nitrogen().pressure(175.0, 0.00375);
        assert!((p - 10_009e3).abs() < 3e3, "p = {p}");
    }

    fn fd<F: Fn(f64) -> f64>(f: F, x: f64, h: f64) -> f64 {
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    #[test]
    fn derivatives_equal_finite_differences() {
        let k = BwrConstants::nitrogen();
        for &t in &[250.0, 293.15, 350.0, 450.0] {
            for &rho in &[5.0, 50.0, 150.0, 250.0, 400.0] {
                let v = 1.0 / rho;
                let p = k.eval(t, v);
                let dpdt = fd(|t| k.pressure(t, v), t, 1e-3);
                let dpdv = fd(|v| k.pressure(t, v), v, v * 1e-6);
                assert!(((p.dp_dt - dpdt) / dpdt).abs() < 1e-7, "dP/dT at {t} {rho}");
                assert!(((p.dp_dv - dpdv) / dpdv).abs() < 1e-6, "dP/dv at {t} {rho}");
                // Maxwell relation (ds/dv)_T = (dP/dT)_v for the residual parts.
                let dsdv = fd(|v| k.eval(t, v).s_residual, v, v * 1e-6) + k.r / v;
                assert!(
                    ((dsdv - p.dp_dt) / p.dp_dt).abs() < 1e-6,
                    "Maxwell at {t} {rho}"
                );
                // (ds_res/dT)_v = cv_res / T.
                let dsdt = fd(|t| k.eval(t, v).s_residual, t, 1e-3);
                assert!((dsdt * t - p.cv_residual).abs() < 1e-6 * p.cv_residual.abs().max(1.0));
                // cv_res = T * integral of d2P/dT2: check d(cv_res)/dv = T d2P/dT2.
                let d2pdt2 = fd(|t| k.eval(t, v).dp_dt, t, 1e-3);
                assert!(
                    (k.d2p_dt2(t, v) - d2pdt2).abs() < 1e-6 * d2pdt2.abs().max(1e-3),
                    "d2P/dT2 at {t} {rho}"
                );
                assert!(
                    (p.d2p_dt2 - d2pdt2).abs() < 1e-6 * d2pdt2.abs().max(1e-3),
                    "d2P/dT2 at {t} {rho}"
                );
                let d2pdtdv = fd(|v| k.eval(t, v).dp_dt, v, v * 1e-6);
                assert!(
                    (p.d2p_dtdv - d2pdtdv).abs() < 1e-6 * d2pdtdv.abs(),
                    "d2P/dTdv at {t} {rho}"
                );
                let dcvdv = fd(|v| k.eval(t, v).cv_residual, v, v * 1e-6);
                assert!(
                    (dcvdv - t * d2pdt2).abs() < 1e-5 * (t * d2pdt2).abs().max(1e-3),
                    "cv identity at {t} {rho}: {dcvdv} vs {}",
                    t * d2pdt2
                );
            }
        }
    }

    #[test]
    fn internal_energy_residual_has_the_derivatives_of_the_pressure() {
        // (du/dT)_v = c_v - c_v0 and (du/dv)_T = T (dP/dT)_v - P, by finite differences
        let c = BwrConstants::nitrogen();
        for (t, rho) in [
            (293.15, 50.0),
            (293.15, 200.0),
            (400.0, 150.0),
            (250.0, 250.0),
        ] {
            let v = 1.0 / rho;
            let p = c.eval(t, v);
            let ht = 1e-5 * t;
            let du_dt = (c.u_residual(t + ht, v) - c.u_residual(t - ht, v)) / (2.0 * ht);
            assert!(
                (du_dt - p.cv_residual).abs() < 1e-6 * p.cv_residual.abs().max(1.0),
                "{t} {rho}: {du_dt} vs {}",
                p.cv_residual
            );
            let hv = 1e-5 * v;
            let du_dv = (c.u_residual(t, v + hv) - c.u_residual(t, v - hv)) / (2.0 * hv);
            let expect = t * p.dp_dt - p.pressure;
            assert!(
                (du_dv / expect - 1.0).abs() < 1e-6,
                "{t} {rho}: {du_dv} vs {expect}"
            );
            // the split used by the accumulator
            let split = c.u_residual_athermal(v) - 0.5 * p.cv_residual * t;
            assert!((split - c.u_residual(t, v)).abs() < 1e-9 * c.u_residual(t, v).abs());
        }
        assert!(c.u_residual(300.0, 1e6).abs() < 1e-3);
    }

    #[test]
    fn real_gas_parts_vanish_at_low_density() {
        let k = BwrConstants::nitrogen();
        let p = k.eval(300.0, 1e8);
        assert!(p.cv_residual.abs() < 1e-6);
        assert!(p.s_residual.abs() < 1e-5);
        assert!(((p.pressure * 1e8) / (k.r * 300.0) - 1.0).abs() < 1e-9);
    }
}
