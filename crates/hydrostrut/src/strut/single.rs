//! The single-accumulator strut of the paper's test layout (Figure 2, right; Eqs. 1, 6-9).
//!
//! ```text
//! F      = -A (p_strut - p_atm) + F_f(v)                       (Eq. 1, gauge rod force)
//! p_strut = P_gas + dp_valve(v, i_eff)
//! V_gas  = V_0 + A x + (V_oil / beta) (P_gas - p_atm)          (Eqs. 7-8)
//! ```
//!
//! `A` is the piston area (used for both the rod force and the displaced volume, as in the
//! paper), `p_atm` the atmospheric pressure on the outside of the rod and at which the oil was
//! filled. The paper writes Eq. (1) with the accumulator pressure alone; with absolute pressures
//! the force on the rod is the gauge pressure times the area, and `atmospheric_pressure_pa = 0`
//! recovers the paper's form.

use super::{StepOutput, StrutInput, StrutModel};
use crate::accumulator::{Accumulator, AccumulatorParams, AdvanceError, GasState};
use crate::error::{ConfigError, StepError};
use crate::friction::FrictionCurve;
use crate::valve::{CurrentResponse, ValveMap};

/// Hydraulic oil filling the strut.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct OilParams {
    /// Oil volume the unit was filled with, `V_oil`, m3. Paper: 190 ml (test layout).
    pub volume_m3: f64,
    /// Effective bulk modulus `beta`, Pa (mineral oil 1.4-1.8 GPa; entrained air lowers it).
    pub bulk_modulus_pa: f64,
}

/// Physical parameters of the single-accumulator strut.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleStrutParams {
    /// Piston diameter, m. Paper: 32 mm.
    pub piston_diameter_m: f64,
    /// Atmospheric pressure outside the rod and at oil filling, Pa.
    pub atmospheric_pressure_pa: f64,
    /// The oil.
    pub oil: OilParams,
    /// The accumulator.
    pub accumulator: AccumulatorParams,
    /// Response of valve 1 to its current.
    pub response: CurrentResponse,
    /// Largest valve current, A. Paper: 1.5 A.
    pub max_current_a: f64,
}

impl SingleStrutParams {
    /// The paper's test layout: 32 mm piston, 190 ml oil, 7 MPa charge, 40 ms valve response.
    pub fn test_layout() -> Self {
        Self {
            piston_diameter_m: 0.032,
            atmospheric_pressure_pa: 101_325.0,
            oil: OilParams {
                volume_m3: 190e-6,
                bulk_modulus_pa: 1.5e9,
            },
            accumulator: AccumulatorParams::test_unit(),
            response: CurrentResponse::default(),
            max_current_a: 1.5,
        }
    }
}

/// State of the single-accumulator strut.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleState {
    /// Simulated time, s.
    pub time_s: f64,
    /// Gas state of the accumulator.
    pub gas: GasState,
    /// Effective valve current, A.
    pub current_eff_a: f64,
}

/// The single-accumulator strut, built and checked.
#[derive(Debug, Clone)]
pub struct SingleStrut {
    params: SingleStrutParams,
    area_m2: f64,
    kappa_m3_pa: f64,
    accumulator: Accumulator,
    map: ValveMap,
    friction: FrictionCurve,
}

fn positive(name: &str, value: f64, unit: &'static str) -> Result<(), ConfigError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ConfigError::Invalid {
            name: name.into(),
            value,
            unit,
            reason: "must be finite and positive".into(),
        })
    }
}

