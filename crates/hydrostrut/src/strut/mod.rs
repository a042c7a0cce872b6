//! The strut: the sub-models of the paper's Figure 6 combined and stepped in time.
//!
//! Read in this order:
//! - [`params`](StrutParams): what a strut is built from;
//! - `cylinder`: piston, friction and the rod force `F = -A (p_strut - p_atm) + F_f(v)`;
//! - `branch`: one accumulator behind its valve, `p_strut = P_i + dp_Vi(Q_i)`;
//! - [`flow_split`]: the equilibrium of two open paths (Eqs. 10-14), a problem type and its
//!   solver;
//! - [`SingleStrut`] (the test layout) and [`DualStrut`] (the full layout): the two models,
//!   each a [`StrutModel`];
//! - [`Strut`]: either model, built from [`StrutParams`] with one or two branches.
//!
//! A strut is built once from its parameters (every configuration error is found then) and is
//! immutable; its state is small `Copy` data that the caller owns and passes to
//! [`StrutModel::step`], so that a vehicle model, an FMU or a design sweep can run many struts
//! and keep, copy or reset their states freely. Caches that save work between steps live
//! inside the state, private. A step allocates nothing.

mod branch;
mod cavity;
pub mod circuit;
mod cylinder;
mod dual;
pub mod flow_split;
mod output;
mod params;
mod single;
mod velocity_force;

pub use crate::input::StrutInput;
pub use branch::BranchState;
pub use dual::{DualState, DualStrut};
pub use flow_split::{SplitKeys, SplitMethod, SplitParams};
pub use output::{
    output_columns, output_indices, BranchOutput, StepOutput, OUTPUT_BRANCH, OUTPUT_BRANCHES,
    OUTPUT_COLUMNS, SINGLE_COLUMNS, STEP_COLUMNS,
};
pub use params::{BranchParams, CylinderKeys, CylinderParams, OilKeys, OilParams, StrutParams};
pub use single::{SingleState, SingleStrut};
pub use velocity_force::VelocityForce;

use crate::accumulator::Accumulator;
use crate::error::{ConfigError, StepError};
use crate::friction::FrictionCurve;
use crate::valve::{Valve, ValveMap};
use branch::Branch;
use cylinder::Cylinder;

/// A strut model that can be stepped in time.
pub trait StrutModel {
    /// The state carried from step to step.
    type State: Copy + std::fmt::Debug;

    /// The state at time `time_s` in thermal equilibrium (gas at ambient temperature) at the
    /// input's displacement, with the valve current settled at the input's command, and the
    /// outputs there.
    fn start(
        &self,
        time_s: f64,
        input: &StrutInput,
    ) -> Result<(Self::State, StepOutput), StepError>;

    /// Advances `state` by `dt` (s) to the input's displacement and velocity, with the current
    /// commands held over the step, and returns the outputs at the end of the step.
    fn step(
        &self,
        state: &mut Self::State,
        dt: f64,
        input: &StrutInput,
    ) -> Result<StepOutput, StepError>;

    /// Every output column's value ([`OUTPUT_COLUMNS`]' order) of `out`, the outputs that left
    /// `state`: its own columns and, for a circuit of more than two branches, the further
    /// branches' from the state (zero otherwise). What a writer of rows calls.
    fn values(&self, state: &Self::State, out: &StepOutput) -> [f64; OUTPUT_COLUMNS.len()] {
        let _ = state;
        out.values_with(&[BranchOutput::default(); 2])
    }
}

/// A strut of any layout: what a configuration builds.
// built once and shared: the size of the smaller variant does not matter
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Strut {
    /// One accumulator behind one valve (the test layout).
    Single(SingleStrut),
    /// Two accumulators behind two valves (the full layout).
    Dual(DualStrut),
    /// A circuit of restrictions and accumulators (the 4S4, the passive baseline).
    Circuit(circuit::CircuitStrut),
}

/// State of a [`Strut`]: the state of its model.
// `Copy` data that callers keep by value (boxing would allocate on every copy)
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StrutState {
    /// State of a single-accumulator strut.
    Single(SingleState),
    /// State of a two-accumulator strut.
    Dual(DualState),
    /// State of a circuit strut.
    Circuit(circuit::CircuitState),
}

