//! What the characterisation data say about themselves, before any interpolation: points at
//! the same velocity whose drop falls as the current rises (less damping at more current, in
//! the measurements), and points the interpolated map does not reproduce.
//!
//! A map that is corrected to rise with the current (`map_method = "pchip"`) departs from the
//! data there; the user should know both facts in the data's own terms (rows, currents, drops),
//! not only the corrected interpolant's small residual.

use super::ValveMap;
use crate::table::Origin;

/// A map is said to reproduce a data point within 1 % of its drop or 1 kPa.
const REPRODUCED_REL: f64 = 1e-2;
const REPRODUCED_ABS_PA: f64 = 1e3;

/// The findings on data `v` (m/s), `i` (A), `dp` (Pa) of `origin`, one message each (at most a
/// few of each kind, with the count of the rest), for the map built from them.
pub(crate) fn findings(
    origin: &Origin<'_>,
    v: &[f64],
    i: &[f64],
    dp: &[f64],
    map: &ValveMap,
) -> Vec<String> {
    let mut out = Vec::new();
    // inversions: for each point, the point at the same velocity and the next higher current
    let mut inversions = Vec::new();
    for a in 0..v.len() {
        let next = (0..v.len())
            .filter(|&b| (v[b] - v[a]).abs() <= 1e-9 * v[a].abs().max(1.0) && i[b] > i[a])
            .min_by(|&x, &y| i[x].total_cmp(&i[y]));
        if let Some(b) = next {
            if dp[b].abs() < dp[a].abs() {
                inversions.push((a, b));
            }
        }
    }
    for &(a, b) in inversions.iter().take(3) {
        out.push(format!(
            "{}: the data have less damping at more current: at v = {} m/s the drop is {:.4e} Pa at {} A (row {}) but {:.4e} Pa at {} A (row {}); are two currents' labels swapped?",
            origin.source,
            v[a],
            dp[a],
            i[a],
            origin.line(a),
            dp[b],
            i[b],
            origin.line(b)
        ));
    }
    if inversions.len() > 3 {
        out.push(format!(
            "{}: {} more pairs of data points with less damping at more current",
            origin.source,
            inversions.len() - 3
        ));
    }
    // departures: points the map does not reproduce
    let departs: Vec<(usize, f64)> = (0..v.len())
        .filter_map(|k| {
            let m = map.pressure_drop(v[k], i[k]);
            let tol = REPRODUCED_REL * dp[k].abs() + REPRODUCED_ABS_PA;
            ((m - dp[k]).abs() > tol).then_some((k, m))
        })
        .collect();
    for &(k, m) in departs.iter().take(3) {
        out.push(format!(
            "{}: the map departs from the data point of row {} (v = {} m/s, {} A): {m:.4e} Pa against the measured {:.4e} Pa",
            origin.source,
            origin.line(k),
            v[k],
            i[k],
            dp[k]
        ));
    }
    if departs.len() > 3 {
        out.push(format!(
            "{}: the map departs from {} more data points by more than 1 % + 1 kPa",
            origin.source,
            departs.len() - 3
        ));
    }
    out
}
