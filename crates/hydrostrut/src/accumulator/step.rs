//! One accumulator step: the Strang splitting of the energy equation (see the
//! [module docs](super)), as a volume-independent preparation and a completion that a flow split
//! may call for many trial end volumes.

use super::{in_domain, Accumulator, AdvanceError, GasState};
use crate::gas::GasPoint;

impl Accumulator {
    /// The part of a step that does not depend on the end volume (the first half step of heat
    /// exchange): computed once per step, then [`Accumulator::finish`] may be called for as many
    /// trial end volumes as a flow split needs.
    #[inline]
    pub(crate) fn prepare(&self, state: &GasState, dt: f64) -> Prepared {
        self.prepare_with(state, self.half_step_decay(dt))
    }

    /// The heat-exchange factor of a half step, `exp(-dt / (2 tau))` (1 for `tau = inf`, 0 for
    /// `tau = 0`), for [`Accumulator::prepare_with`].
    #[inline]
    pub(crate) fn half_step_decay(&self, dt: f64) -> f64 {
        let tau = self.params.thermal_time_constant_s;
        if tau.is_infinite() {
            1.0
        } else if tau <= 0.0 {
            0.0
        } else {
            (-0.5 * dt / tau).exp()
        }
    }

    /// As [`Accumulator::prepare`] with a precomputed [`Accumulator::half_step_decay`].
    #[inline]
    pub(crate) fn prepare_with(&self, state: &GasState, eps: f64) -> Prepared {
        let ts = self.params.ambient_temperature_k;
        let t_a = ts + (state.temperature_k - ts) * eps;
        let (start, curvature) = match state.carry {
            Some(c) if c.applies(state, t_a) => (self.carried_point(&c, t_a), c.curvature),
            _ => {
                let p = self.gas.point(t_a, state.specific_volume_m3_kg);
                (p, self.gas.isentrope_curvature(&p))
            }
        };
        let dt_dv_a = start.isentropic_dt_dv();
        Prepared {
            eps,
            t_a,
            s_a: start.entropy_j_kg_k,
            dt_dv_a,
            d2t_dv2_a: curvature,
            dp_dv_s: start.dp_dv_pa_kg_m3 + start.dp_dt_pa_k * dt_dv_a,
            dp_dt_a: start.dp_dt_pa_k,
            v_n: state.specific_volume_m3_kg,
            p_a: start.pressure_pa,
            d2p_dt2_a: start.d2p_dt2,
            d2p_dtdv_a: start.d2p_dtdv,
        }
    }

    /// Completes a step prepared by [`Accumulator::prepare`]: the adiabatic compression to the
    /// volume that satisfies the constraint and the second half step of heat exchange.
    #[inline]
    pub(crate) fn finish(
        &self,
        prep: &Prepared,
        v_geom_m3: f64,
        kappa_m3_pa: f64,
        p_fill_pa: f64,
    ) -> Result<GasState, AdvanceError> {
        self.finish_with(prep, v_geom_m3, kappa_m3_pa, p_fill_pa)
            .map(|f| self.with_carry(&f))
    }

    /// The end pressure of a step prepared by [`Accumulator::prepare`] as a polynomial in the
    /// specific volume about the start of the compression, for many trial volumes without an
    /// evaluation of the equation of state: the model on which the flow split finds its root
    /// ([`crate::strut::flow_split`]), each root then checked on the exact step.
    ///
    /// With `dv = v - v_n` and the end temperature `T_e = T_s + (T_b - T_s) eps`, `T_b = T_a +
    /// T' dv + T'' dv^2 / 2` along the isentrope, the Taylor expansion of `P(T_e, v)` about
    /// `(T_a, v_n)` to second order in `dv` and in `dT_0 = (eps - 1)(T_a - T_s)` is
    ///
    /// ```text
    /// P_e = a0 + a1 dv + c2 dv^2 / 2
    /// a0 = P + P_T dT_0 + P_TT dT_0^2 / 2
    /// a1 = P_v + eps P_T T' + (eps P_TT T' + P_Tv) dT_0
    /// c2 = P_vv + 2 eps P_Tv T' + eps^2 P_TT T'^2 + eps P_T T''
    /// ```
    ///
    /// continued by the cubic and quartic terms of the polytrope `P ~ v^-n` with the same
    /// first two derivatives (`n + 1 = -v c2 / a1`), which takes most of the third order:
    /// the error stays of third order in the step's compression but small, below 1e-10 of the
    /// pressure at a compression of 1e-3 of the volume and 1e-7 at 1e-2 (the test below).
    pub(crate) fn predictor(&self, prep: &Prepared, kappa_m3_pa: f64, p_fill_pa: f64) -> Predictor {
        let ts = self.params.ambient_temperature_k;
        let eps = prep.eps;
        let d_t0 = (eps - 1.0) * (prep.t_a - ts);
        let (p_t, p_tt, p_tv) = (prep.dp_dt_a, prep.d2p_dt2_a, prep.d2p_dtdv_a);
        let (t1, t2) = (prep.dt_dv_a, prep.d2t_dv2_a);
        let p_vv = self.gas.bwr.d2p_dv2(prep.t_a, prep.v_n);
        let p_v = prep.dp_dv_s - p_t * t1;
        Predictor {
            a0: prep.p_a + d_t0 * (p_t + 0.5 * p_tt * d_t0),
            a1: p_v + eps * p_t * t1 + (eps * p_tt * t1 + p_tv) * d_t0,
            half_c2: 0.5 * (p_vv + eps * (2.0 * p_tv * t1 + eps * p_tt * t1 * t1 + p_t * t2)),
            v_n: prep.v_n,
            mass_kg: self.mass_kg,
            kappa_m3_pa,
            p_fill_pa,
        }
    }

