//! What a sweep runs: the quarter car (its corner levelled once per design) or the full
//! vehicle (its four struts levelled per run, driven over two tracks and steered by the run's
//! manoeuvre), each from its base configuration with the design point's factors set.

use super::spec::ModelKind;
use crate::config::VehicleConfig;
use crate::control::ControllerKind;
use crate::full::config::FullConfig;
use crate::full::manoeuvre::steer::MANOEUVRES;
use crate::full::run::FullSummary;
use crate::full::scenario::FullScenario;
use crate::road::Event;
use crate::scenario::Course;
use hydrostrut::config::{StrutConfig, StrutData};

/// A sweep's base vehicle.
#[derive(Debug, Clone, PartialEq)]
pub enum SweepVehicle {
    /// One corner.
    Quarter(Box<VehicleConfig>),
    /// The whole vehicle.
    Full(Box<FullConfig>),
}

impl From<VehicleConfig> for SweepVehicle {
    fn from(v: VehicleConfig) -> Self {
        Self::Quarter(Box::new(v))
    }
}

impl From<FullConfig> for SweepVehicle {
    fn from(v: FullConfig) -> Self {
        Self::Full(Box::new(v))
    }
}

impl SweepVehicle {
    /// Which model it is.
    pub fn model(&self) -> ModelKind {
        match self {
            Self::Quarter(_) => ModelKind::Quarter,
            Self::Full(_) => ModelKind::Full,
        }
    }

    /// Whether `section` is the vehicle's (else the strut's).
    pub fn is_vehicle_section(&self, section: &str) -> bool {
        match self {
            Self::Quarter(_) => crate::scenario::is_vehicle_section(section),
            Self::Full(_) => crate::full::config::is_full_section(section),
        }
    }

    /// The number `section.key` of the vehicle's table.
    pub fn get_f64(&self, section: &str, key: &str) -> Option<f64> {
        match self {
            Self::Quarter(v) => v.get_f64(section, key),
            Self::Full(v) => v.get_f64(section, key),
        }
    }

    /// Checks it against its tables.
    pub fn validate(&self) -> Result<(), String> {
        match self {
            Self::Quarter(v) => v.validate().map_err(|e| e.to_string()),
            Self::Full(v) => v.validate().map_err(|e| e.to_string()),
        }
    }

    /// Its time step, s.
    pub fn dt_s(&self) -> f64 {
        match self {
            Self::Quarter(v) => v.run.dt_s,
            Self::Full(v) => v.run.dt_s,
        }
    }

    /// Its controller's law.
    pub fn controller(&self) -> ControllerKind {
        match self {
            Self::Quarter(v) => v.controller.kind,
            Self::Full(v) => v.controller.kind,
        }
    }
}

/// One full-vehicle run of a sweep, as data.
pub(super) struct FullRun<'a> {
    /// The vehicle with the design point's factors set.
    pub vehicle: FullConfig,
    /// The strut with the design point's factors set.
    pub strut: StrutConfig,
    /// The strut's data files.
    pub data: &'a StrutData,
    /// The road and the drive.
    pub course: Course,
    /// Events under the left and the right wheels only.
    pub track_events: [Vec<Event>; 2],
    /// The manoeuvre's name.
    pub manoeuvre: &'a str,
}

impl FullRun<'_> {
    /// Levels, builds and drives the run: the summary and the front left strut's levelled
    /// charge pressures.
    pub fn run(self) -> Result<(FullSummary, [f64; 2]), String> {
        let params = self
            .strut
            .strut_params(self.data)
            .map_err(|e| e.to_string())?;
        let built = FullScenario::driving(
            self.vehicle,
            self.strut,
            self.course,
            self.track_events,
            self.manoeuvre,
        )
        .map_err(|e| e.to_string())?
        .build(&params)
        .map_err(|e| e.to_string())?;
        let mut charge = [f64::NAN; 2];
        for (c, p) in charge.iter_mut().zip(&built.level[0].charge_pressure_pa) {
            *c = *p;
        }
        let summary = built.run(|_| true).map_err(|e| e.to_string())?;
        Ok((summary, charge))
    }
}

/// Both accumulators' charge volumes scaled to the `total` (m3) with accumulator 1's share
/// `split` (each kept as it is when not given).
pub(super) fn scale_accumulators(
    strut: &mut StrutConfig,
    total: Option<f64>,
    split: Option<f64>,
) -> Result<(), String> {
    let a2 = strut
        .accumulator_2
        .as_mut()
        .ok_or("accumulators.*: the strut has one accumulator")?;
    let (v1, v2) = (strut.accumulator_1.charge_volume_m3, a2.charge_volume_m3);
    let t = total.unwrap_or(v1 + v2);
    let f1 = split.unwrap_or(v1 / (v1 + v2));
    strut.accumulator_1.charge_volume_m3 = t * f1;
    a2.charge_volume_m3 = t * (1.0 - f1);
    Ok(())
}

/// The manoeuvres of a sweep of `model`: the quarter car drives none; the full vehicle any of
/// [`MANOEUVRES`] but a recorded steer (a file of the command line's).
pub(super) fn manoeuvres(model: ModelKind, given: &[String]) -> Result<Vec<String>, String> {
    if given.is_empty() {
        return Err("run.manoeuvres: one at least (\"none\" drives straight)".into());
    }
    for (k, m) in given.iter().enumerate() {
        if given[..k].contains(m) {
            return Err(format!("run.manoeuvres: {m} is named twice"));
        }
        match model {
            ModelKind::Quarter if m != "none" => {
                return Err(format!(
                    "run.manoeuvres: {m}: the quarter car is not steered (model = \"full\" drives manoeuvres)"
                ))
            }
            ModelKind::Full if m == "steer-file" || !MANOEUVRES.contains(&m.as_str()) => {
                return Err(format!(
                    "run.manoeuvres: {m}: a sweep drives none, dlc, step-steer or circle"
                ))
            }
            _ => {}
        }
    }
    Ok(given.to_vec())
}
