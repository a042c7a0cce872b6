//! The default corner on the default full-layout strut, levelled, for the tests.
#![allow(dead_code)]

use hydrostrut::config::StrutConfig;
use hydrostrut::strut::Strut;
use hydrostrut_vehicle::config::VehicleConfig;
use hydrostrut_vehicle::level::level;
use hydrostrut_vehicle::quarter_car::QuarterCar;
use hydrostrut_vehicle::road::{Drive, RandomRoad};

/// The Defender corner on the 4S4CVD full layout, levelled by charge pressure, at step `dt`.
pub fn car(vehicle: &VehicleConfig, dt: f64) -> QuarterCar<Strut> {
    car_with(vehicle, dt, |_| {})
}

/// As [`car`], on the full layout changed by `change`.
pub fn car_with(
    vehicle: &VehicleConfig,
    dt: f64,
    change: impl FnOnce(&mut StrutConfig),
) -> QuarterCar<Strut> {
    let mut config = StrutConfig::full_layout();
    change(&mut config);
    let params = config.strut_params_from(std::path::Path::new(".")).unwrap();
    let l = level(&params, vehicle.corner_data(), vehicle.run.leveling).unwrap();
    QuarterCar {
        element: l.strut,
        data: l.data,
        offset_m: l.offset_m,
        dt_s: dt,
    }
}

/// An ISO 8608 road of `class` at `speed` (m/s) for `duration` (s), on a 2 cm grid.
pub fn iso_road(class: char, speed: f64, duration: f64, seed: u64) -> Drive {
    let road = RandomRoad::iso(class, 2.0, speed * duration + 1.0, 0.02, 2.83, seed).unwrap();
    Drive::new(Box::new(road), speed).unwrap()
}