    /// As [`Accumulator::finish`], returning the raw result with the sensitivity of the end
    /// pressure to the geometric gas volume ([`Accumulator::with_carry`] makes the state).
    #[inline]
    pub(crate) fn finish_with(
        &self,
        prep: &Prepared,
        v_geom_m3: f64,
        kappa_m3_pa: f64,
        p_fill_pa: f64,
    ) -> Result<Finished, AdvanceError> {
        if !v_geom_m3.is_finite() {
            return Err(AdvanceError::NotFinite {
                quantity: "gas volume, m3",
                value: v_geom_m3,
            });
        }
        if v_geom_m3 <= 0.0 {
            return Err(AdvanceError::Bottoming {
                gas_volume_m3: v_geom_m3,
            });
        }
        let ts = self.params.ambient_temperature_k;
        let eps = prep.eps;
        let m = self.mass_kg;
        let gas = &self.gas;
        // predictor: the end pressure linear in the volume (along the isentrope, then the second
        // half step of heat exchange), which makes the volume constraint linear; the temperature
        // along the isentrope to second order. Newton then starts within ~1e-9 of the solution.
        let heat = (eps - 1.0) * prep.dp_dt_a;
        let a0 = prep.p_a + heat * (prep.t_a - ts);
        let a1 = prep.dp_dv_s + heat * prep.dt_dv_a;
        let mut v =
            (v_geom_m3 + kappa_m3_pa * (a0 - a1 * prep.v_n - p_fill_pa)) / (m - kappa_m3_pa * a1);
        if v.is_nan() || v <= 0.0 {
            v = v_geom_m3 / m;
        }
        let dv0 = v - prep.v_n;
        let mut t_b = prep.t_a + dv0 * (prep.dt_dv_a + 0.5 * prep.d2t_dv2_a * dv0);
        if t_b.is_nan() || t_b <= 0.0 {
            t_b = prep.t_a;
        }
        let mut residual = f64::INFINITY;
        for _ in 0..30 {
            if !(v.is_finite() && t_b.is_finite()) {
                return Err(AdvanceError::NotFinite {
                    quantity: if v.is_finite() {
                        "gas temperature, K"
                    } else {
                        "gas specific volume, m3/kg"
                    },
                    value: if v.is_finite() { t_b } else { v },
                });
            }
            if !in_domain(v) {
                return Err(AdvanceError::Bottoming {
                    gas_volume_m3: m * v,
                });
            }
            let gb = gas.point(t_b, v);
            let t_e = ts + (t_b - ts) * eps;
            // the equation of state at the end temperature: a second-order Taylor step from the
            // point just evaluated when the second half step of heat exchange changes the
            // temperature by less than 0.01 K (error below 1e-12 of the pressure), else anew
            let d_t = t_e - t_b;
            let ge = if d_t.abs() < 0.01 {
                let p_tt = gb.d2p_dt2;
                crate::gas::BwrPoint {
                    pressure: gb.pressure_pa + d_t * (gb.dp_dt_pa_k + 0.5 * p_tt * d_t),
                    dp_dt: gb.dp_dt_pa_k + p_tt * d_t,
                    dp_dv: gb.dp_dv_pa_kg_m3 + gb.d2p_dtdv * d_t,
                    cv_residual: 0.0,
                    s_residual: 0.0,
                    d2p_dt2: p_tt,
                    d2p_dtdv: gb.d2p_dtdv,
                }
            } else {
                gas.bwr.eval(t_e, v)
            };
            // residuals: isentrope (J/(kg K)) and volume constraint (m3)
            let r1 = gb.entropy_j_kg_k - prep.s_a;
            let r2 = m * v - v_geom_m3 - kappa_m3_pa * (ge.pressure - p_fill_pa);
            residual = r2;
            let j11 = gb.cv_j_kg_k / t_b;
            let j12 = gb.dp_dt_pa_k;
            let j21 = -kappa_m3_pa * ge.dp_dt * eps;
            let j22 = m - kappa_m3_pa * ge.dp_dv;
            let det = j11 * j22 - j12 * j21;
            let idet = 1.0 / det;
            let dt_b = -(r1 * j22 - j12 * r2) * idet;
            let dv = -(j11 * r2 - j21 * r1) * idet;
            if dt_b.abs() <= 1e-7 * t_b && dv.abs() <= 1e-7 * v.abs() {
                // Newton converges quadratically: after an update this small the error is of
                // order 1e-14; the pressure follows the update to first order
                let t_b = t_b + dt_b;
                let v = v + dv;
                if !in_domain(v) {
                    return Err(AdvanceError::Bottoming {
                        gas_volume_m3: m * v,
                    });
                }
                let t_e = ts + (t_b - ts) * eps;
                // dP/dV_geom from the Jacobian: J d(t_b, v)/dV_geom = (0, 1)
                let dp_dvgeom = (ge.dp_dt * eps * -j12 + ge.dp_dv * j11) * idet;
                let pressure_pa = ge.pressure + ge.dp_dt * eps * dt_b + ge.dp_dv * dv;
                return Ok(Finished {
                    temperature_k: t_e,
                    specific_volume_m3_kg: v,
                    pressure_pa,
                    dp_dvgeom_pa_m3: dp_dvgeom,
                    last: gb,
                    update: (dt_b, dv),
                });
            }
            t_b = (t_b + dt_b).clamp(0.5 * t_b, 2.0 * t_b);
            v += dv;
        }
        Err(AdvanceError::NoConvergence {
            residual_m3: residual,
            iterations: 30,
        })
    }
}

