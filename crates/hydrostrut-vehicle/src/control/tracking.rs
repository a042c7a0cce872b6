//! Force tracking: the damping currents that make a demanded damping force at the measured
//! velocity, by inverting the valve map along its current axis.
//!
//! The strut's damping force is `F_d = -A dp(v_e, i_d)` with `v_e` the velocity equivalent to
//! a valve's flow; with both valves open the flow is taken as split evenly (`v_e = v / 2`,
//! exact for equal valves at equal accumulator pressures). A semi-active valve can only
//! dissipate and only between its softest and hardest curves: a demand that would push
//! (`F v <= 0`) gets the low current, one beyond the range the nearer end. In between, the
//! drop rises with the current at every velocity (the map is checked for it at load time), so
//! Brent's method finds the one current.

use crate::valves::Valves;
use hydrostrut::solve::{brent, BrentOptions};
use hydrostrut::valve::ValveMap;

/// The damping current in `[low, high]` at which `map` gives the drop `dp_pa` at velocity
/// `v_m_s` (the nearer end when out of reach).
pub fn invert(map: &ValveMap, v_m_s: f64, dp_pa: f64, low: f64, high: f64) -> f64 {
    // the drop has the sign of -v; only a demand of that sign can be met
    let push = dp_pa * -v_m_s;
    if push.is_nan() || push <= 0.0 {
        return low;
    }
    let target = dp_pa.abs();
    let g = |i: f64| map.pressure_drop(v_m_s, i).abs() - target;
    let (g_lo, g_hi) = (g(low), g(high));
    if g_lo >= 0.0 {
        return low;
    }
    if g_hi <= 0.0 {
        return high;
    }
    let opt = BrentOptions {
        xtol: 1e-6,
        max_iter: 60,
        ..BrentOptions::default()
    };
    match brent(g, low, high, opt) {
        Ok(root) => root.x,
        Err(_) => low,
    }
}

/// The damping currents of the open valves of `strut` for the damping force `force_n` at
/// strut velocity `v_m_s`, within `[low, high]`.
pub fn track<V: Valves + ?Sized>(
    strut: &V,
    force_n: f64,
    v_m_s: f64,
    open: [bool; 2],
    low: f64,
    high: f64,
) -> [f64; 2] {
    let n = (0..strut.valves()).filter(|&k| open[k]).count();
    let mut out = [low; 2];
    if n == 0 {
        return out;
    }
    let v_e = v_m_s / n as f64;
    let dp = -force_n / strut.area_m2();
    for k in 0..strut.valves() {
        if open[k] {
            out[k] = invert(strut.map(k), v_e, dp, low, high);
        }
    }
    out
}
