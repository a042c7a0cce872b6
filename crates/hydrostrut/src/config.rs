//! The configuration of a strut, as read from and written to TOML by the tools, and the one
//! table of parameters (name, unit, meaning, source) that the configuration printer and the
//! documentation read.
//!
//! Data files (`map_file`, `table_file`) are paths relative to the configuration file, or
//! `"embedded"` for the synthetic defaults compiled into the library; [`crate::io`] reads them
//! into [`StrutData`], from which [`StrutConfig::build_with`] builds the strut.

use crate::accumulator::{AccumulatorParams, GasMassModel};
use crate::error::ConfigError;
use crate::friction::FrictionCurve;
use crate::strut::{BranchParams, OilParams, SplitParams, Strut, StrutParams};
use crate::valve::{CurrentResponse, MapTransform, Normally, ValveMap, ValveParams};

/// The value of a data-file field that selects the embedded default data set.
pub const EMBEDDED: &str = "embedded";

/// Layout of the strut.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Layout {
    /// One accumulator behind one valve: the paper's test layout.
    Single,
    /// Two accumulators behind two valves: the paper's full 4S4CVD.
    Full,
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
    /// Normally open or closed.
    pub normally: Normally,
    /// Closing (damping current rising) time constant, s.
    pub closing_time_constant_s: f64,
    /// Opening (damping current falling) time constant, s.
    pub opening_time_constant_s: f64,
    /// Largest current, A; also the blocking damping current.
    pub max_current_a: f64,
    /// Effective damping current from which the valve passes no flow, A.
    pub blocking_threshold_a: f64,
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
    /// Accumulator 2 (full layout only).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub accumulator_2: Option<AccumulatorParams>,
    /// Valve 2 (full layout only).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub valve_2: Option<ValveSection>,
    /// Flow split (used by the full layout).
    pub flow_split: SplitParams,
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

macro_rules! accumulator_params {
    ($sec:literal, $p0:literal, $v0:literal) => {
        [
            p($sec, "charge_pressure_pa", "Pa", "nitrogen charge pressure, absolute", $p0),
            p($sec, "charge_volume_m3", "m3", "gas volume at charge (V_0 of Eq. 7)", $v0),
            p($sec, "thermal_time_constant_s", "s", "thermal time constant of Eq. (3): inf adiabatic, 0 isothermal", "assumed: 3 s, within the 1-10 s that Pourmovahed & Otis report for accumulators"),
            p($sec, "ambient_temperature_k", "K", "ambient (wall) temperature T_s, also the charge temperature", "assumed: 293.15 K"),
            p($sec, "gas_mass_model", "-", "gas mass from the charge state: \"real_gas\" (BWR) or \"ideal_gas\" (the paper's Eq. 6)", "real gas, consistent with the BWR spring"),
        ]
    };
}

macro_rules! valve_params {
    ($sec:literal, $normally:literal) => {
        [
            p($sec, "map_file", "-", "valve map CSV (velocity_m_s,current_a,pressure_drop_pa; current as damping current), or \"embedded\" (synthetic)", "scripts/generate_default_data.py"),
            p($sec, "map_transform", "-", "interpolate \"asinh\"(dp / scale) or \"none\" (the paper's direct spline)", "asinh: monotonic on lock-up data"),
            p($sec, "map_transform_scale_pa", "Pa", "scale of the asinh transform: linear below, logarithmic above", "0.1 MPa"),
            p($sec, "normally", "-", "\"open\": no current gives the lowest damping; \"closed\": no current blocks (damping current = max_current_a - current)", $normally),
            p($sec, "closing_time_constant_s", "s", "first-order time constant when the damping current rises", "paper, Section 3.3: 40 ms"),
            p($sec, "opening_time_constant_s", "s", "first-order time constant when the damping current falls", "paper, Section 3.3: 40 ms (measured 8-12 ms)"),
            p($sec, "max_current_a", "A", "largest current; commands outside 0..max are errors; the damping current that blocks", "paper, Section 1: 1.5 A"),
            p($sec, "blocking_threshold_a", "A", "effective damping current from which the valve passes no flow", "1.35 A, between the highest characterised 1.2 A and 1.5 A"),
        ]
    };
}

