//! The surface through the (transformed) valve data that the map tabulates: the paper's
//! thin-plate spline, or a shape-preserving tensor PCHIP (the default).
//!
//! Thin-plate spline (the paper, Section 3.3): `y(v, i) = tps(v, i) - tps(0, i)` through all
//! points `(v_k, i_k, T(dp_k))`. Smooth, but on a pressure-compensated valve's data it does not
//! keep the drop rising with the current between the current lines.
//!
//! Tensor PCHIP (`pchip`): along each measured current line `i_j`, the Fritsch-Carlson PCHIP of
//! `T(dp)` in velocity, `g_j(v) - g_j(0)` (tangent continuation beyond the line's measured
//! velocities); across the lines, at each velocity, the PCHIP of those values in current. PCHIP
//! preserves the monotonicity of its data, so data whose drop falls with velocity and rises with
//! current (in magnitude, `-sign(v) dp`) give a map that does so everywhere between them (Fritsch
//! & Carlson 1980). Where a line's tangent continuation would fall below the line of the next
//! lower current (beyond what the bench measured at high current), it is raised to it: the map
//! never has less damping at more current.

use super::transform::MapTransform;
use crate::interp::{Pchip, ThinPlateSpline};

/// How the map interpolates between the data, as the configuration names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum MapMethod {
    /// Tensor PCHIP: monotone in velocity and in current wherever the data are.
    Pchip,
    /// The paper's thin-plate spline through all points.
    ThinPlate,
}

crate::choice_parameter!(MapMethod, ["pchip", "thin_plate"]);

/// One current line of the data: the PCHIP of the transformed drop in velocity.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Line {
    current_a: f64,
    pchip: Pchip,
    at_zero: f64,
}

impl Line {
    /// `g(v) - g(0)`; beyond the knots the pressure drop continues along its tangent (linear in
    /// the drop, as the map does beyond all data).
    fn eval(&self, v: f64, t: MapTransform) -> f64 {
        let k = self.pchip.knots();
        let (lo, hi) = (k[0], k[k.len() - 1]);
        let g = if v < lo || v > hi {
            let (end, edge) = if v < lo { (0, lo) } else { (k.len() - 1, hi) };
            let (p, dpdy) = t.inverse(self.pchip.values()[end]);
            t.forward(p + dpdy * self.pchip.slopes()[end] * (v - edge))
        } else {
            self.pchip.eval(v)
        };
        g - self.at_zero
    }
}

/// The interpolating surface `y(v, i)` in the transformed coordinate, zero at zero velocity.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Surface {
    /// The paper's thin-plate spline.
    ThinPlate(ThinPlateSpline),
    /// Tensor PCHIP over the current lines (increasing current), in the transform's coordinate.
    Pchip(Vec<Line>, MapTransform),
}

