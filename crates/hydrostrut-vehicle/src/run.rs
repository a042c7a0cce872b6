//! A run: the quarter car driven over a road for a duration under a controller, streaming each
//! step to a sink and accumulating metrics and the energy balance in constant memory.

use crate::control::{ControlParams, Controller, Gains, Measurement, SpringState};
use crate::energy::{EnergyAccount, EnergyBalance};
use crate::error::VehicleError;
use crate::metrics::{Metrics, MetricsAccount};
use crate::quarter_car::{CarOutput, QuarterCar};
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
    if !(opt.duration_s.is_finite() && opt.duration_s > 0.0) {
        return Err(VehicleError::Other(format!(
            "duration {} s: must be finite and positive",
            opt.duration_s
        )));
    }
    let steps = (opt.duration_s / dt).round();
    if steps > 2e9 {
        return Err(VehicleError::Other(format!(
            "duration {} s at {dt} s steps is {steps:e} steps, at most 2e9",
            opt.duration_s
        )));
    }
    let steps = steps as usize;
    let mut controller = Controller::new(control, dt)?;
    let signal = |t: f64| handling.map_or(0.0, |s| s.at(t));
    let r = car.data.corner.motion_ratio;
    let measure = |time_s: f64, body: [f64; 2], wheel: f64, strut: f64| Measurement {
        time_s,
        body_m_s: body[0],
        body_m_s2: body[1],
        wheel_m_s: wheel,
        strut_m_s: strut,
        motion_ratio: r,
        handling: signal(time_s),
    };
    let open = car.element.open_at(0.0);
    let first = controller.first(&car.element, &measure(0.0, [0.0; 2], 0.0, 0.0));
    let gains = Gains::scaled(controller.params(), car, open, first)?;
    controller.use_gains(&gains);
    let (mut state, out0) = car.start(open, first, opt.settle_s)?;
    let mut metrics = MetricsAccount::new(dt, out0.tyre.force_n, opt.metrics_from_s);
    let mut energy = EnergyAccount::new(&out0);
    metrics.push(&out0);
    let mut stopped = !sink(&Record {
        out: &out0,
        weighted_m_s2: metrics.weighted_m_s2(),
        spring_state: controller.spring_state(),
        handling: signal(0.0),
    });
    let mut last_v = 0.0;
    let mut taken = 0;
    for n in 0..steps {
        if stopped {
            break;
        }
        let m = measure(
            state.time_s,
            [state.body_m_s, state.body_m_s2],
            state.wheel_m_s,
            last_v,
        );
        let cmd = controller.command(&car.element, n, &m);
        let t1 = (n + 1) as f64 * dt;
        let o = car.step(&mut state, road(t1), cmd)?;
        state.time_s = t1;
        last_v = o.strut_velocity_m_s;
        metrics.push(&o);
        energy.push(&o);
        taken += 1;
        stopped = !sink(&Record {
            out: &o,
            weighted_m_s2: metrics.weighted_m_s2(),
            spring_state: controller.spring_state(),
            handling: signal(t1),
        });
    }
    Ok(Summary {
        metrics: metrics.metrics(),
        energy: energy.balance(),
        steps: taken,
        stopped,
        gains,
    })
}
