//! A run described as data and built once: the vehicle and strut configurations with their
//! settings ([`Setup`]), the road, speed and duration ([`Course`]) and the switch's handling
//! signal make a [`Scenario`]; [`Scenario::build`] levels the corner, builds the road and the
//! run's options into a [`Built`] run that [`Built::run`] drives. The CLI, Python and the sweep
//! all assemble their runs here, so a new option, road form or controller is added once.
//!
//! A setting is `section.key = value`: a section of the vehicle's table (`corner`, `tyre`,
//! `stroke`, `controller`, `run`) sets the vehicle, any other the strut; a number is checked by
//! the parameter table's bounds, a word (a choice or a file name) by the table's reader through
//! the configuration's TOML form.
//!
//! ```
//! use hydrostrut::config::StrutConfig;
//! use hydrostrut_vehicle::config::VehicleConfig;
//! use hydrostrut_vehicle::road::spec::Base;
//! use hydrostrut_vehicle::scenario::{Course, Scenario, Setup};
//!
//! let mut setup = Setup { vehicle: VehicleConfig::default(), strut: StrutConfig::full_layout() };
//! setup.set("corner.sprung_mass_kg", "500").unwrap();
//! setup.set("controller.kind", "skyhook").unwrap();
//! assert!(setup.set("corner.no_such", "1").is_err());
//! let params = setup.strut.strut_params_from(std::path::Path::new(".")).unwrap();
//! let course = Course { base: Base::Flat, events: vec![], speed_m_s: 10.0, duration_s: 0.5 };
//! let run = Scenario { setup, course, handling: None }.build(&params).unwrap();
//! let summary = run.run(|_| true).unwrap();
//! assert_eq!(summary.steps, 500);
//! // at rest on a flat road the body hardly moves
//! assert!(summary.metrics.weighted_rms_m_s2 < 1e-2);
//! ```

use crate::config::{self as vconfig, VehicleConfig};
use crate::error::VehicleError;
use crate::level::{level, LevelReport, Leveled};
use crate::quarter_car::QuarterCar;
use crate::road::spec::{build, warnings, Base};
use crate::road::{Drive, Event};
use crate::run::{run, Record, RunOptions, Signal, Summary};
use hydrostrut::config::StrutConfig;
use hydrostrut::strut::{Strut, StrutParams};

/// The vehicle and the strut, settings applied.
#[derive(Debug, Clone, PartialEq)]
pub struct Setup {
    /// The vehicle (corner, tyre, stroke, controller, run).
    pub vehicle: VehicleConfig,
    /// The strut's configuration.
    pub strut: StrutConfig,
}

/// Whether `section` is one of the vehicle's (else the strut's).
pub fn is_vehicle_section(section: &str) -> bool {
    vconfig::sections().iter().any(|(n, _)| *n == section)
}

impl Setup {
    /// Sets `name` (`section.key`) to `value` as written (a number, or a word: a choice or a
    /// file name), in the vehicle or the strut, whichever owns the section.
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), VehicleError> {
        match value.trim().parse::<f64>() {
            Ok(x) => self.set_f64(name, x),
            Err(_) => {
                let (section, key) = split(name)?;
                if is_vehicle_section(section) {
                    self.vehicle = set_word(&self.vehicle, section, key, value.trim())?;
                    Ok(())
                } else {
                    set_strut(&mut self.strut, name, value)
                }
            }
        }
    }

    /// Sets the number `name` (`section.key`) to `value`, checked by the parameter table.
    pub fn set_f64(&mut self, name: &str, value: f64) -> Result<(), VehicleError> {
        let (section, key) = split(name)?;
        if is_vehicle_section(section) {
            Ok(self.vehicle.set_f64(section, key, value)?)
        } else {
            set_strut(&mut self.strut, name, &value.to_string())
        }
    }

    /// Checks both configurations against the parameter tables.
    pub fn validate(&self) -> Result<(), VehicleError> {
        self.vehicle.validate()?;
        self.strut
            .validate()
            .map_err(|e| VehicleError::Other(format!("the strut configuration: {e}")))
    }

    /// The corner levelled on the strut of `params` (built from [`Setup::strut`]).
    pub fn level(&self, params: &StrutParams) -> Result<Leveled, VehicleError> {
        level(
            params,
            self.vehicle.corner_data(),
            self.vehicle.run.leveling,
        )
    }

    /// The levelled quarter car on the strut of `params`.
    pub fn corner(&self, params: &StrutParams) -> Result<Corner, VehicleError> {
        Ok(self.corner_on(self.level(params)?))
    }

    /// The quarter car on the corner `leveled` (as [`Setup::level`] gave it).
    pub fn corner_on(&self, leveled: Leveled) -> Corner {
        let warnings = leveled.strut.warnings();
        let (car, level) = leveled.into_car(self.vehicle.run.dt_s);
        Corner {
            car,
            level,
            warnings,
        }
    }
}

