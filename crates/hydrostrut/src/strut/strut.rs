//! The strut: one or two accumulators, each behind its own valve (the paper's Figure 2).
//!
//! ```text
//! F       = -A (p_strut - p_atm) + F_f(v)                             (Eqs. 1 and 13)
//! p_strut = P_i + dp_Vi(Q_i)        for every open path i             (Eq. 11)
//! Q3      = -A v = Q1 + Q2                                            (Eq. 10)
//! V_gas,i = V_0,i - V_oil,in,i + kappa_i (P_i - p_atm)                (Eqs. 7-8)
//! ```
//!
//! `A` is the piston area (rod force and displaced volume, as in the paper), `p_atm` the
//! atmospheric pressure outside the rod and at oil filling (0 recovers the paper's Eq. 1). The
//! oil's compressibility is lumped with the accumulators as in Eq. (8): `kappa_i = V_oil / beta`
//! shared in proportion to the charge volumes. With every valve blocked, only the oil between the
//! piston and the valves is compressed: `dp_strut = (beta / V_strut_side) dV_displaced`.
//!
//! Each step: the valve currents follow their commands ([`crate::valve::CurrentResponse`]); a
//! valve whose damping current reaches its blocking threshold passes no flow; the oil displaced
//! over the step, `-A (x_n+1 - x_n)`, goes to the open accumulators, divided by the flow split
//! ([`super::flow_split`]) when both are open; the oil volume each accumulator receives is the
//! trapezoidal integral of its valve flow, and the second takes the remainder, so that the oil
//! volume is conserved exactly.

use super::flow_split::{self, SplitError, SplitParams};
use super::{StepOutput, StrutInput, StrutModel};
use crate::accumulator::{
    Accumulator, AccumulatorParams, AdvanceError, Finished, GasState, Prepared,
};
use crate::error::{ConfigError, StepError};
use crate::friction::FrictionCurve;
use crate::valve::{SliceKey, Valve, ValveMap, ValveParams, ValveSlice};

/// Hydraulic oil filling the strut.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct OilParams {
    /// Oil volume the unit was filled with, `V_oil`, m3. Paper: 190 ml (test layout).
    pub volume_m3: f64,
    /// Effective bulk modulus `beta`, Pa (mineral oil 1.4-1.8 GPa; entrained air lowers it).
    pub bulk_modulus_pa: f64,
    /// Oil between the piston and the valves, m3: the only compliance when every valve blocks.
    pub strut_side_volume_m3: f64,
}

/// One accumulator with its valve.
#[derive(Debug, Clone)]
pub struct BranchParams {
    /// The accumulator.
    pub accumulator: AccumulatorParams,
    /// The valve's map.
    pub map: ValveMap,
    /// The valve's convention and response.
    pub valve: ValveParams,
}

/// Physical and numerical parameters of a strut.
#[derive(Debug, Clone)]
pub struct StrutParams {
    /// Piston diameter, m. Paper: 32 mm.
    pub piston_diameter_m: f64,
    /// Atmospheric pressure outside the rod and at oil filling, Pa.
    pub atmospheric_pressure_pa: f64,
    /// The oil.
    pub oil: OilParams,
    /// One (test layout) or two (full layout) accumulators with their valves.
    pub branches: Vec<BranchParams>,
    /// Friction.
    pub friction: FrictionCurve,
    /// The flow split (two branches only).
    pub split: SplitParams,
}

