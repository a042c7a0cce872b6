//! A run: the quarter car driven over a road for a duration under a controller, streaming each
//! step to a sink and accumulating metrics and the energy balance in constant memory.

use crate::control::{ControlParams, Controller, Gains, Measurement, SpringState};
use crate::energy::{EnergyAccount, EnergyBalance};
use crate::error::VehicleError;
use crate::metrics::{Metrics, MetricsAccount};
use crate::quarter_car::{CarOutput, CarState, QuarterCar};
use crate::suspension::Suspension;
use crate::valves::Valves;
use serde::Serialize;

/// A signal in time (the switch's handling indicator), linearly interpolated and held
/// beyond its ends.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    t: Vec<f64>,
    v: Vec<f64>,
}

impl Signal {
    /// The signal through `(t, v)`: times strictly increasing, values finite; `source` names
    /// the data in messages.
    pub fn new(t: Vec<f64>, v: Vec<f64>, source: &str) -> Result<Self, VehicleError> {
        if t.is_empty() || t.len() != v.len() {
            return Err(VehicleError::Other(format!(
                "{source}: a signal needs one or more samples, as many times as values"
            )));
        }
        for k in 0..t.len() {
            if !t[k].is_finite() || (k > 0 && t[k] <= t[k - 1]) || !v[k].is_finite() {
                return Err(VehicleError::Other(format!(
                    "{source}: sample {} (t = {}, value = {}): times must be finite and strictly increasing, values finite",
                    k + 1,
                    t[k],
                    v[k]
                )));
            }
        }
        Ok(Self { t, v })
    }

    /// The value at `t_s`.
    pub fn at(&self, t_s: f64) -> f64 {
        let k = self.t.partition_point(|&x| x <= t_s);
        if k == 0 {
            return self.v[0];
        }
        if k == self.t.len() {
            return self.v[k - 1];
        }
        let (t0, t1) = (self.t[k - 1], self.t[k]);
        let w = (t_s - t0) / (t1 - t0);
        self.v[k - 1] + w * (self.v[k] - self.v[k - 1])
    }
}

/// What a run is asked to do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Simulated duration, s.
    pub duration_s: f64,
    /// Time at rest under the first command before `t = 0`, s.
    pub settle_s: f64,
    /// Metrics from this time on, s.
    pub metrics_from_s: f64,
}

/// One step as the sink sees it.
#[derive(Debug, Clone, Copy)]
pub struct Record<'a> {
    /// The quarter car's outputs.
    pub out: &'a CarOutput,
    /// The `W_k`-weighted body acceleration, m/s2.
    pub weighted_m_s2: f64,
    /// The spring state commanded.
    pub spring_state: SpringState,
    /// The handling signal.
    pub handling: f64,
}

/// What a run gives.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Summary {
    /// Ride comfort, road holding, energy and currents.
    pub metrics: Metrics,
    /// The first-law balance.
    pub energy: EnergyBalance,
    /// Steps taken.
    pub steps: usize,
    /// Whether the sink stopped the run early.
    pub stopped: bool,
    /// The reference-damper gains the controller used.
    pub gains: Gains,
}

/// The quarter car under its controller, one step at a time: the loop [`run`] drives and the
/// benchmark times (one loop: the controller measures what `run` gives it, the last strut
/// velocity included).
#[derive(Debug, Clone)]
pub struct Simulation<'c, S: Suspension> {
    car: &'c QuarterCar<S>,
    controller: Controller,
    handling: Option<&'c Signal>,
    state: CarState<S::State>,
    last_v: f64,
    command_a: [f64; 2],
    n: usize,
    gains: Gains,
}

impl<'c, S: Suspension + Valves> Simulation<'c, S> {
    /// `car` at rest at `t = 0` (settled for `settle_s` under the first command) under
    /// `control`, its reference gains scaled to the car; with the outputs at rest.
    pub fn start(
        car: &'c QuarterCar<S>,
        control: ControlParams,
        handling: Option<&'c Signal>,
        settle_s: f64,
    ) -> Result<(Self, CarOutput), VehicleError> {
        let mut controller = Controller::new(control, car.dt_s)?;
        let open = car.element.open_at(0.0);
        let at_rest = Measurement {
            motion_ratio: car.data.corner.motion_ratio,
            handling: handling.map_or(0.0, |s| s.at(0.0)),
            ..Default::default()
        };
        let first = controller.first(&car.element, &at_rest);
        let gains = Gains::scaled(controller.params(), car, open, first)?;
        controller.use_gains(&gains);
        let (state, out0) = car.start(open, first, settle_s)?;
        let sim = Self {
            car,
            controller,
            handling,
            state,
            last_v: 0.0,
            command_a: first,
            n: 0,
            gains,
        };
        Ok((sim, out0))
    }

