//! The configuration of a strut, as read from and written to TOML by the tools, and the one
//! table of parameters (name, unit, meaning, source) that the configuration printer and the
//! documentation read.
//!
//! Data files (`map_file`, `table_file`) are paths relative to the configuration file, or
//! `"embedded"` for the synthetic defaults compiled into the library; [`crate::io`] reads them
//! into [`StrutData`], from which [`StrutConfig::build_with`] builds the strut.

use crate::accumulator::AccumulatorParams;
use crate::error::ConfigError;
use crate::friction::FrictionCurve;
use crate::params::{Bound, ParamError, ParamSpec, Parameters, Section};
use crate::strut::circuit::describe::{BranchSection, HydraulicsSection, HYDRAULICS};
use crate::strut::circuit::{preset, CircuitSection, CIRCUIT};
use crate::strut::{BranchParams, CylinderParams, OilParams, SplitParams, Strut, StrutParams};
use crate::valve::{Normally, ValveMap, ValveParams};

pub use crate::table::EMBEDDED;

/// Layout of the strut.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Layout {
    /// One accumulator behind one valve: the paper's test layout.
    Single,
    /// Two accumulators behind two valves: the paper's full 4S4CVD.
    Full,
    /// The 4S4, the 4S4CVD's predecessor: two accumulators with floating pistons, damper packs
    /// with bypass solenoids, a shut-off valve ([`crate::strut::circuit::preset`]).
    #[cfg_attr(feature = "serde", serde(rename = "4s4"))]
    FourSFour,
    /// The passive baseline: a coil spring and a monotube damper.
    Passive,
    /// A circuit of the user's own topology: `[hydraulics]` and one `[[branch]]` per branch
    /// ([`crate::strut::circuit::describe`]), branch `i`'s accumulator `[accumulator_i]`.
    Circuit,
}

crate::parameters! {
    /// The friction table.
    #[derive(Debug, Clone, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    pub struct FrictionSection, keys FrictionKeys {
        /// Friction CSV (`velocity_m_s,friction_n`) or `"embedded"`.
        table_file: String = EMBEDDED.to_string(), "-", Bound::Any,
            "friction CSV (velocity_m_s,friction_n), or \"embedded\" (synthetic)",
            "scripts/generate_default_data.py";
    }
}

/// A complete strut configuration.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct StrutConfig {
    /// Layout.
    pub layout: Layout,
    /// Geometry.
    pub strut: CylinderParams,
    /// Oil.
    pub oil: OilParams,
    /// Accumulator 1.
    pub accumulator_1: AccumulatorParams,
    /// Valve 1.
    pub valve_1: ValveParams,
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
    pub valve_2: Option<ValveParams>,
    /// Flow split (used by the full layout).
    pub flow_split: SplitParams,
    /// Friction.
    pub friction: FrictionSection,
    /// The assumed data of a circuit (the 4s4 and passive layouts only).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub circuit: Option<CircuitSection>,
    /// Accumulator 3 (a described circuit's third branch).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub accumulator_3: Option<AccumulatorParams>,
    /// Accumulator 4 (a described circuit's fourth branch).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub accumulator_4: Option<AccumulatorParams>,
    /// The common data of a described circuit (layout `circuit` only).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub hydraulics: Option<HydraulicsSection>,
    /// The branches of a described circuit, `[[branch]]` (layout `circuit` only).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub branch: Option<Vec<BranchSection>>,
}

mod circuit;

pub use crate::params::{branch_sections, FLOW_SPLIT, FRICTION, OIL, STRUT};

crate::choice_parameter!(Layout, ["single", "full", "4s4", "passive", "circuit"]);

impl Layout {
    /// The layout named `name` (`"single"` or `"full"`, as in configuration files).
    pub fn parse(name: &str) -> Result<Self, ConfigError> {
        match name {
            "single" | "4s4cvd-test" => Ok(Layout::Single),
            "full" | "4s4cvd" => Ok(Layout::Full),
            "4s4" => Ok(Layout::FourSFour),
            "passive" => Ok(Layout::Passive),
            "circuit" => Ok(Layout::Circuit),
            other => Err(ConfigError::Other(format!(
                "layout `{other}`: expected \"single\" (or \"4s4cvd-test\"), \"full\" (or \"4s4cvd\"), \"4s4\", \"passive\" or \"circuit\""
            ))),
        }
    }

    /// Whether the strut is built as a circuit (4s4, passive, circuit) rather than the
    /// 4S4CVD's own valve models.
    pub fn is_circuit(self) -> bool {
        matches!(self, Layout::FourSFour | Layout::Passive | Layout::Circuit)
    }
}