impl StrutState {
    /// Simulated time, s.
    pub fn time_s(&self) -> f64 {
        match self {
            StrutState::Single(s) => s.time_s(),
            StrutState::Dual(s) => s.time_s(),
            StrutState::Circuit(s) => s.time_s(),
        }
    }
}

impl Strut {
    /// Builds the strut: a [`SingleStrut`] from one branch, a [`DualStrut`] from two.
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
        if let Some(c) = &p.circuit {
            let mut maps: Vec<ValveMap> = p.branches.iter().map(|b| b.map.clone()).collect();
            if maps.is_empty() {
                return Err(ConfigError::Other(
                    "a circuit needs the valve map of its valve 1".into(),
                ));
            }
            if maps.len() == 1 {
                maps.push(maps[0].clone()); // one map serves both commands
            }
            return Ok(Strut::Circuit(circuit::CircuitStrut::with_maps(c, &maps)?));
        }
        let cylinder = Cylinder::new(&p)?;
        if p.branches.is_empty() || p.branches.len() > 2 {
            return Err(ConfigError::Other(format!(
                "a strut has 1 or 2 accumulators, not {}",
                p.branches.len()
            )));
        }
        for (k, b) in p.branches.iter().enumerate() {
            let p0 = b.accumulator.charge_pressure_pa;
            if p0 <= cylinder.p_atm {
                let (section, _) = crate::params::branch_sections(k + 1);
                return Err(ConfigError::Invalid {
                    name: crate::params::qualified(
                        section,
                        crate::accumulator::AccumulatorParams::KEYS.charge_pressure_pa,
                    ),
                    value: p0,
                    unit: "Pa",
                    reason: format!(
                        "must be above the atmospheric pressure {} Pa (charge pressures are absolute)",
                        cylinder.p_atm
                    ),
                });
            }
        }
        let total_v0: f64 = p
            .branches
            .iter()
            .map(|b| b.accumulator.charge_volume_m3)
            .sum();
        let oil = p.oil;
        let branch = |k: usize| {
            let b = &p.branches[k];
            let kappa =
                oil.volume_m3 / oil.bulk_modulus_pa * b.accumulator.charge_volume_m3 / total_v0;
            Branch::new(k + 1, b, cylinder.area_m2, kappa)
        };
        Ok(if p.branches.len() == 1 {
            Strut::Single(SingleStrut {
                branch: branch(0)?,
                cylinder,
            })
        } else {
            let branches = [branch(0)?, branch(1)?];
            for (k, b) in branches.iter().enumerate() {
                b.valve
                    .require_monotonic_in_velocity(crate::params::branch_sections(k + 1).1)?;
            }
            Strut::Dual(DualStrut {
                branches,
                cylinder,
                split: p.split,
            })
        })
    }

    /// What is doubtful but usable about the strut's data, one message each (see
    /// [`Valve::warnings`]): for the caller to show (the library prints nothing).
    pub fn warnings(&self) -> Vec<String> {
        if let Strut::Circuit(_) = self {
            return Vec::new();
        }
        (0..self.accumulators())
            .flat_map(|k| {
                self.valve(k)
                    .warnings(crate::params::branch_sections(k + 1).1)
            })
            .collect()
    }

    fn cylinder(&self) -> &Cylinder {
        match self {
            Strut::Single(s) => &s.cylinder,
            Strut::Dual(s) => &s.cylinder,
            Strut::Circuit(s) => &s.cylinder,
        }
    }

    fn branch(&self, k: usize) -> &Branch {
        match self {
            Strut::Single(s) if k == 0 => &s.branch,
            Strut::Single(_) => panic!("a single-accumulator strut has no branch {}", k + 1),
            Strut::Dual(s) => &s.branches[k],
            Strut::Circuit(s) => panic!(
                "circuit {} has no proportional-valve branch {} (use its circuit API)",
                s.name(),
                k + 1
            ),
        }
    }

    /// The damping current of valve (or command) `k` at physical current `i` (A): a valve's
    /// convention ([`Valve::damping_current`]); a circuit's switched valves take the command
    /// as it is.
    pub fn damping_current(&self, k: usize, i: f64) -> f64 {
        match self {
            Strut::Circuit(c) => c.damping_current_for(k, i),
            _ => self.valve(k).damping_current(i),
        }
    }

    /// The largest current command of valve (or command) `k` (0-based), A: a valve's
    /// `max_current_a`, a circuit's largest command on it (0 where nothing follows it).
    pub fn max_current_a(&self, k: usize) -> f64 {
        match self {
            Strut::Circuit(c) => c.max_command_a(k),
            _ => self.valve(k).params().max_current_a,
        }
    }

    /// The circuit, if the strut is one.
    pub fn circuit(&self) -> Option<&circuit::CircuitStrut> {
        match self {
            Strut::Circuit(c) => Some(c),
            _ => None,
        }
    }

    /// Piston area `A`, m2.
    pub fn area_m2(&self) -> f64 {
        self.cylinder().area_m2
    }

    /// Compliance of the oil between piston and valves, `V_strut_side / beta`, m3/Pa.
    pub fn strut_side_compliance_m3_pa(&self) -> f64 {
        self.cylinder().kappa_strut_m3_pa
    }

    /// Atmospheric pressure, Pa.
    pub fn atmospheric_pressure_pa(&self) -> f64 {
        self.cylinder().p_atm
    }

    /// Number of accumulators (1 or 2; a circuit's branches, 1 to 4).
    pub fn accumulators(&self) -> usize {
        match self {
            Strut::Single(_) => 1,
            Strut::Dual(_) => 2,
            Strut::Circuit(c) => c.branch_count(),
        }
    }

    /// Accumulator `k` (0-based). Panics if the strut has no such accumulator.
    pub fn accumulator(&self, k: usize) -> &Accumulator {
        match self {
            Strut::Circuit(c) => c.accumulator(k),
            _ => &self.branch(k).spring.acc,
        }
    }

    /// Valve `k` (0-based). Panics if the strut has no such valve (a circuit's valves are its
    /// restrictions: [`Strut::circuit`]).
    pub fn valve(&self, k: usize) -> &Valve {
        &self.branch(k).valve
    }

    /// The valve map of valve 1 (a circuit's proportional valves' map).
    pub fn valve_map(&self) -> &ValveMap {
        match self {
            Strut::Circuit(c) => c.map(),
            _ => self.valve(0).map(),
        }
    }

    /// The friction curve.
    pub fn friction(&self) -> &FrictionCurve {
        &self.cylinder().friction
    }

    /// The flow-split settings (`None` for a single-accumulator strut).
    pub fn split_params(&self) -> Option<&SplitParams> {
        match self {
            Strut::Single(_) | Strut::Circuit(_) => None,
            Strut::Dual(s) => Some(&s.split),
        }
    }
}

