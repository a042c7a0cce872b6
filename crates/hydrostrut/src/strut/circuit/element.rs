//! A branch's restrictions built for stepping: each law with its drop `dp(Q)` and its flow
//! `Q(dp)` (one of them closed-form, the other its inverse by a safeguarded Newton root), and
//! the actuators of the controlled ones (see [`super::restriction`] for the laws).
//!
//! The actuators' states (a proportional valve's damping current, a solenoid's opening) are
//! held in the strut's state, one slot each, so that a built circuit is immutable.

use super::restriction::Restriction;
use crate::error::ConfigError;
use crate::solve::{increasing_root, MonotoneOptions};
use crate::valve::{Valve, ValveMap};

/// The most actuated elements a circuit may hold.
pub const MAX_ACTUATORS: usize = 8;

/// A flow scale for bracketing, m3/s.
const FLOW_SCALE: f64 = 1e-5;
/// A drop scale for bracketing, Pa.
const DROP_SCALE: f64 = 1e4;

/// An element built for stepping.
#[derive(Debug, Clone)]
pub(crate) enum Element {
    /// `dp = k Q |Q| + r Q`.
    Orifice { k: f64, r: f64 },
    /// Piecewise linear through the table.
    Pack { q: Vec<f64>, dp: Vec<f64> },
    /// Flow-defined relief.
    Relief {
        crack_in: f64,
        crack_out: f64,
        r: f64,
    },
    /// `dp = p_s tanh(Q / Q_s)`.
    Seal { p_s: f64, q_s: f64 },
    /// Blocked while the slot is 0 (closed); no drop open.
    ShutOff { slot: usize },
    /// An orifice of area `y a`: `dp = (k Q |Q| + r Q) / y^2`.
    Solenoid { slot: usize, k: f64 },
    /// The strut's proportional valve at the slot's damping current.
    Proportional { slot: usize, valve: Box<Valve> },
    /// In series.
    Series(Vec<Element>),
    /// In parallel.
    Parallel(Vec<Element>),
}

/// What drives an actuator slot.
#[derive(Debug, Clone)]
pub(crate) enum Actuator {
    /// Open (1) below the pull-in current, closed (0) at or above it, instantly.
    ShutOff { control: usize, pull_in_a: f64 },
    /// The opening moves at `rate` per second towards its target.
    Solenoid {
        control: usize,
        pull_in_a: f64,
        rate: f64,
        normally_open: bool,
    },
    /// The damping current with the valve's first-order response.
    Proportional { control: usize, valve: Box<Valve> },
}

impl Actuator {
    /// The command index (0-based) the actuator follows.
    pub fn control(&self) -> usize {
        match self {
            Actuator::ShutOff { control, .. }
            | Actuator::Solenoid { control, .. }
            | Actuator::Proportional { control, .. } => control - 1,
        }
    }

    /// The settled state under a command `i` (A).
    pub fn settled(&self, i: f64) -> f64 {
        match self {
            Actuator::ShutOff { pull_in_a, .. } => f64::from(u8::from(i < *pull_in_a)),
            Actuator::Solenoid {
                pull_in_a,
                normally_open,
                ..
            } => f64::from(u8::from((i < *pull_in_a) == *normally_open)),
            Actuator::Proportional { valve, .. } => valve.damping_current(i),
        }
    }

    /// The state after a step of `dt` (s) from `prev` under the command `i`.
    pub fn advance(&self, prev: f64, i: f64, dt: f64) -> f64 {
        let target = self.settled(i);
        match self {
            Actuator::ShutOff { .. } => target,
            Actuator::Solenoid { rate, .. } => {
                let reach = rate * dt;
                if reach.is_infinite() || (target - prev).abs() <= reach {
                    target
                } else {
                    prev + reach * (target - prev).signum()
                }
            }
            Actuator::Proportional { valve, .. } => valve.response().advance(prev, target, dt),
        }
    }

    /// The largest command, A (a proportional valve's blocking current; twice the pull-in
    /// current of a switched valve).
    pub fn max_current_a(&self) -> f64 {
        match self {
            Actuator::ShutOff { pull_in_a, .. } | Actuator::Solenoid { pull_in_a, .. } => {
                2.0 * pull_in_a
            }
            Actuator::Proportional { valve, .. } => valve.params().max_current_a,
        }
    }
}