/// The top-level parameter: the layout.
pub const LAYOUT: ParamSpec = ParamSpec {
    key: "layout",
    unit: "-",
    kind: <Layout as crate::params::ParamField>::KIND,
    bound: Bound::Any,
    default: "single",
    meaning: "\"single\" (one accumulator and valve: the paper's test layout), \"full\" (two: the 4S4CVD), \"4s4\" (its predecessor: damper packs, bypass and shut-off solenoids, floating pistons), \"passive\" (coil spring and stock damper) or \"circuit\" (the [[branch]] tables' own topology)",
    source: "paper, Fig. 2 and Fig. 1; the 4s4 and passive data are assumptions (see [circuit])",
};

/// A parameter of the configuration: its section (`""` for the top level) and its spec.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Param {
    /// Section.
    pub section: &'static str,
    /// The parameter.
    pub spec: &'static ParamSpec,
}

/// The sections of the configuration in file order with their parameters (the `_2` sections
/// serve the full layout).
pub fn sections() -> [(&'static str, &'static [ParamSpec]); 13] {
    let (a1, v1) = branch_sections(1);
    let (a2, v2) = branch_sections(2);
    let (a3, _) = branch_sections(3);
    let (a4, _) = branch_sections(4);
    const TOP: &[ParamSpec] = &[LAYOUT];
    [
        ("", TOP),
        (STRUT, CylinderParams::SPECS),
        (OIL, OilParams::SPECS),
        (a1, AccumulatorParams::SPECS),
        (v1, ValveParams::SPECS),
        (a2, AccumulatorParams::SPECS),
        (v2, ValveParams::SPECS),
        (a3, AccumulatorParams::SPECS),
        (a4, AccumulatorParams::SPECS),
        (FLOW_SPLIT, SplitParams::SPECS),
        (FRICTION, FrictionSection::SPECS),
        (CIRCUIT, CircuitSection::SPECS),
        (HYDRAULICS, HydraulicsSection::SPECS),
    ]
}

/// Every configuration parameter, in file order: the one parameter table that the
/// configuration printer, the FMU's model description and the Python stubs read.
pub fn parameters() -> impl Iterator<Item = Param> {
    sections()
        .into_iter()
        .flat_map(|(section, specs)| specs.iter().map(move |spec| Param { section, spec }))
}

impl StrutConfig {
    /// The paper's test layout with the embedded synthetic data: 32 mm piston, 190 ml oil, one
    /// accumulator charged to 7 MPa (0.16 l assumed) behind a normally-open valve.
    pub fn test_layout() -> Self {
        Self {
            layout: Layout::Single,
            strut: CylinderParams::default(),
            oil: OilParams::default(),
            accumulator_1: AccumulatorParams::default(),
            valve_1: ValveParams::default(),
            accumulator_2: None,
            valve_2: None,
            flow_split: SplitParams::default(),
            friction: FrictionSection::default(),
            circuit: None,
            accumulator_3: None,
            accumulator_4: None,
            hydraulics: None,
            branch: None,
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
            valve_2: Some(ValveParams {
                normally: Normally::Closed,
                ..ValveParams::default()
            }),
            ..Self::test_layout()
        }
    }

    /// The default configuration of a layout.
    pub fn default_for(layout: Layout) -> Self {
        match layout {
            Layout::Single => Self::test_layout(),
            Layout::Full => Self::full_layout(),
            Layout::FourSFour => {
                let (strut, oil, [a1, a2]) = preset::four_s_four_parts();
                Self {
                    layout,
                    strut,
                    oil,
                    accumulator_1: a1,
                    accumulator_2: Some(a2),
                    circuit: Some(CircuitSection::default()),
                    ..Self::test_layout()
                }
            }
            Layout::Passive => {
                let (strut, oil, a1) = preset::passive_parts();
                Self {
                    layout,
                    strut,
                    oil,
                    accumulator_1: a1,
                    circuit: Some(preset::passive_section()),
                    ..Self::test_layout()
                }
            }
            Layout::Circuit => Self::default_for(Layout::FourSFour)
                .as_circuit()
                .expect("the 4s4 preset describes itself"),
        }
    }

    /// The strut parameters, with the data tables in `data`.
    pub fn strut_params(&self, data: &StrutData) -> Result<StrutParams, ConfigError> {
        self.check_circuit_sections()?;
        if self.layout.is_circuit() {
            return self.circuit_params(data);
        }
        let mut branches = vec![valve_branch(data, 0, &self.valve_1, self.accumulator_1)?];
        match (self.layout, &self.accumulator_2, &self.valve_2) {
            (Layout::Single, None, None) => {}
            (Layout::Single, _, _) => {
                return Err(ConfigError::Other(
                    "layout = \"single\" takes no [accumulator_2] or [valve_2] section".into(),
                ))
            }
            (Layout::Full, Some(a), Some(v)) => branches.push(valve_branch(data, 1, v, *a)?),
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
            (Layout::FourSFour | Layout::Passive | Layout::Circuit, _, _) => {
                unreachable!("built as circuits")
            }
        }
        Ok(StrutParams {
            cylinder: self.strut,
            oil: self.oil,
            branches,
            friction: data.friction.clone(),
            split: self.flow_split,
            circuit: None,
        })
    }