/// State of a strut: small `Copy` data owned by the caller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrutState {
    /// Simulated time, s.
    pub time_s: f64,
    /// Displacement at the end of the last step, m.
    pub displacement_m: f64,
    /// Gas states (the second unused with one accumulator).
    pub gas: [GasState; 2],
    /// Effective damping currents of the valves, A.
    pub damping_current_a: [f64; 2],
    /// Valve flows at the end of the last step, m3/s (positive into the accumulator).
    pub flow_m3_s: [f64; 2],
    /// Oil volume each accumulator has received since the start, m3.
    pub oil_received_m3: [f64; 2],
    /// Oil volume displaced by the piston since the start, `-A (x - x_0)`, m3.
    pub oil_displaced_m3: f64,
    /// Oil volume held compressed in the strut while every valve blocks, m3.
    pub oil_stored_m3: f64,
    /// Strut pressure at the end of the last step, Pa.
    pub p_strut_pa: f64,
    /// Step for which `decay` holds, s.
    pub cached_dt_s: f64,
    /// Decay factors of that step: heat exchange of each accumulator, closing and opening of
    /// each valve.
    pub decay: [f64; 6],
    /// Each valve's map at its last damping current (kept while the current is unchanged).
    pub map_cache: [Option<SliceKey>; 2],
}

/// A strut built from its parameters: immutable, shared by any number of states.
#[derive(Debug, Clone)]
pub struct Strut {
    area_m2: f64,
    p_atm: f64,
    kappa_strut_m3_pa: f64,
    n: usize,
    acc: [Accumulator; 2],
    valve: [Valve; 2],
    kappa: [f64; 2],
    v0: [f64; 2],
    friction: FrictionCurve,
    split: SplitParams,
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

/// What a flow-split residual evaluation produces.
#[derive(Clone, Copy)]
struct Trial {
    fin: [Finished; 2],
    dp: [f64; 2],
    received: [f64; 2],
    /// `dP_i / d(received_i)`, Pa/m3.
    stiffness: [f64; 2],
    /// `d dp_i / dQ_i`, Pa s/m3.
    dp_slope: [f64; 2],
}

impl Strut {
    /// Builds the strut.
    ///
    /// ```
    /// use hydrostrut::config::StrutConfig;
    /// use hydrostrut::strut::{StrutInput, StrutModel};
    /// let strut = StrutConfig::test_layout().build(std::path::Path::new(".")).unwrap();
    /// let rest = StrutInput::default();
    /// let (mut state, out) = strut.start(0.0, &rest).unwrap();
    /// assert!(out.force_n < -5000.0); // the gas spring carries about 5.5 kN
    /// // one 1 ms step compressing at 0.1 m/s
    /// let input = StrutInput { displacement_m: -1e-4, velocity_m_s: -0.1, ..rest };
    /// let out = strut.step(&mut state, 1e-3, &input).unwrap();
    /// assert!(out.friction_n < 0.0 && out.damping_force_n < 0.0);
    /// ```
    pub fn new(p: StrutParams) -> Result<Self, ConfigError> {
        positive("strut.piston_diameter_m", p.piston_diameter_m, "m")?;
        if !(p.atmospheric_pressure_pa.is_finite() && p.atmospheric_pressure_pa >= 0.0) {
            return Err(ConfigError::Invalid {
                name: "strut.atmospheric_pressure_pa".into(),
                value: p.atmospheric_pressure_pa,
                unit: "Pa",
                reason: "must be finite and not negative".into(),
            });
        }
        if !(p.oil.volume_m3.is_finite() && p.oil.volume_m3 >= 0.0) {
            return Err(ConfigError::Invalid {
                name: "oil.volume_m3".into(),
                value: p.oil.volume_m3,
                unit: "m3",
                reason: "must be finite and not negative".into(),
            });
        }
        positive("oil.bulk_modulus_pa", p.oil.bulk_modulus_pa, "Pa")?;
        positive("oil.strut_side_volume_m3", p.oil.strut_side_volume_m3, "m3")?;
        positive("flow_split.tolerance_pa", p.split.tolerance_pa, "Pa")?;
        positive(
            "flow_split.paper_threshold_pa",
            p.split.paper_threshold_pa,
            "Pa",
        )?;
        if p.branches.is_empty() || p.branches.len() > 2 {
            return Err(ConfigError::Other(format!(
                "a strut has 1 or 2 accumulators, not {}",
                p.branches.len()
            )));
        }
        let area_m2 = std::f64::consts::PI * p.piston_diameter_m.powi(2) / 4.0;
        let mut acc = Vec::new();
        let mut valve = Vec::new();
        for (k, b) in p.branches.iter().enumerate() {
            acc.push(Accumulator::with_prefix(
                b.accumulator,
                &format!("accumulator_{}.", k + 1),
            )?);
            valve.push(Valve::new(
                b.map.clone(),
                b.valve,
                area_m2,
                &format!("valve_{}.", k + 1),
            )?);
        }
        let n = acc.len();
        if n == 1 {
            acc.push(acc[0]);
            valve.push(valve[0].clone());
        }
        let total_v0: f64 = p
            .branches
            .iter()
            .map(|b| b.accumulator.charge_volume_m3)
            .sum();
        let mut kappa = [0.0; 2];
        let mut v0 = [0.0; 2];
        for k in 0..2 {
            v0[k] = acc[k].params().charge_volume_m3;
            kappa[k] = if k < n {
                p.oil.volume_m3 / p.oil.bulk_modulus_pa * v0[k] / total_v0
            } else {
                0.0
            };
        }
        let valve: [Valve; 2] = [valve[0].clone(), valve[1].clone()];
        Ok(Self {
            area_m2,
            p_atm: p.atmospheric_pressure_pa,
            kappa_strut_m3_pa: p.oil.strut_side_volume_m3 / p.oil.bulk_modulus_pa,
            n,
            acc: [acc[0], acc[1]],
            valve,
            kappa,
            v0,
            friction: p.friction,
            split: p.split,
        })
    }

