//! The FMU's variables, derived from the library's own tables (the output columns and the
//! configuration's parameter table), so that no list is kept twice; and the model description
//! written from them.

use hydrostrut::config::{StrutConfig, PARAMETERS};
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
    /// For outputs, the index into [`hydrostrut::strut::StepOutput::values`]; for parameters,
    /// the index into [`PARAMETERS`].
    pub index: usize,
}

/// Inputs: relative displacement, relative velocity, the two valve currents.
pub const INPUTS: [(&str, &str, &str); 4] = [
    (
        "displacement_m",
        "m",
        "relative displacement, negative in compression",
    ),
    (
        "velocity_m_s",
        "m/s",
        "relative velocity, negative in compression",
    ),
    ("current_1_a", "A", "current command of valve 1"),
    ("current_2_a", "A", "current command of valve 2"),
];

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

/// The value of a numeric configuration parameter, if it is one.
pub fn parameter_value(cfg: &toml::Value, section: &str, key: &str) -> Option<f64> {
    let v = if section.is_empty() {
        cfg.get(key)?
    } else {
        cfg.get(section)?.get(key)?
    };
    match v {
        toml::Value::Float(f) => Some(*f),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// Every variable of the FMU for a configuration (its layout decides which outputs and
/// parameters exist).
pub fn variables(cfg: &StrutConfig) -> Vec<Variable> {
    let value = toml::Value::try_from(cfg).expect("a configuration serialises");
    let mut out = Vec::new();
    for (k, (name, unit, desc)) in INPUTS.iter().enumerate() {
        out.push(Variable {
            vr: k as u32,
            name: name.to_string(),
            unit: unit.to_string(),
            description: desc.to_string(),
            causality: Causality::Input,
            start: Some(0.0),
            index: k,
        });
    }
    let n = if cfg.accumulator_2.is_some() {
        OUTPUT_COLUMNS.len()
    } else {
        hydrostrut::strut::SINGLE_COLUMNS
    };
    for (k, (name, unit, desc)) in OUTPUT_COLUMNS.iter().enumerate().take(n) {
        if NOT_OUTPUTS.contains(name) {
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
        });
    }
    for (k, p) in PARAMETERS.iter().enumerate() {
        if let Some(v) = parameter_value(&value, p.section, p.key) {
            let name = if p.section.is_empty() {
                p.key.to_string()
            } else {
                format!("{}.{}", p.section, p.key)
            };
            let unit = if p.unit == "-" {
                String::new()
            } else {
                p.unit.to_string()
            };
            out.push(Variable {
                vr: PARAMETER_VR0 + k as u32,
                name,
                unit,
                description: p.description.to_string(),
                causality: Causality::Parameter,
                start: Some(v),
                index: k,
            });
        }
    }
    out
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn real(v: f64) -> String {
    if v.is_infinite() {
        if v > 0.0 {
            "INF".into()
        } else {
            "-INF".into()
        }
    } else {
        format!("{v:e}")
    }
}

/// A GUID for a configuration: a hash of its TOML text (the FMU checks it at instantiation).
pub fn guid(config_toml: &str) -> String {
    // FNV-1a, 128 bits from two 64-bit lanes
    let mut a: u64 = 0xcbf29ce484222325;
    let mut b: u64 = 0x84222325cbf29ce4;
    for byte in config_toml.bytes() {
        a = (a ^ byte as u64).wrapping_mul(0x100000001b3);
        b = (b ^ (byte as u64).rotate_left(3)).wrapping_mul(0x100000001b3);
    }
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// Model identifier (the shared library's name).
pub const MODEL_IDENTIFIER: &str = "hydrostrut_fmu";

/// The model description of the FMU for a configuration.
pub fn model_description(cfg: &StrutConfig, config_toml: &str) -> String {
    let vars = variables(cfg);
    let mut units: Vec<&str> = vars
        .iter()
        .map(|v| v.unit.as_str())
        .filter(|u| !u.is_empty())
        .collect();
    units.sort();
    units.dedup();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"hydrostrut\" guid=\"{}\" description=\"4S4CVD hydropneumatic semi-active strut ({} layout): SI units, compression and the force resisting it negative\" generationTool=\"hydrostrut {}\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n",
        guid(config_toml),
        if cfg.accumulator_2.is_some() { "full" } else { "single" },
        env!("CARGO_PKG_VERSION")
    ));
    x.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"false\" providesDirectionalDerivative=\"false\"/>\n"
    ));
    x.push_str("  <UnitDefinitions>\n");
    for u in &units {
        x.push_str(&format!("    <Unit name=\"{}\"/>\n", xml_escape(u)));
    }
    x.push_str("  </UnitDefinitions>\n");
    x.push_str("  <DefaultExperiment startTime=\"0\" stopTime=\"1\" stepSize=\"0.001\"/>\n");
    x.push_str("  <ModelVariables>\n");
    for v in &vars {
        let (causality, variability) = match v.causality {
            Causality::Input => ("input", "continuous"),
            Causality::Output => ("output", "continuous"),
            Causality::Parameter => ("parameter", "fixed"),
        };
        let unit = if v.unit.is_empty() {
            String::new()
        } else {
            format!(" unit=\"{}\"", xml_escape(&v.unit))
        };
        let start = v
            .start
            .map(|s| format!(" start=\"{}\"", real(s)))
            .unwrap_or_default();
        x.push_str(&format!(
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{causality}\" variability=\"{variability}\">\n      <Real{unit}{start}/>\n    </ScalarVariable>\n",
            xml_escape(&v.name),
            v.vr,
            xml_escape(&v.description)
        ));
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    for i in &outputs {
        x.push_str(&format!("      <Unknown index=\"{i}\"/>\n"));
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for i in &outputs {
        x.push_str(&format!("      <Unknown index=\"{i}\"/>\n"));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