    /// The layout's name as files write it.
    pub fn layout_name(&self) -> &'static str {
        match self.layout {
            Layout::Single => "single",
            Layout::Full => "full",
            Layout::FourSFour => "4s4",
            Layout::Passive => "passive",
            Layout::Circuit => "circuit",
        }
    }

    /// Builds the strut with the data tables in `data`.
    pub fn build_with(&self, data: &StrutData) -> Result<Strut, ConfigError> {
        Strut::new(self.strut_params(data)?)
    }

    /// The valve sections, valve 1 first.
    pub fn valves(&self) -> impl Iterator<Item = &ValveParams> {
        std::iter::once(&self.valve_1).chain(self.valve_2.as_ref())
    }
}

/// Valve `k`'s branch (0-based) of the 4S4CVD's models: its section `valve`, its map from
/// `data`, the accumulator `accumulator`.
fn valve_branch(
    data: &StrutData,
    k: usize,
    valve: &ValveParams,
    accumulator: AccumulatorParams,
) -> Result<BranchParams, ConfigError> {
    let map = data
        .valve_maps
        .get(k)
        .cloned()
        .ok_or_else(|| ConfigError::Other(format!("no valve map given for valve {}", k + 1)))?;
    Ok(BranchParams {
        accumulator,
        map,
        valve: valve.clone(),
    })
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

impl StrutConfig {
    /// The sections the configuration has, by name, in file order.
    fn present_sections(&self) -> [(&'static str, Option<&dyn Section>); 12] {
        let (a1, v1) = branch_sections(1);
        let (a2, v2) = branch_sections(2);
        let (a3, _) = branch_sections(3);
        let (a4, _) = branch_sections(4);
        [
            (STRUT, Some(&self.strut)),
            (OIL, Some(&self.oil)),
            (a1, Some(&self.accumulator_1)),
            (v1, Some(&self.valve_1)),
            (a2, self.accumulator_2.as_ref().map(|s| s as &dyn Section)),
            (v2, self.valve_2.as_ref().map(|s| s as &dyn Section)),
            (a3, self.accumulator_3.as_ref().map(|s| s as &dyn Section)),
            (a4, self.accumulator_4.as_ref().map(|s| s as &dyn Section)),
            (FLOW_SPLIT, Some(&self.flow_split)),
            (FRICTION, Some(&self.friction)),
            (CIRCUIT, self.circuit.as_ref().map(|s| s as &dyn Section)),
            (
                HYDRAULICS,
                self.hydraulics.as_ref().map(|s| s as &dyn Section),
            ),
        ]
    }

    /// The section `name`, to change it.
    fn section_mut(&mut self, name: &str) -> Option<&mut dyn Section> {
        let (a1, v1) = branch_sections(1);
        let (a2, v2) = branch_sections(2);
        let (a3, _) = branch_sections(3);
        let (a4, _) = branch_sections(4);
        match name {
            STRUT => Some(&mut self.strut),
            OIL => Some(&mut self.oil),
            FLOW_SPLIT => Some(&mut self.flow_split),
            FRICTION => Some(&mut self.friction),
            CIRCUIT => self.circuit.as_mut().map(|s| s as &mut dyn Section),
            s if s == a1 => Some(&mut self.accumulator_1),
            s if s == v1 => Some(&mut self.valve_1),
            s if s == a2 => self.accumulator_2.as_mut().map(|s| s as &mut dyn Section),
            s if s == v2 => self.valve_2.as_mut().map(|s| s as &mut dyn Section),
            s if s == a3 => self.accumulator_3.as_mut().map(|s| s as &mut dyn Section),
            s if s == a4 => self.accumulator_4.as_mut().map(|s| s as &mut dyn Section),
            HYDRAULICS => self.hydraulics.as_mut().map(|s| s as &mut dyn Section),
            _ => None,
        }
    }

    /// The value of numeric parameter `key` of `section` (`""` for the top level), if the
    /// configuration has that section and the parameter is numeric.
    pub fn get_f64(&self, section: &str, key: &str) -> Option<f64> {
        let (_, s) = self
            .present_sections()
            .into_iter()
            .find(|(n, _)| *n == section)?;
        s?.value(key)
    }

    /// Sets numeric parameter `key` of `section`; an error names what is wrong.
    pub fn set_f64(&mut self, section: &str, key: &str, value: f64) -> Result<(), ParamError> {
        self.section_mut(section)
            .ok_or_else(|| ParamError::NoSection(section.to_string()))?
            .set_value(key, value)
    }

    /// Checks every parameter against its bound in the table; messages name `section.key`.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (name, section) in self.present_sections() {
            if let Some(s) = section {
                s.check(name)?;
            }
        }
        Ok(())
    }
}
