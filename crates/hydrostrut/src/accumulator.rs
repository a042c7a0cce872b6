//! Hydropneumatic accumulator: a fixed mass of nitrogen behind a rolling diaphragm, compressed
//! by the oil, exchanging heat with its surroundings (the paper's Eqs. 3 and 6-9).
//!
//! ## Governing equations
//! Energy equation of the gas (Otis & Pourmovahed 1985; the paper's Eq. 3), from
//! `du = dq - P dv` with `du = c_v dT + (T (dP/dT)_v - P) dv`:
//!
//! ```text
//! dT/dt = (T_s - T) / tau  -  T (dP/dT)_v / c_v * dv/dt
//! ```
//!
//! Gas mass from the charge state `(P_0, V_0, T_s)` (Eq. 6): `m = V_0 / v(P_0, T_s)` with the real
//! gas (default), or `m = P_0 V_0 / (R T_s)` (the paper's ideal-gas Eq. 6, as an option).
//!
//! Gas volume with oil compressibility (Eqs. 7-8): the caller gives the geometric gas volume
//! `V_geom` (for the single strut `V_0 + A x`) and the oil compliance `kappa = V_oil / beta`; the
//! oil, filled at `p_fill`, shrinks by `kappa (P - p_fill)` and leaves that volume to the gas:
//!
//! ```text
//! m v = V_geom + kappa (P(T, v) - p_fill)
//! ```
//!
//! The paper lags this (Eq. 9 neglects the rate of the oil term); here it is solved exactly at
//! the end of every step, together with the energy equation.
//!
//! ## Integration
//! One step is a Strang splitting of the energy equation into its two exactly solvable parts:
//! 1. heat exchange at constant volume for `dt/2`: `T - T_s` decays by `exp(-dt / (2 tau))`;
//! 2. adiabatic compression to the new volume: the specific entropy `s(T, v)` (derived from the
//!    same equation of state, see [`crate::gas`]) is conserved, so this part has no
//!    time-discretisation error at any speed;
//! 3. heat exchange for another `dt/2`.
//!
//! The end state must satisfy the volume constraint, so steps 2-3 and the constraint are solved
//! together by Newton's method on `(T_b, v)`, the temperature after step 2 and the specific
//! volume. The scheme is second order in `dt` for finite `tau`, exactly isentropic for
//! `tau = inf` (a closed cycle returns to its start state) and exactly isothermal for `tau = 0`.

use crate::error::{ConfigError, GasError};
use crate::gas::{GasPoint, Nitrogen};

/// How the gas mass follows from the charge state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum GasMassModel {
    /// `m = V_0 / v(P_0, T_s)` from the BWR equation of state (default).
    RealGas,
    /// `m = P_0 V_0 / (R T_s)`: the paper's Eq. (6).
    IdealGas,
}

/// Parameters of one accumulator.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct AccumulatorParams {
    /// Charge pressure `P_0`, Pa absolute. Paper: 7 MPa (test layout), 3.65 MPa (full layout).
    pub charge_pressure_pa: f64,
    /// Charge volume `V_0` (gas volume at charge), m3. Not given by the paper for the test unit.
    pub charge_volume_m3: f64,
    /// Thermal time constant `tau`, s: `inf` for adiabatic, 0 for isothermal. Typically 1-10 s.
    pub thermal_time_constant_s: f64,
    /// Ambient (wall) temperature `T_s`, K, also the charge temperature.
    pub ambient_temperature_k: f64,
    /// How the gas mass follows from the charge state.
    pub gas_mass_model: GasMassModel,
}

impl AccumulatorParams {
    /// The test unit of the paper: 7 MPa charge, 0.16 l (assumed), 3 s, 293.15 K, real gas.
    pub fn test_unit() -> Self {
        Self {
            charge_pressure_pa: 7e6,
            charge_volume_m3: 0.16e-3,
            thermal_time_constant_s: 3.0,
            ambient_temperature_k: 293.15,
            gas_mass_model: GasMassModel::RealGas,
        }
    }

