//! Parameters of a valve: the data its map is made from, its normally-open or normally-closed
//! convention, its response time constants, its current range and blocking threshold.

use super::{MapMethod, Normally, TransformKind};
use crate::params::Bound;
use crate::table::EMBEDDED;

crate::parameters! {
    /// One valve: the data its map is made from, its convention and its response.
    #[derive(Debug, Clone, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    pub struct ValveParams, keys ValveKeys {
        /// Valve map CSV (`velocity_m_s,current_a,pressure_drop_pa`) or `"embedded"`.
        map_file: String = EMBEDDED.to_string(), "-", Bound::Any,
            "valve map CSV (velocity_m_s,current_a,pressure_drop_pa; current as damping current), or \"embedded\" (synthetic)",
            "scripts/generate_default_data.py";
        /// Interpolation between the data points.
        map_method: MapMethod = MapMethod::Pchip, "-", Bound::Any,
            "\"pchip\": tensor PCHIP, keeps the drop falling with velocity and rising with current between the data; \"thin_plate\": the paper's thin-plate spline",
            "pchip: shape-preserving (Fritsch-Carlson); the paper, Section 3.3: thin-plate spline";
        /// Transform of the pressure drop before interpolation.
        map_transform: TransformKind = TransformKind::Asinh, "-", Bound::Any,
            "interpolate \"asinh\"(dp / scale) or \"none\" (the drop itself, as the paper does)",
            "asinh: follows the exponential lock-up rise";
        /// Scale of the `asinh` transform.
        map_transform_scale_pa: f64 = 1e5, "Pa", Bound::Positive,
            "scale of the asinh transform: linear below, logarithmic above",
            "0.1 MPa";
        /// Normally open or closed.
        normally: Normally = Normally::Open, "-", Bound::Any,
            "\"open\": no current gives the lowest damping; \"closed\": no current blocks (damping current = max_current_a - current)",
            "open for valve 1 (the paper's V1, the tested valve); closed for valve 2 (the paper's V2: the fail-safe)";
        /// Closing (damping current rising) time constant.
        closing_time_constant_s: f64 = 0.04, "s", Bound::NonNegative,
            "first-order time constant when the damping current rises",
            "paper, Section 3.3: 40 ms";
        /// Opening (damping current falling) time constant.
        opening_time_constant_s: f64 = 0.04, "s", Bound::NonNegative,
            "first-order time constant when the damping current falls",
            "paper, Section 3.3: 40 ms (measured 8-12 ms)";
        /// Largest current; also the blocking damping current.
        max_current_a: f64 = 1.5, "A", Bound::Positive,
            "largest current; commands outside 0..max are errors; the damping current that blocks",
            "paper, Section 1: 1.5 A";
        /// Effective damping current from which the valve passes no flow.
        blocking_threshold_a: f64 = 1.35, "A", Bound::Positive,
            "effective damping current from which the valve passes no flow",
            "1.35 A, between the highest characterised 1.2 A and 1.5 A";
        /// Cracking pressure of a blow-off valve in parallel; 0 for none.
        blow_off_pressure_pa: f64 = 0.0, "Pa", Bound::NonNegative,
            "cracking pressure of a blow-off (relief) valve in parallel with this one, which caps the drop; 0: none",
            "none, as in the paper; later Pretoria work adds one against lock-up shocks";
        /// Flow gain of the blow-off valve above its cracking pressure.
        blow_off_gain_m3_s_pa: f64 = 1e-9, "m3/(s Pa)", Bound::Positive,
            "flow of the blow-off valve per pascal above its cracking pressure",
            "assumption: 1e-9, the 0.4 l/s of a 0.5 m/s stroke of the 32 mm piston at 0.4 MPa over cracking";
    }
}