/// The end of an accumulator step, from [`Accumulator::finish_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Finished {
    /// End temperature, K.
    pub(crate) temperature_k: f64,
    /// End specific volume, m3/kg.
    pub(crate) specific_volume_m3_kg: f64,
    /// End pressure, Pa.
    pub(crate) pressure_pa: f64,
    /// The last evaluation of the equation of state (before the final update).
    pub(crate) last: GasPoint,
    /// The final Newton update `(dT_b, dv)`.
    pub(crate) update: (f64, f64),
    /// Sensitivity of the end pressure to the geometric gas volume, `dP/dV_geom`, Pa/m3
    /// (negative: less volume, more pressure).
    pub(crate) dp_dvgeom_pa_m3: f64,
}

impl Finished {
    /// The end state, without the evaluation carried to the next step (see
    /// [`Accumulator::with_carry`]).
    #[inline]
    pub(crate) fn state(&self) -> GasState {
        GasState {
            temperature_k: self.temperature_k,
            specific_volume_m3_kg: self.specific_volume_m3_kg,
            pressure_pa: self.pressure_pa,
            carry: None,
        }
    }
}

/// The end pressure of a step as a quadratic in the volume, from [`Accumulator::predictor`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Predictor {
    /// Pressure at the start volume, Pa.
    a0: f64,
    /// `dP_e/dv` there, Pa kg/m3.
    a1: f64,
    /// Half of `d2P_e/dv2`, Pa kg2/m6.
    half_c2: f64,
    /// Specific volume at the start of the step, m3/kg.
    v_n: f64,
    /// Gas mass, kg.
    mass_kg: f64,
    /// Oil compliance, m3/Pa.
    kappa_m3_pa: f64,
    /// Oil filling pressure, Pa.
    p_fill_pa: f64,
}

