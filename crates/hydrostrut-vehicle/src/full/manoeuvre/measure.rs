//! What a manoeuvre measures, step by step in constant memory:
//!
//! - the lane change ([`LaneChangeAccount`]): the cones the body's outline covered, the path
//!   deviation `|Y - y_path(X)|` from lane A's entry to lane C's end (max and RMS), and whether
//!   the vehicle got through;
//! - the step steer ([`StepAccount`], ISO 7401): the steady yaw rate and lateral acceleration
//!   (the mean of the last second), the yaw rate's peak and overshoot, and the response times
//!   from the steering wheel's 50 % to 90 % of the steady yaw rate and to its peak;
//! - the constant-speed steer ramp and the constant-radius method ([`RampAccount`], ISO 4138):
//!   least-squares slopes over the lateral accelerations of 0.1-0.3 g (quasi-steady): the
//!   understeer gradient `d delta / d a_y - L / u^2` at constant speed, `d delta / d a_y` on
//!   a constant radius (the Ackermann angle `L / R` does not move), and the roll gradient
//!   `d phi / d a_y`.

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

/// The most record highs (or lows) a step steer keeps: past it every other one is dropped and
/// then only every other one kept (the highest always), so the response time is then known to
/// the spacing of those kept.
pub const STEP_RECORDS: usize = 4096;

/// The yaw rate's record highs on one side of zero, `(t, r)` with `r` above every earlier
/// sample: the first time the yaw rate reaches a level is the first record at or above it.
#[derive(Debug, Clone)]
struct Records {
    // every `stride`-th record, and the highest
    kept: Vec<(f64, f64)>,
    highest: Option<(f64, f64)>,
    seen: usize,
    stride: usize,
}

impl Default for Records {
    fn default() -> Self {
        Self {
            kept: Vec::new(),
            highest: None,
            seen: 0,
            stride: 1,
        }
    }
}

impl Records {
    fn push(&mut self, t: f64, r: f64) {
        let higher = self.highest.map_or(r > 0.0, |x| r > x.1);
        if !higher {
            return;
        }
        self.highest = Some((t, r));
        if self.seen % self.stride == 0 {
            if self.kept.len() == STEP_RECORDS {
                // every other one dropped, and from now on every other one kept
                let mut k = 0;
                self.kept.retain(|_| {
                    k += 1;
                    k % 2 == 1
                });
                self.stride *= 2;
            }
            if self.seen % self.stride == 0 {
                self.kept.push((t, r));
            }
        }
        self.seen += 1;
    }

    /// The time of the first record at or above `level` (NaN if none).
    fn first_at(&self, level: f64) -> f64 {
        self.kept
            .iter()
            .chain(self.highest.as_ref())
            .find(|x| x.1 >= level)
            .map_or(f64::NAN, |x| x.0)
    }

    /// The highest sample and its time.
    fn peak(&self) -> Option<(f64, f64)> {
        self.highest
    }
}

/// Accumulates the step steer in constant memory: the yaw rate's record highs and lows after
/// the steering wheel's half-way point (one sample per millisecond at most), and the last
/// second's sums for the steady state.
#[derive(Debug, Clone)]
pub struct StepAccount {
    angle_rad: f64,
    end_s: f64,
    half_s: Option<f64>,
    last_sample_s: Option<f64>,
    // records of r (left turns) and of -r (right turns)
    highs: [Records; 2],
    tail: (f64, f64, usize),
}

impl StepAccount {
    /// The account for a step to `angle_rad` of a run ending at `end_s`.
    pub fn new(angle_rad: f64, end_s: f64) -> Self {
        Self {
            angle_rad,
            end_s,
            half_s: None,
            last_sample_s: None,
            highs: Default::default(),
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
            // one sample per millisecond at most
            let due = self.last_sample_s.map_or(true, |s| t - s >= 1e-3 - 1e-12);
            if due {
                self.last_sample_s = Some(t);
                self.highs[0].push(t, r);
                self.highs[1].push(t, -r);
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
        let side = &self.highs[usize::from(sign < 0.0)];
        let (peak, t_peak) = side.peak().map_or((0.0, half), |x| (x.1, x.0));
        let t90 = side.first_at(0.9 * steady.abs());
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

    /// The gradients, at wheelbase `l` and speed `u` of the constant-speed method, or on the
    /// constant radius `radius_m` (`None` without two samples).
    pub fn result(&self, l: f64, u: f64, g: f64, radius_m: Option<f64>) -> Option<RampResult> {
        let det = self.n * self.saa - self.sa * self.sa;
        if self.n < 2.0 || det <= 0.0 {
            return None;
        }
        let slope = |i: usize| (self.n * self.sx[i] - self.sa * self.s[i]) / det;
        let k = match radius_m {
            None => slope(0) - l / (u * u),
            Some(_) => slope(0),
        };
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
            circle: (has("circle") || has("circle-radius")).then(RampResult::default),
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The first time a history reaches `level`, by brute force.
    fn first(history: &[(f64, f64)], level: f64) -> f64 {
        history
            .iter()
            .find(|x| x.1 >= level)
            .map_or(f64::NAN, |x| x.0)
    }

    #[test]
    fn the_records_give_the_first_passage_of_every_level_as_the_history_does() {
        // a second-order yaw response with overshoot and a little noise, 20 s at 1 kHz
        let mut rng = hydrostrut::input::road::SplitMix64::new(7);
        let history: Vec<(f64, f64)> = (0..20_000)
            .map(|k| {
                let t = k as f64 * 1e-3;
                let (w, z) = (8.0, 0.4);
                let wd = w * (1.0f64 - z * z).sqrt();
                let r = 0.3
                    * (1.0 - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin()));
                (t, r + 1e-4 * (rng.next_f64() - 0.5))
            })
            .collect();
        let mut rec = Records::default();
        for &(t, r) in &history {
            rec.push(t, r);
        }
        assert!(rec.kept.len() < 1000, "{} records", rec.kept.len());
        for level in [0.01, 0.15, 0.27, 0.3, 0.33, 0.36] {
            assert_eq!(
                rec.first_at(level).to_bits(),
                first(&history, level).to_bits(),
                "{level}"
            );
        }
        let peak = history.iter().fold(0.0f64, |m, x| m.max(x.1));
        assert_eq!(rec.peak().unwrap().1, peak);
    }

    #[test]
    fn a_yaw_rate_that_rises_for_ever_is_kept_in_bounded_memory() {
        // every sample a new high: the records thin, the first and the highest stay, and the
        // first passage is known to the spacing of those kept
        let mut rec = Records::default();
        let n = 200_000;
        for k in 1..=n {
            rec.push(k as f64 * 1e-3, k as f64);
        }
        assert!(rec.kept.len() <= STEP_RECORDS, "{}", rec.kept.len());
        assert_eq!(rec.kept[0], (1e-3, 1.0));
        assert_eq!(rec.peak(), Some((n as f64 * 1e-3, n as f64)));
        let spacing = 2.0 * n as f64 * 1e-3 / STEP_RECORDS as f64;
        for level in [10.0, 5e4, 1.5e5] {
            let err = rec.first_at(level) - level * 1e-3;
            assert!((0.0..=spacing).contains(&err), "{level}: {err}");
        }
    }
}
