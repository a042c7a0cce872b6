//! Nitrogen as a real gas: the BWR equation of state with the ideal-gas heat capacity.
//!
//! Specific entropy, from `ds = c_v0/T dT + (dP/dT)_v dv` integrated from the ideal-gas limit:
//!
//! ```text
//! s(T, v) = integral c_v0/T dT + R ln v + s_res(T, v)
//! ```
//!
//! with `s_res` from [`super::bwr`]. The reference state is arbitrary; only differences matter.

use super::ideal::IdealTable;
use super::{BwrConstants, IdealHeatCapacity};
use crate::error::GasError;
use crate::solve::{brent, BrentOptions};

/// How a gas state's volume is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Volume {
    /// Density `rho`, kg/m3.
    Density(f64),
    /// Specific volume `v = 1 / rho`, m3/kg.
    SpecificVolume(f64),
}

/// Real-gas nitrogen: BWR equation of state plus ideal-gas heat capacity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nitrogen {
    /// Equation-of-state constants, per kg.
    pub bwr: BwrConstants,
    /// Ideal-gas heat capacity.
    pub ideal: IdealHeatCapacity,
    /// A table of `ideal` for the hot loop (must tabulate `ideal`), or `None` to evaluate the
    /// correlation directly.
    pub ideal_table: Option<&'static IdealTable>,
}

impl Default for Nitrogen {
    fn default() -> Self {
        static TABLE: std::sync::OnceLock<IdealTable> = std::sync::OnceLock::new();
        let bwr = BwrConstants::nitrogen();
        let ideal = IdealHeatCapacity::nitrogen(bwr.r);
        Self {
            bwr,
            ideal,
            ideal_table: Some(TABLE.get_or_init(|| IdealTable::new(ideal))),
        }
    }
}

/// Thermodynamic properties of nitrogen at one `(T, v)` point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GasPoint {
    /// Temperature `T`, K.
    pub temperature_k: f64,
    /// Specific volume `v`, m3/kg.
    pub specific_volume_m3_kg: f64,
    /// Pressure `P`, Pa.
    pub pressure_pa: f64,
    /// `(dP/dT)_v`, Pa/K.
    pub dp_dt_pa_k: f64,
    /// `(dP/dv)_T`, Pa kg/m3.
    pub dp_dv_pa_kg_m3: f64,
    /// Real-gas isochoric heat capacity `c_v`, J/(kg K).
    pub cv_j_kg_k: f64,
    /// Ideal-gas isochoric heat capacity `c_v0`, J/(kg K).
    pub cv0_j_kg_k: f64,
    /// Specific entropy `s` (arbitrary reference), J/(kg K).
    pub entropy_j_kg_k: f64,
    /// `(d2P/dT2)_v`, Pa/K2.
    pub d2p_dt2: f64,
    /// `d2P/(dT dv)`, Pa kg/(m3 K).
    pub d2p_dtdv: f64,
    /// Ideal-gas entropy integral `integral c_v0/T dT`, J/(kg K).
    pub s0_j_kg_k: f64,
    /// `dc_v0/dT`, J/(kg K2).
    pub dcv0_dt: f64,
}

impl GasPoint {
    /// Isentropic slope `(dT/dv)_s = -T (dP/dT)_v / c_v`, K kg/m3.
    pub fn isentropic_dt_dv(&self) -> f64 {
        -self.temperature_k * self.dp_dt_pa_k / self.cv_j_kg_k
    }

    /// Isentropic pressure slope `(dP/dv)_s = (dP/dv)_T - T (dP/dT)_v^2 / c_v`, Pa kg/m3.
    pub fn isentropic_dp_dv(&self) -> f64 {
        self.dp_dv_pa_kg_m3 + self.dp_dt_pa_k * self.isentropic_dt_dv()
    }
}

impl Nitrogen {
    /// Largest density accepted by the inversions, kg/m3: about twice the critical density
    /// (313 kg/m3), far beyond the range (250 kg/m3) where this constant set is checked.
    pub const MAX_DENSITY_KG_M3: f64 = 700.0;

    /// All properties at temperature `t` (K) and specific volume `v` (m3/kg). No checks: use
    /// [`Nitrogen::check`] first where the inputs are not known to be valid.
    ///
    /// ```
    /// use hydrostrut::gas::Nitrogen;
    /// let g = Nitrogen::default().point(293.15, 1.0 / 100.0);
    /// assert!((g.pressure_pa / 8.68087e6 - 1.0).abs() < 0.006); // reference: 8.68087 MPa
    /// assert!((g.cv_j_kg_k / 763.31 - 1.0).abs() < 0.015);       // reference: 763.31 J/(kg K)
    /// ```
    #[inline]
    pub fn point(&self, t: f64, v: f64) -> GasPoint {
        let b = self.bwr.eval(t, v);
        let (cv0, s0, dcv0) = match self.ideal_table {
            Some(table) => table.eval3(t),
            None => (
                self.ideal.cv0(t),
                self.ideal.entropy_integral(t),
                (self.ideal.cv0(t + 1e-3) - self.ideal.cv0(t - 1e-3)) / 2e-3,
            ),
        };
        GasPoint {
            temperature_k: t,
            specific_volume_m3_kg: v,
            pressure_pa: b.pressure,
            dp_dt_pa_k: b.dp_dt,
            dp_dv_pa_kg_m3: b.dp_dv,
            cv_j_kg_k: cv0 + b.cv_residual,
            cv0_j_kg_k: cv0,
            entropy_j_kg_k: s0 + self.bwr.r * v.ln() + b.s_residual,
            d2p_dt2: b.d2p_dt2,
            d2p_dtdv: b.d2p_dtdv,
            s0_j_kg_k: s0,
            dcv0_dt: dcv0,
        }
    }