    /// Piston area `A`, m2.
    pub fn area_m2(&self) -> f64 {
        self.area_m2
    }

    /// Compliance of the oil between piston and valves, `V_strut_side / beta`, m3/Pa.
    pub fn strut_side_compliance_m3_pa(&self) -> f64 {
        self.kappa_strut_m3_pa
    }

    /// Number of accumulators (1 or 2).
    pub fn accumulators(&self) -> usize {
        self.n
    }

    /// Accumulator `k` (0-based).
    pub fn accumulator(&self, k: usize) -> &Accumulator {
        &self.acc[k]
    }

    /// Valve `k` (0-based).
    pub fn valve(&self, k: usize) -> &Valve {
        &self.valve[k]
    }

    /// The valve map of valve 1.
    pub fn valve_map(&self) -> &ValveMap {
        self.valve[0].map()
    }

    /// The friction curve.
    pub fn friction(&self) -> &FrictionCurve {
        &self.friction
    }

    /// The flow-split settings.
    pub fn split_params(&self) -> &SplitParams {
        &self.split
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
        let currents = [input.current_1_a, input.current_2_a];
        for k in 0..self.n {
            let max = self.valve[k].params().max_current_a;
            let i = currents[k];
            if !(i >= 0.0 && i <= max) {
                return Err(StepError::CurrentOutOfRange {
                    time_s,
                    valve: k + 1,
                    current_a: i,
                    max_a: max,
                });
            }
        }
        Ok(())
    }

    fn advance_error(&self, time_s: f64, k: usize, e: AdvanceError) -> StepError {
        match e {
            AdvanceError::Bottoming { gas_volume_m3 } => StepError::Bottoming {
                time_s,
                accumulator: k + 1,
                gas_volume_m3,
                reason: format!(
                    "no gas volume left that the equation of state covers (charge volume {} m3)",
                    self.v0[k]
                ),
            },
            AdvanceError::NoConvergence { residual_m3 } => StepError::NoConvergence {
                time_s,
                what: if k == 0 {
                    "accumulator 1 state"
                } else {
                    "accumulator 2 state"
                },
                iterations: 30,
                residual: residual_m3,
            },
        }
    }

