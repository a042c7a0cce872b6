//! The full vehicle's configuration: one TOML file of sections, the body and both axles from
//! [`super::params`], the tyre, stroke, controller and run from the quarter car's table (the
//! same at every corner), printed with a comment on every parameter (`hydrostrut vehicle
//! config --model full`). The struts stand on the axles (motion ratio 1).

use super::kinematics::FullData;
use super::params::{AxleParams, BodyParams, DriveParams, SteeringParams, SwitchParams};
use super::side_tyre::SideTyre;
use crate::config::{render_sections, CONTROLLER, RUN, STROKE, TYRE};
use crate::control::ControlParams;
use crate::error::VehicleError;
use crate::full::manoeuvre::DriverParams;
use crate::magic_formula::MfParams;
use crate::params::{RunParams, StrokeParams, TyreParams};
use hydrostrut::params::{ParamSpec, Parameters};
use hydrostrut::ConfigError;
use serde::{Deserialize, Serialize};

/// Section of the body.
pub const BODY: &str = "body";
/// Section of the front axle.
pub const FRONT_AXLE: &str = "front_axle";
/// Section of the rear axle.
pub const REAR_AXLE: &str = "rear_axle";
/// Section of the steering.
pub const STEERING: &str = "steering";
/// Section of the switch's vehicle signals.
pub const SWITCH: &str = "switch";
/// Section of the preview driver.
pub const DRIVER: &str = "driver";
/// Section of the drive and brakes of a driven run.
pub const DRIVE: &str = "drive";
/// Section of the tyres' Magic Formula coefficients.
pub const MAGIC_FORMULA: &str = "magic_formula";

/// A full-vehicle configuration.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FullConfig {
    /// The body: masses, inertias, centre of gravity, wheelbase, seats.
    pub body: BodyParams,
    /// The front axle.
    pub front_axle: AxleParams,
    /// The rear axle.
    pub rear_axle: AxleParams,
    /// The tyres' vertical law.
    pub tyre: TyreParams,
    /// The tyres' side forces (Magic Formula).
    #[serde(default)]
    pub magic_formula: MfParams,
    /// The steering.
    #[serde(default)]
    pub steering: SteeringParams,
    /// The path-following driver (the lane change).
    #[serde(default)]
    pub driver: DriverParams,
    /// The drive and brakes, and the driver's speed loop, of a driven run.
    #[serde(default)]
    pub drive: DriveParams,
    /// Ride height and stops of every strut.
    pub stroke: StrokeParams,
    /// Every corner's controller.
    pub controller: ControlParams,
    /// What the 4S4 switch reads of the vehicle.
    #[serde(default)]
    pub switch: SwitchParams,
    /// Levelling and stepping.
    pub run: RunParams,
}

/// The sections in file order with their parameters.
pub fn sections() -> [(&'static str, &'static [ParamSpec]); 12] {
    [
        (BODY, BodyParams::SPECS),
        (FRONT_AXLE, AxleParams::SPECS),
        (REAR_AXLE, AxleParams::SPECS),
        (TYRE, TyreParams::SPECS),
        (MAGIC_FORMULA, MfParams::SPECS),
        (STEERING, SteeringParams::SPECS),
        (DRIVER, DriverParams::SPECS),
        (DRIVE, DriveParams::SPECS),
        (STROKE, StrokeParams::SPECS),
        (CONTROLLER, ControlParams::SPECS),
        (SWITCH, SwitchParams::SPECS),
        (RUN, RunParams::SPECS),
    ]
}

impl FullConfig {
    /// What the 4S4 switch reads of the vehicle.
    pub fn signal(&self) -> crate::full::handling::VehicleSignal {
        crate::full::handling::VehicleSignal {
            switch: self.switch,
            steering_ratio: self.steering.ratio,
            handling_on: self.controller.handling_on,
        }
    }

    /// The vehicle's data.
    pub fn data(&self) -> FullData {
        FullData {
            body: self.body,
            axles: [self.front_axle, self.rear_axle],
            tyre: self.tyre,
            stroke: self.stroke,
            motion_ratio: 1.0,
            side_tyre: SideTyre::MagicFormula(self.magic_formula),
            drive: self.drive,
        }
    }

