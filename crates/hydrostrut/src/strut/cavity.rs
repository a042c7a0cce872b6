//! Cavitation: the oil column separates where the strut pressure would fall below the oil's
//! cavitation (gas-release) pressure `p_c`.
//!
//! ```text
//! p_strut = p_c                    while the cavity is open (V_c > 0)
//! P_i + dp_Vi(Q_i) = p_c           each open valve passes the flow that pressure drives
//! V_c = sum_i V_rec,i + V_stored - V_displaced >= 0                  (oil conservation)
//! ```
//!
//! In rebound the piston draws oil faster than the valves let it out of the accumulators: the
//! strut pressure stops at `p_c` (the force at `-A (p_c - p_atm)` plus friction), each
//! accumulator delivers the flow its valve passes under `p_c - P_i` (the valve map inverted
//! along the flow), and the rest of the swept volume is a cavity. The accumulators' oil is the
//! trapezoidal integral of those flows; when the piston returns it closes the cavity first, and
//! the column rejoins when the cavity volume reaches zero. With every valve blocked the
//! strut-side oil decompresses to `p_c` and the cavity takes the rest.
//!
//! Energy: the rod's work at `p_c` against the atmosphere is stored as `(p_atm - p_c) V_c` and
//! returned as the cavity closes; the valves dissipate `(P_i - p_c) |Q_i|` meanwhile. Vapour
//! cavitation proper (mineral oil's vapour pressure is below 100 Pa at 40 C) and the release of
//! dissolved air (a few kPa) are lumped into the one pressure `p_c`; the dissolution lag of air
//! is not modelled (the cavity closes as it opened).

use super::branch::{Branch, BranchState};
use crate::accumulator::{AdvanceError, GasState, Prepared};
use crate::solve::{brent, BrentOptions};
use crate::valve::ValveSlice;

/// The flow (m3/s, positive into the accumulator) at which the valve's drop is `dp_pa`: the
/// valve's characteristic inverted along the flow (it rises with the flow).
pub(crate) fn flow_at_drop(s: &ValveSlice<'_>, dp_pa: f64, area_m2: f64) -> f64 {
    let f = |q: f64| s.pressure_drop(q) - dp_pa;
    let f0 = f(0.0);
    if f0 == 0.0 || !f0.is_finite() {
        return 0.0;
    }
    // expand away from zero flow towards the sign of the drop until the bracket holds
    let dir = if f0 > 0.0 { -1.0 } else { 1.0 };
    let mut step = area_m2 * 0.01;
    let mut far = dir * step;
    for _ in 0..200 {
        let v = f(far);
        if v.is_nan() {
            return 0.0;
        }
        if (v > 0.0) != (f0 > 0.0) || v == 0.0 {
            break;
        }
        step *= 2.0;
        far = dir * step;
    }
    let (a, b) = if far < 0.0 { (far, 0.0) } else { (0.0, far) };
    match brent(
        f,
        a,
        b,
        BrentOptions {
            xtol: 1e-15,
            rtol: 1e-13,
            ..BrentOptions::default()
        },
    ) {
        Ok(r) => r.x,
        Err(crate::solve::BrentError::MaxIterations(r)) => r.x,
        Err(_) => 0.0,
    }
}