    /// Curvature of the isentrope through `g`, `(d2T/dv2)_s`, K kg2/m6:
    ///
    /// ```text
    /// T' = -T P_T / c_v
    /// T'' = -[T' P_T + T (P_Tv + P_TT T')] / c_v + T P_T / c_v^2 (c_v,v + c_v,T T')
    /// c_v,v = T P_TT,   c_v,T = c_v0'(T) - 3 (c_v - c_v0) / T
    /// ```
    #[inline]
    pub fn isentrope_curvature(&self, g: &GasPoint) -> f64 {
        let t = g.temperature_k;
        let (p_tt, p_tv) = (g.d2p_dt2, g.d2p_dtdv);
        let dcv0 = g.dcv0_dt;
        let cv = g.cv_j_kg_k;
        let icv = 1.0 / cv;
        let cv_t = dcv0 - 3.0 * (cv - g.cv0_j_kg_k) * (1.0 / t);
        let cv_v = t * p_tt;
        let p_t = g.dp_dt_pa_k;
        let d1 = -t * p_t * icv;
        (-(d1 * p_t + t * (p_tv + p_tt * d1)) + t * p_t * icv * (cv_v + cv_t * d1)) * icv
    }

    /// Pressure `P`, Pa, at `t` (K) and `v` (m3/kg).
    #[inline]
    pub fn pressure(&self, t: f64, v: f64) -> f64 {
        self.bwr.pressure(t, v)
    }

    /// Checks that `(t, v)` is inside the domain: finite, positive, density at most
    /// [`Nitrogen::MAX_DENSITY_KG_M3`].
    pub fn check(&self, t: f64, v: f64) -> Result<(), GasError> {
        if !(t.is_finite() && t > 0.0) {
            return Err(GasError::OutOfDomain {
                quantity: "temperature",
                value: t,
                unit: "K",
                reason: "must be finite and positive",
            });
        }
        if !(v.is_finite() && v > 0.0 && 1.0 / v <= Self::MAX_DENSITY_KG_M3) {
            return Err(GasError::OutOfDomain {
                quantity: "specific volume",
                value: v,
                unit: "m3/kg",
                reason: "must be finite, positive and give a density of at most 700 kg/m3",
            });
        }
        Ok(())
    }

    /// Lowest temperature of a gas query ([`Nitrogen::at`]), K. Nitrogen's critical point is at
    /// 126.2 K; well below it dense states are liquid, which the equation does not describe.
    pub const QUERY_MIN_TEMPERATURE_K: f64 = 100.0;
    /// Highest temperature of a gas query, K.
    pub const QUERY_MAX_TEMPERATURE_K: f64 = 1000.0;

    /// The properties at temperature `t` (K) and the given density or specific volume, with the
    /// state checked against the domain (temperature within
    /// [`Nitrogen::QUERY_MIN_TEMPERATURE_K`]..[`Nitrogen::QUERY_MAX_TEMPERATURE_K`], a positive
    /// pressure): the one gas query behind the CLI and Python.
    ///
    /// ```
    /// use hydrostrut::gas::{Nitrogen, Volume};
    /// let g = Nitrogen::default().at(293.15, Volume::Density(80.0)).unwrap();
    /// assert!(g.pressure_pa > 6.5e6 && g.pressure_pa < 7.5e6);
    /// assert!(Nitrogen::default().at(293.15, Volume::Density(-1.0)).is_err());
    /// ```
    pub fn at(&self, t: f64, volume: Volume) -> Result<GasPoint, GasError> {
        if !(Self::QUERY_MIN_TEMPERATURE_K..=Self::QUERY_MAX_TEMPERATURE_K).contains(&t) {
            return Err(GasError::OutOfDomain {
                quantity: "temperature",
                value: t,
                unit: "K",
                reason:
                    "must be between 100 and 1000 K, the gas phase the equation of state describes",
            });
        }
        let v = match volume {
            Volume::SpecificVolume(v) => v,
            Volume::Density(rho) => {
                if !(rho.is_finite() && rho > 0.0) {
                    return Err(GasError::OutOfDomain {
                        quantity: "density",
                        value: rho,
                        unit: "kg/m3",
                        reason: "must be finite and positive",
                    });
                }
                1.0 / rho
            }
        };
        self.check(t, v)?;
        let g = self.point(t, v);
        if g.pressure_pa.is_nan() || g.pressure_pa <= 0.0 {
            return Err(GasError::OutOfDomain {
                quantity: "state",
                value: g.pressure_pa,
                unit: "Pa",
                reason: "gives no positive pressure: outside the gas phase the equation of state describes",
            });
        }
        Ok(g)
    }

