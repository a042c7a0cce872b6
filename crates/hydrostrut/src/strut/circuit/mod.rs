//! A strut as a small hydraulic circuit: the cylinder connected to any number of branches, each
//! a chain of [restrictions](Restriction) ending in an accumulator, optionally with a coil
//! spring beside the cylinder. The 4S4 (the 4S4CVD's predecessor) and a passive coil-and-damper
//! baseline are presets of it ([`preset`]); the 4S4CVD's own layouts keep their specialised
//! models ([`super::SingleStrut`], [`super::DualStrut`]), which the same description reproduces
//! (tested).
//!
//! ```text
//! F      = -A (p_strut - p_atm) + F_f(v) + F_coil(x)                 (Eqs. 1, 13)
//! p_strut = P_i + dp_i(Q_i)           for every open branch i         (Eq. 11)
//! sum_i Q_i = Q3 = -A v                                               (Eq. 10)
//! F_coil = -F_pre + k_coil x
//! ```
//!
//! Every branch's flow rises with `p_strut - P_i` (each restriction's drop rises with its flow,
//! the accumulator's pressure with the oil it receives), so the flow split is one bracketed
//! scalar root in the strut pressure, whatever the number of branches ([`split`]); blocked
//! branches drop out. Oil is conserved exactly (the last open branch takes the remainder of the
//! displaced volume, as in the two-branch model).

pub mod describe;
#[cfg(feature = "serde")]
mod describe_read;
pub mod element;
pub mod params;
pub mod preset;
pub mod restriction;
pub mod split;

mod branch;
mod model;
mod paths;
mod step;

pub use element::MAX_ACTUATORS;
pub use model::{CircuitBranchState, CircuitState, CircuitStrut};
pub use params::{CircuitKeys, CircuitSection, CIRCUIT};
pub(crate) use paths::CircuitPaths;
pub use restriction::Restriction;

use super::{CylinderParams, OilParams};
use crate::accumulator::AccumulatorParams;
use crate::friction::FrictionCurve;

/// The most branches a circuit may have.
pub const MAX_BRANCHES: usize = 4;

/// One branch: its restrictions from the strut to the accumulator, and the accumulator.
#[derive(Debug, Clone, PartialEq)]
pub struct CircuitBranch {
    /// What the branch is called in messages and tables (`stiff`, `soft`).
    pub name: String,
    /// The restrictions between the strut and the accumulator.
    pub path: Restriction,
    /// The accumulator.
    pub accumulator: AccumulatorParams,
}

/// A coil spring beside the cylinder: `F_coil = -F_pre + k x` (negative: it carries the load).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coil {
    /// Rate `k`, N/m.
    pub rate_n_m: f64,
    /// Preload at zero displacement, `F_pre`, N (positive: compressed).
    pub preload_n: f64,
}

impl Coil {
    /// Force, N, at displacement `x` (m).
    #[inline]
    pub fn force_n(&self, x_m: f64) -> f64 {
        -self.preload_n + self.rate_n_m * x_m
    }

    /// Stored energy relative to zero displacement, `integral F dx`, J.
    #[inline]
    pub fn energy_j(&self, x_m: f64) -> f64 {
        -self.preload_n * x_m + 0.5 * self.rate_n_m * x_m * x_m
    }
}

/// A strut circuit's description.
#[derive(Debug, Clone, PartialEq)]
pub struct CircuitParams {
    /// The circuit's name (`4s4`, `passive`).
    pub name: String,
    /// Piston and atmosphere.
    pub cylinder: CylinderParams,
    /// The oil.
    pub oil: OilParams,
    /// Oil density `rho` for the orifice laws, kg/m3.
    pub oil_density_kg_m3: f64,
    /// Seal and bearing friction of the cylinder.
    pub friction: FrictionCurve,
    /// A coil spring beside the cylinder, if any.
    pub coil: Option<Coil>,
    /// The branches, 1 to [`MAX_BRANCHES`].
    pub branches: Vec<CircuitBranch>,
}
