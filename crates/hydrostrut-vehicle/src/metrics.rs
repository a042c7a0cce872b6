//! Ride comfort and road holding of a run, accumulated step by step in constant memory:
//!
//! - comfort (ISO 2631-1): the `W_k`-weighted body acceleration `a_w` ([`crate::weighting`]),
//!   its RMS, the vibration dose value `VDV = (integral a_w^4 dt)^(1/4)`, the crest factor
//!   `max |a_w| / RMS`, the maximum transient vibration value (the largest 1 s running RMS,
//!   rectangular window);
//! - road holding: the dynamic tyre load `RMS(F_t - F_static) / F_static`, the least tyre load,
//!   the time off the ground;
//! - stroke: travel RMS and extremes, time on each stop;
//! - energy: what the valves and friction, tyre and stops dissipate, the heat given off;
//! - the strut: peak gas temperature, statistics of the commanded and effective currents.
//!
//! Times in a state (off the ground, on a stop) interpolate the crossings linearly between
//! steps.

use crate::quarter_car::CarOutput;
use crate::stats::Moments;
pub use crate::stats::Stats;
use crate::vibration::VibrationAccount;
use serde::Serialize;

/// The metrics of a run; every name carries its unit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Metrics {
    /// Duration the metrics cover, s.
    pub duration_s: f64,
    /// RMS of the unweighted body acceleration, m/s2.
    pub body_acceleration_rms_m_s2: f64,
    /// RMS of the `W_k`-weighted body acceleration, m/s2.
    pub weighted_rms_m_s2: f64,
    /// Vibration dose value of the weighted acceleration, m/s1.75.
    pub vdv_m_s1_75: f64,
    /// Crest factor of the weighted acceleration, -.
    pub crest_factor: f64,
    /// Largest 1 s running RMS of the weighted acceleration (MTVV), m/s2.
    pub running_rms_max_m_s2: f64,
    /// Static tyre load, N.
    pub static_tyre_load_n: f64,
    /// RMS of the dynamic tyre load over the static load, -.
    pub dynamic_tyre_load_ratio: f64,
    /// Least tyre load, N.
    pub min_tyre_load_n: f64,
    /// Time the tyre is off the ground, s.
    pub time_off_ground_s: f64,
    /// Strut travel from ride height (negative in compression), m.
    pub travel_m: Stats,
    /// Time on the bump stop, s.
    pub time_on_bump_stop_s: f64,
    /// Time on the rebound stop, s.
    pub time_on_rebound_stop_s: f64,
    /// Energy dissipated by the strut's valves and friction (or a linear damper), J.
    pub strut_dissipated_j: f64,
    /// Energy dissipated by the tyre, J.
    pub tyre_dissipated_j: f64,
    /// Energy dissipated by the stops, J.
    pub stop_dissipated_j: f64,
    /// Heat given off by the gas, J.
    pub heat_j: f64,
    /// Highest gas temperature of any accumulator, K (`NaN` without a strut).
    pub peak_gas_temperature_k: f64,
    /// Time the strut's oil column spent separated (a cavity open), s.
    pub cavitating_s: f64,
    /// Largest cavity volume in the strut, m3.
    pub largest_cavity_m3: f64,
    /// Commanded physical current of valve 1, A.
    pub current_cmd_1_a: Stats,
    /// Commanded physical current of valve 2, A.
    pub current_cmd_2_a: Stats,
    /// Effective current of valve 1, A.
    pub current_eff_1_a: Stats,
    /// Effective current of valve 2, A.
    pub current_eff_2_a: Stats,
}

/// The fraction of a step in which a quantity going linearly from `a` to `b` is positive.
fn fraction(a: f64, b: f64) -> f64 {
    match (a > 0.0, b > 0.0) {
        (true, true) => 1.0,
        (false, false) => 0.0,
        (true, false) => a / (a - b),
        (false, true) => b / (b - a),
    }
}

/// What the step-to-step integrals read of the output before: a dozen numbers, where a copy of
/// the whole [`CarOutput`] would move its strut columns every step.
#[derive(Debug, Clone, Copy)]
struct Previous {
    time_s: f64,
    tyre: crate::tyre::TyreState,
    bump_m: f64,
    rebound_m: f64,
    stop_dissipation_w: f64,
    dissipation_w: f64,
    heat_loss_w: f64,
    /// The strut's cavity, m3 (`None` without a strut).
    cavity_m3: Option<f64>,
}

impl Previous {
    fn of(o: &CarOutput) -> Self {
        Self {
            time_s: o.time_s,
            tyre: o.tyre,
            bump_m: o.stop.bump_m,
            rebound_m: o.stop.rebound_m,
            stop_dissipation_w: o.stop.dissipation_w,
            dissipation_w: o.element.dissipation_w,
            heat_loss_w: o.element.heat_loss_w,
            cavity_m3: o.element.strut.as_ref().map(|s| s.cavity_m3),
        }
    }
}

/// Accumulates [`Metrics`] from the outputs of a run.
#[derive(Debug, Clone)]
pub struct MetricsAccount {
    from_s: f64,
    static_load: f64,
    body: VibrationAccount,
    tyre: Moments,
    min_tyre: f64,
    off_ground: f64,
    travel: Moments,
    bump: f64,
    rebound: f64,
    first_s: f64,
    last_s: f64,
    dissipated: [f64; 4],
    last: Option<Previous>,
    peak_t: f64,
    cavitating: f64,
    largest_cavity: f64,
    currents: [Moments; 4],
}