    /// The end state of accumulator `k` having received `received` m3 of oil in total.
    #[inline]
    fn finish(&self, k: usize, prep: &Prepared, received: f64) -> Result<GasState, AdvanceError> {
        self.acc[k].finish(prep, self.v0[k] - received, self.kappa[k], self.p_atm)
    }

    /// Equilibrium at ambient temperature with `received` m3 of oil in accumulator `k`.
    fn equilibrium(&self, k: usize, received: f64) -> Result<GasState, AdvanceError> {
        self.acc[k].equilibrium(self.v0[k] - received, self.kappa[k], self.p_atm)
    }

    fn output(
        &self,
        s: &StrutState,
        input: &StrutInput,
        dp: [f64; 2],
        error_pa: f64,
    ) -> Result<StepOutput, StepError> {
        let v = input.velocity_m_s;
        let p_strut = s.p_strut_pa;
        if p_strut.is_nan() || p_strut <= 0.0 {
            let k = if self.n == 2 && dp[1].abs() > dp[0].abs() {
                1
            } else {
                0
            };
            return Err(StepError::Cavitation {
                time_s: s.time_s,
                p_strut_pa: p_strut,
                p_gas_pa: s.gas[k].pressure_pa,
                dp_valve_pa: dp[k],
                velocity_m_s: v,
            });
        }
        let friction = self.friction.force(v);
        let force = -self.area_m2 * (p_strut - self.p_atm) + friction;
        // split of the force into a spring part (gas pressure of the first open path) and damping
        let k = (0..self.n)
            .find(|&k| !self.valve[k].is_blocked(s.damping_current_a[k]))
            .unwrap_or(0);
        let spring = -self.area_m2 * (s.gas[k].pressure_pa - self.p_atm);
        let mut o = StepOutput {
            time_s: s.time_s,
            displacement_m: input.displacement_m,
            velocity_m_s: v,
            force_n: force,
            p_strut_pa: p_strut,
            p_gas_1_pa: s.gas[0].pressure_pa,
            t_gas_1_k: s.gas[0].temperature_k,
            v_gas_1_m3: self.acc[0].gas_volume_m3(&s.gas[0]),
            dp_valve_1_pa: dp[0],
            current_cmd_1_a: input.current_1_a,
            current_eff_1_a: self.valve[0].physical_current(s.damping_current_a[0]),
            friction_n: friction,
            spring_force_n: spring,
            damping_force_n: force - spring - friction,
            q_1_m3_s: s.flow_m3_s[0],
            equilibrium_error_pa: error_pa,
            oil_displaced_m3: s.oil_displaced_m3,
            oil_received_1_m3: s.oil_received_m3[0],
            oil_stored_m3: s.oil_stored_m3,
            ..StepOutput::default()
        };
        if self.n == 2 {
            o.p_gas_2_pa = s.gas[1].pressure_pa;
            o.t_gas_2_k = s.gas[1].temperature_k;
            o.v_gas_2_m3 = self.acc[1].gas_volume_m3(&s.gas[1]);
            o.dp_valve_2_pa = dp[1];
            o.current_cmd_2_a = input.current_2_a;
            o.current_eff_2_a = self.valve[1].physical_current(s.damping_current_a[1]);
            o.q_2_m3_s = s.flow_m3_s[1];
            o.oil_received_2_m3 = s.oil_received_m3[1];
        }
        Ok(o)
    }

