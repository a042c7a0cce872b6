//! Semi-active control through the real valves: a law samples the corner at its own rate,
//! its command reaches the valves after a delay, and the valves' lag and map do the rest.
//!
//! - [`params`](ControlParams): the law, its gains, rate, delay, spring state and currents;
//! - [`gains`](Gains): reference-damper gains given as damping ratios, scaled to the corner;
//! - [`laws`]: what each law demands from a measurement (damping currents or a damping force);
//! - [`tracking`]: a demanded damping force turned into currents by inverting the valve map
//!   along its current axis at the measured velocity;
//! - [`Controller`]: the sampling, the delay line and the spring state, giving each step's
//!   physical currents.

mod gains;
pub mod laws;
mod params;
pub mod tracking;

pub use gains::Gains;
pub use laws::{Demand, Measurement};
pub use params::{ControlKeys, ControlParams, ControllerKind, SpringState, SECTION};

use crate::valves::Valves;

/// A law at its sample rate, with its delay line, giving physical valve currents each step.
#[derive(Debug, Clone)]
pub struct Controller {
    params: ControlParams,
    every: usize,
    line: Vec<[f64; 2]>,
    handling: bool,
    spring: SpringState,
    held: [f64; 2],
}

impl Controller {
    /// A controller for steps of `dt` (its rate and delay rounded to whole steps).
    pub fn new(params: ControlParams, dt: f64) -> Result<Self, crate::VehicleError> {
        use hydrostrut::params::Parameters;
        params.validate(SECTION)?;
        if params.handling_off > params.handling_on {
            return Err(crate::VehicleError::Other(format!(
                "{}.{} = {} must not exceed {}.{} = {} (the hysteresis band)",
                SECTION,
                ControlParams::KEYS.handling_off,
                params.handling_off,
                SECTION,
                ControlParams::KEYS.handling_on,
                params.handling_on
            )));
        }
        if params.low_current_a > params.high_current_a {
            return Err(crate::VehicleError::Other(format!(
                "{}.{} must not exceed {}.{}",
                SECTION,
                ControlParams::KEYS.low_current_a,
                SECTION,
                ControlParams::KEYS.high_current_a
            )));
        }
        let every = (((1.0 / (params.rate_hz * dt)).round().min(1e12)) as usize).max(1);
        // bounded by the table (delay_s at most 1 s); clamped so that no value overflows
        let delay = (params.delay_s / dt).round().clamp(0.0, 1e7) as usize;
        Ok(Self {
            params,
            every,
            line: vec![[0.0; 2]; delay + 1],
            handling: false,
            spring: params.spring_state,
            held: [0.0; 2],
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ControlParams {
        &self.params
    }

    /// Uses the reference-damper gains `g` (in N s/m) from now on.
    pub fn use_gains(&mut self, g: &Gains) {
        self.params = g.apply(self.params);
    }

    /// The spring state of the last sample.
    pub fn spring_state(&self) -> SpringState {
        self.spring
    }

    /// Whether the switch is in handling mode.
    pub fn handling_mode(&self) -> bool {
        self.handling
    }

    /// The physical currents of `element` for `demand` in spring state `spring`.
    fn currents<S: Valves>(
        &self,
        element: &S,
        spring: SpringState,
        demand: Demand,
        v: f64,
    ) -> [f64; 2] {
        let p = &self.params;
        if p.kind == ControllerKind::FailSafe {
            return [0.0; 2];
        }
        let n = element.valves();
        let open = [n > 0 && !spring.blocks(0), n > 1 && !spring.blocks(1)];
        let high = (0..n)
            .map(|k| element.max_damping_current(k))
            .fold(p.high_current_a, f64::min);
        let low = p.low_current_a.min(high);
        let id = match demand {
            Demand::Currents(i) => i,
            Demand::Force(f) => tracking::track(element, f, v, open, low, high),
        };
        let mut out = [0.0; 2];
        for k in 0..n {
            out[k] = if open[k] {
                element.command(k, id[k].clamp(low, high))
            } else {
                element.command(k, element.blocking_current(k))
            };
        }
        out
    }

    /// The first command, before the run (the controller's output at rest).
    pub fn first<S: Valves>(&mut self, element: &S, m: &Measurement) -> [f64; 2] {
        let (spring, demand) = laws::demand(&self.params, m, &mut self.handling);
        self.spring = spring;
        let c = self.currents(element, spring, demand, m.strut_m_s);
        self.line.iter_mut().for_each(|x| *x = c);
        self.held = c;
        c
    }

    /// The physical currents for step `n` (from `t_n` to `t_n+1`), sampling `m` (the corner at
    /// `t_n`) when a sample is due.
    pub fn command<S: Valves>(&mut self, element: &S, n: usize, m: &Measurement) -> [f64; 2] {
        if n % self.every == 0 {
            let (spring, demand) = laws::demand(&self.params, m, &mut self.handling);
            self.spring = spring;
            self.held = self.currents(element, spring, demand, m.strut_m_s);
        }
        let len = self.line.len();
        self.line[n % len] = self.held;
        // the command sampled `len - 1` steps ago
        self.line[(n + 1) % len]
    }
}