impl MetricsAccount {
    /// An account for a run of step `dt` with static tyre load `static_load_n`, counting from
    /// `from_s` on.
    pub fn new(dt: f64, static_load_n: f64, from_s: f64) -> Self {
        Self {
            from_s,
            static_load: static_load_n,
            body: VibrationAccount::new(dt),
            tyre: Moments::default(),
            min_tyre: f64::INFINITY,
            off_ground: 0.0,
            travel: Moments::default(),
            bump: 0.0,
            rebound: 0.0,
            first_s: f64::NAN,
            last_s: f64::NAN,
            dissipated: [0.0; 4],
            last: None,
            peak_t: f64::NAN,
            cavitating: 0.0,
            largest_cavity: 0.0,
            currents: [Moments::default(); 4],
        }
    }

    /// The weighted acceleration of the last output pushed, m/s2.
    pub fn weighted_m_s2(&self) -> f64 {
        self.body.weighted_m_s2()
    }

    /// Adds one output (the filter runs on every output; the statistics from `from_s` on).
    pub fn push(&mut self, o: &CarOutput) {
        let counted = o.time_s >= self.from_s - 1e-12;
        self.body.push(o.body[2], counted);
        let last = self.last.replace(Previous::of(o));
        if !counted {
            return;
        }
        let ft = o.tyre.force_n;
        self.tyre.push(ft - self.static_load);
        self.min_tyre = self.min_tyre.min(ft);
        self.travel.push(o.travel_m);
        if self.first_s.is_nan() {
            self.first_s = o.time_s;
        }
        self.last_s = o.time_s;
        if let Some(p) = last.filter(|p| p.time_s >= self.from_s - 1e-12) {
            let dt = o.time_s - p.time_s;
            self.off_ground += dt * fraction(-p.tyre.push_n, -o.tyre.push_n);
            self.bump += dt * fraction(p.bump_m, o.stop.bump_m);
            self.rebound += dt * fraction(p.rebound_m, o.stop.rebound_m);
            let trap = |x: f64, y: f64| 0.5 * (x + y) * dt;
            self.dissipated[0] += trap(p.dissipation_w, o.element.dissipation_w);
            self.dissipated[1] += crate::tyre::step_dissipation_j(&p.tyre, &o.tyre);
            self.dissipated[2] += trap(p.stop_dissipation_w, o.stop.dissipation_w);
            self.dissipated[3] += trap(p.heat_loss_w, o.element.heat_loss_w);
            if let (Some(a), Some(b)) = (p.cavity_m3, &o.element.strut) {
                if a > 0.0 || b.cavity_m3 > 0.0 {
                    self.cavitating += dt;
                }
            }
        }
        if let Some(s) = &o.element.strut {
            self.largest_cavity = self.largest_cavity.max(s.cavity_m3);
            let t = if s.v_gas_2_m3 > 0.0 {
                s.t_gas_1_k.max(s.t_gas_2_k)
            } else {
                s.t_gas_1_k
            };
            self.peak_t = if self.peak_t.is_nan() {
                t
            } else {
                self.peak_t.max(t)
            };
            for (m, v) in self.currents.iter_mut().zip([
                s.current_cmd_1_a,
                s.current_cmd_2_a,
                s.current_eff_1_a,
                s.current_eff_2_a,
            ]) {
                m.push(v);
            }
        } else {
            for (m, v) in
                self.currents
                    .iter_mut()
                    .zip([o.current_cmd_a[0], o.current_cmd_a[1], 0.0, 0.0])
            {
                m.push(v);
            }
        }
    }

    /// The metrics so far.
    pub fn metrics(&self) -> Metrics {
        let v = self.body.vibration();
        Metrics {
            duration_s: if self.first_s.is_nan() {
                0.0
            } else {
                self.last_s - self.first_s
            },
            body_acceleration_rms_m_s2: v.acceleration_rms_m_s2,
            weighted_rms_m_s2: v.weighted_rms_m_s2,
            vdv_m_s1_75: v.vdv_m_s1_75,
            crest_factor: v.crest_factor,
            running_rms_max_m_s2: v.running_rms_max_m_s2,
            static_tyre_load_n: self.static_load,
            dynamic_tyre_load_ratio: self.tyre.stats().rms / self.static_load,
            min_tyre_load_n: self.min_tyre,
            time_off_ground_s: self.off_ground,
            travel_m: self.travel.stats(),
            time_on_bump_stop_s: self.bump,
            time_on_rebound_stop_s: self.rebound,
            strut_dissipated_j: self.dissipated[0],
            tyre_dissipated_j: self.dissipated[1],
            stop_dissipated_j: self.dissipated[2],
            heat_j: self.dissipated[3],
            peak_gas_temperature_k: self.peak_t,
            cavitating_s: self.cavitating,
            largest_cavity_m3: self.largest_cavity,
            current_cmd_1_a: self.currents[0].stats(),
            current_cmd_2_a: self.currents[1].stats(),
            current_eff_1_a: self.currents[2].stats(),
            current_eff_2_a: self.currents[3].stats(),
        }
    }
}
