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

/// The SI base-unit exponents of a unit of the tables (`kg`, `m`, `s`, `K`, `A`).
fn base_unit(unit: &str) -> Option<&'static str> {
    Some(match unit {
        "m" => r#"m="1""#,
        "m/s" => r#"m="1" s="-1""#,
        "m2" => r#"m="2""#,
        "m3" => r#"m="3""#,
        "m3/s" => r#"m="3" s="-1""#,
        "m3/kg" => r#"kg="-1" m="3""#,
        "s" => r#"s="1""#,
        "N" => r#"kg="1" m="1" s="-2""#,
        "Pa" => r#"kg="1" m="-1" s="-2""#,
        "K" => r#"K="1""#,
        "A" => r#"A="1""#,
        "J" => r#"kg="1" m="2" s="-2""#,
        "W" => r#"kg="1" m="2" s="-3""#,
        "N/m" => r#"kg="1" s="-2""#,
        // a conductance: m3/s per Pa = m4 s / kg
        "m3/(s Pa)" => r#"kg="-1" m="4" s="1""#,
        _ => return None,
    })
}

/// `YYYY-MM-DDThh:mm:ssZ` of `seconds` since 1970 (UTC), by the civil-from-days algorithm.
pub fn iso8601(seconds: u64) -> String {
    let days = (seconds / 86_400) as i64;
    let rem = seconds % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem / 60 % 60,
        rem % 60
    )
}

/// The model description of the FMU for a configuration, generated at `generated` (an
/// ISO 8601 time, if known).
pub fn model_description(cfg: &StrutConfig, config_toml: &str) -> String {
    model_description_at(cfg, config_toml, None)
}

/// As [`model_description`], stating the generation time.
pub fn model_description_at(
    cfg: &StrutConfig,
    config_toml: &str,
    generated: Option<&str>,
) -> String {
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
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"hydrostrut\" guid=\"{}\" description=\"4S4CVD hydropneumatic semi-active strut ({} layout): SI units, compression and the force resisting it negative. Inputs set at t are the values at t; fmi2DoStep(t, h) steps to t + h along the inputs carried by their derivatives (fmi2SetRealInputDerivatives, orders 1 and 2) or else extrapolated (displacement by the velocity input, velocity through its last samples); valve currents held over the step. x = 0 is the charge position; the static force there is the gas force on the piston.\" author=\"{}\" version=\"{}\" license=\"{}\" generationTool=\"hydrostrut {}\"{} variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n",
        guid(config_toml),
        cfg.layout_name(),
        xml_escape(env!("CARGO_PKG_AUTHORS")),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_LICENSE"),
        env!("CARGO_PKG_VERSION"),
        generated
            .map(|g| format!(" generationDateAndTime=\"{g}\""))
            .unwrap_or_default()
    ));
    x.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canInterpolateInputs=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"false\" providesDirectionalDerivative=\"false\"/>\n"
    ));
    x.push_str("  <UnitDefinitions>\n");
    for u in &units {
        match base_unit(u) {
            Some(b) => x.push_str(&format!(
                "    <Unit name=\"{}\">\n      <BaseUnit {b}/>\n    </Unit>\n",
                xml_escape(u)
            )),
            None => x.push_str(&format!("    <Unit name=\"{}\"/>\n", xml_escape(u))),
        }
    }
    x.push_str("  </UnitDefinitions>\n");
    x.push_str("  <LogCategories>\n    <Category name=\"logStatusError\" description=\"errors: bad calls, bad values, states the model does not cover\"/>\n    <Category name=\"logStatusWarning\" description=\"warnings: doubtful but usable data (a valve map with less damping at more current)\"/>\n    <Category name=\"logAll\" description=\"every message\"/>\n  </LogCategories>\n");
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
        // whole numbers as Integer (no unit), in i32's range
        let number = |x: f64| {
            if v.integer {
                format!(
                    "{}",
                    x.clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i32
                )
            } else {
                real(x)
            }
        };
        let start = v
            .start
            .map(|s| format!(" start=\"{}\"", number(s)))
            .unwrap_or_default();
        let bound = |name: &str, b: Option<f64>| {
            b.filter(|b| b.is_finite())
                .map(|b| format!(" {name}=\"{}\"", number(b)))
                .unwrap_or_default()
        };
        let (kind, unit) = if v.integer {
            ("Integer", String::new())
        } else {
            ("Real", unit)
        };
        let (min, max) = (bound("min", v.min), bound("max", v.max));
        x.push_str(&format!(
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{causality}\" variability=\"{variability}\">\n      <{kind}{unit}{min}{max}{start}/>\n    </ScalarVariable>\n",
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
    // after a step the outputs are the strut's state: no direct feedthrough from the inputs at
    // the same communication point
    for i in &outputs {
        x.push_str(&format!(
            "      <Unknown index=\"{i}\" dependencies=\"\"/>\n"
        ));
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    // in initialisation mode the outputs are the equilibrium at the inputs and parameters
    let sources: Vec<String> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality != Causality::Output)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    let kinds = vec!["dependent"; sources.len()].join(" ");
    for i in &outputs {
        x.push_str(&format!(
            "      <Unknown index=\"{i}\" dependencies=\"{}\" dependenciesKind=\"{kinds}\"/>\n",
            sources.join(" ")
        ));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