/// One open branch while the strut sits at `p_c`: its end gas state, the oil it has received in
/// total, its end flow and its valve drop. The received oil solves
/// `V_rec = V_rec,n + dt (Q_n + Q(P(V_rec))) / 2` with `Q(P)` the flow at the drop `p_c - P`
/// (a function increasing in `V_rec` with slope at least 1, so the root is unique).
#[allow(clippy::too_many_arguments)]
pub(crate) fn cavitating_branch(
    b: &Branch,
    prev: &BranchState,
    prep: &Prepared,
    slice: &ValveSlice<'_>,
    dt: f64,
    p_cav_pa: f64,
    p_atm: f64,
    area_m2: f64,
) -> Result<(GasState, f64, f64, f64), AdvanceError> {
    let r0 = prev.oil_received_m3;
    let q0 = prev.flow_m3_s;
    let mut failed: Option<AdvanceError> = None;
    let mut flow_of = |r: f64| -> Option<(GasState, f64)> {
        match b.spring.finish(prep, r, p_atm) {
            Ok(g) => Some((g, flow_at_drop(slice, p_cav_pa - g.pressure_pa, area_m2))),
            Err(e) => {
                failed = Some(e);
                None
            }
        }
    };
    let g = |r: f64, fl: &mut dyn FnMut(f64) -> Option<(GasState, f64)>| -> f64 {
        match fl(r) {
            Some((_, q)) => r - r0 - 0.5 * dt * (q0 + q),
            None => f64::NAN,
        }
    };
    // bracket: the residual at r0 and one trapezoid step away from it
    let at0 = g(r0, &mut flow_of);
    if at0.is_nan() {
        return Err(failed.unwrap_or(AdvanceError::NotFinite {
            quantity: "cavitating accumulator",
            value: f64::NAN,
        }));
    }
    let mut other = r0 - at0;
    let mut width = at0.abs().max(1e-15);
    let mut g_other = g(other, &mut flow_of);
    for _ in 0..60 {
        if g_other.is_nan() || (g_other > 0.0) != (at0 > 0.0) || g_other == 0.0 {
            break;
        }
        width *= 2.0;
        other = r0 - at0.signum() * width;
        g_other = g(other, &mut flow_of);
    }
    if g_other.is_nan() {
        return Err(failed.unwrap_or(AdvanceError::NotFinite {
            quantity: "cavitating accumulator",
            value: f64::NAN,
        }));
    }
    let (lo, hi) = if other < r0 { (other, r0) } else { (r0, other) };
    let r = if at0 == 0.0 {
        r0
    } else {
        match brent(
            |r| g(r, &mut flow_of),
            lo,
            hi,
            BrentOptions {
                xtol: 1e-18,
                rtol: 1e-14,
                ..BrentOptions::default()
            },
        ) {
            Ok(root) => root.x,
            Err(crate::solve::BrentError::MaxIterations(root)) => root.x,
            Err(_) => {
                return Err(failed.unwrap_or(AdvanceError::NoConvergence {
                    residual_m3: at0,
                    iterations: 0,
                }))
            }
        }
    };
    let (gas, q) = flow_of(r).ok_or(failed.unwrap_or(AdvanceError::NotFinite {
        quantity: "cavitating accumulator",
        value: r,
    }))?;
    Ok((gas, r, q, p_cav_pa - gas.pressure_pa))
}

/// The strut-side column with every valve blocked: from the pressure `p_n`, the oil held
/// compressed `V_s,n` and the cavity `V_c,n` at the start of the step, and the volume the
/// piston pushes in this step `dV` (m3), the end pressure, held volume and cavity. The
/// reference `p_ref = p_n - V_s,n / kappa` is the pressure at which the column was shut in.
pub(crate) fn locked_column(
    p_n: f64,
    stored_n: f64,
    cavity_n: f64,
    dv: f64,
    kappa: f64,
    p_cav_pa: f64,
) -> (f64, f64, f64) {
    let p_ref = p_n - stored_n / kappa;
    let net = stored_n - cavity_n + dv;
    let p_raw = p_ref + net / kappa;
    if p_raw >= p_cav_pa {
        (p_raw, net, 0.0)
    } else {
        let stored = kappa * (p_cav_pa - p_ref);
        (p_cav_pa, stored, stored - net)
    }
}

/// The energy the strut-side oil holds beyond the accumulators' (J): the column shut in at
/// `p_ref` and compressed by `V_s`, `(p_ref - p_atm) V_s + V_s^2 / (2 kappa)` (its work at the
/// strut pressure since it was shut in), and the cavity's `(p_atm - p_c) V_c`.
pub(crate) fn strut_side_energy(
    p_strut: f64,
    stored: f64,
    cavity: f64,
    kappa: f64,
    p_atm: f64,
    p_cav_pa: f64,
) -> f64 {
    let p_ref = p_strut - stored / kappa;
    (p_ref - p_atm) * stored + 0.5 * stored * stored / kappa + (p_atm - p_cav_pa) * cavity
}

/// The energy a column shut in at `p_ref` and compressed by `V_s` (m3) loses when a valve
/// opens onto an accumulator at `P` (Pa): `V_s^2 / (2 kappa) + (p_ref - P) V_s`, J, what the
/// column held beyond the work `(P - p_atm) V_s` the accumulator receives with the oil.
pub(crate) fn release_energy(p_strut: f64, stored: f64, kappa: f64, p_acc: f64) -> f64 {
    let p_ref = p_strut - stored / kappa;
    0.5 * stored * stored / kappa + (p_ref - p_acc) * stored
}
