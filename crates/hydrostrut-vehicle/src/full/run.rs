//! A full-vehicle run: the vehicle over its four wheels' roads for a duration, steered, the
//! quarter car's controller at each corner (measuring the body over that corner's strut, the
//! axle under it and the strut; the 4S4 switch reads the vehicle's lateral acceleration as its
//! handling signal, with the roll angle and rates of [`VehicleSignal`]), streaming each step to
//! a sink and accumulating in constant memory:
//!
//! - per corner, the quarter car's [`Metrics`] of that corner (its body point's `W_k`
//!   acceleration, the tyre's dynamic load and lift-off, strut travel and stop contact, the
//!   strut's dissipation, gas temperature and cavitation), from the corner's view of the step
//!   ([`FullOutput::corner`]);
//! - ISO 2631-1 vertical measures at the driver's and a rear passenger's seat positions
//!   (`a = z'' - x theta'' + y phi''` at the seat's `x`, `y`);
//! - the body's roll and pitch angles and rates; lateral acceleration, yaw rate, steer, load
//!   transfer and wheel lift ([`super::handling`]);
//! - the first law and each strut's dissipation ([`super::energy`]).

use super::energy::FullEnergyAccount;
use super::handling::{HandlingAccount, HandlingSummary, VehicleSignal};
use super::kinematics::DOF;
use super::modal_skyhook::{ModalGains, ModalSkyhook};
use super::model::{FullOutput, FullVehicle};
use super::seat::{SeatAccount, SeatVibration};
use crate::control::{ControlParams, Controller, ControllerKind, Gains, Measurement};
use crate::energy::EnergyBalance;
use crate::error::VehicleError;
use crate::full::manoeuvre::measure::ManoeuvreResult;
use crate::metrics::{Metrics, MetricsAccount};
use crate::quarter_car::{CarOutput, QuarterCar};
use crate::run::RunOptions;
use crate::stats::{Moments, Stats};
use crate::suspension::Suspension;
use crate::valves::Valves;
use crate::vibration::Vibration;
use serde::Serialize;

/// What a full-vehicle run gives.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FullSummary {
    /// Each corner's metrics, front left, front right, rear left, rear right.
    pub corners: [Metrics; 4],
    /// Vertical comfort at the driver's seat.
    pub driver: Vibration,
    /// Vertical comfort at the rear passenger's seat.
    pub passenger: Vibration,
    /// Every axis at the driver's seat, and the vector sums.
    pub driver_seat: SeatVibration,
    /// Every axis at the rear passenger's seat, and the vector sums.
    pub passenger_seat: SeatVibration,
    /// Body roll angle, rad (positive: left side up).
    pub roll_rad: Stats,
    /// Body roll rate, rad/s.
    pub roll_rate_rad_s: Stats,
    /// Body pitch angle, rad (positive: nose down).
    pub pitch_rad: Stats,
    /// Body pitch rate, rad/s.
    pub pitch_rate_rad_s: Stats,
    /// Lateral acceleration, yaw, steer, load transfer and wheel lift.
    pub handling: HandlingSummary,
    /// What the manoeuvre measured (filled by the scenario that steered the run).
    pub manoeuvre: ManoeuvreResult,
    /// The first-law balance.
    pub energy: EnergyBalance,
    /// Each strut's dissipation over the run, J.
    pub strut_dissipated_j: [f64; 4],
    /// The reference-damper gains of each corner's controller.
    pub gains: [Gains; 4],
    /// The modal skyhook's gains (when it is the law).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub modal_gains: Option<ModalGains>,
    /// Steps taken.
    pub steps: usize,
    /// Whether the sink stopped the run early.
    pub stopped: bool,
}