    /// Residual of the flow split for a trial end flow `q1` into accumulator 1.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn trial(
        &self,
        q1: f64,
        q3: f64,
        dv3: f64,
        s: &StrutState,
        prep: &[Prepared; 2],
        vs: &[ValveSlice; 2],
        dt: f64,
    ) -> Result<(f64, Trial), (usize, AdvanceError)> {
        let d1 = 0.5 * (s.flow_m3_s[0] + q1) * dt;
        let received = [s.oil_received_m3[0] + d1, s.oil_received_m3[1] + dv3 - d1];
        let fin = |k: usize| {
            self.acc[k]
                .finish_with(
                    &prep[k],
                    self.v0[k] - received[k],
                    self.kappa[k],
                    self.p_atm,
                )
                .map_err(|e| (k, e))
        };
        let (f1, f2) = (fin(0)?, fin(1)?);
        let (d1, s1) = vs[0].pressure_drop_with_slope(q1);
        let (d2, s2) = vs[1].pressure_drop_with_slope(q3 - q1);
        let r = (f1.pressure_pa + d1) - (f2.pressure_pa + d2);
        Ok((
            r,
            Trial {
                fin: [f1, f2],
                dp: [d1, d2],
                received,
                stiffness: [-f1.dp_dvgeom_pa_m3, -f2.dp_dvgeom_pa_m3],
                dp_slope: [s1, s2],
            },
        ))
    }

    /// The flow split of a step with both valves open. Brent's method (the default) runs on
    /// the residual with the two accumulators linearised around the latest exact trial (their end
    /// pressures are smooth and nearly linear over the step's tiny volume corrections); each
    /// root is checked with the exact residual and the linearisation renewed until the exact
    /// residual meets the tolerance (in practice after one or two). The paper's method, and
    /// Brent's should the linearisation not converge, run on the exact residual throughout.
    #[allow(clippy::too_many_arguments)]
    fn split(
        &self,
        q3: f64,
        dv3: f64,
        s: &StrutState,
        prep: &[Prepared; 2],
        vs: &[ValveSlice; 2],
        dt: f64,
        time_s: f64,
    ) -> Result<(f64, f64, Trial), StepError> {
        let err = |(k, e): (usize, AdvanceError)| self.advance_error(time_s, k, e);
        // previous flow into accumulator 1, moved with the change of the piston flow
        let q3_prev = s.flow_m3_s[0] + s.flow_m3_s[1];
        let fraction = if q3_prev != 0.0 {
            (s.flow_m3_s[0] / q3_prev).clamp(0.0, 1.0)
        } else {
            0.5
        };
        let guess = s.flow_m3_s[0] + fraction * (q3 - q3_prev);
        let scale = (1e-3 * q3.abs())
            .max(1e-3 * s.flow_m3_s[0].abs())
            .max(self.area_m2 * 1e-6);
        let tol = self.split.tolerance_pa;
        if self.split.method == flow_split::SplitMethod::Brent {
            let (mut q_a, mut r_a, mut t_a) = {
                let (r, t) = self.trial(guess, q3, dv3, s, prep, vs, dt).map_err(err)?;
                (guess, r, t)
            };
            for _ in 0..6 {
                if r_a.abs() <= tol {
                    return Ok((q_a, r_a, t_a));
                }
                let (p1, p2, k1, k2) = (
                    t_a.fin[0].pressure_pa,
                    t_a.fin[1].pressure_pa,
                    t_a.stiffness[0],
                    t_a.stiffness[1],
                );
                let half = 0.5 * dt;
                let lin = |q: f64| {
                    let d = (q - q_a) * half;
                    Some(
                        (p1 + k1 * d + vs[0].pressure_drop(q))
                            - (p2 - k2 * d + vs[1].pressure_drop(q3 - q)),
                    )
                };
                // start the bracket at the Newton estimate of the linearised root
                let slope = (k1 + k2) * half + t_a.dp_slope[0] + t_a.dp_slope[1];
                let (start, width) = if slope > 0.0 && slope.is_finite() {
                    let q_n = q_a - r_a / slope;
                    (q_n, (0.05 * (q_n - q_a).abs()).max(1e-14))
                } else {
                    (q_a, scale)
                };
                let root = flow_split::solve(
                    lin,
                    q3,
                    start,
                    width,
                    &SplitParams {
                        tolerance_pa: 0.1 * tol,
                        ..self.split
                    },
                )
                .map_err(|e| split_error(time_s, e))?;
                let (r, t) = self.trial(root.q1, q3, dv3, s, prep, vs, dt).map_err(err)?;
                q_a = root.q1;
                r_a = r;
                t_a = t;
            }
        }
        // the exact residual throughout
        let mut failure = None;
        let residual = |q1: f64| match self.trial(q1, q3, dv3, s, prep, vs, dt) {
            Ok((r, _)) => Some(r),
            Err(e) => {
                failure = Some(e);
                None
            }
        };
        let split = flow_split::solve(residual, q3, guess, scale, &self.split);
        if let Some(e) = failure {
            return Err(err(e));
        }
        let split = split.map_err(|e| split_error(time_s, e))?;
        let (r, t) = self
            .trial(split.q1, q3, dv3, s, prep, vs, dt)
            .map_err(err)?;
        Ok((split.q1, r, t))
    }
}

