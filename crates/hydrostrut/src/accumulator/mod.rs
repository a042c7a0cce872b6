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

mod carry;
mod params;
mod spring;
mod step;

pub use params::{AccumulatorKeys, AccumulatorParams, GasMassModel};
pub(crate) use spring::GasSpring;
pub(crate) use step::{Finished, Predictor, Prepared};

use crate::error::{ConfigError, GasError};
use crate::gas::Nitrogen;
use carry::Carry;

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
    pub(crate) carry: Option<Carry>,
}

impl GasState {
    /// The state without the evaluation carried from the step that made it: the next step then
    /// evaluates the equation of state anew (same result to rounding, more work).
    pub fn uncached(&self) -> Self {
        Self {
            carry: None,
            ..*self
        }
    }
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
    /// A volume or state that is not a number (NaN or infinite): not a bottoming.
    NotFinite {
        /// Which quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
    },
}

/// Whether a specific volume (m3/kg) is inside the equation of state's domain (NaN is not).
#[inline]
pub(crate) fn in_domain(v: f64) -> bool {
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

    /// As [`Accumulator::new`], naming the configuration section `section` (such as
    /// `"accumulator_1"`) in messages.
    pub fn with_prefix(params: AccumulatorParams, section: &str) -> Result<Self, ConfigError> {
        params.validate(section)?;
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
                        name: crate::params::qualified(
                            section,
                            AccumulatorParams::KEYS.charge_pressure_pa,
                        ),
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
                return Ok(self.state_at_point(self.gas.point(t, v)));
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
}