    /// Checks every value against the table's bounds, and the centre of gravity within the
    /// wheelbase.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.body.validate(BODY)?;
        self.front_axle.validate(FRONT_AXLE)?;
        self.rear_axle.validate(REAR_AXLE)?;
        self.tyre.validate(TYRE)?;
        self.magic_formula.validate(MAGIC_FORMULA)?;
        self.steering.validate(STEERING)?;
        self.driver.validate(DRIVER)?;
        self.drive.validate(DRIVE)?;
        self.stroke.validate(STROKE)?;
        self.controller.validate(CONTROLLER)?;
        self.switch.validate(SWITCH)?;
        self.run.validate(RUN)?;
        let b = &self.body;
        if b.cg_to_front_axle_m >= b.wheelbase_m {
            return Err(ConfigError::Other(format!(
                "body.cg_to_front_axle_m = {} m: the centre of gravity must lie within the wheelbase of {} m",
                b.cg_to_front_axle_m, b.wheelbase_m
            )));
        }
        Ok(())
    }

    /// The number `section.key`, if the tables have it.
    pub fn get_f64(&self, section: &str, key: &str) -> Option<f64> {
        match section {
            BODY => self.body.get_f64(key),
            FRONT_AXLE => self.front_axle.get_f64(key),
            REAR_AXLE => self.rear_axle.get_f64(key),
            TYRE => self.tyre.get_f64(key),
            MAGIC_FORMULA => self.magic_formula.get_f64(key),
            STEERING => self.steering.get_f64(key),
            DRIVER => self.driver.get_f64(key),
            DRIVE => self.drive.get_f64(key),
            STROKE => self.stroke.get_f64(key),
            CONTROLLER => self.controller.get_f64(key),
            SWITCH => self.switch.get_f64(key),
            RUN => self.run.get_f64(key),
            _ => None,
        }
    }

    /// Sets the number `section.key` (unchecked: [`FullConfig::validate`]).
    pub fn set_f64(&mut self, section: &str, key: &str, value: f64) -> Result<(), ConfigError> {
        let r = match section {
            BODY => self.body.set_f64(key, value),
            FRONT_AXLE => self.front_axle.set_f64(key, value),
            REAR_AXLE => self.rear_axle.set_f64(key, value),
            TYRE => self.tyre.set_f64(key, value),
            MAGIC_FORMULA => self.magic_formula.set_f64(key, value),
            STEERING => self.steering.set_f64(key, value),
            DRIVER => self.driver.set_f64(key, value),
            DRIVE => self.drive.set_f64(key, value),
            STROKE => self.stroke.set_f64(key, value),
            CONTROLLER => self.controller.set_f64(key, value),
            SWITCH => self.switch.set_f64(key, value),
            RUN => self.run.set_f64(key, value),
            _ => {
                return Err(ConfigError::Other(format!(
                    "no full-vehicle section [{section}]"
                )))
            }
        };
        r.map_err(|e| ConfigError::Other(format!("{section}.{key}: {e}")))
    }

    /// Sets `name` (`section.key`) to `value` as written: a number through the table, a word
    /// (a choice) through the TOML form.
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), VehicleError> {
        let (section, key) = crate::scenario::split(name)?;
        match value.trim().parse::<f64>() {
            Ok(x) => Ok(self.set_f64(section, key, x)?),
            Err(_) => {
                *self = crate::scenario::set_word(self, section, key, value.trim())?;
                Ok(())
            }
        }
    }
}

/// Whether `section` is one of the full vehicle's (else the strut's).
pub fn is_full_section(section: &str) -> bool {
    sections().iter().any(|(n, _)| *n == section)
}

/// Parses and validates a configuration from TOML text; `source` names it in messages.
pub fn parse(text: &str, source: &str) -> Result<FullConfig, ConfigError> {
    let cfg: FullConfig = toml::from_str(text)
        .map_err(|e| ConfigError::Other(format!("{source}: {}", e.to_string().trim_end())))?;
    cfg.validate()
        .map_err(|e| ConfigError::Other(format!("{source}: {e}")))?;
    Ok(cfg)
}

/// The configuration as TOML with a comment on every parameter (unit, meaning, source).
pub fn render(cfg: &FullConfig) -> Result<String, ConfigError> {
    let value = toml::Value::try_from(cfg)
        .map_err(|e| ConfigError::Other(format!("serialising the full vehicle: {e}")))?;
    render_sections(
        "# hydrostrut full-vehicle configuration. SI units.\n\
         # Defaults: a Land Rover Defender 110 on the 4S4CVD strut at each corner; sources below, assumptions marked as such.\n",
        &value,
        &sections(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_printed_default_reads_back_and_documents_every_field() {
        let cfg = FullConfig::default();
        let text = render(&cfg).unwrap();
        assert_eq!(parse(&text, "printed").unwrap(), cfg);
        let documented: usize = sections().iter().map(|(_, s)| s.len()).sum();
        assert_eq!(
            text.lines()
                .filter(|l| l.starts_with("# ") && l.contains("; source: "))
                .count(),
            documented
        );
        let e = parse(
            &text.replace("cg_to_front_axle_m = 1.397", "cg_to_front_axle_m = 3.0"),
            "f.toml",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("f.toml") && e.contains("wheelbase"), "{e}");
        let mut c = cfg;
        c.set("controller.kind", "skyhook").unwrap();
        c.set("rear_axle.anti_roll_n_m_rad", "2e4").unwrap();
        assert_eq!(c.rear_axle.anti_roll_n_m_rad, 2e4);
        assert!(c.set("body.no_such", "1").is_err());
    }
}
