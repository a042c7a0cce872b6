//! Spring and damping characteristics of any strut in any of its states, about the position
//! where it carries a load: what the seed's Figures 21 and 22 compare across the 4S4CVD, the
//! 4S4 and the baseline damper.
//!
//! - Spring (Figure 21): the force at rest (every branch the state opens in equilibrium at
//!   ambient temperature) against the displacement from the static position; its rate there by
//!   a central difference over +-1 mm.
//! - Damping (Figure 22), steady: at the static position, the strut started at velocity `v`
//!   with the accumulators at their static pressures (the flow split of the held pressures),
//!   `F_d(v) = F(v) - F(0) - F_f(v) = -A (p_strut(v) - p_strut(0))`: the restrictions' total
//!   drop at the piston flow, what the seed reads from the valves' drop; the column's
//!   separation at `p_c` (the rebound plateau) included.
//! - Damping over a sine: amplitude `a` about the static position at frequency `f`, three
//!   periods, the last recorded; the step output `damping_force_n` (its power is the
//!   restrictions' dissipation, `sum dp_i Q_i`), read at a velocity as the mean of the two
//!   passes of the period through it. Where the gas springs of two open branches lag each other
//!   this adds their circulation's hysteresis, so the steady curve is the characteristic and the
//!   sine its check.

use super::CharacteriseError;
use hydrostrut::strut::{StepOutput, Strut, StrutInput, StrutModel};

/// A strut state: the physical commands that select it.
#[derive(Debug, Clone, PartialEq)]
pub struct StrutState {
    /// The state's name (`soft, 0 A`).
    pub name: String,
    /// Commands (`current_1_a`, `current_2_a`), A.
    pub commands: [f64; 2],
}

fn at_rest(strut: &Strut, x: f64, c: [f64; 2]) -> Result<StepOutput, hydrostrut::StepError> {
    let input = StrutInput {
        displacement_m: x,
        velocity_m_s: 0.0,
        current_1_a: c[0],
        current_2_a: c[1],
    };
    Ok(strut.start(0.0, &input)?.1)
}

fn step_error(what: &str, error: hydrostrut::StepError) -> CharacteriseError {
    CharacteriseError::Step {
        what: what.to_string(),
        error,
    }
}

/// The displacement (m) at which `strut` in state `c` carries `load_n` (N, positive) at rest,
/// searched in `[-0.3, 0.3]` m by bisection on the static force.
pub fn static_position(strut: &Strut, c: [f64; 2], load_n: f64) -> Result<f64, CharacteriseError> {
    // the force rises (less negative) with extension; errors (bottoming) read as compressed
    let f = |x: f64| at_rest(strut, x, c).map_or(f64::NEG_INFINITY, |o| o.force_n + load_n);
    let (mut lo, mut hi) = (-0.3, 0.3);
    // the lowest point the gas still covers
    while f(lo) == f64::NEG_INFINITY && lo < hi - 1e-6 {
        lo = 0.5 * (lo + hi);
    }
    if !(f(lo) <= 0.0 && f(hi) >= 0.0) {
        return Err(step_error(
            &format!("static position under {load_n} N"),
            hydrostrut::StepError::NoConvergence {
                time_s: 0.0,
                what: "static position (no displacement in -0.3..0.3 m carries the load)",
                iterations: 0,
                residual: f(lo),
            },
        ));
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// The force at rest at `x0 + dx` for each `dx` (m): `(dx, F)` for every point the gas covers.
pub fn spring_about(strut: &Strut, c: [f64; 2], x0: f64, dx: &[f64]) -> Vec<(f64, f64)> {
    dx.iter()
        .filter_map(|&d| at_rest(strut, x0 + d, c).ok().map(|o| (d, o.force_n)))
        .collect()
}

/// The spring rate at rest at `x0`, N/m: `(F(x0 + 1 mm) - F(x0 - 1 mm)) / 2 mm`.
pub fn rate_at(strut: &Strut, c: [f64; 2], x0: f64) -> Result<f64, CharacteriseError> {
    let h = 1e-3;
    let f = |x: f64| at_rest(strut, x, c).map(|o| o.force_n);
    let (a, b) = (
        f(x0 + h).map_err(|e| step_error("spring rate", e))?,
        f(x0 - h).map_err(|e| step_error("spring rate", e))?,
    );
    Ok((a - b) / (2.0 * h))
}

/// The steady damping force at velocity `v` (m/s) at displacement `x0` in state `c`, N.
pub fn damping_steady(
    strut: &Strut,
    c: [f64; 2],
    x0: f64,
    v: f64,
) -> Result<f64, CharacteriseError> {
    let at = |v: f64| {
        let input = StrutInput {
            displacement_m: x0,
            velocity_m_s: v,
            current_1_a: c[0],
            current_2_a: c[1],
        };
        strut
            .start(0.0, &input)
            .map(|(_, o)| o.force_n - o.friction_n)
            .map_err(|e| step_error(&format!("steady damping at {v} m/s"), e))
    };
    Ok(at(v)? - at(0.0)?)
}

/// The last of three periods of a sine of amplitude `a` (m) and frequency `f` (Hz) about `x0`
/// in state `c`, compression first, in steps of `dt` (s): each step's velocity and damping
/// force.
pub fn damping_sine(
    strut: &Strut,
    c: [f64; 2],
    x0: f64,
    a: f64,
    f: f64,
    dt: f64,
) -> Result<Vec<(f64, f64)>, CharacteriseError> {
    let w = 2.0 * std::f64::consts::PI * f;
    let input = |t: f64| StrutInput {
        displacement_m: x0 - a * (w * t).sin(),
        velocity_m_s: -a * w * (w * t).cos(),
        current_1_a: c[0],
        current_2_a: c[1],
    };
    let what = format!("damping sine {a} m at {f} Hz");
    let (mut s, _) = strut
        .start(0.0, &input(0.0))
        .map_err(|e| step_error(&what, e))?;
    let period = (1.0 / (f * dt)).round() as usize;
    let mut out = Vec::with_capacity(period);
    for k in 1..=3 * period {
        let o = strut
            .step(&mut s, dt, &input(k as f64 * dt))
            .map_err(|e| step_error(&what, e))?;
        if k > 2 * period {
            out.push((o.velocity_m_s, o.damping_force_n));
        }
    }
    Ok(out)
}

/// The damping force at velocity `v` (m/s) on a recorded period: the mean of the forces where
/// the period passes through `v` (linear between samples); `None` if it never does.
pub fn damping_at(period: &[(f64, f64)], v: f64) -> Option<f64> {
    let mut sum = 0.0;
    let mut n = 0;
    for w in period.windows(2) {
        let ((v0, f0), (v1, f1)) = (w[0], w[1]);
        if (v0 - v) * (v1 - v) <= 0.0 && v0 != v1 {
            sum += f0 + (f1 - f0) * (v - v0) / (v1 - v0);
            n += 1;
        }
    }
    (n > 0).then(|| sum / n as f64)
}