impl StrutModel for Strut {
    type State = StrutState;

    fn start(
        &self,
        time_s: f64,
        input: &StrutInput,
    ) -> Result<(StrutState, StepOutput), StepError> {
        self.check_input(time_s, input)?;
        let x = input.displacement_m;
        let displaced = -self.area_m2 * x;
        let currents = [input.current_1_a, input.current_2_a];
        let mut id = [0.0; 2];
        for k in 0..self.n {
            id[k] = self.valve[k].damping_current(currents[k]);
        }
        let open: [bool; 2] = [
            !self.valve[0].is_blocked(id[0]),
            self.n == 2 && !self.valve[1].is_blocked(id[1]),
        ];
        // the displaced oil sits in the open accumulators, in pressure equilibrium at rest
        let err = |k: usize, e| self.advance_error(time_s, k, e);
        let (received, stored) = match (open[0], open[1]) {
            (true, true) => {
                let f = |r1: f64| -> f64 {
                    match (self.equilibrium(0, r1), self.equilibrium(1, displaced - r1)) {
                        (Ok(a), Ok(b)) => a.pressure_pa - b.pressure_pa,
                        (Err(_), _) => 1e30,
                        (_, Err(_)) => -1e30,
                    }
                };
                let lo = displaced - 0.999 * self.v0[1];
                let hi = 0.999 * self.v0[0];
                let r = crate::solve::brent(f, lo.min(hi), hi.max(lo), crate::solve::BrentOptions::default())
                    .map_err(|_| StepError::Bottoming { time_s, accumulator: 1, gas_volume_m3: 0.0, reason: format!("no equilibrium split of the displaced oil {displaced} m3 between the accumulators") })?;
                ([r.x, displaced - r.x], 0.0)
            }
            (true, false) => ([displaced, 0.0], 0.0),
            (false, true) => ([0.0, displaced], 0.0),
            (false, false) => ([0.0, 0.0], displaced),
        };
        let mut gas = [GasState {
            temperature_k: 0.0,
            specific_volume_m3_kg: 0.0,
            pressure_pa: 0.0,
            carry: None,
        }; 2];
        for k in 0..self.n {
            gas[k] = self.equilibrium(k, received[k]).map_err(|e| err(k, e))?;
        }
        if self.n == 1 {
            gas[1] = gas[0];
        }
        let q3 = -self.area_m2 * input.velocity_m_s;
        let mut flow = [0.0; 2];
        let mut dp = [0.0; 2];
        let mut error = 0.0;
        let p_strut = match (open[0], open[1]) {
            (true, false) => {
                flow[0] = q3;
                dp[0] = self.valve[0].pressure_drop(q3, id[0]);
                gas[0].pressure_pa + dp[0]
            }
            (false, true) => {
                flow[1] = q3;
                dp[1] = self.valve[1].pressure_drop(q3, id[1]);
                gas[1].pressure_pa + dp[1]
            }
            (false, false) => {
                // every valve blocked from the start: the strut-side oil holds the pressure of the
                // accumulators at rest, compressed by the displacement
                let p0 = gas[0]
                    .pressure_pa
                    .max(if self.n == 2 { gas[1].pressure_pa } else { 0.0 });
                p0 + stored / self.kappa_strut_m3_pa
            }
            (true, true) => {
                // split the piston flow with the accumulators' pressures held (no step yet)
                let r = |q1: f64| {
                    let d = [
                        self.valve[0].pressure_drop(q1, id[0]),
                        self.valve[1].pressure_drop(q3 - q1, id[1]),
                    ];
                    Some((gas[0].pressure_pa + d[0]) - (gas[1].pressure_pa + d[1]))
                };
                let scale = (q3.abs() + self.area_m2 * 1e-3).max(1e-12);
                let s = flow_split::solve(
                    r,
                    q3,
                    0.5 * q3,
                    scale,
                    &SplitParams {
                        method: flow_split::SplitMethod::Brent,
                        ..self.split
                    },
                )
                .map_err(|e| split_error(time_s, e))?;
                flow = [s.q1, q3 - s.q1];
                dp = [
                    self.valve[0].pressure_drop(flow[0], id[0]),
                    self.valve[1].pressure_drop(flow[1], id[1]),
                ];
                error = s.residual_pa.abs();
                gas[0].pressure_pa + dp[0]
            }
        };
        let state = StrutState {
            time_s,
            displacement_m: x,
            gas,
            damping_current_a: id,
            flow_m3_s: flow,
            oil_received_m3: received,
            oil_displaced_m3: displaced,
            oil_stored_m3: stored,
            p_strut_pa: p_strut,
            cached_dt_s: f64::NAN,
            decay: [0.0; 6],
            map_cache: [None; 2],
        };
        let out = self.output(&state, input, dp, error)?;
        Ok((state, out))
    }

