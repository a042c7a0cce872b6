//! The model description (`modelDescription.xml`) of the FMU, written from its variables.

use crate::variables::{variables, Causality};
use hydrostrut::config::StrutConfig;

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
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"hydrostrut\" guid=\"{}\" description=\"4S4CVD hydropneumatic semi-active strut ({} layout): SI units, compression and the force resisting it negative. Inputs set at t are the values at t; fmi2DoStep(t, h) steps to t + h along the inputs carried by their derivatives (fmi2SetRealInputDerivatives, orders 1 and 2) or else extrapolated (displacement by the velocity input, velocity through its last samples); valve currents held over the step. x = 0 is the charge position; the static force there is the gas force on the piston.\" generationTool=\"hydrostrut {}\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n",
        guid(config_toml),
        if cfg.accumulator_2.is_some() { "full" } else { "single" },
        env!("CARGO_PKG_VERSION")
    ));
    x.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canInterpolateInputs=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"false\" providesDirectionalDerivative=\"false\"/>\n"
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