impl StrutModel for Strut {
    type State = StrutState;

    fn start(
        &self,
        time_s: f64,
        input: &StrutInput,
    ) -> Result<(StrutState, StepOutput), StepError> {
        Ok(match self {
            Strut::Single(m) => {
                let (s, o) = m.start(time_s, input)?;
                (StrutState::Single(s), o)
            }
            Strut::Dual(m) => {
                let (s, o) = m.start(time_s, input)?;
                (StrutState::Dual(s), o)
            }
            Strut::Circuit(m) => {
                let (s, o) = m.start(time_s, input)?;
                (StrutState::Circuit(s), o)
            }
        })
    }

    #[inline]
    fn step(
        &self,
        state: &mut StrutState,
        dt: f64,
        input: &StrutInput,
    ) -> Result<StepOutput, StepError> {
        match (self, state) {
            (Strut::Single(m), StrutState::Single(s)) => m.step(s, dt, input),
            (Strut::Dual(m), StrutState::Dual(s)) => m.step(s, dt, input),
            (Strut::Circuit(m), StrutState::Circuit(s)) => m.step(s, dt, input),
            (_, s) => Err(StepError::BadInput {
                time_s: s.time_s(),
                name: "state",
                value: f64::NAN,
                reason: "belongs to a strut of the other layout",
            }),
        }
    }

    fn values(&self, state: &StrutState, out: &StepOutput) -> [f64; OUTPUT_COLUMNS.len()] {
        match (self, state) {
            (Strut::Circuit(m), StrutState::Circuit(s)) => m.values(s, out),
            _ => out.values_with(&[BranchOutput::default(); 2]),
        }
    }
}
