//! Parameters of a strut: the oil, each branch (an accumulator with its valve), the cylinder and
//! the flow-split settings, as the model is built from them.

use super::SplitParams;
use crate::accumulator::AccumulatorParams;
use crate::friction::FrictionCurve;
use crate::valve::{ValveMap, ValveParams};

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
