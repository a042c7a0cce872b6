//! The vehicle configuration: one TOML file of sections, each a parameter struct of the
//! table in [`crate::params`] and [`crate::control`], read from text and printed with a
//! comment on every parameter (`hydrostrut vehicle config`). The strut has its own file
//! (`hydrostrut config`).

use crate::control::ControlParams;
use crate::params::{CornerParams, RunParams, StrokeParams, TyreParams};
use crate::quarter_car::CornerData;
use hydrostrut::params::{ParamSpec, Parameters};
use hydrostrut::ConfigError;
use serde::{Deserialize, Serialize};

/// Section of the corner's masses.
pub const CORNER: &str = "corner";
/// Section of the tyre.
pub const TYRE: &str = "tyre";
/// Section of ride height and stops.
pub const STROKE: &str = "stroke";
/// Section of the controller.
pub const CONTROLLER: &str = crate::control::SECTION;
/// Section of the run.
pub const RUN: &str = "run";

/// A quarter-car configuration.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleConfig {
    /// Masses, gravity, motion ratio.
    pub corner: CornerParams,
    /// The tyre.
    pub tyre: TyreParams,
    /// Ride height and stops.
    pub stroke: StrokeParams,
    /// The controller.
    pub controller: ControlParams,
    /// Levelling and stepping.
    pub run: RunParams,
}

/// The sections in file order with their parameters.
pub fn sections() -> [(&'static str, &'static [ParamSpec]); 5] {
    [
        (CORNER, CornerParams::SPECS),
        (TYRE, TyreParams::SPECS),
        (STROKE, StrokeParams::SPECS),
        (CONTROLLER, ControlParams::SPECS),
        (RUN, RunParams::SPECS),
    ]
}

impl VehicleConfig {
    /// The corner's data.
    pub fn corner_data(&self) -> CornerData {
        CornerData {
            corner: self.corner,
            tyre: self.tyre,
            stroke: self.stroke,
        }
    }

    /// Checks every value against the table's bounds.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.corner.validate(CORNER)?;
        self.tyre.validate(TYRE)?;
        self.stroke.validate(STROKE)?;
        self.controller.validate(CONTROLLER)?;
        self.run.validate(RUN)
    }

    /// A numeric parameter by section and key.
    pub fn get_f64(&self, section: &str, key: &str) -> Option<f64> {
        match section {
            CORNER => self.corner.get_f64(key),
            TYRE => self.tyre.get_f64(key),
            STROKE => self.stroke.get_f64(key),
            CONTROLLER => self.controller.get_f64(key),
            RUN => self.run.get_f64(key),
            _ => None,
        }
    }

    /// Sets a numeric parameter by section and key (unchecked: [`VehicleConfig::validate`]).
    pub fn set_f64(&mut self, section: &str, key: &str, value: f64) -> Result<(), ConfigError> {
        let r = match section {
            CORNER => self.corner.set_f64(key, value),
            TYRE => self.tyre.set_f64(key, value),
            STROKE => self.stroke.set_f64(key, value),
            CONTROLLER => self.controller.set_f64(key, value),
            RUN => self.run.set_f64(key, value),
            _ => {
                return Err(ConfigError::Other(format!(
                    "no vehicle section [{section}]"
                )))
            }
        };
        r.map_err(|e| ConfigError::Other(format!("{section}.{key}: {e}")))
    }
}

/// Parses and validates a configuration from TOML text; `source` names it in messages.
pub fn parse(text: &str, source: &str) -> Result<VehicleConfig, ConfigError> {
    let cfg: VehicleConfig = toml::from_str(text)
        .map_err(|e| ConfigError::Other(format!("{source}: {}", e.to_string().trim_end())))?;
    cfg.validate()
        .map_err(|e| ConfigError::Other(format!("{source}: {e}")))?;
    Ok(cfg)
}

/// The configuration as TOML with a comment on every parameter (unit, meaning, source).
pub fn render(cfg: &VehicleConfig) -> Result<String, ConfigError> {
    let value = toml::Value::try_from(cfg)
        .map_err(|e| ConfigError::Other(format!("serialising the vehicle: {e}")))?;
    render_sections(
        "# hydrostrut vehicle (quarter car) configuration. SI units.\n\
         # Defaults: a Land Rover Defender 110 corner; sources below, assumptions marked as such.\n",
        &value,
        &sections(),
    )
}

/// `value`'s `sections` as TOML under `header`, each parameter with its comment (meaning,
/// unit, source) from the parameter table, and the sign convention.
pub fn render_sections(
    header: &str,
    value: &toml::Value,
    sections: &[(&str, &[ParamSpec])],
) -> Result<String, ConfigError> {
    let mut out = String::from(header);
    out.push_str(
        "# Strut sign convention: compression (negative displacement) and the force resisting it are negative.\n",
    );
    for (section, specs) in sections {
        out.push_str(&format!("\n[{section}]\n"));
        for spec in specs.iter() {
            let v = value
                .get(section)
                .and_then(|s| s.get(spec.key))
                .ok_or_else(|| ConfigError::Other(format!("{section}.{} missing", spec.key)))?;
            out.push_str(&format!(
                "# {} [{}]; source: {}\n{} = {v}\n",
                spec.meaning, spec.unit, spec.source, spec.key
            ));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_printed_default_reads_back_and_documents_every_field() {
        let cfg = VehicleConfig::default();
        let text = render(&cfg).unwrap();
        assert_eq!(parse(&text, "printed").unwrap(), cfg);
        let value = toml::Value::try_from(cfg).unwrap();
        let fields: usize = value
            .as_table()
            .unwrap()
            .values()
            .map(|s| s.as_table().unwrap().len())
            .sum();
        let documented: usize = sections().iter().map(|(_, s)| s.len()).sum();
        assert_eq!(fields, documented);
        assert_eq!(
            text.lines()
                .filter(|l| l.starts_with("# ") && l.contains("; source: "))
                .count(),
            documented
        );
    }

    #[test]
    fn bad_values_and_unknown_keys_are_named() {
        let text = render(&VehicleConfig::default()).unwrap();
        let e = parse(
            &text.replace("sprung_mass_kg = 570.0", "sprung_mass_kg = -1.0"),
            "v.toml",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("v.toml") && e.contains("corner.sprung_mass_kg"),
            "{e}"
        );
        let e = parse(&text.replace("motion_ratio", "motion_rate"), "v.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("motion_rate"), "{e}");
    }
}