impl SingleStrut {
    /// Builds the strut from its parameters, valve map and friction curve.
    ///
    /// ```
    /// use hydrostrut::friction::FrictionCurve;
    /// use hydrostrut::strut::{SingleStrut, SingleStrutParams, StrutInput, StrutModel};
    /// use hydrostrut::valve::ValveMap;
    /// let strut = SingleStrut::new(
    ///     SingleStrutParams::test_layout(),
    ///     ValveMap::embedded_default(),
    ///     FrictionCurve::embedded_default(),
    /// )
    /// .unwrap();
    /// let rest = StrutInput::default();
    /// let (mut state, out) = strut.start(0.0, &rest).unwrap();
    /// assert!(out.force_n < -5000.0); // the gas spring carries about 5.5 kN
    /// // one 1 ms step compressing at 0.1 m/s
    /// let input = StrutInput { displacement_m: -1e-4, velocity_m_s: -0.1, ..rest };
    /// let out = strut.step(&mut state, 1e-3, &input).unwrap();
    /// assert!(out.friction_n < 0.0 && out.damping_force_n < 0.0);
    /// ```
    pub fn new(
        params: SingleStrutParams,
        map: ValveMap,
        friction: FrictionCurve,
    ) -> Result<Self, ConfigError> {
        positive("strut.piston_diameter_m", params.piston_diameter_m, "m")?;
        if !(params.atmospheric_pressure_pa.is_finite() && params.atmospheric_pressure_pa >= 0.0) {
            return Err(ConfigError::Invalid {
                name: "strut.atmospheric_pressure_pa".into(),
                value: params.atmospheric_pressure_pa,
                unit: "Pa",
                reason: "must be finite and not negative".into(),
            });
        }
        if !(params.oil.volume_m3.is_finite() && params.oil.volume_m3 >= 0.0) {
            return Err(ConfigError::Invalid {
                name: "oil.volume_m3".into(),
                value: params.oil.volume_m3,
                unit: "m3",
                reason: "must be finite and not negative".into(),
            });
        }
        positive("oil.bulk_modulus_pa", params.oil.bulk_modulus_pa, "Pa")?;
        positive("valve_1.max_current_a", params.max_current_a, "A")?;
        params.response.validate("valve_1.")?;
        let (i_lo, i_hi) = map.current_range();
        if i_hi > params.max_current_a || i_lo < 0.0 {
            return Err(ConfigError::Other(format!(
                "{}: valve map currents {i_lo}..{i_hi} A exceed valve_1.max_current_a = {} A",
                map.source(),
                params.max_current_a
            )));
        }
        let accumulator = Accumulator::with_prefix(params.accumulator, "accumulator_1.")?;
        let area_m2 = std::f64::consts::PI * params.piston_diameter_m.powi(2) / 4.0;
        Ok(Self {
            params,
            area_m2,
            kappa_m3_pa: params.oil.volume_m3 / params.oil.bulk_modulus_pa,
            accumulator,
            map,
            friction,
        })
    }

    /// Piston area `A`, m2.
    pub fn area_m2(&self) -> f64 {
        self.area_m2
    }

    /// The parameters.
    pub fn params(&self) -> &SingleStrutParams {
        &self.params
    }

    /// The accumulator.
    pub fn accumulator(&self) -> &Accumulator {
        &self.accumulator
    }

    /// The valve map.
    pub fn valve_map(&self) -> &ValveMap {
        &self.map
    }

    /// The friction curve.
    pub fn friction(&self) -> &FrictionCurve {
        &self.friction
    }

    fn check_input(&self, time_s: f64, input: &StrutInput) -> Result<(), StepError> {
        for (name, value) in [
            ("displacement_m", input.displacement_m),
            ("velocity_m_s", input.velocity_m_s),
        ] {
            if !value.is_finite() {
                return Err(StepError::BadInput {
                    time_s,
                    name,
                    value,
                    reason: "must be finite",
                });
            }
        }
        let i = input.current_1_a;
        if !(i >= 0.0 && i <= self.params.max_current_a) {
            return Err(StepError::CurrentOutOfRange {
                time_s,
                valve: 1,
                current_a: i,
                max_a: self.params.max_current_a,
            });
        }
        Ok(())
    }

