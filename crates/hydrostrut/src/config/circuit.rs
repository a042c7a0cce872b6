//! The circuit layouts of a configuration: the 4S4 and the passive baseline (presets on the
//! configuration's sections and its `[circuit]` data), and a circuit of the user's own
//! topology (`layout = "circuit"`: `[hydraulics]`, one `[[branch]]` per branch, branch `i`'s
//! accumulator `[accumulator_i]`; see [`crate::strut::circuit::describe`]). Any layout can be
//! written as a described circuit ([`StrutConfig::as_circuit`]) to start a new topology from.

use super::{valve_branch, Layout, StrutConfig, StrutData};
use crate::accumulator::AccumulatorParams;
use crate::error::ConfigError;
use crate::params::{branch_sections, Parameters};
use crate::strut::circuit::describe::{
    group, BranchSection, Element, HydraulicsSection, ProportionalElement, HYDRAULICS,
};
use crate::strut::circuit::{
    preset, CircuitBranch, CircuitParams, Coil, Restriction, CIRCUIT, MAX_BRANCHES,
};
use crate::strut::StrutParams;

/// The longest branch name, in characters.
const MAX_NAME: usize = 64;

impl StrutConfig {
    /// The accumulator sections, `[accumulator_1]` to `[accumulator_4]`, those present.
    pub fn accumulator_sections(&self) -> [Option<&AccumulatorParams>; MAX_BRANCHES] {
        [
            Some(&self.accumulator_1),
            self.accumulator_2.as_ref(),
            self.accumulator_3.as_ref(),
            self.accumulator_4.as_ref(),
        ]
    }

    /// The number of the strut's branches (its accumulators): the layout's, or a described
    /// circuit's `[[branch]]` tables.
    pub fn branch_count(&self) -> usize {
        match (self.layout, &self.branch) {
            (Layout::Circuit, Some(b)) => b.len(),
            _ => self.accumulator_sections().iter().flatten().count(),
        }
    }

    /// Refuses a section that belongs to another layout.
    pub(super) fn check_circuit_sections(&self) -> Result<(), ConfigError> {
        let layout = self.layout_name();
        let wrong = |what: &str, belongs: &str| {
            Err(ConfigError::Other(format!(
                "layout = \"{layout}\" takes no {what} section (it belongs to layout {belongs})"
            )))
        };
        if self.circuit.is_some() && !matches!(self.layout, Layout::FourSFour | Layout::Passive) {
            return wrong("[circuit]", "\"4s4\" or \"passive\"");
        }
        if self.layout != Layout::Circuit {
            if self.hydraulics.is_some() {
                return wrong("[hydraulics]", "\"circuit\"");
            }
            if self.branch.is_some() {
                return wrong("[[branch]]", "\"circuit\"");
            }
            if self.accumulator_3.is_some() || self.accumulator_4.is_some() {
                return wrong("[accumulator_3] or [accumulator_4]", "\"circuit\"");
            }
        }
        Ok(())
    }

    /// The strut parameters of a circuit layout: a preset (4s4, passive) on the
    /// configuration's cylinder, oil, accumulators and `[circuit]` data, or the described
    /// circuit.
    pub(super) fn circuit_params(&self, data: &StrutData) -> Result<StrutParams, ConfigError> {
        let circuit = if self.layout == Layout::Circuit {
            self.described(data)?
        } else {
            self.preset(data)?
        };
        // the proportional valves' maps and sections (a circuit's accumulators are its own)
        let mut branches = vec![valve_branch(data, 0, &self.valve_1, self.accumulator_1)?];
        if let Some(v) = &self.valve_2 {
            branches.push(valve_branch(data, 1, v, self.accumulator_1)?);
        }
        Ok(StrutParams {
            cylinder: self.strut,
            oil: self.oil,
            branches,
            friction: data.friction.clone(),
            split: self.flow_split,
            circuit: Some(circuit),
        })
    }

    /// The 4s4 or passive preset.
    fn preset(&self, data: &StrutData) -> Result<CircuitParams, ConfigError> {
        let section = self.circuit.ok_or_else(|| {
            ConfigError::Other(format!(
                "layout = \"{}\" needs a [circuit] section",
                self.layout_name()
            ))
        })?;
        section.validate(CIRCUIT)?;
        if self.valve_2.is_some() {
            return Err(ConfigError::Other(format!(
                "layout = \"{}\" takes no [valve_2] section (its valves are the circuit's)",
                self.layout_name()
            )));
        }
        match (self.layout, &self.accumulator_2) {
            (Layout::FourSFour, Some(a2)) => preset::four_s_four_with(
                self.strut,
                self.oil,
                [self.accumulator_1, *a2],
                &data.friction,
                &section,
            ),
            (Layout::FourSFour, None) => Err(ConfigError::Other(
                "layout = \"4s4\" needs an [accumulator_2] section".into(),
            )),
            (_, None) => preset::passive_with(
                self.strut,
                self.oil,
                self.accumulator_1,
                &data.friction,
                &section,
            ),
            (_, Some(_)) => Err(ConfigError::Other(
                "layout = \"passive\" takes no [accumulator_2] section".into(),
            )),
        }
    }