impl Predictor {
    /// The predicted end pressure, Pa, and its sensitivity `dP/dV_geom`, Pa/m3, for the
    /// geometric gas volume `v_geom_m3`: the volume constraint `m v = V_geom + kappa (P -
    /// p_fill)` solved for `dv` by two fixed-point corrections of its linear solution (each
    /// gains the factor `kappa dP/dV_geom`, the oil's compliance beside the gas's, on the
    /// nonlinear terms).
    #[inline]
    pub(crate) fn at(&self, v_geom_m3: f64) -> (f64, f64) {
        let (m, k) = (self.mass_kg, self.kappa_m3_pa);
        let den = 1.0 / (m - k * self.a1);
        let dv1 = (v_geom_m3 + k * (self.a0 - self.p_fill_pa) - m * self.v_n) * den;
        // the pressure's terms beyond the linear one: the quadratic, and the cubic and quartic
        // of the polytrope with the same first two derivatives (exponent n + 1 = -v P'' / P')
        let r = 2.0 * self.half_c2 / self.a1;
        let iv = 1.0 / self.v_n;
        let h3 = self.half_c2 * (r - iv) / 3.0;
        let h4 = h3 * (r - 2.0 * iv) / 4.0;
        let nl = |dv: f64| dv * dv * (self.half_c2 + dv * (h3 + dv * h4));
        let dnl = |dv: f64| dv * (2.0 * self.half_c2 + dv * (3.0 * h3 + dv * 4.0 * h4));
        let mut dv = dv1;
        for _ in 0..2 {
            dv = dv1 + k * nl(dv) * den;
        }
        let slope = self.a1 + dnl(dv);
        (self.a0 + self.a1 * dv + nl(dv), slope / (m - k * slope))
    }
}

