//! What steers the vehicle: a manoeuvre gives the steering wheel's angle (open loop) or the
//! driver's (closed loop, the lane change), and the steering system turns it into the front
//! road wheels' angle:
//!
//! ```text
//! delta_cmd = delta_sw / i_s,    tau_s delta' + delta = delta_cmd   (exact over each step)
//! ```
//!
//! The manoeuvres: straight ahead; the ISO 3888-1 double lane change under the preview driver;
//! the ISO 7401 step steer (the steering wheel turned at a rate to an angle, then held); the
//! ISO 4138 constant-speed method (the steering wheel turned slowly at a constant rate, the
//! vehicle passing through quasi-steady states); the ISO 4138 constant-radius method (the
//! preview driver on a circle of radius `R`, left from the start, the speed raised slowly:
//! a driven run, [`crate::full::longitudinal`]); a recorded steering-wheel angle against time
//! (linear between the samples, held after the last).

use super::driver::{pursue, DriverParams};
use super::lane_change::LaneChange;
use crate::full::params::SteeringParams;
use crate::full::FullOutput;

/// A manoeuvre.
#[derive(Debug, Clone, PartialEq)]
pub enum Manoeuvre {
    /// No steering: straight ahead (the ride runs).
    Straight,
    /// The ISO 3888-1 double lane change, driven by the preview driver.
    LaneChange(LaneChange),
    /// ISO 7401 step steer.
    StepSteer {
        /// Steering-wheel angle held after the step, rad (left positive).
        angle_rad: f64,
        /// When the steering wheel starts to turn, s.
        start_s: f64,
        /// Steering-wheel rate of the step, rad/s.
        rate_rad_s: f64,
    },
    /// ISO 4138, constant-speed method: the steering wheel turned at a constant rate.
    SteerRamp {
        /// Steering-wheel rate, rad/s (left positive).
        rate_rad_s: f64,
        /// When the ramp starts, s.
        start_s: f64,
    },
    /// A recorded steering-wheel angle: `(t_s, angle_rad)` rising in time.
    Series(Vec<(f64, f64)>),
    /// ISO 4138, constant-radius method: the driver on a circle, the speed raised.
    ConstantRadius {
        /// Radius `R` of the circle, m (turning left; the start lies on it, heading along it).
        radius_m: f64,
        /// Rate at which the target speed rises, m/s2.
        ramp_m_s2: f64,
        /// When it starts to rise, s.
        start_s: f64,
    },
}

impl Manoeuvre {
    /// The open-loop steering-wheel angle at `t_s`, rad (`None` for the driven lane change).
    pub fn steering_wheel_rad(&self, t_s: f64) -> Option<f64> {
        Some(match self {
            Self::Straight => 0.0,
            Self::LaneChange(_) | Self::ConstantRadius { .. } => return None,
            Self::StepSteer {
                angle_rad,
                start_s,
                rate_rad_s,
            } => {
                let t = (t_s - start_s).max(0.0);
                let reach = rate_rad_s.abs() * t;
                angle_rad.signum() * reach.min(angle_rad.abs())
            }
            Self::SteerRamp {
                rate_rad_s,
                start_s,
            } => rate_rad_s * (t_s - start_s).max(0.0),
            Self::Series(s) => interpolate(s, t_s),
        })
    }

    /// The manoeuvre's name as the command line writes it.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Straight => "none",
            Self::LaneChange(_) => "dlc",
            Self::StepSteer { .. } => "step-steer",
            Self::SteerRamp { .. } => "circle",
            Self::Series(_) => "steer-file",
            Self::ConstantRadius { .. } => "circle-radius",
        }
    }

    /// The target speed a manoeuvre drives itself with, from `speed_m_s` over `duration_s`
    /// (the constant-radius method's ramp; `None` for the others).
    pub fn speed_plan(
        &self,
        speed_m_s: f64,
        duration_s: f64,
    ) -> Option<crate::full::longitudinal::SpeedPlan> {
        let Self::ConstantRadius {
            ramp_m_s2, start_s, ..
        } = self
        else {
            return None;
        };
        let end = duration_s.max(*start_s + 1.0);
        let top =
            (speed_m_s + ramp_m_s2 * (end - start_s)).min(crate::full::longitudinal::SPEED_MAX_M_S);
        crate::full::longitudinal::SpeedPlan::new(
            vec![(0.0, speed_m_s), (*start_s, speed_m_s), (end, top)],
            "the constant-radius ramp",
        )
        .ok()
    }
}