    /// The described circuit: its `[hydraulics]`, `[[branch]]` tables and accumulators, each
    /// element checked against the parameter table before anything is built.
    fn described(&self, data: &StrutData) -> Result<CircuitParams, ConfigError> {
        let h = self.hydraulics.ok_or_else(|| {
            ConfigError::Other("layout = \"circuit\" needs a [hydraulics] section".into())
        })?;
        h.validate(HYDRAULICS)?;
        let tables = self.branch.as_deref().unwrap_or(&[]);
        let n = tables.len();
        if n == 0 || n > MAX_BRANCHES {
            return Err(ConfigError::Other(format!(
                "layout = \"circuit\" needs 1 to {MAX_BRANCHES} [[branch]] tables, not {n}"
            )));
        }
        let accumulators = self.accumulator_sections();
        for (k, a) in accumulators.iter().enumerate() {
            let (name, _) = branch_sections(k + 1);
            match (a, k < n) {
                (None, true) => {
                    return Err(ConfigError::Other(format!(
                        "[[branch]] {} needs its accumulator, an [{name}] section",
                        k + 1
                    )))
                }
                (Some(_), false) => {
                    return Err(ConfigError::Other(format!(
                        "an [{name}] section but only {n} [[branch]] tables"
                    )))
                }
                (Some(a), true) => a.validate(name)?,
                (None, false) => {}
            }
        }
        let area = std::f64::consts::PI * self.strut.piston_diameter_m.powi(2) / 4.0;
        let valves = [Some(&self.valve_1), self.valve_2.as_ref()];
        let mut branches = Vec::with_capacity(n);
        for (k, b) in tables.iter().enumerate() {
            let at = format!("[[branch]] {} ({})", k + 1, b.name);
            if b.name.is_empty() || b.name.chars().count() > MAX_NAME {
                return Err(ConfigError::Other(format!(
                    "[[branch]] {}: name must be 1 to {MAX_NAME} characters",
                    k + 1
                )));
            }
            let mut path = group(&at, &b.path, false, area, &valves, 0)?;
            let path = if path.len() == 1 {
                path.remove(0)
            } else {
                Restriction::Series(path)
            };
            path.validate(&at).map_err(ConfigError::Other)?;
            branches.push(CircuitBranch {
                name: b.name.clone(),
                path,
                accumulator: *accumulators[k].expect("checked above"),
            });
        }
        let coil = (h.coil_rate_n_m > 0.0 || h.coil_preload_n > 0.0).then_some(Coil {
            rate_n_m: h.coil_rate_n_m,
            preload_n: h.coil_preload_n,
        });
        Ok(CircuitParams {
            name: "circuit".into(),
            cylinder: self.strut,
            oil: self.oil,
            oil_density_kg_m3: h.oil_density_kg_m3,
            friction: data.friction.scaled(h.friction_scale)?,
            coil,
            branches,
        })
    }

    /// This configuration written as a described circuit (`layout = "circuit"`), the same
    /// strut: the 4S4CVD's valves as proportional elements on their `[valve_N]` sections, the
    /// 4s4 and passive presets' restrictions element by element. A starting point for a
    /// topology of one's own (`hydrostrut config --topology 4s4 --as-circuit`).
    pub fn as_circuit(&self) -> Result<StrutConfig, ConfigError> {
        self.check_circuit_sections()?;
        let proportional = |name: &str, control: usize| BranchSection {
            name: name.into(),
            path: vec![Element::Proportional(ProportionalElement { control })],
        };
        let described = |b: &CircuitBranch| BranchSection {
            name: b.name.clone(),
            path: match &b.path {
                Restriction::Series(v) => v.iter().map(Element::describe).collect(),
                r => vec![Element::describe(r)],
            },
        };
        let mut h = HydraulicsSection::default();
        let (branch, valve_2) = match self.layout {
            Layout::Circuit => return Ok(self.clone()),
            Layout::Single => (vec![proportional("only", 1)], None),
            Layout::Full => (
                vec![proportional("stiff", 1), proportional("soft", 2)],
                self.valve_2.clone(),
            ),
            Layout::FourSFour | Layout::Passive => {
                let d = self.circuit.ok_or_else(|| {
                    ConfigError::Other(format!(
                        "layout = \"{}\" needs a [circuit] section",
                        self.layout_name()
                    ))
                })?;
                h.friction_scale = d.friction_scale;
                let branches = if self.layout == Layout::FourSFour {
                    let a2 = self.accumulator_2.ok_or_else(|| {
                        ConfigError::Other(
                            "layout = \"4s4\" needs an [accumulator_2] section".into(),
                        )
                    })?;
                    preset::four_s_four_branches(&self.strut, [self.accumulator_1, a2], &d)
                } else {
                    h.coil_rate_n_m = d.coil_rate_n_m;
                    h.coil_preload_n = d.coil_preload_n;
                    vec![preset::passive_branch(&self.strut, self.accumulator_1, &d)]
                };
                (branches.iter().map(described).collect(), None)
            }
        };
        Ok(StrutConfig {
            layout: Layout::Circuit,
            valve_2,
            circuit: None,
            hydraulics: Some(h),
            branch: Some(branch),
            ..self.clone()
        })
    }
}
