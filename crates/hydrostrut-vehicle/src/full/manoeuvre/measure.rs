//! What a manoeuvre measures, step by step in constant memory:
//!
//! - the lane change ([`LaneChangeAccount`]): the cones the body's outline covered, the path
//!   deviation `|Y - y_path(X)|` from lane A's entry to lane C's end (max and RMS), and whether
//!   the vehicle got through;
//! - the step steer ([`StepAccount`], ISO 7401): the steady yaw rate and lateral acceleration
//!   (the mean of the last second), the yaw rate's peak and overshoot, and the response times
//!   from the steering wheel's 50 % to 90 % of the steady yaw rate and to its peak;
//! - the constant-speed steer ramp ([`RampAccount`], ISO 4138): least-squares slopes over the
//!   lateral accelerations of 0.1-0.3 g (quasi-steady): the understeer gradient `d delta /
//!   d a_y - L / u^2` and the roll gradient `d phi / d a_y`.

use super::lane_change::{covers, outline, LaneChange};
use crate::full::FullOutput;
use serde::Serialize;

/// The lane change's result.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct LaneChangeResult {
    /// Cones the body's outline covered at least once.
    pub cones_hit: usize,
    /// Cones on the course.
    pub cones: usize,
    /// Largest `|Y - y_path(X)|` over the gated course, m.
    pub path_deviation_max_m: f64,
    /// Its RMS, m.
    pub path_deviation_rms_m: f64,
    /// Whether the centre of gravity reached lane C's end.
    pub completed: bool,
}

/// Accumulates the lane change.
#[derive(Debug, Clone)]
pub struct LaneChangeAccount {
    course: LaneChange,
    cones: Vec<(f64, f64)>,
    hit: Vec<bool>,
    length_m: f64,
    width_m: f64,
    centre_ahead_m: f64,
    max: f64,
    sum_sq: f64,
    n: usize,
    completed: bool,
}

impl LaneChangeAccount {
    /// The account for `course`, the body's outline `length_m` by `width_m` with its centre
    /// `centre_ahead_m` ahead of the centre of gravity.
    pub fn new(course: LaneChange, length_m: f64, width_m: f64, centre_ahead_m: f64) -> Self {
        let cones = course.cones();
        Self {
            hit: vec![false; cones.len()],
            cones,
            course,
            length_m,
            width_m,
            centre_ahead_m,
            max: 0.0,
            sum_sq: 0.0,
            n: 0,
            completed: false,
        }
    }

    /// Adds a step.
    pub fn push(&mut self, o: &FullOutput) {
        let [x, y] = o.lateral.position_m;
        let psi = o.lateral.heading_rad;
        let q = outline(x, y, psi, self.length_m, self.width_m, self.centre_ahead_m);
        let reach = 0.5 * self.length_m + self.centre_ahead_m.abs();
        for (c, h) in self.cones.iter().zip(self.hit.iter_mut()) {
            if !*h && (c.0 - x).abs() <= reach + self.width_m && covers(&q, *c) {
                *h = true;
            }
        }
        let [a, _, c] = self.course.gates();
        if x >= a.start_m && x <= c.end_m {
            let d = (y - self.course.path_y_m(x)).abs();
            self.max = self.max.max(d);
            self.sum_sq += d * d;
            self.n += 1;
        }
        if x >= c.end_m {
            self.completed = true;
        }
    }

    /// The result so far.
    pub fn result(&self) -> LaneChangeResult {
        LaneChangeResult {
            cones_hit: self.hit.iter().filter(|h| **h).count(),
            cones: self.cones.len(),
            path_deviation_max_m: self.max,
            path_deviation_rms_m: if self.n == 0 {
                0.0
            } else {
                (self.sum_sq / self.n as f64).sqrt()
            },
            completed: self.completed,
        }
    }
}

/// The step steer's result (ISO 7401).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct StepResult {
    /// Steady yaw rate (mean over the last second), rad/s.
    pub yaw_rate_steady_rad_s: f64,
    /// Peak yaw rate, rad/s.
    pub yaw_rate_peak_rad_s: f64,
    /// Overshoot: peak over steady, less 1.
    pub yaw_rate_overshoot: f64,
    /// From the steering wheel's 50 % to 90 % of the steady yaw rate, s.
    pub yaw_rate_response_time_s: f64,
    /// From the steering wheel's 50 % to the yaw rate's peak, s.
    pub yaw_rate_peak_time_s: f64,
    /// Steady lateral acceleration (mean over the last second), m/s2.
    pub lateral_acceleration_steady_m_s2: f64,
    /// Steady yaw rate per steering-wheel angle, 1/s.
    pub yaw_rate_gain_1_s: f64,
}

/// Accumulates the step steer: the time history of what ISO 7401 reads, one sample per step.
#[derive(Debug, Clone)]
pub struct StepAccount {
    angle_rad: f64,
    end_s: f64,
    half_s: Option<f64>,
    // (time, yaw rate) for the response times; the last second's sums for the steady state
    samples: Vec<(f64, f64)>,
    tail: (f64, f64, usize),
}

impl StepAccount {
    /// The account for a step to `angle_rad` of a run ending at `end_s`.
    pub fn new(angle_rad: f64, end_s: f64) -> Self {
        Self {
            angle_rad,
            end_s,
            half_s: None,
            samples: Vec::new(),
            tail: (0.0, 0.0, 0),
        }
    }