    fn geometric_volume(&self, x: f64) -> f64 {
        self.params.accumulator.charge_volume_m3 + self.area_m2 * x
    }

    fn map_advance_error(&self, time_s: f64, x: f64, e: AdvanceError) -> StepError {
        match e {
            AdvanceError::Bottoming { gas_volume_m3 } => StepError::Bottoming {
                time_s,
                accumulator: 1,
                gas_volume_m3,
                reason: format!(
                    "displacement {x} m leaves no gas volume the equation of state covers (charge volume {} m3)",
                    self.params.accumulator.charge_volume_m3
                ),
            },
            AdvanceError::NoConvergence { residual_m3 } => StepError::NoConvergence {
                time_s,
                what: "accumulator 1 state",
                iterations: 30,
                residual: residual_m3,
            },
        }
    }

    fn output(&self, state: &SingleState, input: &StrutInput) -> Result<StepOutput, StepError> {
        let v = input.velocity_m_s;
        let p_gas = state.gas.pressure_pa;
        let dp = self.map.pressure_drop(v, state.current_eff_a);
        let p_strut = p_gas + dp;
        if p_strut.is_nan() || p_strut <= 0.0 {
            return Err(StepError::Cavitation {
                time_s: state.time_s,
                p_strut_pa: p_strut,
                p_gas_pa: p_gas,
                dp_valve_pa: dp,
                velocity_m_s: v,
            });
        }
        let p_atm = self.params.atmospheric_pressure_pa;
        let friction = self.friction.force(v);
        let spring = -self.area_m2 * (p_gas - p_atm);
        let damping = -self.area_m2 * dp;
        Ok(StepOutput {
            time_s: state.time_s,
            displacement_m: input.displacement_m,
            velocity_m_s: v,
            force_n: spring + damping + friction,
            p_strut_pa: p_strut,
            p_gas_1_pa: p_gas,
            t_gas_1_k: state.gas.temperature_k,
            v_gas_1_m3: self.accumulator.gas_volume_m3(&state.gas),
            dp_valve_1_pa: dp,
            current_cmd_1_a: input.current_1_a,
            current_eff_1_a: state.current_eff_a,
            friction_n: friction,
            spring_force_n: spring,
            damping_force_n: damping,
        })
    }
}

impl StrutModel for SingleStrut {
    type State = SingleState;

    fn start(
        &self,
        time_s: f64,
        input: &StrutInput,
    ) -> Result<(SingleState, StepOutput), StepError> {
        self.check_input(time_s, input)?;
        let x = input.displacement_m;
        let gas = self
            .accumulator
            .equilibrium(
                self.geometric_volume(x),
                self.kappa_m3_pa,
                self.params.atmospheric_pressure_pa,
            )
            .map_err(|e| self.map_advance_error(time_s, x, e))?;
        let state = SingleState {
            time_s,
            gas,
            current_eff_a: input.current_1_a,
        };
        let out = self.output(&state, input)?;
        Ok((state, out))
    }

    #[inline]
    fn step(
        &self,
        state: &mut SingleState,
        dt: f64,
        input: &StrutInput,
    ) -> Result<StepOutput, StepError> {
        let time_s = state.time_s + dt;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(StepError::BadInput {
                time_s: state.time_s,
                name: "dt",
                value: dt,
                reason: "must be finite and positive",
            });
        }
        self.check_input(time_s, input)?;
        let x = input.displacement_m;
        let gas = self
            .accumulator
            .advance(
                &state.gas,
                dt,
                self.geometric_volume(x),
                self.kappa_m3_pa,
                self.params.atmospheric_pressure_pa,
            )
            .map_err(|e| self.map_advance_error(time_s, x, e))?;
        let next = SingleState {
            time_s,
            gas,
            current_eff_a: self
                .params
                .response
                .advance(state.current_eff_a, input.current_1_a, dt),
        };
        let out = self.output(&next, input)?;
        *state = next;
        Ok(out)
    }
}