    fn step(
        &self,
        state: &mut StrutState,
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
        if state.cached_dt_s != dt {
            // exponentials of the step, computed once for as long as the step stays the same
            let mut d = [0.0; 6];
            for k in 0..self.n {
                d[k] = self.acc[k].half_step_decay(dt);
                let (c, o) = self.valve[k].params().response.factors(dt);
                d[2 + 2 * k] = c;
                d[3 + 2 * k] = o;
            }
            state.decay = d;
            state.cached_dt_s = dt;
        }
        let s: &StrutState = state;
        let currents = [input.current_1_a, input.current_2_a];
        let mut id = [0.0; 2];
        let mut open = [false; 2];
        for k in 0..self.n {
            let target = self.valve[k].damping_current(currents[k]);
            id[k] = self.valve[k].params().response.advance_with(
                s.damping_current_a[k],
                target,
                (s.decay[2 + 2 * k], s.decay[3 + 2 * k]),
            );
            open[k] = !self.valve[k].is_blocked(id[k]);
        }
        let x = input.displacement_m;
        let q3 = -self.area_m2 * input.velocity_m_s;
        // oil displaced this step, plus any oil released from compression in the strut
        let mut dv3 = -self.area_m2 * (x - s.displacement_m);
        let mut stored = s.oil_stored_m3;
        if open[0] || open[1] {
            dv3 += stored;
            stored = 0.0;
        }
        let prep0 = self.acc[0].prepare_with(&s.gas[0], s.decay[0]);
        let prep = [
            prep0,
            if self.n == 2 {
                self.acc[1].prepare_with(&s.gas[1], s.decay[1])
            } else {
                prep0
            },
        ];
        let err = |k: usize, e| self.advance_error(time_s, k, e);
        if self.n == 1 && open[0] {
            // the single-accumulator strut with its valve open: updated in place, after every
            // check has passed, so that an error leaves the state as it was
            let received = s.oil_received_m3[0] + dv3;
            let displaced = s.oil_displaced_m3 - self.area_m2 * (x - s.displacement_m);
            let gas = self.finish(0, &prep[0], received).map_err(|e| err(0, e))?;
            let dp0 = self.valve[0]
                .at_cached(id[0], &mut state.map_cache[0])
                .pressure_drop(q3);
            let p_strut = gas.pressure_pa + dp0;
            if p_strut.is_nan() || p_strut <= 0.0 {
                return Err(StepError::Cavitation {
                    time_s,
                    p_strut_pa: p_strut,
                    p_gas_pa: gas.pressure_pa,
                    dp_valve_pa: dp0,
                    velocity_m_s: input.velocity_m_s,
                });
            }
            state.time_s = time_s;
            state.displacement_m = x;
            state.damping_current_a = id;
            state.gas[0] = gas;
            state.flow_m3_s = [q3, 0.0];
            state.oil_received_m3[0] = received;
            state.oil_displaced_m3 = displaced;
            state.oil_stored_m3 = 0.0;
            state.p_strut_pa = p_strut;
            return self.output(state, input, [dp0, 0.0], 0.0);
        }
        let mut next = *s;
        next.time_s = time_s;
        next.displacement_m = x;
        next.damping_current_a = id;
        next.oil_displaced_m3 = s.oil_displaced_m3 - self.area_m2 * (x - s.displacement_m);
        let mut dp = [0.0; 2];
        let mut error = 0.0;
        match (open[0], open[1]) {
            (true, true) => {
                let vs = [
                    self.valve[0].at_cached(id[0], &mut next.map_cache[0]),
                    self.valve[1].at_cached(id[1], &mut next.map_cache[1]),
                ];
                let (q1, r, t) = self.split(q3, dv3, s, &prep, &vs, dt, time_s)?;
                next.gas = [
                    self.acc[0].with_carry(&t.fin[0]),
                    self.acc[1].with_carry(&t.fin[1]),
                ];
                next.oil_received_m3 = t.received;
                next.flow_m3_s = [q1, q3 - q1];
                dp = t.dp;
                error = r.abs();
                next.p_strut_pa = t.fin[0].pressure_pa + t.dp[0];
            }
            (a, b) if a || b => {
                let (j, o) = if a { (0, 1) } else { (1, 0) };
                next.oil_received_m3[j] = s.oil_received_m3[j] + dv3;
                next.gas[j] = self
                    .finish(j, &prep[j], next.oil_received_m3[j])
                    .map_err(|e| err(j, e))?;
                if self.n == 2 {
                    next.gas[o] = self
                        .finish(o, &prep[o], s.oil_received_m3[o])
                        .map_err(|e| err(o, e))?;
                }
                next.flow_m3_s = [0.0; 2];
                next.flow_m3_s[j] = q3;
                dp[j] = self.valve[j]
                    .at_cached(id[j], &mut next.map_cache[j])
                    .pressure_drop(q3);
                next.p_strut_pa = next.gas[j].pressure_pa + dp[j];
            }
            _ => {
                // every valve blocked: the oil between piston and valves is compressed
                for k in 0..self.n {
                    next.gas[k] = self
                        .finish(k, &prep[k], s.oil_received_m3[k])
                        .map_err(|e| err(k, e))?;
                }
                next.flow_m3_s = [0.0; 2];
                next.oil_stored_m3 = stored + dv3;
                next.p_strut_pa = s.p_strut_pa + dv3 / self.kappa_strut_m3_pa;
            }
        }
        if open[0] || open[1] {
            next.oil_stored_m3 = 0.0;
        }
        let out = self.output(&next, input, dp, error)?;
        *state = next;
        Ok(out)
    }
}

fn split_error(time_s: f64, e: SplitError) -> StepError {
    match e {
        SplitError::NotBracketed { residual_pa, .. } => StepError::NoConvergence { time_s, what: "flow split (no sign change of the equilibrium residual: is a valve map not monotonic in velocity?)", iterations: 80, residual: residual_pa.abs() },
        SplitError::Evaluation => StepError::NoConvergence { time_s, what: "flow split (an accumulator left its domain)", iterations: 0, residual: f64::NAN },
    }
}