    /// Checks the parameters; `prefix` names the configuration section in messages.
    pub fn validate(&self, prefix: &str) -> Result<(), ConfigError> {
        let bad = |name: &str, value: f64, unit: &'static str, reason: &str| ConfigError::Invalid {
            name: format!("{prefix}{name}"),
            value,
            unit,
            reason: reason.into(),
        };
        if !(self.charge_pressure_pa.is_finite() && self.charge_pressure_pa > 0.0) {
            return Err(bad(
                "charge_pressure_pa",
                self.charge_pressure_pa,
                "Pa",
                "must be finite and positive (absolute pressure)",
            ));
        }
        if !(self.charge_volume_m3.is_finite() && self.charge_volume_m3 > 0.0) {
            return Err(bad(
                "charge_volume_m3",
                self.charge_volume_m3,
                "m3",
                "must be finite and positive",
            ));
        }
        if self.thermal_time_constant_s.is_nan() || self.thermal_time_constant_s < 0.0 {
            return Err(bad(
                "thermal_time_constant_s",
                self.thermal_time_constant_s,
                "s",
                "must be 0 (isothermal), positive, or inf (adiabatic)",
            ));
        }
        if !(self.ambient_temperature_k.is_finite()
            && self.ambient_temperature_k > 100.0
            && self.ambient_temperature_k < 600.0)
        {
            return Err(bad(
                "ambient_temperature_k",
                self.ambient_temperature_k,
                "K",
                "must be between 100 and 600 K",
            ));
        }
        Ok(())
    }
}

/// State of the gas in an accumulator: small `Copy` data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GasState {
    /// Gas temperature `T`, K.
    pub temperature_k: f64,
    /// Specific volume `v`, m3/kg.
    pub specific_volume_m3_kg: f64,
    /// Gas pressure `P(T, v)`, Pa absolute.
    pub pressure_pa: f64,
    /// The equation of state evaluated by the step that made this state (at the temperature
    /// before its last half step of heat exchange), so that the next step can start from it
    /// instead of evaluating it anew. Used only while `temperature_k` and
    /// `specific_volume_m3_kg` are unchanged.
    pub carry: Option<Carry>,
}

/// What a step hands to the next (see [`GasState::carry`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Carry {
    /// Properties at the temperature after the adiabatic compression and the state's volume.
    pub point: GasPoint,
    /// `(dc_v/dT)_v` there, J/(kg K2).
    pub dcv_dt: f64,
    /// Isentrope curvature there, K kg2/m6.
    pub curvature: f64,
    /// The state temperature this belongs to, K.
    pub for_temperature_k: f64,
}

/// Why an accumulator step failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AdvanceError {
    /// The gas volume would be exhausted (or its density beyond the equation of state).
    Bottoming {
        /// Gas volume that was asked for, m3.
        gas_volume_m3: f64,
    },
    /// Newton's method did not converge.
    NoConvergence {
        /// Last residual of the volume constraint, m3.
        residual_m3: f64,
        /// Iterations spent.
        iterations: usize,
    },
}

/// Whether a specific volume (m3/kg) is inside the equation of state's domain (NaN is not).
#[inline]
fn in_domain(v: f64) -> bool {
    v > 0.0 && 1.0 / v <= Nitrogen::MAX_DENSITY_KG_M3
}

/// An accumulator built from its parameters: gas mass fixed, ready to step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accumulator {
    gas: Nitrogen,
    params: AccumulatorParams,
    mass_kg: f64,
}

impl Accumulator {
    /// Builds the accumulator, computing the gas mass from the charge state.
    ///
    /// ```
    /// use hydrostrut::accumulator::{Accumulator, AccumulatorParams};
    /// let acc = Accumulator::new(AccumulatorParams::test_unit()).unwrap();
    /// // 0.16 l of nitrogen at 7 MPa and 20 degC: 12.94 g by the reference equation (CoolProp)
    /// assert!((acc.mass_kg() / 0.012936 - 1.0).abs() < 0.003);
    /// ```
    pub fn new(params: AccumulatorParams) -> Result<Self, ConfigError> {
        Self::with_prefix(params, "")
    }

