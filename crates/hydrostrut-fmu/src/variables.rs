//! The FMU's variables, derived from the library's own tables (the input and output columns
//! and the configuration's parameter table), so that no list is kept twice.

use hydrostrut::config::{parameters, StrutConfig};
use hydrostrut::input::INPUT_COLUMNS;
use hydrostrut::params::Kind;
use hydrostrut::strut::OUTPUT_COLUMNS;

/// Causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the importer every step.
    Input,
    /// Computed every step.
    Output,
    /// Fixed before initialisation.
    Parameter,
}

/// One scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Value reference.
    pub vr: u32,
    /// Name.
    pub name: String,
    /// Unit (empty for none).
    pub unit: String,
    /// Description.
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Start value (inputs and parameters).
    pub start: Option<f64>,
    /// For inputs, the index into [`hydrostrut::input::StrutInput::values`]; for outputs, into
    /// [`hydrostrut::strut::StepOutput::values`]; for parameters, into the parameter table
    /// ([`hydrostrut::config::parameters`]).
    pub index: usize,
    /// Whether a parameter is a whole number.
    pub integer: bool,
    /// Smallest value the FMU accepts, if bounded.
    pub min: Option<f64>,
    /// Largest value the FMU accepts, if bounded.
    pub max: Option<f64>,
}

/// Output columns that echo inputs or time, left out of the outputs.
const NOT_OUTPUTS: [&str; 5] = [
    "time_s",
    "displacement_m",
    "velocity_m_s",
    "current_cmd_1_a",
    "current_cmd_2_a",
];

/// First value reference of the outputs.
pub const OUTPUT_VR0: u32 = 100;
/// First value reference of the parameters.
pub const PARAMETER_VR0: u32 = 1000;

/// Every variable of the FMU for a configuration (its layout decides which outputs and
/// parameters exist).
pub fn variables(cfg: &StrutConfig) -> Vec<Variable> {
    let mut out = Vec::new();
    let dual = cfg.accumulator_2.is_some();
    // the valves' current ranges bound the current inputs
    let max_current = [
        Some(cfg.valve_1.max_current_a),
        cfg.valve_2.as_ref().map(|v| v.max_current_a),
    ];
    for (k, (name, unit, desc)) in INPUT_COLUMNS.iter().enumerate() {
        let valve = name
            .strip_prefix("current_")
            .and_then(|r| r.chars().next())
            .and_then(|c| c.to_digit(10));
        // a single-accumulator strut has no valve 2; a described circuit has two commands
        if valve == Some(2) && !dual && cfg.layout != hydrostrut::config::Layout::Circuit {
            continue;
        }
        // the upper bound is the parameter valve_N.max_current_a, which the importer may change:
        // a static max would go stale, so the description names it and the step checks it
        let bounded = valve.and_then(|n| max_current[n as usize - 1]);
        let description = match valve {
            Some(n) if bounded.is_some() => {
                format!(
                    "{desc}; 0 to valve_{n}.max_current_a (default {} A)",
                    bounded.unwrap()
                )
            }
            _ => desc.to_string(),
        };
        out.push(Variable {
            vr: k as u32,
            name: name.to_string(),
            unit: unit.to_string(),
            description,
            causality: Causality::Input,
            start: Some(0.0),
            index: k,
            integer: false,
            min: bounded.map(|_| 0.0),
            max: None,
        });
    }
    let n = cfg.branch_count();
    for &k in hydrostrut::strut::output_indices(n) {
        let (name, unit, desc) = OUTPUT_COLUMNS[k];
        if NOT_OUTPUTS.contains(&name) {
            continue;
        }
        out.push(Variable {
            vr: OUTPUT_VR0 + k as u32,
            name: name.to_string(),
            unit: unit.to_string(),
            description: desc.to_string(),
            causality: Causality::Output,
            start: None,
            index: k,
            integer: false,
            min: None,
            max: None,
        });
    }
    for (k, p) in parameters().enumerate() {
        let spec = p.spec;
        if p.section == hydrostrut::config::FLOW_SPLIT && (!dual || cfg.layout.is_circuit()) {
            // the two-valve flow split: the single layout has one path, and a circuit
            // divides its flow by its own solve, which these parameters do not reach
            continue;
        }
        if let Some(value) = cfg.get_f64(p.section, spec.key) {
            let name = hydrostrut::params::qualified(p.section, spec.key);
            let unit = if spec.unit == "-" {
                String::new()
            } else {
                spec.unit.to_string()
            };
            out.push(Variable {
                vr: PARAMETER_VR0 + k as u32,
                name,
                unit,
                description: spec.meaning.to_string(),
                causality: Causality::Parameter,
                start: Some(value),
                index: k,
                integer: spec.kind == Kind::Integer,
                min: spec.bound.min(),
                max: spec.bound.max(),
            });
        }
    }
    out
}