    /// Specific volume `v`, m3/kg, at pressure `p` (Pa) and temperature `t` (K), by Brent's
    /// method on the density between 0 and [`Nitrogen::MAX_DENSITY_KG_M3`].
    ///
    /// ```
    /// use hydrostrut::gas::Nitrogen;
    /// let n = Nitrogen::default();
    /// let v = n.specific_volume(7e6, 293.15).unwrap();
    /// assert!((n.pressure(293.15, v) - 7e6).abs() < 1e-3);
    /// ```
    pub fn specific_volume(&self, p: f64, t: f64) -> Result<f64, GasError> {
        if !(p.is_finite() && p > 0.0) {
            return Err(GasError::OutOfDomain {
                quantity: "pressure",
                value: p,
                unit: "Pa",
                reason: "must be finite and positive",
            });
        }
        self.check(t, 1.0)?;
        let f = |rho: f64| self.pressure(t, 1.0 / rho) - p;
        let lo = 1e-9;
        let hi = Self::MAX_DENSITY_KG_M3;
        let opt = BrentOptions {
            xtol: 1e-13,
            rtol: 1e-15,
            ..BrentOptions::default()
        };
        match brent(f, lo, hi, opt) {
            Ok(r) => Ok(1.0 / r.x),
            Err(_) => Err(GasError::NoConvergence {
                what: "specific volume from pressure (no density up to 700 kg/m3 gives it)",
                residual: f(hi),
            }),
        }
    }

    /// Temperature `T`, K, at which the specific entropy at volume `v` equals `s`, by Newton's
    /// method (`(ds/dT)_v = c_v / T > 0`, so the root is unique) from the guess `t_guess`.
    pub fn temperature_at_entropy(&self, s: f64, v: f64, t_guess: f64) -> Result<f64, GasError> {
        let mut t = t_guess;
        let mut last = f64::INFINITY;
        for _ in 0..50 {
            let g = self.point(t, v);
            let r = g.entropy_j_kg_k - s;
            let dt = -r * t / g.cv_j_kg_k;
            let next = (t + dt).clamp(0.5 * t, 2.0 * t);
            last = r;
            t = next;
            if dt.abs() <= 1e-12 * t {
                return Ok(t);
            }
        }
        Err(GasError::NoConvergence {
            what: "temperature from entropy",
            residual: last,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entropy_inversion_round_trips() {
        let n = Nitrogen::default();
        for &(t, rho) in &[(293.15, 42.0), (400.0, 150.0), (250.0, 5.0)] {
            let s = n.point(t, 1.0 / rho).entropy_j_kg_k;
            let back = n.temperature_at_entropy(s, 1.0 / rho, 300.0).unwrap();
            assert!((back - t).abs() < 1e-9, "{back} vs {t}");
        }
    }

    #[test]
    fn isentropic_slopes_equal_finite_differences() {
        let n = Nitrogen::default();
        let (t, v) = (320.0, 1.0 / 120.0);
        let g = n.point(t, v);
        let h = v * 1e-5;
        let t_plus = n
            .temperature_at_entropy(g.entropy_j_kg_k, v + h, t)
            .unwrap();
        let t_minus = n
            .temperature_at_entropy(g.entropy_j_kg_k, v - h, t)
            .unwrap();
        let fd = (t_plus - t_minus) / (2.0 * h);
        assert!((fd / g.isentropic_dt_dv() - 1.0).abs() < 1e-6);
        let p_fd = (n.pressure(t_plus, v + h) - n.pressure(t_minus, v - h)) / (2.0 * h);
        assert!((p_fd / g.isentropic_dp_dv() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn isentrope_curvature_equals_finite_differences() {
        let n = Nitrogen::default();
        for &(t, rho) in &[(293.15, 40.0), (400.0, 150.0), (330.0, 240.0)] {
            let v = 1.0 / rho;
            let g = n.point(t, v);
            let h = v * 1e-3;
            let tp = n
                .temperature_at_entropy(g.entropy_j_kg_k, v + h, t)
                .unwrap();
            let tm = n
                .temperature_at_entropy(g.entropy_j_kg_k, v - h, t)
                .unwrap();
            let fd = (tp - 2.0 * t + tm) / (h * h);
            let c = n.isentrope_curvature(&g);
            assert!((c / fd - 1.0).abs() < 1e-4, "{t} {rho}: {c} vs {fd}");
        }
    }

    #[test]
    fn rejects_out_of_domain_states() {
        let n = Nitrogen::default();
        assert!(n.check(-1.0, 0.01).is_err());
        assert!(n.check(300.0, 1.0 / 800.0).is_err());
        assert!(n.check(300.0, f64::NAN).is_err());
        assert!(n.specific_volume(-5.0, 300.0).is_err());
        assert!(n.specific_volume(1e12, 300.0).is_err());
    }
}