impl FullSummary {
    /// A summary with every part present (zeros, NaN where a run's part may be absent): what
    /// a study's metric columns are named after, with the parts of the manoeuvres `names`.
    pub fn template(names: &[&str]) -> Self {
        let metrics = MetricsAccount::new(1e-3, 1.0, 0.0).metrics();
        let seat = SeatAccount::new([0.0; 3], 1e-3).vibration();
        let stats = Moments::default().stats();
        Self {
            corners: [metrics; 4],
            driver: seat.vertical,
            passenger: seat.vertical,
            driver_seat: seat,
            passenger_seat: seat,
            roll_rad: stats,
            roll_rate_rad_s: stats,
            pitch_rad: stats,
            pitch_rate_rad_s: stats,
            handling: HandlingAccount::default().summary(),
            manoeuvre: ManoeuvreResult::template(names),
            energy: EnergyBalance {
                side_work_j: f64::NAN,
                link_dissipated_j: f64::NAN,
                ..Default::default()
            },
            strut_dissipated_j: [0.0; 4],
            gains: [Gains::default(); 4],
            modal_gains: Some(ModalGains::default()),
            steps: 0,
            stopped: false,
        }
    }
}

impl FullOutput {
    /// Corner `k` of the step as a quarter car's output: the body point over its strut, the
    /// axle point under it, its strut, stops and tyre (the masses' energy is the vehicle's,
    /// left at 0 here).
    pub fn corner(&self, data: &super::FullData, k: usize) -> CarOutput {
        let body = |n: usize| data.body_point(k, &self.q[n]);
        let axle = |n: usize| data.axle_point(k, &self.q[n]);
        let c = &self.corners[k];
        CarOutput {
            time_s: self.time_s,
            road: c.road,
            body: [body(0), body(1), body(2)],
            wheel: [axle(0), axle(1), axle(2)],
            travel_m: c.travel_m,
            strut_displacement_m: c.strut_displacement_m,
            strut_velocity_m_s: c.strut_velocity_m_s,
            element: c.element,
            stop: c.stop,
            tyre: c.tyre,
            current_cmd_a: c.current_cmd_a,
            mechanical_j: 0.0,
        }
    }

    /// Vertical acceleration of the body at `(x, y)` from its centre of gravity, m/s2.
    pub fn body_acceleration_at(&self, x_m: f64, y_m: f64) -> f64 {
        let a = &self.q[2];
        a[0] - x_m * a[1] + y_m * a[2]
    }
}