fn interpolate(s: &[(f64, f64)], t: f64) -> f64 {
    let Some(first) = s.first() else {
        return 0.0;
    };
    if t <= first.0 {
        return first.1;
    }
    let i = s.partition_point(|p| p.0 <= t);
    if i >= s.len() {
        return s[s.len() - 1].1;
    }
    let (a, b) = (s[i - 1], s[i]);
    a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)
}

/// Steers a run: the manoeuvre, the driver, the steering system's state.
#[derive(Debug, Clone)]
pub struct Steerer {
    /// The manoeuvre.
    pub manoeuvre: Manoeuvre,
    /// The steering system.
    pub steering: SteeringParams,
    /// The driver (the lane change).
    pub driver: DriverParams,
    /// Wheelbase, m.
    pub wheelbase_m: f64,
    /// Held speed, m/s.
    pub speed_m_s: f64,
    /// A driven run's target speed (`None`: held).
    pub speed: Option<crate::full::longitudinal::SpeedPlan>,
    road_wheel_rad: f64,
    steering_wheel_rad: f64,
}

impl Steerer {
    /// A steerer at rest (wheels straight).
    pub fn new(
        manoeuvre: Manoeuvre,
        steering: SteeringParams,
        driver: DriverParams,
        wheelbase_m: f64,
        speed_m_s: f64,
    ) -> Self {
        Self {
            manoeuvre,
            steering,
            driver,
            wheelbase_m,
            speed_m_s,
            speed: None,
            road_wheel_rad: 0.0,
            steering_wheel_rad: 0.0,
        }
    }

    /// The road wheels' angle over the step from the output `o` to `o.time_s + dt_s`, rad.
    pub fn next(&mut self, o: &FullOutput, dt_s: f64) -> f64 {
        let ratio = self.steering.ratio;
        let t = o.time_s + 0.5 * dt_s;
        let cmd = match &self.manoeuvre {
            Manoeuvre::LaneChange(lc) => {
                let u = match self.speed {
                    None => self.speed_m_s,
                    Some(_) => o.lateral.u_m_s,
                };
                let (xp, yp, psi_p) = self.driver.predicted_pose(&o.lateral, u);
                let xt = xp + self.driver.preview_m(u);
                let delta = pursue(xp, yp, psi_p, (xt, lc.path_y_m(xt)), self.wheelbase_m);
                self.steering_wheel_rad = delta * ratio;
                delta
            }
            Manoeuvre::ConstantRadius { radius_m, .. } => {
                // the circle through the start, its centre (0, R): the predicted pose's arc
                // position, the target a preview distance further along
                let u = o.lateral.u_m_s;
                let (xp, yp, psi_p) = self.driver.predicted_pose(&o.lateral, u);
                let r = *radius_m;
                let angle = xp.atan2(r - yp) + self.driver.preview_m(u) / r;
                let target = (r * angle.sin(), r - r * angle.cos());
                let delta = pursue(xp, yp, psi_p, target, self.wheelbase_m);
                self.steering_wheel_rad = delta * ratio;
                delta
            }
            m => {
                let sw = m.steering_wheel_rad(t).unwrap_or(0.0);
                self.steering_wheel_rad = sw;
                sw / ratio
            }
        };
        let tau = self.steering.lag_s;
        self.road_wheel_rad = if tau > 0.0 {
            cmd + (self.road_wheel_rad - cmd) * (-dt_s / tau).exp()
        } else {
            cmd
        };
        self.road_wheel_rad
    }

    /// A driven run's longitudinal demand over the step from the output `o`, N (`None`: the
    /// speed is held).
    pub fn drive_n(&self, data: &crate::full::FullData, o: &FullOutput, dt_s: f64) -> Option<f64> {
        self.speed.as_ref().map(|p| p.demand_n(data, o, dt_s))
    }

    /// The steering wheel's angle over the last step, rad.
    pub fn steering_wheel_rad(&self) -> f64 {
        self.steering_wheel_rad
    }
}

/// Names of the manoeuvres, as the command line and Python write them.
pub const MANOEUVRES: [&str; 6] = [
    "none",
    "dlc",
    "step-steer",
    "circle",
    "circle-radius",
    "steer-file",
];