/// The orifice coefficient `k = rho / (2 C_d^2 a^2)`, Pa s2/m6.
fn orifice_k(rho: f64, cd: f64, a: f64) -> f64 {
    rho / (2.0 * cd * cd * a * a)
}

/// Builds `r` (in branch `branch`, `at` names it), assigning actuator slots in order.
pub(crate) fn build(
    r: &Restriction,
    at: &str,
    rho: f64,
    area_m2: f64,
    maps: &[ValveMap],
    actuators: &mut Vec<Actuator>,
) -> Result<Element, ConfigError> {
    let slot = |a: Actuator, actuators: &mut Vec<Actuator>| -> Result<usize, ConfigError> {
        if actuators.len() >= MAX_ACTUATORS {
            return Err(ConfigError::Other(format!(
                "{at}: a circuit holds at most {MAX_ACTUATORS} controlled valves"
            )));
        }
        actuators.push(a);
        Ok(actuators.len() - 1)
    };
    Ok(match r {
        Restriction::Orifice {
            area_m2: a,
            discharge_coefficient,
            laminar_pa_s_m3,
        } => Element::Orifice {
            k: orifice_k(rho, *discharge_coefficient, *a),
            r: *laminar_pa_s_m3,
        },
        Restriction::Pack { flow_m3_s, drop_pa } => Element::Pack {
            q: flow_m3_s.clone(),
            dp: drop_pa.clone(),
        },
        Restriction::Relief {
            crack_in_pa,
            crack_out_pa,
            resistance_pa_s_m3,
        } => Element::Relief {
            crack_in: *crack_in_pa,
            crack_out: *crack_out_pa,
            r: *resistance_pa_s_m3,
        },
        Restriction::Seal {
            breakaway_pa,
            smoothing_m3_s,
        } => Element::Seal {
            p_s: *breakaway_pa,
            q_s: *smoothing_m3_s,
        },
        Restriction::ShutOff { control, pull_in_a } => Element::ShutOff {
            slot: slot(
                Actuator::ShutOff {
                    control: *control,
                    pull_in_a: *pull_in_a,
                },
                actuators,
            )?,
        },
        Restriction::Solenoid {
            control,
            pull_in_a,
            switching_time_s,
            normally_open,
            area_m2: a,
            discharge_coefficient,
        } => Element::Solenoid {
            slot: slot(
                Actuator::Solenoid {
                    control: *control,
                    pull_in_a: *pull_in_a,
                    rate: 1.0 / switching_time_s,
                    normally_open: *normally_open,
                },
                actuators,
            )?,
            k: orifice_k(rho, *discharge_coefficient, *a),
        },
        Restriction::Proportional { control, valve } => {
            let map = maps.get(control.wrapping_sub(1)).ok_or_else(|| {
                ConfigError::Other(format!(
                    "{at}: no valve map for the proportional valve on command {control}"
                ))
            })?;
            let valve = Box::new(Valve::new(map.clone(), valve.clone(), area_m2, at)?);
            Element::Proportional {
                slot: slot(
                    Actuator::Proportional {
                        control: *control,
                        valve: valve.clone(),
                    },
                    actuators,
                )?,
                valve,
            }
        }
        Restriction::Series(v) | Restriction::Parallel(v) => {
            let mut built = Vec::with_capacity(v.len());
            for (k, e) in v.iter().enumerate() {
                built.push(build(
                    e,
                    &format!("{at}.{}", k + 1),
                    rho,
                    area_m2,
                    maps,
                    actuators,
                )?);
            }
            if matches!(r, Restriction::Series(_)) {
                Element::Series(built)
            } else {
                Element::Parallel(built)
            }
        }
    })
}

/// The tolerance of a parallel's inverse, the drop at which its flows add up: 1e-13 of the
/// drop or 1e-12 Pa, or a flow residual of 1e-20 m3/s. The absolute 1e-12 Pa ends the search
/// of a root at zero drop whose flows cannot meet the residual in floating point (a flow far
/// below its elements' resolution), which would otherwise bisect toward zero until the
/// evaluation limit.
const PARALLEL_INVERSE: MonotoneOptions = MonotoneOptions {
    xtol: 1e-12,
    rtol: 1e-13,
    ftol: 1e-20,
    max_evaluations: 200,
};