impl Surface {
    /// The surface of `method` through `(v_k, i_k, T(dp_k))`; errors are messages without the
    /// source (the caller adds it).
    pub(crate) fn fit(
        method: MapMethod,
        v: &[f64],
        i: &[f64],
        dp: &[f64],
        transform: MapTransform,
        line_of_row: impl Fn(usize) -> usize,
    ) -> Result<Self, String> {
        let values: Vec<f64> = dp.iter().map(|&d| transform.forward(d)).collect();
        let mut currents: Vec<f64> = i.to_vec();
        currents.sort_by(|a, b| a.total_cmp(b));
        currents.dedup();
        if currents.len() < 2 {
            return Err(format!(
                "every point is at {} A: a map needs data at two currents at least",
                currents.first().copied().unwrap_or(f64::NAN)
            ));
        }
        match method {
            MapMethod::ThinPlate => {
                let points: Vec<[f64; 2]> = v.iter().zip(i).map(|(&a, &b)| [a, b]).collect();
                ThinPlateSpline::fit(&points, &values)
                    .map(Surface::ThinPlate)
                    .map_err(|e| match e {
                        crate::interp::tps::TpsError::Duplicate(a, b) => format!(
                            "rows {} and {} hold the same (velocity, current) point",
                            line_of_row(a),
                            line_of_row(b)
                        ),
                        other => other.to_string(),
                    })
            }
            MapMethod::Pchip => {
                let mut lines = Vec::new();
                for &c in &currents {
                    let mut pts: Vec<(f64, f64, usize)> = (0..v.len())
                        .filter(|&k| i[k] == c)
                        .map(|k| (v[k], values[k], k))
                        .collect();
                    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                    if let Some(w) = pts.windows(2).find(|w| w[0].0 == w[1].0) {
                        return Err(format!(
                            "rows {} and {} hold the same (velocity, current) point",
                            line_of_row(w[0].2),
                            line_of_row(w[1].2)
                        ));
                    }
                    if pts.len() < 2 {
                        return Err(format!(
                            "the current line {c} A has {} point: the pchip method needs two or more on every current (or map_method = \"thin_plate\")",
                            pts.len()
                        ));
                    }
                    let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
                    let y: Vec<f64> = pts.iter().map(|p| p.1).collect();
                    let pchip = Pchip::new(&x, &y).map_err(|e| e.to_string())?;
                    let mut line = Line {
                        current_a: c,
                        pchip,
                        at_zero: 0.0,
                    };
                    line.at_zero = line.eval(0.0, transform);
                    lines.push(line);
                }
                Ok(Surface::Pchip(lines, transform))
            }
        }
    }

    /// `y(v, i)`, `i` within the data's current range.
    pub(crate) fn eval(&self, v: f64, i: f64) -> f64 {
        match self {
            Surface::ThinPlate(t) => t.eval(v, i) - t.eval(0.0, i),
            Surface::Pchip(lines, t) => {
                let mut across: Vec<f64> = Vec::with_capacity(lines.len());
                for l in lines {
                    let g = l.eval(v, *t);
                    // never less damping at more current (compression y > 0, rebound y < 0)
                    let g = match across.last() {
                        Some(&prev) if v < 0.0 => g.max(prev),
                        Some(&prev) if v > 0.0 => g.min(prev),
                        _ => g,
                    };
                    across.push(g);
                }
                let c: Vec<f64> = lines.iter().map(|l| l.current_a).collect();
                match Pchip::new(&c, &across) {
                    Ok(p) => p.eval(i),
                    Err(_) => f64::NAN,
                }
            }
        }
    }

    /// `[y, dy/dv, dy/di, d2y/dv di]` at a table node (`i` within `i_range`): analytic for the
    /// spline, central differences (one-sided at the current range's ends) for PCHIP.
    pub(crate) fn node(&self, v: f64, i: f64, v_span: f64, i_range: (f64, f64)) -> [f64; 4] {
        let hc = 1e-4 * (i_range.1 - i_range.0).max(1e-3);
        match self {
            Surface::ThinPlate(tps) => {
                let g = tps.gradient(v, i);
                let g0 = tps.gradient(0.0, i);
                let cross = (tps.gradient(v, i + hc)[0] - tps.gradient(v, i - hc)[0]) / (2.0 * hc);
                [tps.eval(v, i) - tps.eval(0.0, i), g[0], g[1] - g0[1], cross]
            }
            Surface::Pchip(..) => {
                let hv = 1e-6 * v_span.max(1e-6);
                let (ia, ib) = ((i - hc).max(i_range.0), (i + hc).min(i_range.1));
                let dv = |i: f64| (self.eval(v + hv, i) - self.eval(v - hv, i)) / (2.0 * hv);
                let di = (self.eval(v, ib) - self.eval(v, ia)) / (ib - ia);
                let dvi = (dv(ib) - dv(ia)) / (ib - ia);
                [self.eval(v, i), dv(i), di, dvi]
            }
        }
    }
}

impl Surface {
    /// Whether the map continues each current line beyond its own measured velocities (PCHIP)
    /// rather than along the tangent of the interpolated edge (spline).
    pub(crate) fn continues_lines(&self) -> bool {
        matches!(self, Surface::Pchip(..))
    }
}
