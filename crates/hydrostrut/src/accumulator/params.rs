//! Parameters of an accumulator: its charge state, heat transfer and gas-mass model.

use crate::error::ConfigError;
use crate::params::{Bound, Parameters};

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

crate::choice_parameter!(GasMassModel, ["real_gas", "ideal_gas"]);

crate::parameters! {
    /// Parameters of one accumulator: its nitrogen charge and its heat exchange.
    #[derive(Debug, Clone, Copy, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    pub struct AccumulatorParams, keys AccumulatorKeys {
        /// Charge pressure `P_0`, absolute.
        charge_pressure_pa: f64 = 7e6, "Pa", Bound::Positive,
            "nitrogen charge pressure, absolute",
            "paper: 7 MPa (test layout, Section 2); 3.65 MPa in both accumulators of the full layout (Section 5.3)";
        /// Charge volume `V_0`: the gas volume at charge.
        charge_volume_m3: f64 = 0.16e-3, "m3", Bound::Positive,
            "gas volume at charge (V_0 of Eq. 7)",
            "assumed 0.16 l for the test unit (not given); full layout: 0.11 l (accumulator 1) and 0.16 l (accumulator 2), paper Section 5.3";
        /// Thermal time constant `tau`: `inf` for adiabatic, 0 for isothermal. Typically 1-10 s.
        thermal_time_constant_s: f64 = 3.0, "s", Bound::TimeConstant,
            "thermal time constant of Eq. (3): inf adiabatic, 0 isothermal",
            "assumed: 3 s, within the 1-10 s that Pourmovahed & Otis report for accumulators";
        /// Ambient (wall) temperature `T_s`, also the charge temperature.
        ambient_temperature_k: f64 = 293.15, "K", Bound::Between(200.0, 450.0),
            "ambient (wall) temperature T_s, also the charge temperature; 200-450 K: nitrogen well above its critical 126 K, where the BWR constants hold (c_v within 3 %)",
            "assumed: 293.15 K";
        /// How the gas mass follows from the charge state.
        gas_mass_model: GasMassModel = GasMassModel::RealGas, "-", Bound::Any,
            "gas mass from the charge state: \"real_gas\" (BWR) or \"ideal_gas\" (the paper's Eq. 6)",
            "real gas, consistent with the BWR spring";
    }
}

impl AccumulatorParams {
    /// The test unit of the paper: 7 MPa charge, 0.16 l (assumed), 3 s, 293.15 K, real gas
    /// (the defaults of the parameter table).
    pub fn test_unit() -> Self {
        Self::default()
    }

    /// Checks the parameters against the table's bounds; `section` (such as
    /// `"accumulator_1"`, or empty) names them in messages.
    pub fn validate(&self, section: &str) -> Result<(), ConfigError> {
        Parameters::validate(self, section)
    }
}