/// The tolerance of a series' inverse, the flow at which its drops add up: 1e-13 of the flow or
/// 1e-24 m3/s (four orders below the parallel's residual), or a drop residual of 1e-6 Pa.
const SERIES_INVERSE: MonotoneOptions = MonotoneOptions {
    xtol: 1e-24,
    rtol: 1e-13,
    ftol: 1e-6,
    max_evaluations: 200,
};

/// The larger of a slope and a tiny positive floor (an infinite conductance's stand-in).
#[inline]
fn floor_slope(s: f64) -> f64 {
    s.max(1e-300)
}

impl Element {
    /// Whether the element passes no flow with the actuators at `act`.
    pub fn blocked(&self, act: &[f64]) -> bool {
        match self {
            Element::ShutOff { slot } | Element::Solenoid { slot, .. } => act[*slot] <= 0.0,
            Element::Proportional { slot, valve } => valve.is_blocked(act[*slot]),
            Element::Series(v) => v.iter().any(|e| e.blocked(act)),
            Element::Parallel(v) => v.iter().all(|e| e.blocked(act)),
            _ => false,
        }
    }

    /// Pressure drop at flow `q`, Pa, and its slope `d dp / dQ`, Pa s/m3 (an open element).
    pub fn drop(&self, q: f64, act: &[f64]) -> (f64, f64) {
        match self {
            Element::Orifice { k, r } => (k * q * q.abs() + r * q, 2.0 * k * q.abs() + r),
            Element::Solenoid { slot, k } => {
                let y2 = act[*slot] * act[*slot];
                (k * q * q.abs() / y2, 2.0 * k * q.abs() / y2)
            }
            Element::Pack { q: qs, dp } => piecewise_linear(qs, dp, q),
            Element::Relief {
                crack_in,
                crack_out,
                r,
            } => {
                if q > 0.0 {
                    (crack_in + r * q, *r)
                } else if q < 0.0 {
                    (-crack_out + r * q, *r)
                } else {
                    (0.0, *r)
                }
            }
            Element::Seal { p_s, q_s } => {
                let t = (q / q_s).tanh();
                (p_s * t, p_s / q_s * (1.0 - t * t))
            }
            Element::ShutOff { .. } => (0.0, 0.0),
            Element::Proportional { slot, valve } => {
                valve.at(act[*slot]).pressure_drop_with_slope(q)
            }
            Element::Series(v) => v.iter().fold((0.0, 0.0), |(d, s), e| {
                let (de, se) = e.drop(q, act);
                (d + de, s + se)
            }),
            Element::Parallel(v) => {
                // the drop at which the open elements' flows add up to q: at most the least
                // drop any one open element would need for the whole flow (a start on the
                // root's side, close to it where one element carries most of the flow)
                let start = v
                    .iter()
                    .filter(|e| {
                        !e.blocked(act) && e.quadratic(act).is_some_and(|(k, r)| k > 0.0 || r > 0.0)
                            || matches!(e, Element::Pack { .. })
                    })
                    .map(|e| e.drop(q, act).0)
                    .fold(f64::NAN, |a: f64, d| if a.abs() <= d.abs() { a } else { d });
                let start = if start.is_finite() { start } else { 0.0 };
                let r = increasing_root(
                    |dp| {
                        let (f, s) = self.flow(dp, act);
                        (f - q, s)
                    },
                    start,
                    DROP_SCALE,
                    PARALLEL_INVERSE,
                );
                match r {
                    Ok(r) => {
                        let (_, s) = self.flow(r.x, act);
                        (r.x, 1.0 / floor_slope(s))
                    }
                    Err(crate::solve::MonotoneError::MaxEvaluations(r)) => {
                        // the flows cannot match q more closely in floating point (a flow
                        // far below its elements' resolution): the drop found, its slope
                        let (_, s) = self.flow(r.x, act);
                        (r.x, 1.0 / floor_slope(s))
                    }
                    Err(_) => (f64::NAN, f64::NAN),
                }
            }
        }
    }