/// Sets the strut's `name` (`section.key`) to `value` as written (a number through the
/// parameter table, a word through the TOML form).
pub fn set_strut(strut: &mut StrutConfig, name: &str, value: &str) -> Result<(), VehicleError> {
    let (section, key) = split(name)?;
    match value.trim().parse::<f64>() {
        Ok(x) => strut
            .set_f64(section, key, x)
            .map_err(|e| VehicleError::Other(format!("{name}: {e}"))),
        Err(_) => {
            *strut = set_word(strut, section, key, value.trim())?;
            Ok(())
        }
    }
}

/// `section.key` split, or an error naming `name`.
pub(crate) fn split(name: &str) -> Result<(&str, &str), VehicleError> {
    name.split_once('.')
        .ok_or_else(|| VehicleError::Other(format!("{name}: expected SECTION.KEY")))
}

/// `cfg` with `section.key` set to the word `word` through its TOML form, so that the table's
/// own reader checks it; an unknown parameter, or a word it does not take, is an error naming
/// both.
pub(crate) fn set_word<T: serde::Serialize + serde::de::DeserializeOwned>(
    cfg: &T,
    section: &str,
    key: &str,
    word: &str,
) -> Result<T, VehicleError> {
    let other = |m: String| VehicleError::Other(m);
    let mut v = toml::Value::try_from(cfg).map_err(|e| other(e.to_string()))?;
    let table = v
        .get_mut(section)
        .and_then(|t| t.as_table_mut())
        .ok_or_else(|| other(format!("no section [{section}]")))?;
    if !table.contains_key(key) {
        return Err(other(format!("no parameter `{key}` in [{section}]")));
    }
    if table.get(key).is_some_and(|x| !x.is_str()) {
        return Err(other(format!("`{word}` is not a number")));
    }
    table.insert(key.to_string(), toml::Value::String(word.to_string()));
    v.try_into()
        .map_err(|e: toml::de::Error| other(e.to_string().trim_end().to_string()))
}

/// A levelled quarter car and what the levelling found.
#[derive(Debug, Clone)]
pub struct Corner {
    /// The car, its strut resting at ride height.
    pub car: QuarterCar<Strut>,
    /// The static state.
    pub level: LevelReport,
    /// What the strut's configuration made doubtful.
    pub warnings: Vec<String>,
}

/// The road under the run and how it is driven.
#[derive(Debug, Clone, PartialEq)]
pub struct Course {
    /// The road's base (ISO 8608, flat or recorded).
    pub base: Base,
    /// Events on it.
    pub events: Vec<Event>,
    /// Speed `v`, m/s.
    pub speed_m_s: f64,
    /// Simulated time, s.
    pub duration_s: f64,
}

/// A run as data: who drives, over what, for how long.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The vehicle and strut.
    pub setup: Setup,
    /// The road and the drive.
    pub course: Course,
    /// The switch's handling signal against time (none: 0).
    pub handling: Option<Signal>,
}

impl Scenario {
    /// The run on the strut of `params`: validated, levelled, its road built.
    pub fn build(&self, params: &StrutParams) -> Result<Built, VehicleError> {
        self.setup.validate()?;
        self.build_on(self.setup.level(params)?)
    }

    /// The run on the corner `leveled` (levelled once for many runs, as a sweep does).
    pub fn build_on(&self, leveled: Leveled) -> Result<Built, VehicleError> {
        let v = &self.setup.vehicle;
        let c = &self.course;
        let (dt, contact) = (v.run.dt_s, v.tyre.contact_length_m);
        let drive = build(&c.base, &c.events, c.speed_m_s, c.duration_s, dt, contact)?;
        let mut corner = self.setup.corner_on(leveled);
        corner
            .warnings
            .extend(warnings(&c.events, c.speed_m_s, dt, contact));
        Ok(Built {
            corner,
            drive,
            options: RunOptions {
                duration_s: c.duration_s,
                settle_s: v.run.settle_s,
                metrics_from_s: v.run.metrics_from_s,
            },
            scenario: self.clone(),
        })
    }
}

/// A run ready to drive.
pub struct Built {
    /// The levelled car (its warnings with the road's).
    pub corner: Corner,
    /// The road against time.
    pub drive: Drive,
    /// Duration, settling, metrics window.
    pub options: RunOptions,
    /// What it was built from.
    pub scenario: Scenario,
}

impl Built {
    /// Steps of the run.
    pub fn steps(&self) -> usize {
        (self.options.duration_s / self.corner.car.dt_s).round() as usize
    }

    /// Drives the run; `sink` receives every step (the start first) and returns `false` to
    /// stop.
    pub fn run(&self, sink: impl FnMut(&Record) -> bool) -> Result<Summary, VehicleError> {
        run(
            &self.corner.car,
            |t| self.drive.at(t),
            self.scenario.setup.vehicle.controller,
            self.scenario.handling.as_ref(),
            self.options,
            sink,
        )
    }
}