/// The volume-independent part of an accumulator step, from [`Accumulator::prepare`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Prepared {
    /// Heat-exchange factor of a half step, `exp(-dt / (2 tau))`.
    pub(crate) eps: f64,
    /// Temperature after the first half step, K.
    pub(crate) t_a: f64,
    /// Specific entropy after the first half step (conserved by the compression), J/(kg K).
    pub(crate) s_a: f64,
    /// Isentropic slope `(dT/dv)_s` there, K kg/m3.
    pub(crate) dt_dv_a: f64,
    /// Isentrope curvature `(d2T/dv2)_s` there, K kg2/m6.
    pub(crate) d2t_dv2_a: f64,
    /// Isentropic pressure slope `(dP/dv)_s` there, Pa kg/m3.
    pub(crate) dp_dv_s: f64,
    /// `(dP/dT)_v` there, Pa/K.
    pub(crate) dp_dt_a: f64,
    /// Specific volume at the start of the step, m3/kg.
    pub(crate) v_n: f64,
    /// Pressure after the first half step (at `t_a`, `v_n`), Pa.
    pub(crate) p_a: f64,
    /// `(d2P/dT2)_v` there, Pa/K2.
    pub(crate) d2p_dt2_a: f64,
    /// `d2P/(dT dv)` there, Pa kg/(K m3).
    pub(crate) d2p_dtdv_a: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accumulator::{AccumulatorParams, GasMassModel};

    fn params(tau: f64) -> AccumulatorParams {
        AccumulatorParams {
            thermal_time_constant_s: tau,
            ..AccumulatorParams::test_unit()
        }
    }

    #[test]
    fn equilibrium_without_oil_is_the_charge_state() {
        let acc = Accumulator::new(params(3.0)).unwrap();
        let s = acc.equilibrium(0.16e-3, 0.0, 101325.0).unwrap();
        assert!((s.pressure_pa - 7e6).abs() < 1e-3, "{}", s.pressure_pa);
    }

    #[test]
    fn ideal_gas_mass_differs_by_the_compressibility_factor() {
        // Below its Boyle temperature (327 K) nitrogen has Z < 1 at moderate pressure: the
        // reference equation gives Z = 0.99512 at 7 MPa, 293.15 K (CoolProp), so the ideal-gas
        // Eq. (6) underestimates the mass by about 0.5 %.
        let real = Accumulator::new(params(3.0)).unwrap().mass_kg();
        let ideal = Accumulator::new(AccumulatorParams {
            gas_mass_model: GasMassModel::IdealGas,
            ..params(3.0)
        })
        .unwrap()
        .mass_kg();
        let z = ideal / real;
        assert!((z - 0.99512).abs() < 0.003, "Z = {z}");
    }

    #[test]
    fn oil_compressibility_enlarges_the_gas_volume() {
        let acc = Accumulator::new(params(3.0)).unwrap();
        let kappa = 190e-6 / 1.5e9;
        let s = acc.equilibrium(0.16e-3, kappa, 101325.0).unwrap();
        let vol = acc.gas_volume_m3(&s);
        let expect = 0.16e-3 + kappa * (s.pressure_pa - 101325.0);
        assert!((vol - expect).abs() < 1e-15);
        assert!(vol > 0.16e-3 && s.pressure_pa < 7e6);
    }

    #[test]
    fn the_predictor_follows_the_exact_step_to_third_order() {
        // the predictor against the exact end state of the step for compressions and
        // expansions from 1e-4 to 3e-2 of the geometric volume: at a step's usual compression
        // (1e-3) below 1e-9 of the pressure (7 MPa: 7e-3 Pa, under the flow split's 0.01 Pa
        // tolerance), shrinking at least with the cube of the compression (the quadratic alone
        // leaves about 2e-6 at 1e-2, the polytrope's cubic and quartic 1e-7); the stiffness to
        // second order
        for tau in [f64::INFINITY, 3.0, 0.05] {
            let acc = Accumulator::new(params(tau)).unwrap();
            let kappa = 1.27e-13;
            let s0 = acc.equilibrium(0.16e-3, kappa, 101325.0).unwrap();
            let s1 = acc.advance(&s0, 1e-3, 0.1595e-3, kappa, 101325.0).unwrap();
            let prep = acc.prepare(&s1, 1e-3);
            let pred = acc.predictor(&prep, kappa, 101325.0);
            // the geometric volume at the start: the gas volume less the oil's compression
            let v_start = acc.gas_volume_m3(&s1) - kappa * (s1.pressure_pa - 101325.0);
            let err = |c: f64| {
                let v = v_start * (1.0 - c);
                let exact = acc.finish_with(&prep, v, kappa, 101325.0).unwrap();
                let (p, k) = pred.at(v);
                (
                    (p - exact.pressure_pa).abs() / exact.pressure_pa,
                    (k - exact.dp_dvgeom_pa_m3).abs() / exact.dp_dvgeom_pa_m3.abs(),
                )
            };
            let e: Vec<(f64, (f64, f64))> = [1e-4, 1e-3, 1e-2, 3e-2, -1e-3, -1e-2]
                .iter()
                .map(|&c| (c, err(c)))
                .collect();
            let at = |c: f64| e.iter().find(|x| x.0 == c).unwrap().1;
            assert!(at(1e-4).0 < 1e-12 && at(1e-3).0 < 1e-9, "tau {tau}: {e:?}");
            assert!(at(-1e-3).0 < 1e-9 && at(-1e-2).0 < 1e-6, "tau {tau}: {e:?}");
            assert!(at(1e-2).0 < 2e3 * at(1e-3).0, "tau {tau}: {e:?}");
            assert!(at(3e-2).0 < 1e-5, "tau {tau}: {e:?}");
            assert!(at(1e-4).1 < 1e-8 && at(1e-3).1 < 1e-6, "tau {tau}: {e:?}");
        }
    }

    #[test]
    fn pressure_sensitivity_equals_finite_differences() {
        for tau in [f64::INFINITY, 3.0, 1e-9] {
            let acc = Accumulator::new(params(tau)).unwrap();
            let kappa = 1.27e-13;
            let s0 = acc.equilibrium(0.16e-3, kappa, 101325.0).unwrap();
            let s1 = acc.advance(&s0, 1e-3, 0.1595e-3, kappa, 101325.0).unwrap();
            let prep = acc.prepare(&s1, 1e-3);
            let v = 0.1590e-3;
            let f = acc.finish_with(&prep, v, kappa, 101325.0).unwrap();
            let h = 1e-10;
            let hi = acc
                .finish_with(&prep, v + h, kappa, 101325.0)
                .unwrap()
                .pressure_pa;
            let lo = acc
                .finish_with(&prep, v - h, kappa, 101325.0)
                .unwrap()
                .pressure_pa;
            let fd = (hi - lo) / (2.0 * h);
            assert!(
                (f.dp_dvgeom_pa_m3 / fd - 1.0).abs() < 1e-5,
                "tau {tau}: {} vs {fd}",
                f.dp_dvgeom_pa_m3
            );
        }
    }

    #[test]
    fn bottoming_is_reported() {
        let acc = Accumulator::new(params(f64::INFINITY)).unwrap();
        let s = acc.equilibrium(0.16e-3, 0.0, 0.0).unwrap();
        assert!(matches!(
            acc.advance(&s, 1e-3, -1e-6, 0.0, 0.0),
            Err(AdvanceError::Bottoming { .. })
        ));
        assert!(matches!(
            acc.advance(&s, 1e-3, 1e-9, 0.0, 0.0),
            Err(AdvanceError::Bottoming { .. })
        ));
    }

    #[test]
    fn rejects_bad_parameters() {
        let e = Accumulator::with_prefix(
            AccumulatorParams {
                charge_volume_m3: -1.0,
                ..params(1.0)
            },
            "accumulator_1",
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("accumulator_1.charge_volume_m3"),
            "{e}"
        );
        assert!(Accumulator::new(AccumulatorParams {
            thermal_time_constant_s: -1.0,
            ..params(1.0)
        })
        .is_err());
    }
}