    /// The element's law as `dp = k Q |Q| + r Q` when it has that form (orifices, open
    /// solenoids and shut-off valves, and series of them): `(k, r)`.
    #[inline]
    fn quadratic(&self, act: &[f64]) -> Option<(f64, f64)> {
        match self {
            Element::Orifice { k, r } => Some((*k, *r)),
            Element::Solenoid { slot, k } => Some((k / (act[*slot] * act[*slot]), 0.0)),
            Element::ShutOff { .. } => Some((0.0, 0.0)),
            Element::Series(v) => v.iter().try_fold((0.0, 0.0), |(k, r), e| {
                e.quadratic(act).map(|(ke, re)| (k + ke, r + re))
            }),
            _ => None,
        }
    }

    /// Flow at drop `dp`, m3/s, and its slope `dQ / d dp`, m3/(s Pa) (an open element).
    pub fn flow(&self, dp: f64, act: &[f64]) -> (f64, f64) {
        if let Element::Series(_) = self {
            // a series of orifices is one orifice: its flow in closed form
            if let Some((k, r)) = self.quadratic(act) {
                if k > 0.0 || r > 0.0 {
                    return orifice_flow(k, r, dp);
                }
            }
        }
        match self {
            Element::Orifice { k, r } => orifice_flow(*k, *r, dp),
            Element::Solenoid { slot, k } => {
                let y = act[*slot];
                orifice_flow(k / (y * y), 0.0, dp)
            }
            Element::Pack { q, dp: d } => piecewise_linear(d, q, dp),
            Element::Relief {
                crack_in,
                crack_out,
                r,
            } => {
                if dp > *crack_in {
                    ((dp - crack_in) / r, 1.0 / r)
                } else if dp < -crack_out {
                    ((dp + crack_out) / r, 1.0 / r)
                } else {
                    (0.0, 0.0)
                }
            }
            Element::Parallel(v) => {
                v.iter()
                    .filter(|e| !e.blocked(act))
                    .fold((0.0, 0.0), |(f, s), e| {
                        let (fe, se) = e.flow(dp, act);
                        (f + fe, s + se)
                    })
            }
            _ => {
                // the flow at which the drop is dp
                let r = increasing_root(
                    |q| {
                        let (d, s) = self.drop(q, act);
                        (d - dp, s)
                    },
                    0.0,
                    FLOW_SCALE,
                    SERIES_INVERSE,
                );
                match r {
                    Ok(r) | Err(crate::solve::MonotoneError::MaxEvaluations(r)) => {
                        let (_, s) = self.drop(r.x, act);
                        (r.x, 1.0 / floor_slope(s))
                    }
                    Err(_) => (f64::NAN, f64::NAN),
                }
            }
        }
    }
}

/// The piecewise-linear `y(x)` through the nodes `(xs, ys)` (`xs` increasing), extended by its
/// end segments, with its slope; taken from the segment's nearer node, so that it is exact at
/// every node and keeps its relative precision near a node at zero (a pack's `(0, 0)`: a flow of
/// 1e-20 m3/s gives a drop of 1e-20 times the slope, not the rounding of the segment's far end).
#[inline]
fn piecewise_linear(xs: &[f64], ys: &[f64], x: f64) -> (f64, f64) {
    let n = xs.len();
    let j = xs.partition_point(|&t| t <= x).clamp(1, n - 1);
    let s = (ys[j] - ys[j - 1]) / (xs[j] - xs[j - 1]);
    let k = if (x - xs[j - 1]).abs() <= (xs[j] - x).abs() {
        j - 1
    } else {
        j
    };
    (ys[k] + s * (x - xs[k]), s)
}

/// The orifice's flow at drop `dp`: the root of `k Q |Q| + r Q = dp`, with its slope.
#[inline]
fn orifice_flow(k: f64, r: f64, dp: f64) -> (f64, f64) {
    let a = dp.abs();
    if a == 0.0 {
        return (0.0, 1.0 / floor_slope(r));
    }
    let q = if k > 0.0 {
        // the stable form of (-r + sqrt(r^2 + 4 k a)) / (2 k)
        2.0 * a / (r + (r * r + 4.0 * k * a).sqrt())
    } else {
        a / r
    };
    let q = q.copysign(dp);
    (q, 1.0 / floor_slope(2.0 * k * q.abs() + r))
}

#[cfg(all(test, feature = "io"))]
#[path = "element_tests.rs"]
mod tests;
