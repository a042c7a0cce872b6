//! The vehicle benchmark of `hydrostrut bench` and the criterion benchmarks: the default
//! Defender corner on the full strut (levelled, passive at 0.6 A) on an ISO 8608 class C road
//! at 72 km/h, 1 kHz; the quarter car's step against the strut's own step on the same inputs
//! (the strut replayed from the same state with the displacements, velocities and currents the
//! quarter car gave it).

use crate::config::VehicleConfig;
use crate::control::ControlParams;
use crate::error::VehicleError;
use crate::level::level;
use crate::quarter_car::QuarterCar;
use crate::road::{Drive, RandomRoad};
use crate::run::{run, RunOptions, Simulation};
use crate::suspension::Suspension;
use hydrostrut::strut::{Strut, StrutParams};
use std::time::Instant;

/// Speed of the scenario, m/s (72 km/h).
pub const SPEED_M_S: f64 = 20.0;

/// The scenario: the levelled car, its road for `steps` steps, the controller.
pub struct Scenario {
    /// The quarter car on the full strut.
    pub car: QuarterCar<Strut>,
    /// The class C road.
    pub road: Drive,
    /// Passive at 0.6 A.
    pub control: ControlParams,
}

/// The scenario on the strut of `params` (the full layout's defaults in `hydrostrut bench`).
pub fn scenario(params: &StrutParams, steps: usize) -> Result<Scenario, VehicleError> {
    let mut v = VehicleConfig::default();
    v.controller.low_current_a = 0.6;
    let l = level(params, v.corner_data(), v.run.leveling)?;
    let dt = v.run.dt_s;
    let length = SPEED_M_S * dt * (steps as f64 + 10.0);
    let road = RandomRoad::iso('C', 2.0, length, SPEED_M_S * dt, 2.83, 11)?;
    Ok(Scenario {
        car: QuarterCar {
            element: l.strut,
            data: l.data,
            offset_m: l.offset_m,
            dt_s: dt,
        },
        road: Drive::new(Box::new(road), SPEED_M_S)?,
        control: v.controller,
    })
}

/// One step of the strut as the quarter car drove it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrutStep {
    /// Displacement, m.
    pub x_m: f64,
    /// Velocity, m/s.
    pub v_m_s: f64,
    /// Physical currents, A.
    pub current_a: [f64; 2],
}

/// Times of the scenario, ns per step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleBench {
    /// Steps timed.
    pub steps: usize,
    /// The quarter car's step (road, controller, the coupled step), ns.
    pub car_ns: f64,
    /// The whole run loop (with metrics, `W_k` filter and energy account), ns.
    pub run_ns: f64,
    /// The strut's own step on the same inputs, ns.
    pub strut_ns: f64,
}

/// The car at rest under its controller, as [`run`] starts it.
pub fn start(s: &Scenario) -> Result<Simulation<'_, Strut>, VehicleError> {
    Ok(Simulation::start(&s.car, s.control, None, SETTLE_S)?.0)
}

/// Time at rest before the timed steps, s.
const SETTLE_S: f64 = 0.5;

/// Steps the car `steps` times through [`run`]'s loop, recording what the strut was given
/// (untimed) or not.
pub fn drive(
    s: &Scenario,
    steps: usize,
    mut record: Option<&mut Vec<StrutStep>>,
) -> Result<f64, VehicleError> {
    let mut sim = start(s)?;
    let road = |t: f64| s.road.at(t);
    let mut sum = 0.0;
    for _ in 0..steps {
        let o = sim.step(&road)?;
        sum += o.element.force_n;
        if let Some(rec) = record.as_deref_mut() {
            rec.push(StrutStep {
                x_m: o.strut_displacement_m,
                v_m_s: o.strut_velocity_m_s,
                current_a: sim.command_a(),
            });
        }
    }
    Ok(sum)
}

/// Times the scenario over `steps` steps.
pub fn measure(s: &Scenario, steps: usize) -> Result<VehicleBench, VehicleError> {
    let mut inputs = Vec::with_capacity(steps);
    drive(s, steps, Some(&mut inputs))?;
    // the car
    let t = Instant::now();
    std::hint::black_box(drive(s, steps, None)?);
    let car_ns = t.elapsed().as_secs_f64() * 1e9 / steps as f64;
    // the run loop
    let opt = RunOptions {
        duration_s: steps as f64 * s.car.dt_s,
        settle_s: SETTLE_S,
        metrics_from_s: 0.0,
    };
    let t = Instant::now();
    std::hint::black_box(run(
        &s.car,
        |t| s.road.at(t),
        s.control,
        None,
        opt,
        |_| true,
    )?);
    let run_ns = t.elapsed().as_secs_f64() * 1e9 / steps as f64;
    // the strut alone on the same inputs from the same state
    let mut e = start(s)?.state().element;
    let dt = s.car.dt_s;
    let t = Instant::now();
    let mut sum = 0.0;
    for i in &inputs {
        let o = Suspension::step(&s.car.element, &mut e, dt, i.x_m, i.v_m_s, i.current_a)
            .map_err(|error| VehicleError::Step { time_s: 0.0, error })?;
        sum += o.force_n;
    }
    std::hint::black_box(sum);
    let strut_ns = t.elapsed().as_secs_f64() * 1e9 / steps as f64;
    Ok(VehicleBench {
        steps,
        car_ns,
        run_ns,
        strut_ns,
    })
}
