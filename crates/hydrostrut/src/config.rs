//! The configuration of a strut, as read from and written to TOML by the tools, and the one
//! table of parameters (name, unit, meaning, source) that the configuration printer and the
//! documentation read.
//!
//! Data files (`map_file`, `table_file`) are paths relative to the configuration file, or
//! `"embedded"` for the synthetic defaults compiled into the library.

use crate::accumulator::{AccumulatorParams, GasMassModel};
use crate::error::{ConfigError, DataError};
use crate::friction::FrictionCurve;
use crate::strut::{OilParams, SingleStrut, SingleStrutParams};
use crate::valve::{CurrentResponse, MapTransform, ValveMap};
use std::path::Path;

/// The value of a data-file field that selects the embedded default data set.
pub const EMBEDDED: &str = "embedded";

/// Layout of the strut.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Layout {
    /// One accumulator behind one valve: the paper's test layout.
    Single,
}

/// Geometry of the strut.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct StrutSection {
    /// Piston diameter, m.
    pub piston_diameter_m: f64,
    /// Atmospheric pressure, Pa.
    pub atmospheric_pressure_pa: f64,
}

/// Pressure-drop transform of the valve map, as named in the configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum TransformName {
    /// The paper's direct spline of the pressure drop.
    None,
    /// Spline of `asinh(dp / map_transform_scale_pa)`.
    Asinh,
}

/// One valve.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct ValveSection {
    /// Valve map CSV (`velocity_m_s,current_a,pressure_drop_pa`) or `"embedded"`.
    pub map_file: String,
    /// Transform of the pressure drop before interpolation.
    pub map_transform: TransformName,
    /// Scale of the `asinh` transform, Pa.
    pub map_transform_scale_pa: f64,
    /// Closing (current rising) time constant, s.
    pub closing_time_constant_s: f64,
    /// Opening (current falling) time constant, s.
    pub opening_time_constant_s: f64,
    /// Largest current, A.
    pub max_current_a: f64,
}

/// The friction table.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct FrictionSection {
    /// Friction CSV (`velocity_m_s,friction_n`) or `"embedded"`.
    pub table_file: String,
}

/// A complete strut configuration.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct StrutConfig {
    /// Layout.
    pub layout: Layout,
    /// Geometry.
    pub strut: StrutSection,
    /// Oil.
    pub oil: OilParams,
    /// Accumulator 1.
    pub accumulator_1: AccumulatorParams,
    /// Valve 1.
    pub valve_1: ValveSection,
    /// Friction.
    pub friction: FrictionSection,
}

/// A documented parameter of the configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParamInfo {
    /// Section (`""` for top-level keys).
    pub section: &'static str,
    /// Key.
    pub key: &'static str,
    /// Unit (`"-"` for none).
    pub unit: &'static str,
    /// Meaning.
    pub description: &'static str,
    /// Where the default comes from.
    pub source: &'static str,
}

const fn p(
    section: &'static str,
    key: &'static str,
    unit: &'static str,
    description: &'static str,
    source: &'static str,
) -> ParamInfo {
    ParamInfo {
        section,
        key,
        unit,
        description,
        source,
    }
}

/// Every configuration parameter, in file order.
pub const PARAMETERS: &[ParamInfo] = &[
    p("", "layout", "-", "strut layout: \"single\" (one accumulator, one valve: the paper's test layout)", "paper, Fig. 2 right"),
    p("strut", "piston_diameter_m", "m", "piston diameter; its area serves both rod force and displaced volume", "paper, Section 1: 32 mm"),
    p("strut", "atmospheric_pressure_pa", "Pa", "pressure outside the rod and at oil filling; 0 gives the paper's Eq. (1) literally", "standard atmosphere"),
    p("oil", "volume_m3", "m3", "oil volume the unit was filled with (V_oil of Eq. 8)", "paper, Section 2: 190 ml"),
    p("oil", "bulk_modulus_pa", "Pa", "effective bulk modulus of the oil (beta of Eq. 8); air in the oil lowers it", "assumed: 1.5 GPa, mineral oil ISO VG 46 (Shell Tellus S2 V46) 1.4-1.8 GPa"),
    p("accumulator_1", "charge_pressure_pa", "Pa", "nitrogen charge pressure, absolute", "paper, Section 2: 7 MPa"),
    p("accumulator_1", "charge_volume_m3", "m3", "gas volume at charge (V_0 of Eq. 7)", "assumed: 0.16 l, not given for the test unit (the larger accumulator of the paper's full layout)"),
    p("accumulator_1", "thermal_time_constant_s", "s", "thermal time constant of Eq. (3): inf adiabatic, 0 isothermal", "assumed: 3 s, within the 1-10 s that Pourmovahed & Otis report for accumulators"),
    p("accumulator_1", "ambient_temperature_k", "K", "ambient (wall) temperature T_s, also the charge temperature", "assumed: 293.15 K"),
    p("accumulator_1", "gas_mass_model", "-", "gas mass from the charge state: \"real_gas\" (BWR) or \"ideal_gas\" (the paper's Eq. 6)", "real gas, consistent with the BWR spring"),
    p("valve_1", "map_file", "-", "valve map CSV (velocity_m_s,current_a,pressure_drop_pa), or \"embedded\" (synthetic)", "scripts/generate_default_data.py"),
    p("valve_1", "map_transform", "-", "interpolate \"asinh\"(dp / scale) or \"none\" (the paper's direct spline)", "asinh: monotonic on lock-up data"),
    p("valve_1", "map_transform_scale_pa", "Pa", "scale of the asinh transform: linear below, logarithmic above", "0.1 MPa"),
    p("valve_1", "closing_time_constant_s", "s", "first-order time constant when the current rises (more damping)", "paper, Section 3.3: 40 ms"),
    p("valve_1", "opening_time_constant_s", "s", "first-order time constant when the current falls (less damping)", "paper, Section 3.3: 40 ms (measured 8-12 ms)"),
    p("valve_1", "max_current_a", "A", "largest valve current; commands outside 0..max are errors", "paper, Section 1: 1.5 A"),
    p("friction", "table_file", "-", "friction CSV (velocity_m_s,friction_n), or \"embedded\" (synthetic)", "scripts/generate_default_data.py"),
];