    /// Adds a step with the steering wheel at `wheel_rad`.
    pub fn push(&mut self, o: &FullOutput, wheel_rad: f64) {
        let t = o.time_s;
        if self.half_s.is_none() && wheel_rad.abs() >= 0.5 * self.angle_rad.abs() {
            self.half_s = Some(t);
        }
        let r = o.lateral.r_rad_s;
        if self.half_s.is_some() {
            // one sample per millisecond at most keeps a long run bounded
            let due = match self.samples.last() {
                Some(s) => t - s.0 >= 1e-3 - 1e-12,
                None => true,
            };
            if due {
                self.samples.push((t, r));
            }
        }
        if t >= self.end_s - 1.0 - 1e-12 {
            self.tail.0 += r;
            self.tail.1 += o.lateral_acceleration_m_s2;
            self.tail.2 += 1;
        }
    }

    /// The result (`None` before the step).
    pub fn result(&self) -> Option<StepResult> {
        let half = self.half_s?;
        let n = self.tail.2.max(1) as f64;
        let steady = self.tail.0 / n;
        let sign = steady.signum();
        let (mut peak, mut t_peak) = (0.0f64, half);
        let mut t90 = f64::NAN;
        for &(t, r) in &self.samples {
            let r = r * sign;
            if t90.is_nan() && r >= 0.9 * steady.abs() {
                t90 = t;
            }
            if r > peak {
                peak = r;
                t_peak = t;
            }
        }
        Some(StepResult {
            yaw_rate_steady_rad_s: steady,
            yaw_rate_peak_rad_s: peak * sign,
            yaw_rate_overshoot: if steady == 0.0 {
                0.0
            } else {
                peak / steady.abs() - 1.0
            },
            yaw_rate_response_time_s: t90 - half,
            yaw_rate_peak_time_s: t_peak - half,
            lateral_acceleration_steady_m_s2: self.tail.1 / n,
            yaw_rate_gain_1_s: steady / self.angle_rad,
        })
    }
}

/// The steer ramp's result (ISO 4138, constant speed).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct RampResult {
    /// Understeer gradient `d delta / d a_y - L / u^2`, rad per m/s2 (positive: understeer).
    pub understeer_gradient_rad_m_s2: f64,
    /// Understeer gradient in degrees per g.
    pub understeer_gradient_deg_g: f64,
    /// Roll gradient `d phi / d a_y` (left side up per leftward acceleration), rad per m/s2.
    pub roll_gradient_rad_m_s2: f64,
    /// Roll gradient in degrees per g.
    pub roll_gradient_deg_g: f64,
    /// Steering-wheel angle gradient `d delta_sw / d a_y`, rad per m/s2.
    pub steering_wheel_gradient_rad_m_s2: f64,
    /// Samples in the 0.1-0.3 g window.
    pub samples: usize,
}

/// Least-squares sums of the ramp's quasi-steady window.
#[derive(Debug, Clone, Default)]
pub struct RampAccount {
    n: f64,
    sa: f64,
    saa: f64,
    s: [f64; 3],
    sx: [f64; 3],
}

impl RampAccount {
    /// Adds a step with the road wheels at `road_rad` and the steering wheel at `wheel_rad`.
    pub fn push(&mut self, o: &FullOutput, road_rad: f64, wheel_rad: f64, g: f64) {
        let a = o.lateral_acceleration_m_s2.abs();
        if a < 0.1 * g || a > 0.3 * g {
            return;
        }
        let sign = o.lateral_acceleration_m_s2.signum();
        self.n += 1.0;
        self.sa += a;
        self.saa += a * a;
        for (i, v) in [road_rad, o.q[0][2], wheel_rad].into_iter().enumerate() {
            self.s[i] += sign * v;
            self.sx[i] += sign * v * a;
        }
    }

    /// The gradients, at wheelbase `l` and speed `u` (`None` without two samples).
    pub fn result(&self, l: f64, u: f64, g: f64) -> Option<RampResult> {
        let det = self.n * self.saa - self.sa * self.sa;
        if self.n < 2.0 || det <= 0.0 {
            return None;
        }
        let slope = |i: usize| (self.n * self.sx[i] - self.sa * self.s[i]) / det;
        let k = slope(0) - l / (u * u);
        let roll = slope(1);
        Some(RampResult {
            understeer_gradient_rad_m_s2: k,
            understeer_gradient_deg_g: k.to_degrees() * g,
            roll_gradient_rad_m_s2: roll,
            roll_gradient_deg_g: roll.to_degrees() * g,
            steering_wheel_gradient_rad_m_s2: slope(2),
            samples: self.n as usize,
        })
    }
}

impl ManoeuvreResult {
    /// Every part of the manoeuvres `names` present (zeros): what a study's columns are
    /// named after.
    pub fn template(names: &[&str]) -> Self {
        let has = |n: &str| names.contains(&n);
        Self {
            name: "",
            lane_change: has("dlc").then(LaneChangeResult::default),
            step_steer: has("step-steer").then(StepResult::default),
            circle: has("circle").then(RampResult::default),
        }
    }
}

/// What the run's manoeuvre measured (only its own part is present).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct ManoeuvreResult {
    /// The manoeuvre's name (`none`, `dlc`, `step-steer`, `circle`, `steer-file`).
    pub name: &'static str,
    /// The lane change's cones and path.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lane_change: Option<LaneChangeResult>,
    /// The step steer's response.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_steer: Option<StepResult>,
    /// The steer ramp's gradients.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub circle: Option<RampResult>,
}
