//! Parameters of a strut: the oil, each branch (an accumulator with its valve), the cylinder and
//! the flow-split settings, as the model is built from them.

use super::SplitParams;
use crate::accumulator::AccumulatorParams;
use crate::friction::FrictionCurve;
use crate::params::Bound;
use crate::valve::{ValveMap, ValveParams};

crate::parameters! {
    /// Hydraulic oil filling the strut.
    #[derive(Debug, Clone, Copy, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    pub struct OilParams, keys OilKeys {
        /// Oil volume the unit was filled with, `V_oil`.
        volume_m3: f64 = 190e-6, "m3", Bound::NonNegative,
            "oil volume the unit was filled with (V_oil of Eq. 8), lumped with the accumulators",
            "paper, Section 2: 190 ml";
        /// Effective bulk modulus `beta` (mineral oil 1.4-1.8 GPa; entrained air lowers it).
        bulk_modulus_pa: f64 = 1.5e9, "Pa", Bound::Positive,
            "effective bulk modulus of the oil (beta of Eq. 8); air in the oil lowers it",
            "assumed: 1.5 GPa, mineral oil ISO VG 46 (Shell Tellus S2 V46) 1.4-1.8 GPa";
        /// Oil between the piston and the valves: the only compliance when every valve blocks.
        strut_side_volume_m3: f64 = 0.12e-3, "m3", Bound::Positive,
            "oil between piston and valves: the only spring when every valve blocks",
            "assumed: 0.12 l";
        /// Cavitation pressure `p_c`: below it the oil column separates (vapour and released
        /// air lumped).
        cavitation_pressure_pa: f64 = 2.0e3, "Pa", Bound::NonNegative,
            "absolute pressure at which the oil column separates and a cavity opens (p_c): the strut pressure never falls below it",
            "assumed: 2 kPa absolute, an effective gas-release pressure of mineral oil (its vapour pressure proper is below 100 Pa at 40 C)";
    }
}

crate::parameters! {
    /// The cylinder: piston and the atmosphere outside the rod.
    #[derive(Debug, Clone, Copy, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    pub struct CylinderParams, keys CylinderKeys {
        /// Piston diameter; its area serves both rod force and displaced volume.
        piston_diameter_m: f64 = 0.032, "m", Bound::Positive,
            "piston diameter; its area serves both rod force and displaced volume",
            "paper, Section 1: 32 mm";
        /// Atmospheric pressure outside the rod and at oil filling.
        atmospheric_pressure_pa: f64 = 101_325.0, "Pa", Bound::NonNegative,
            "pressure outside the rod and at oil filling; 0 gives the paper's Eq. (1) literally",
            "standard atmosphere";
    }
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
    /// Piston and atmosphere.
    pub cylinder: CylinderParams,
    /// The oil.
    pub oil: OilParams,
    /// One (test layout) or two (full layout) accumulators with their valves.
    pub branches: Vec<BranchParams>,
    /// Friction.
    pub friction: FrictionCurve,
    /// The flow split (two branches only).
    pub split: SplitParams,
    /// A circuit instead of the valve layouts (`branches` then gives only the valve map of
    /// its proportional valves).
    pub circuit: Option<super::circuit::CircuitParams>,
}