impl StrutConfig {
    /// The paper's test layout with the embedded synthetic data.
    pub fn test_layout() -> Self {
        let s = SingleStrutParams::test_layout();
        Self {
            layout: Layout::Single,
            strut: StrutSection {
                piston_diameter_m: s.piston_diameter_m,
                atmospheric_pressure_pa: s.atmospheric_pressure_pa,
            },
            oil: s.oil,
            accumulator_1: AccumulatorParams {
                gas_mass_model: GasMassModel::RealGas,
                ..s.accumulator
            },
            valve_1: ValveSection {
                map_file: EMBEDDED.into(),
                map_transform: TransformName::Asinh,
                map_transform_scale_pa: 1e5,
                closing_time_constant_s: s.response.closing_time_constant_s,
                opening_time_constant_s: s.response.opening_time_constant_s,
                max_current_a: s.max_current_a,
            },
            friction: FrictionSection {
                table_file: EMBEDDED.into(),
            },
        }
    }

    /// The physical parameters of the single strut.
    pub fn single_params(&self) -> SingleStrutParams {
        SingleStrutParams {
            piston_diameter_m: self.strut.piston_diameter_m,
            atmospheric_pressure_pa: self.strut.atmospheric_pressure_pa,
            oil: self.oil,
            accumulator: self.accumulator_1,
            response: CurrentResponse {
                closing_time_constant_s: self.valve_1.closing_time_constant_s,
                opening_time_constant_s: self.valve_1.opening_time_constant_s,
            },
            max_current_a: self.valve_1.max_current_a,
        }
    }

    /// Reads and builds the valve map of valve 1; relative paths are taken from `base_dir`.
    pub fn valve_map(&self, base_dir: &Path) -> Result<ValveMap, ConfigError> {
        let v = &self.valve_1;
        let transform = match v.map_transform {
            TransformName::None => MapTransform::None,
            TransformName::Asinh => MapTransform::Asinh {
                scale_pa: v.map_transform_scale_pa,
            },
        };
        let (text, name) = load(
            &v.map_file,
            base_dir,
            crate::data::VALVE_MAP_CSV,
            crate::data::VALVE_MAP_NAME,
        )?;
        ValveMap::from_csv(&text, &name, transform, v.max_current_a)
    }

    /// Reads and builds the friction curve.
    pub fn friction_curve(&self, base_dir: &Path) -> Result<FrictionCurve, ConfigError> {
        let (text, name) = load(
            &self.friction.table_file,
            base_dir,
            crate::data::FRICTION_CSV,
            crate::data::FRICTION_NAME,
        )?;
        FrictionCurve::from_csv(&text, &name)
    }

    /// Builds the single-accumulator strut, reading data files relative to `base_dir`.
    pub fn build_single(&self, base_dir: &Path) -> Result<SingleStrut, ConfigError> {
        SingleStrut::new(
            self.single_params(),
            self.valve_map(base_dir)?,
            self.friction_curve(base_dir)?,
        )
    }
}

fn load(
    field: &str,
    base_dir: &Path,
    embedded: &str,
    embedded_name: &str,
) -> Result<(String, String), ConfigError> {
    if field == EMBEDDED {
        return Ok((embedded.to_string(), embedded_name.to_string()));
    }
    let path = base_dir.join(field);
    let name = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|e| DataError::Io {
        source_name: name.clone(),
        message: e.to_string(),
    })?;
    Ok((text, name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_configuration_builds() {
        let s = StrutConfig::test_layout()
            .build_single(Path::new("."))
            .unwrap();
        assert!((s.area_m2() - 8.0425e-4).abs() < 1e-7);
    }

    #[test]
    fn missing_data_file_is_named() {
        let mut c = StrutConfig::test_layout();
        c.valve_1.map_file = "no/such/map.csv".into();
        let e = c.build_single(Path::new("/tmp")).unwrap_err();
        assert!(e.to_string().contains("/tmp/no/such/map.csv"), "{e}");
    }
}