/// Runs `car` over `road` (height and rate of the road under each tyre, front left first, at
/// the step's end time, distance travelled and speed) with the front road wheels steered and
/// the wheels driven by `steer` (from the last output, the road wheels' angle over the next
/// step, rad, left positive, and a driven run's longitudinal demand, N, or `None` to hold the
/// speed) under `control` at every corner; `sink` receives every step (the start first) and
/// returns `false` to stop.
pub fn run<S: Suspension + Valves + Clone>(
    car: &FullVehicle<S>,
    road: impl Fn(f64, f64, f64) -> [(f64, f64); 4],
    mut steer: impl FnMut(&FullOutput) -> (f64, Option<f64>),
    control: ControlParams,
    signal: VehicleSignal,
    opt: RunOptions,
    mut sink: impl FnMut(&FullOutput) -> bool,
) -> Result<FullSummary, VehicleError> {
    let dt = car.dt_s;
    let steps = crate::run::step_count(opt.duration_s, dt)?;
    let data = &car.data;
    let r = data.motion_ratio;
    let mut controllers: Vec<Controller> = Vec::with_capacity(4);
    let mut first = [[0.0; 2]; 4];
    let mut open = [[0.0; 2]; 4];
    let mut gains = [Gains::default(); 4];
    for k in 0..4 {
        let mut c = Controller::new(control, dt)?;
        let e = &car.elements[k];
        open[k] = e.open_at(0.0);
        let at_rest = Measurement {
            motion_ratio: r,
            ..Default::default()
        };
        first[k] = c.first(e, &at_rest);
        let corner = QuarterCar {
            element: e.clone(),
            data: data.corner_data(k),
            offset_m: car.offsets_m[k],
            dt_s: dt,
        };
        gains[k] = Gains::scaled(c.params(), &corner, open[k], first[k])?;
        c.use_gains(&gains[k]);
        controllers.push(c);
    }
    let modal = match control.kind {
        ControllerKind::ModalSkyhook => Some(ModalSkyhook::new(data, &control, &gains)?),
        _ => None,
    };
    let (mut state, out0) = car.start(open, first, opt.settle_s)?;
    let mut corners: Vec<MetricsAccount> = (0..4)
        .map(|k| MetricsAccount::new(dt, out0.corners[k].tyre.force_n, opt.metrics_from_s))
        .collect();
    let b = &data.body;
    let seats = [
        (b.driver_x_m, b.driver_y_m),
        (b.passenger_x_m, b.passenger_y_m),
    ];
    let g = b.gravity_m_s2;
    let mut seat = seats.map(|(x, y)| SeatAccount::new([x, y, b.seat_height_m], dt));
    let mut angles = [Moments::default(); 4];
    let mut energy = FullEnergyAccount::new(&out0);
    let mut handling = HandlingAccount::default();
    let mut push = |o: &FullOutput, corners: &mut Vec<MetricsAccount>| {
        let counted = o.time_s >= opt.metrics_from_s - 1e-12;
        handling.push(o, counted);
        for (k, m) in corners.iter_mut().enumerate() {
            m.push(&o.corner(data, k));
        }
        for acc in seat.iter_mut() {
            acc.push(o, g, counted);
        }
        if counted {
            for (m, v) in angles
                .iter_mut()
                .zip([o.q[0][2], o.q[1][2], o.q[0][1], o.q[1][1]])
            {
                m.push(v);
            }
        }
    };
    push(&out0, &mut corners);
    let mut stopped = !sink(&out0);
    let mut last = out0;
    let mut steer_before = 0.0;
    let mut last_v = [0.0; 4];
    let mut taken = 0;
    while taken < steps && !stopped {
        let switch_signal = signal.value(&last, steer_before, dt);
        let mut cmd = [[0.0; 2]; 4];
        let asked = modal.map(|s| s.forces(&state.qd));
        for k in 0..4 {
            let mut m = measure(car, &state.qd, &state.qdd, k, last_v[k], state.time_s);
            m.handling = switch_signal;
            m.vehicle_force_n = asked.map(|f| f[k]);
            cmd[k] = controllers[k].command(&car.elements[k], taken, &m);
        }
        let t1 = (taken + 1) as f64 * dt;
        let (delta, drive) = steer(&last);
        steer_before = last.lateral.steer_rad;
        let u = drive.map_or(car.speed_m_s, |_| last.lateral.u_m_s);
        let roads = road(t1, last.lateral.distance_m + dt * u, u);
        // the step's output in place of the last one
        car.step_into(&mut state, roads, cmd, delta, drive, &mut last)?;
        let o = &last;
        state.time_s = t1;
        for k in 0..4 {
            last_v[k] = o.corners[k].strut_velocity_m_s;
        }
        push(o, &mut corners);
        energy.push(o);
        taken += 1;
        stopped = !sink(o);
    }
    let stats = |k: usize| angles[k].stats();
    Ok(FullSummary {
        corners: std::array::from_fn(|k| corners[k].metrics()),
        driver: seat[0].vibration().vertical,
        passenger: seat[1].vibration().vertical,
        driver_seat: seat[0].vibration(),
        passenger_seat: seat[1].vibration(),
        roll_rad: stats(0),
        roll_rate_rad_s: stats(1),
        pitch_rad: stats(2),
        pitch_rate_rad_s: stats(3),
        handling: handling.summary(),
        manoeuvre: ManoeuvreResult::default(),
        energy: energy.balance(),
        strut_dissipated_j: energy.per_strut_j(),
        gains,
        modal_gains: modal.map(|s| s.gains),
        steps: taken,
        stopped,
    })
}

/// What corner `k`'s controller measures: the body over its strut, the axle under it (the
/// switch's handling signal, the vehicle's lateral acceleration, is set by the run).
fn measure<S: Suspension>(
    car: &FullVehicle<S>,
    qd: &[f64; DOF],
    qdd: &[f64; DOF],
    k: usize,
    strut_m_s: f64,
    time_s: f64,
) -> Measurement {
    let d = &car.data;
    Measurement {
        time_s,
        body_m_s: d.body_point(k, qd),
        body_m_s2: d.body_point(k, qdd),
        wheel_m_s: d.axle_point(k, qd),
        strut_m_s,
        motion_ratio: d.motion_ratio,
        handling: 0.0,
        vehicle_force_n: None,
    }
}