const ACC_1: [ParamInfo; 5] = accumulator_params!(
    "accumulator_1",
    "paper: 7 MPa (test layout, Section 2), 3.65 MPa (full layout, Section 5.3)",
    "assumed 0.16 l for the test unit (not given); 0.11 l in the full layout (paper, Section 5.3)"
);
const ACC_2: [ParamInfo; 5] = accumulator_params!(
    "accumulator_2",
    "paper, Section 5.3: 3.65 MPa",
    "paper, Section 5.3: 0.16 l (with 0.11 l: 0.27 l in all)"
);
const VALVE_1: [ParamInfo; 8] = valve_params!("valve_1", "open (the paper's V1; the tested valve)");
const VALVE_2: [ParamInfo; 8] = valve_params!("valve_2", "closed (the paper's V2: the fail-safe)");

const fn concat_params<const N: usize>(parts: [&[ParamInfo]; 9]) -> [ParamInfo; N] {
    let mut out = [p("", "", "", "", ""); N];
    let mut k = 0;
    let mut i = 0;
    while i < parts.len() {
        let mut j = 0;
        while j < parts[i].len() {
            out[k] = parts[i][j];
            k += 1;
            j += 1;
        }
        i += 1;
    }
    assert!(k == N);
    out
}

const PARAMETER_COUNT: usize = 1 + 2 + 3 + 5 + 8 + 5 + 8 + 4 + 1;

/// Every configuration parameter, in file order (the `_2` sections serve the full layout).
pub const PARAMETERS: &[ParamInfo] = &concat_params::<PARAMETER_COUNT>([
    &[p("", "layout", "-", "\"single\" (one accumulator and valve: the paper's test layout) or \"full\" (two: the 4S4CVD)", "paper, Fig. 2")],
    &[
        p("strut", "piston_diameter_m", "m", "piston diameter; its area serves both rod force and displaced volume", "paper, Section 1: 32 mm"),
        p("strut", "atmospheric_pressure_pa", "Pa", "pressure outside the rod and at oil filling; 0 gives the paper's Eq. (1) literally", "standard atmosphere"),
    ],
    &[
        p("oil", "volume_m3", "m3", "oil volume the unit was filled with (V_oil of Eq. 8), lumped with the accumulators", "paper, Section 2: 190 ml"),
        p("oil", "bulk_modulus_pa", "Pa", "effective bulk modulus of the oil (beta of Eq. 8); air in the oil lowers it", "assumed: 1.5 GPa, mineral oil ISO VG 46 (Shell Tellus S2 V46) 1.4-1.8 GPa"),
        p("oil", "strut_side_volume_m3", "m3", "oil between piston and valves: the only spring when every valve blocks", "assumed: 0.12 l"),
    ],
    &ACC_1,
    &VALVE_1,
    &ACC_2,
    &VALVE_2,
    &[
        p("flow_split", "method", "-", "\"brent\": root of the signed equilibrium residual; \"paper\": fminbnd on |residual| over the flow fraction, then inter-accumulator flow (Eq. 14)", "brent"),
        p("flow_split", "tolerance_pa", "Pa", "equilibrium residual at which the solver stops", "0.01 Pa"),
        p("flow_split", "paper_threshold_pa", "Pa", "paper method: residual above which the inter-accumulator stage runs", "paper, Section 5.2: 10 Pa"),
        p("flow_split", "paper_max_evaluations", "-", "paper method: evaluations of each minimisation at most", "paper, Section 5.1: 500"),
    ],
    &[p("friction", "table_file", "-", "friction CSV (velocity_m_s,friction_n), or \"embedded\" (synthetic)", "scripts/generate_default_data.py")],
]);

fn valve_section(normally: Normally) -> ValveSection {
    let r = CurrentResponse::default();
    ValveSection {
        map_file: EMBEDDED.into(),
        map_transform: TransformName::Asinh,
        map_transform_scale_pa: 1e5,
        normally,
        closing_time_constant_s: r.closing_time_constant_s,
        opening_time_constant_s: r.opening_time_constant_s,
        max_current_a: 1.5,
        blocking_threshold_a: 1.35,
    }
}

impl StrutConfig {
    /// The paper's test layout with the embedded synthetic data: 32 mm piston, 190 ml oil, one
    /// accumulator charged to 7 MPa (0.16 l assumed) behind a normally-open valve.
    pub fn test_layout() -> Self {
        Self {
            layout: Layout::Single,
            strut: StrutSection {
                piston_diameter_m: 0.032,
                atmospheric_pressure_pa: 101_325.0,
            },
            oil: OilParams {
                volume_m3: 190e-6,
                bulk_modulus_pa: 1.5e9,
                strut_side_volume_m3: 0.12e-3,
            },
            accumulator_1: AccumulatorParams {
                gas_mass_model: GasMassModel::RealGas,
                ..AccumulatorParams::test_unit()
            },
            valve_1: valve_section(Normally::Open),
            accumulator_2: None,
            valve_2: None,
            flow_split: SplitParams::default(),
            friction: FrictionSection {
                table_file: EMBEDDED.into(),
            },
        }
    }