    /// As [`Accumulator::new`], naming the configuration section `prefix` in messages.
    pub fn with_prefix(params: AccumulatorParams, prefix: &str) -> Result<Self, ConfigError> {
        params.validate(prefix)?;
        let gas = Nitrogen::default();
        let t = params.ambient_temperature_k;
        let mass_kg = match params.gas_mass_model {
            GasMassModel::IdealGas => {
                params.charge_pressure_pa * params.charge_volume_m3 / (gas.bwr.r * t)
            }
            GasMassModel::RealGas => {
                let v = gas
                    .specific_volume(params.charge_pressure_pa, t)
                    .map_err(|e| ConfigError::Invalid {
                        name: format!("{prefix}charge_pressure_pa"),
                        value: params.charge_pressure_pa,
                        unit: "Pa",
                        reason: e.to_string(),
                    })?;
                params.charge_volume_m3 / v
            }
        };
        Ok(Self {
            gas,
            params,
            mass_kg,
        })
    }

    /// Gas mass `m`, kg.
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }

    /// The parameters.
    pub fn params(&self) -> &AccumulatorParams {
        &self.params
    }

    /// The gas model.
    pub fn gas(&self) -> &Nitrogen {
        &self.gas
    }

    /// Gas volume `V = m v`, m3.
    pub fn gas_volume_m3(&self, s: &GasState) -> f64 {
        self.mass_kg * s.specific_volume_m3_kg
    }

    /// State at temperature `t` (K) and gas volume `volume` (m3).
    pub fn state_at(&self, t: f64, volume_m3: f64) -> Result<GasState, GasError> {
        let v = volume_m3 / self.mass_kg;
        self.gas.check(t, v)?;
        Ok(GasState {
            temperature_k: t,
            specific_volume_m3_kg: v,
            pressure_pa: self.gas.pressure(t, v),
            carry: None,
        })
    }

    /// Thermal equilibrium at ambient temperature with the volume constraint
    /// `m v = v_geom + kappa (P - p_fill)` (see the module docs).
    pub fn equilibrium(
        &self,
        v_geom_m3: f64,
        kappa_m3_pa: f64,
        p_fill_pa: f64,
    ) -> Result<GasState, AdvanceError> {
        let t = self.params.ambient_temperature_k;
        if v_geom_m3.is_nan() || v_geom_m3 <= 0.0 {
            return Err(AdvanceError::Bottoming {
                gas_volume_m3: v_geom_m3,
            });
        }
        let m = self.mass_kg;
        let mut v = v_geom_m3 / m;
        let mut r = f64::INFINITY;
        for _ in 0..50 {
            if !in_domain(v) {
                return Err(AdvanceError::Bottoming {
                    gas_volume_m3: m * v,
                });
            }
            let b = self.gas.bwr.eval(t, v);
            r = m * v - v_geom_m3 - kappa_m3_pa * (b.pressure - p_fill_pa);
            let dv = -r / (m - kappa_m3_pa * b.dp_dv);
            v += dv;
            if dv.abs() <= 1e-14 * v {
                if !in_domain(v) {
                    return Err(AdvanceError::Bottoming {
                        gas_volume_m3: m * v,
                    });
                }
                return Ok(GasState {
                    temperature_k: t,
                    specific_volume_m3_kg: v,
                    pressure_pa: self.gas.pressure(t, v),
                    carry: None,
                });
            }
        }
        Err(AdvanceError::NoConvergence {
            residual_m3: r,
            iterations: 50,
        })
    }

    /// Advances the gas by `dt` (s) to the end state that satisfies
    /// `m v = v_geom + kappa (P - p_fill)`. Allocates nothing.
    #[inline]
    pub fn advance(
        &self,
        state: &GasState,
        dt: f64,
        v_geom_m3: f64,
        kappa_m3_pa: f64,
        p_fill_pa: f64,
    ) -> Result<GasState, AdvanceError> {
        self.finish(&self.prepare(state, dt), v_geom_m3, kappa_m3_pa, p_fill_pa)
    }

    /// The part of a step that does not depend on the end volume (the first half step of heat
    /// exchange): computed once per step, then [`Accumulator::finish`] may be called for as many
    /// trial end volumes as a flow split needs.
    #[inline]
    pub fn prepare(&self, state: &GasState, dt: f64) -> Prepared {
        self.prepare_with(state, self.half_step_decay(dt))
    }

    /// The heat-exchange factor of a half step, `exp(-dt / (2 tau))` (1 for `tau = inf`, 0 for
    /// `tau = 0`), for [`Accumulator::prepare_with`].
    #[inline]
    pub fn half_step_decay(&self, dt: f64) -> f64 {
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
    pub fn prepare_with(&self, state: &GasState, eps: f64) -> Prepared {
        let ts = self.params.ambient_temperature_k;
        let t_a = ts + (state.temperature_k - ts) * eps;
        let (start, curvature) = match state.carry {
            Some(c)
                if c.for_temperature_k == state.temperature_k
                    && c.point.specific_volume_m3_kg == state.specific_volume_m3_kg
                    && (t_a - c.point.temperature_k).abs() < 1.0 =>
            {
                // The previous step's evaluation, moved to t_a at constant volume. At fixed v the
                // BWR equation is exactly P = alpha T + beta + gamma / T^2, its c_v - c_v0 and
                // s - s_ideal exactly proportional to 1 / T^3, so pressure, entropy and c_v move
                // exactly; (dP/dv)_T and d2P/(dT dv), used only by the predictor and the
                // Jacobian, to first order.
                let g = &c.point;
                let (t0, t1) = (g.temperature_k, t_a);
                let d = t1 - t0;
                let (it0, it1) = (1.0 / t0, 1.0 / t1);
                let r = t0 * it1;
                let r3 = r * r * r;
                let (cv0_1, s0_1, dcv0_1) = self.ideal_at(t1);
                let s0_0 = g.s0_j_kg_k;
                let cv_res = g.cv_j_kg_k - g.cv0_j_kg_k;
                let t0_2 = t0 * t0;
                let gamma = g.d2p_dt2 * t0_2 * t0_2 * (1.0 / 6.0);
                let alpha = g.dp_dt_pa_k + 2.0 * gamma * it0 * it0 * it0;
                let beta = g.pressure_pa - alpha * t0 - gamma * it0 * it0;
                let p = GasPoint {
                    temperature_k: t1,
                    specific_volume_m3_kg: g.specific_volume_m3_kg,
                    pressure_pa: alpha * t1 + beta + gamma * it1 * it1,
                    dp_dt_pa_k: alpha - 2.0 * gamma * it1 * it1 * it1,
                    dp_dv_pa_kg_m3: g.dp_dv_pa_kg_m3 + g.d2p_dtdv * d,
                    cv_j_kg_k: cv0_1 + cv_res * r3,
                    cv0_j_kg_k: cv0_1,
                    // s_res = A + B / T^3 with B = -cv_res T^3 / 3
                    entropy_j_kg_k: g.entropy_j_kg_k + (s0_1 - s0_0) - cv_res / 3.0 * (r3 - 1.0),
                    d2p_dt2: g.d2p_dt2 * r3 * r,
                    d2p_dtdv: g.d2p_dtdv,
                    s0_j_kg_k: s0_1,
                    dcv0_dt: dcv0_1,
                };
                (p, c.curvature)
            }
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
        }
    }

    /// The end state of `fin` with the evaluation carried to the next step (see
    /// [`GasState::carry`]).
    pub fn with_carry(&self, fin: &Finished) -> GasState {
        let gb = &fin.last;
        let (dt_b, dv) = fin.update;
        let (t_b, v) = (gb.temperature_k + dt_b, gb.specific_volume_m3_kg + dv);
        // the properties at the converged (t_b, v), to first order in the update
        let dcv0 = gb.dcv0_dt;
        let it = 1.0 / gb.temperature_k;
        let dcv_dt = dcv0 - 3.0 * (gb.cv_j_kg_k - gb.cv0_j_kg_k) * it;
        let point = GasPoint {
            temperature_k: t_b,
            specific_volume_m3_kg: v,
            pressure_pa: gb.pressure_pa + gb.dp_dt_pa_k * dt_b + gb.dp_dv_pa_kg_m3 * dv,
            dp_dt_pa_k: gb.dp_dt_pa_k + gb.d2p_dt2 * dt_b + gb.d2p_dtdv * dv,
            dp_dv_pa_kg_m3: gb.dp_dv_pa_kg_m3 + gb.d2p_dtdv * dt_b,
            cv_j_kg_k: gb.cv_j_kg_k + dcv_dt * dt_b + gb.temperature_k * gb.d2p_dt2 * dv,
            cv0_j_kg_k: gb.cv0_j_kg_k + dcv0 * dt_b,
            entropy_j_kg_k: gb.entropy_j_kg_k + gb.cv_j_kg_k * it * dt_b + gb.dp_dt_pa_k * dv,
            d2p_dt2: gb.d2p_dt2,
            d2p_dtdv: gb.d2p_dtdv,
            s0_j_kg_k: gb.s0_j_kg_k + gb.cv0_j_kg_k * it * dt_b,
            dcv0_dt: dcv0,
        };
        let carry = Carry {
            point,
            dcv_dt,
            curvature: self.gas.isentrope_curvature(&point),
            for_temperature_k: fin.temperature_k,
        };
        GasState {
            carry: Some(carry),
            ..fin.state()
        }
    }

    /// `(c_v0, integral c_v0/T dT, dc_v0/dT)` of the gas at `t` (K).
    #[inline]
    fn ideal_at(&self, t: f64) -> (f64, f64, f64) {
        match self.gas.ideal_table {
            Some(table) => table.eval3(t),
            None => (
                self.gas.ideal.cv0(t),
                self.gas.ideal.entropy_integral(t),
                (self.gas.ideal.cv0(t + 1e-3) - self.gas.ideal.cv0(t - 1e-3)) / 2e-3,
            ),
        }
    }

    /// Completes a step prepared by [`Accumulator::prepare`]: the adiabatic compression to the
    /// volume that satisfies the constraint and the second half step of heat exchange.
    #[inline]
    pub fn finish(
        &self,
        prep: &Prepared,
        v_geom_m3: f64,
        kappa_m3_pa: f64,
        p_fill_pa: f64,
    ) -> Result<GasState, AdvanceError> {
        self.finish_with(prep, v_geom_m3, kappa_m3_pa, p_fill_pa)
            .map(|f| self.with_carry(&f))
    }

    /// As [`Accumulator::finish`], returning the raw result with the sensitivity of the end
    /// pressure to the geometric gas volume ([`Accumulator::with_carry`] makes the state).
    #[inline]
    pub fn finish_with(
        &self,
        prep: &Prepared,
        v_geom_m3: f64,
        kappa_m3_pa: f64,
        p_fill_pa: f64,
    ) -> Result<Finished, AdvanceError> {
        if v_geom_m3.is_nan() || v_geom_m3 <= 0.0 {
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
pub struct Finished {
    /// End temperature, K.
    pub temperature_k: f64,
    /// End specific volume, m3/kg.
    pub specific_volume_m3_kg: f64,
    /// End pressure, Pa.
    pub pressure_pa: f64,
    /// The last evaluation of the equation of state (before the final update).
    pub last: GasPoint,
    /// The final Newton update `(dT_b, dv)`.
    pub update: (f64, f64),
    /// Sensitivity of the end pressure to the geometric gas volume, `dP/dV_geom`, Pa/m3
    /// (negative: less volume, more pressure).
    pub dp_dvgeom_pa_m3: f64,
}

impl Finished {
    /// The end state, without the evaluation carried to the next step (see
    /// [`Accumulator::with_carry`]).
    #[inline]
    pub fn state(&self) -> GasState {
        GasState {
            temperature_k: self.temperature_k,
            specific_volume_m3_kg: self.specific_volume_m3_kg,
            pressure_pa: self.pressure_pa,
            carry: None,
        }
    }
}

/// The volume-independent part of an accumulator step, from [`Accumulator::prepare`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prepared {
    /// Heat-exchange factor of a half step, `exp(-dt / (2 tau))`.
    pub eps: f64,
    /// Temperature after the first half step, K.
    pub t_a: f64,
    /// Specific entropy after the first half step (conserved by the compression), J/(kg K).
    pub s_a: f64,
    /// Isentropic slope `(dT/dv)_s` there, K kg/m3.
    pub dt_dv_a: f64,
    /// Isentrope curvature `(d2T/dv2)_s` there, K kg2/m6.
    pub d2t_dv2_a: f64,
    /// Isentropic pressure slope `(dP/dv)_s` there, Pa kg/m3.
    pub dp_dv_s: f64,
    /// `(dP/dT)_v` there, Pa/K.
    pub dp_dt_a: f64,
    /// Specific volume at the start of the step, m3/kg.
    pub v_n: f64,
    /// Pressure after the first half step (at `t_a`, `v_n`), Pa.
    pub p_a: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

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
            "accumulator_1.",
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
