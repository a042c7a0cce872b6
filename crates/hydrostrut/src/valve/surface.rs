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
        self.column(v).eval(i)
    }

    /// The surface at one velocity `v` (m/s), for evaluations at many currents: for PCHIP the
    /// lines are evaluated and the PCHIP across them built once (the work of an evaluation but
    /// its last look-up).
    pub(crate) fn column(&self, v: f64) -> Column<'_> {
        match self {
            Surface::ThinPlate(t) => Column::ThinPlate(t, v),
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
                Column::Pchip(Pchip::new(&c, &across).ok())
            }
        }
    }

    /// `[y, dy/dv, dy/di, d2y/dv di]` at a table node (`i` within `i_range`): analytic for the
    /// spline, central differences (one-sided at the current range's ends) for PCHIP.
    pub(crate) fn node(&self, v: f64, i: f64, v_span: f64, i_range: (f64, f64)) -> [f64; 4] {
        self.nodes_at(v, v_span, i_range).node(i)
    }

    /// The table nodes at velocity `v` (m/s), for every current of a column of the table: the
    /// same numbers as [`Surface::node`], with the three velocities' columns built once.
    pub(crate) fn nodes_at(&self, v: f64, v_span: f64, i_range: (f64, f64)) -> NodeColumn<'_> {
        let hc = 1e-4 * (i_range.1 - i_range.0).max(1e-3);
        match self {
            Surface::ThinPlate(tps) => NodeColumn::ThinPlate { tps, v, hc },
            Surface::Pchip(..) => {
                let hv = 1e-6 * v_span.max(1e-6);
                NodeColumn::Pchip {
                    columns: Box::new([self.column(v), self.column(v + hv), self.column(v - hv)]),
                    hv,
                    hc,
                    i_range,
                }
            }
        }
    }
}

/// The surface at one velocity, from [`Surface::column`].
pub(crate) enum Column<'a> {
    /// The spline and the velocity.
    ThinPlate(&'a ThinPlateSpline, f64),
    /// The PCHIP across the current lines at the velocity (`None`: the lines' values at it
    /// admit none, and every evaluation is not a number).
    Pchip(Option<Pchip>),
}

impl Column<'_> {
    /// `y(v, i)` at the column's velocity.
    pub(crate) fn eval(&self, i: f64) -> f64 {
        match self {
            Column::ThinPlate(t, v) => t.eval(*v, i) - t.eval(0.0, i),
            Column::Pchip(Some(p)) => p.eval(i),
            Column::Pchip(None) => f64::NAN,
        }
    }
}

/// The table nodes at one velocity, from [`Surface::nodes_at`]; `hc` is the current step of
/// the differences, A.
pub(crate) enum NodeColumn<'a> {
    /// The spline at velocity `v`, m/s: its gradient is analytic.
    ThinPlate {
        tps: &'a ThinPlateSpline,
        v: f64,
        hc: f64,
    },
    /// The columns at `v`, `v + hv` and `v - hv` (m/s) and the current range, A.
    Pchip {
        columns: Box<[Column<'a>; 3]>,
        hv: f64,
        hc: f64,
        i_range: (f64, f64),
    },
}

impl NodeColumn<'_> {
    /// `[y, dy/dv, dy/di, d2y/dv di]` at current `i` (A).
    pub(crate) fn node(&self, i: f64) -> [f64; 4] {
        match self {
            &NodeColumn::ThinPlate { tps, v, hc } => {
                let g = tps.gradient(v, i);
                let g0 = tps.gradient(0.0, i);
                let cross = (tps.gradient(v, i + hc)[0] - tps.gradient(v, i - hc)[0]) / (2.0 * hc);
                [tps.eval(v, i) - tps.eval(0.0, i), g[0], g[1] - g0[1], cross]
            }
            NodeColumn::Pchip {
                columns,
                hv,
                hc,
                i_range,
            } => {
                let [c, up, down] = &**columns;
                let (ia, ib) = ((i - hc).max(i_range.0), (i + hc).min(i_range.1));
                let dv = |i: f64| (up.eval(i) - down.eval(i)) / (2.0 * hv);
                let di = (c.eval(ib) - c.eval(ia)) / (ib - ia);
                let dvi = (dv(ib) - dv(ia)) / (ib - ia);
                [c.eval(i), dv(i), di, dvi]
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A pressure-compensated valve's shape in the transform's coordinate: three current lines
    /// of five velocities, the drop rising with current and lock-up above the last.
    fn data() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let (mut v, mut i, mut dp) = (Vec::new(), Vec::new(), Vec::new());
        for (k, &c) in [0.0, 0.6, 1.2].iter().enumerate() {
            for &x in &[-0.5, -0.2, -0.05, 0.1, 0.4] {
                v.push(x);
                i.push(c);
                dp.push(-x * 1e7 * (1.0 + 2.0 * k as f64) * (1.0 + 3.0 * x.abs()));
            }
        }
        (v, i, dp)
    }

    #[test]
    fn a_column_of_nodes_gives_each_node_as_fresh_evaluations_do() {
        // the node from the columns built once per velocity against the same differences of
        // evaluations that build every column anew: bit for bit, at interior currents and at
        // both ends of the current range (one-sided there)
        let (v, i, dp) = data();
        let t = MapTransform::Asinh { scale_pa: 2e5 };
        let s = Surface::fit(MapMethod::Pchip, &v, &i, &dp, t, |k| k).unwrap();
        let (span, range) = (0.9, (0.0, 1.2));
        for &x in &[-0.61, -0.3, -1e-3, 0.0, 0.07, 0.39, 0.52] {
            let nodes = s.nodes_at(x, span, range);
            for &c in &[0.0f64, 1e-5, 0.3, 0.6, 0.95, 1.2] {
                let hc: f64 = 1e-4 * 1.2;
                let hv = 1e-6 * span;
                let (ia, ib) = ((c - hc).max(0.0), (c + hc).min(1.2));
                let dv = |c: f64| (s.eval(x + hv, c) - s.eval(x - hv, c)) / (2.0 * hv);
                let fresh = [
                    s.eval(x, c),
                    dv(c),
                    (s.eval(x, ib) - s.eval(x, ia)) / (ib - ia),
                    (dv(ib) - dv(ia)) / (ib - ia),
                ];
                assert_eq!(nodes.node(c), fresh, "v {x}, i {c}");
                assert_eq!(s.node(x, c, span, range), fresh);
            }
        }
        // the drop rises with the current along a column (compression: y > 0 rising)
        let col = s.column(-0.3);
        assert!(col.eval(0.0) < col.eval(0.6) && col.eval(0.6) < col.eval(1.2));
    }
}