    /// The paper's full layout (Section 5.3): 0.11 l and 0.16 l at 3.65 MPa; valve 1 normally
    /// open in front of the smaller accumulator, valve 2 normally closed, so that with every
    /// current at zero the strut is the stiffer single-accumulator spring (the fail-safe).
    pub fn full_layout() -> Self {
        let acc = |v0: f64| AccumulatorParams {
            charge_pressure_pa: 3.65e6,
            charge_volume_m3: v0,
            ..AccumulatorParams::test_unit()
        };
        Self {
            layout: Layout::Full,
            accumulator_1: acc(0.11e-3),
            accumulator_2: Some(acc(0.16e-3)),
            valve_2: Some(valve_section(Normally::Closed)),
            ..Self::test_layout()
        }
    }

    /// The default configuration of a layout.
    pub fn default_for(layout: Layout) -> Self {
        match layout {
            Layout::Single => Self::test_layout(),
            Layout::Full => Self::full_layout(),
        }
    }

    fn valve_params(v: &ValveSection) -> ValveParams {
        ValveParams {
            normally: v.normally,
            response: CurrentResponse {
                closing_time_constant_s: v.closing_time_constant_s,
                opening_time_constant_s: v.opening_time_constant_s,
            },
            max_current_a: v.max_current_a,
            blocking_threshold_a: v.blocking_threshold_a,
        }
    }

    /// The valve map's transform as the library uses it.
    pub fn map_transform(v: &ValveSection) -> MapTransform {
        match v.map_transform {
            TransformName::None => MapTransform::None,
            TransformName::Asinh => MapTransform::Asinh {
                scale_pa: v.map_transform_scale_pa,
            },
        }
    }

    /// The strut parameters, with the data tables in `data`.
    pub fn strut_params(&self, data: &StrutData) -> Result<StrutParams, ConfigError> {
        let map = |k: usize| {
            data.valve_maps.get(k).cloned().ok_or_else(|| {
                ConfigError::Other(format!("no valve map given for valve {}", k + 1))
            })
        };
        let mut branches = vec![BranchParams {
            accumulator: self.accumulator_1,
            map: map(0)?,
            valve: Self::valve_params(&self.valve_1),
        }];
        match (self.layout, &self.accumulator_2, &self.valve_2) {
            (Layout::Single, None, None) => {}
            (Layout::Single, _, _) => {
                return Err(ConfigError::Other(
                    "layout = \"single\" takes no [accumulator_2] or [valve_2] section".into(),
                ))
            }
            (Layout::Full, Some(a), Some(v)) => branches.push(BranchParams {
                accumulator: *a,
                map: map(1)?,
                valve: Self::valve_params(v),
            }),
            (Layout::Full, None, _) => {
                return Err(ConfigError::Other(
                    "layout = \"full\" needs an [accumulator_2] section".into(),
                ))
            }
            (Layout::Full, _, None) => {
                return Err(ConfigError::Other(
                    "layout = \"full\" needs a [valve_2] section".into(),
                ))
            }
        }
        Ok(StrutParams {
            piston_diameter_m: self.strut.piston_diameter_m,
            atmospheric_pressure_pa: self.strut.atmospheric_pressure_pa,
            oil: self.oil,
            branches,
            friction: data.friction.clone(),
            split: self.flow_split,
        })
    }

    /// Builds the strut with the data tables in `data`.
    pub fn build_with(&self, data: &StrutData) -> Result<Strut, ConfigError> {
        Strut::new(self.strut_params(data)?)
    }

    /// The valve sections, valve 1 first.
    pub fn valves(&self) -> impl Iterator<Item = &ValveSection> {
        std::iter::once(&self.valve_1).chain(self.valve_2.as_ref())
    }
}

/// The data tables a configuration refers to, loaded: one valve map per valve and the friction
/// curve (see `crate::io::load_data` for reading them from the configured files).
#[derive(Debug, Clone)]
pub struct StrutData {
    /// Valve maps, valve 1 first.
    pub valve_maps: Vec<ValveMap>,
    /// Friction curve.
    pub friction: FrictionCurve,
}
