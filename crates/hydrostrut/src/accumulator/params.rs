//! Parameters of an accumulator: its charge state, heat transfer and gas-mass model.

use crate::error::ConfigError;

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