    /// The handling signal at `t_s` (0 without one).
    pub fn handling(&self, t_s: f64) -> f64 {
        self.handling.map_or(0.0, |s| s.at(t_s))
    }

    /// One step to `t = (n + 1) dt`: the controller measures the state, commands the
    /// currents, the car steps over `road` (height and rate of the road under the tyre
    /// against time).
    pub fn step(&mut self, road: &impl Fn(f64) -> (f64, f64)) -> Result<CarOutput, VehicleError> {
        let s = &self.state;
        let m = Measurement {
            time_s: s.time_s,
            body_m_s: s.body_m_s,
            body_m_s2: s.body_m_s2,
            wheel_m_s: s.wheel_m_s,
            strut_m_s: self.last_v,
            motion_ratio: self.car.data.corner.motion_ratio,
            handling: self.handling(s.time_s),
            vehicle_force_n: None,
        };
        let cmd = self.controller.command(&self.car.element, self.n, &m);
        let t1 = (self.n + 1) as f64 * self.car.dt_s;
        let o = self.car.step(&mut self.state, road(t1), cmd)?;
        self.state.time_s = t1;
        self.last_v = o.strut_velocity_m_s;
        self.command_a = cmd;
        self.n += 1;
        Ok(o)
    }

    /// The state now.
    pub fn state(&self) -> &CarState<S::State> {
        &self.state
    }

    /// The currents commanded last (the first command before any step), A.
    pub fn command_a(&self) -> [f64; 2] {
        self.command_a
    }

    /// The spring state commanded.
    pub fn spring_state(&self) -> SpringState {
        self.controller.spring_state()
    }

    /// The reference-damper gains the controller uses.
    pub fn gains(&self) -> Gains {
        self.gains
    }
}

/// The steps of a run of `duration_s` at steps of `dt` (s): the duration finite and positive,
/// at most 2e9 steps.
pub fn step_count(duration_s: f64, dt: f64) -> Result<usize, VehicleError> {
    if !(duration_s.is_finite() && duration_s > 0.0) {
        return Err(VehicleError::Other(format!(
            "duration {duration_s} s: must be finite and positive"
        )));
    }
    let steps = (duration_s / dt).round();
    if steps > 2e9 {
        return Err(VehicleError::Other(format!(
            "duration {duration_s} s at {dt} s steps is {steps:e} steps, at most 2e9"
        )));
    }
    Ok(steps as usize)
}

/// Runs `car` over `road` (height and rate of the road under the tyre against time) under
/// `control`; `sink` receives every step (the start first) and returns `false` to stop.
pub fn run<S: Suspension + Valves>(
    car: &QuarterCar<S>,
    road: impl Fn(f64) -> (f64, f64),
    control: ControlParams,
    handling: Option<&Signal>,
    opt: RunOptions,
    mut sink: impl FnMut(&Record) -> bool,
) -> Result<Summary, VehicleError> {
    let dt = car.dt_s;
    let steps = step_count(opt.duration_s, dt)?;
    let (mut sim, out0) = Simulation::start(car, control, handling, opt.settle_s)?;
    let mut metrics = MetricsAccount::new(dt, out0.tyre.force_n, opt.metrics_from_s);
    let mut energy = EnergyAccount::new(&out0);
    metrics.push(&out0);
    let mut stopped = !sink(&Record {
        out: &out0,
        weighted_m_s2: metrics.weighted_m_s2(),
        spring_state: sim.spring_state(),
        handling: sim.handling(0.0),
    });
    let mut taken = 0;
    while taken < steps && !stopped {
        let o = sim.step(&road)?;
        metrics.push(&o);
        energy.push(&o);
        taken += 1;
        stopped = !sink(&Record {
            out: &o,
            weighted_m_s2: metrics.weighted_m_s2(),
            spring_state: sim.spring_state(),
            handling: sim.handling(sim.state().time_s),
        });
    }
    Ok(Summary {
        metrics: metrics.metrics(),
        energy: energy.balance(),
        steps: taken,
        stopped,
        gains: sim.gains(),
    })
}