/// A manoeuvre as the front ends describe it: its name and options.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ManoeuvreSpec {
    /// One of [`MANOEUVRES`].
    pub name: String,
    /// The step steer's steering-wheel angle, degrees (default 60).
    pub steer_deg: Option<f64>,
    /// The step's (default 400) or the ramp's (default 5) steering-wheel rate, degrees/s.
    pub steer_rate_deg_s: Option<f64>,
    /// The constant-radius method's radius, m (default 40).
    pub radius_m: Option<f64>,
    /// The constant-radius method's speed ramp, m/s2 (default 0.05: quasi-steady within a few
    /// per cent of the understeer gradient).
    pub speed_ramp_m_s2: Option<f64>,
    /// A recorded steering-wheel angle, `(t_s, angle_rad)` (for `steer-file`).
    pub series: Option<Vec<(f64, f64)>>,
    /// What the series was read from (messages).
    pub series_source: String,
}

impl ManoeuvreSpec {
    /// The manoeuvre for a body `width_m` wide at `speed_m_s`; every option bounded.
    pub fn build(
        &self,
        width_m: f64,
        speed_m_s: f64,
    ) -> Result<Manoeuvre, crate::error::VehicleError> {
        use crate::error::VehicleError;
        let bad = |m: String| Err(VehicleError::Other(m));
        let angle = |x: f64, what: &str| -> Result<f64, VehicleError> {
            if x.is_finite() && x.abs() <= 1e4 {
                Ok(x)
            } else {
                Err(VehicleError::Other(format!(
                    "{what} = {x}: expected a finite angle within +-1e4 degrees"
                )))
            }
        };
        let rate = |default: f64| -> Result<f64, VehicleError> {
            let r = angle(self.steer_rate_deg_s.unwrap_or(default), "steer_rate_deg_s")?;
            if r == 0.0 {
                return Err(VehicleError::Other(
                    "steer_rate_deg_s = 0: the steering wheel would never turn".into(),
                ));
            }
            Ok(r.to_radians())
        };
        if self.series.is_some() && self.name != "steer-file" {
            return bad("a steering-wheel series is read by the manoeuvre steer-file only".into());
        }
        Ok(match self.name.as_str() {
            "none" | "" => Manoeuvre::Straight,
            "dlc" => Manoeuvre::LaneChange(LaneChange {
                vehicle_width_m: width_m,
                approach_m: (1.5 * speed_m_s).max(20.0),
            }),
            "step-steer" => Manoeuvre::StepSteer {
                angle_rad: angle(self.steer_deg.unwrap_or(60.0), "steer_deg")?.to_radians(),
                start_s: 1.0,
                rate_rad_s: rate(400.0)?.abs(),
            },
            "circle" => Manoeuvre::SteerRamp {
                rate_rad_s: rate(5.0)?,
                start_s: 1.0,
            },
            "circle-radius" => {
                let radius_m = self.radius_m.unwrap_or(40.0);
                if !(radius_m.is_finite() && (5.0..=1e4).contains(&radius_m)) {
                    return bad(format!(
                        "radius_m = {radius_m}: expected a circle of 5 to 10000 m"
                    ));
                }
                let ramp_m_s2 = self.speed_ramp_m_s2.unwrap_or(0.05);
                if !(ramp_m_s2.is_finite() && ramp_m_s2 > 0.0 && ramp_m_s2 <= 5.0) {
                    return bad(format!(
                        "speed_ramp_m_s2 = {ramp_m_s2}: expected a rise above 0 and at most 5 m/s2"
                    ));
                }
                Manoeuvre::ConstantRadius {
                    radius_m,
                    ramp_m_s2,
                    start_s: 3.0,
                }
            }
            "steer-file" => {
                let Some(s) = &self.series else {
                    return bad("the manoeuvre steer-file needs a steering-wheel series (time_s, steering_wheel_rad)".into());
                };
                super::series::check_series(
                    s,
                    &self.series_source,
                    2,
                    "a steering-wheel angle within +-100 rad",
                    |a| a.abs() <= 100.0,
                )?;
                Manoeuvre::Series(s.clone())
            }
            other => {
                return bad(format!(
                    "manoeuvre {other:?}: expected one of {}",
                    MANOEUVRES.join(", ")
                ))
            }
        })
    }
}
