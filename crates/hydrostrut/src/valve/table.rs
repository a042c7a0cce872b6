//! A precomputed bicubic Hermite table of the valve map's transformed spline, so that a step
//! costs a few tens of nanoseconds instead of one kernel evaluation per data point.
//!
//! Nodes lie on a uniform grid over the data's velocity span (with zero velocity a node) and
//! current range; each node holds the value `y`, `dy/dv`, `dy/di` and `d2y/(dv di)` of the
//! spline (derivatives analytic from the spline's gradient, the cross derivative by central
//! differences of it). Between nodes the table is the bicubic Hermite interpolant, which is C1
//! and reproduces the spline to fourth order in the node spacing. The grid is refined at build
//! time until the table deviates from the spline by at most 0.1 % of the local pressure drop
//! on a check grid between the nodes, over the measured range.

use crate::interp::hermite::{basis, Basis};

/// The current-direction weights of a table evaluation, from [`HermiteTable::row`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableRow {
    b: usize,
    w: [(f64, f64); 2],
}

/// A bicubic Hermite table on a uniform grid.
#[derive(Debug, Clone, PartialEq)]
pub struct HermiteTable {
    v0: f64,
    hv: f64,
    nv: usize,
    i0: f64,
    hi: f64,
    ni: usize,
    /// `[y, dy/dv, dy/di, d2y/dvdi]` per node, index `ii * nv + iv`.
    nodes: Vec<[f64; 4]>,
}

impl HermiteTable {
    /// Tabulates `f(v, i) -> [y, dy/dv, dy/di, d2y/dvdi]` on `nv x ni` nodes over
    /// `[v_lo, v_hi] x [i_lo, i_hi]`.
    pub fn build(
        f: impl Fn(f64, f64) -> [f64; 4],
        (v_lo, v_hi): (f64, f64),
        nv: usize,
        (i_lo, i_hi): (f64, f64),
        ni: usize,
    ) -> Self {
        let nv = nv.max(2);
        let ni = ni.max(2);
        let hv = (v_hi - v_lo) / (nv - 1) as f64;
        let hi = if i_hi > i_lo {
            (i_hi - i_lo) / (ni - 1) as f64
        } else {
            1.0
        };
        let mut nodes = Vec::with_capacity(nv * ni);
        for b in 0..ni {
            for a in 0..nv {
                nodes.push(f(v_lo + a as f64 * hv, i_lo + b as f64 * hi));
            }
        }
        Self {
            v0: v_lo,
            hv,
            nv,
            i0: i_lo,
            hi,
            ni,
            nodes,
        }
    }

    /// Value and velocity derivative at `(v, i)`; `v` and `i` are clamped to the grid.
    #[inline]
    pub fn eval(&self, v: f64, i: f64) -> (f64, f64) {
        self.eval_row(&self.row(i), v)
    }

    /// The current-direction part of an evaluation at current `i`, for many evaluations at the
    /// same current ([`HermiteTable::eval_row`]).
    #[inline]
    pub fn row(&self, i: f64) -> TableRow {
        let si = ((i - self.i0) / self.hi).clamp(0.0, (self.ni - 1) as f64);
        let b = (si as usize).min(self.ni - 2);
        let t = si - b as f64;
        let Basis { h: ht, d: dt, .. } = basis(t);
        TableRow {
            b,
            w: [(ht[0], dt[0] * self.hi), (ht[1], dt[1] * self.hi)],
        }
    }

    /// As [`HermiteTable::eval`] at the current of `row`.
    #[inline]
    pub fn eval_row(&self, row: &TableRow, v: f64) -> (f64, f64) {
        let sv = ((v - self.v0) / self.hv).clamp(0.0, (self.nv - 1) as f64);
        let a = (sv as usize).min(self.nv - 2);
        let s = sv - a as f64;
        let Basis {
            h: hs,
            d: ds,
            hp: hps,
            dp: dps,
        } = basis(s);
        let mut c = [[0.0f64; 2]; 2]; // [corner p][value, v-derivative], combined over the current
        for (q, w) in row.w.iter().enumerate() {
            let base = (row.b + q) * self.nv + a;
            for p in 0..2 {
                let n = &self.nodes[base + p];
                c[p][0] += w.0 * n[0] + w.1 * n[2];
                c[p][1] += w.0 * n[1] + w.1 * n[3];
            }
        }
        let hv = self.hv;
        let y = hs[0] * c[0][0] + hs[1] * c[1][0] + hv * (ds[0] * c[0][1] + ds[1] * c[1][1]);
        let yv = hps[0] * c[0][0] + hps[1] * c[1][0] + hv * (dps[0] * c[0][1] + dps[1] * c[1][1]);
        (y, yv / hv)
    }

    /// Number of nodes `(velocity, current)`.
    pub fn shape(&self) -> (usize, usize) {
        (self.nv, self.ni)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_bicubic_polynomials_exactly() {
        let f = |v: f64, i: f64| v * v * v - 2.0 * v * i * i + 3.0 * i * i * i + v * i;
        let g = |v: f64, i: f64| {
            [
                f(v, i),
                3.0 * v * v - 2.0 * i * i + i,
                -4.0 * v * i + 9.0 * i * i + v,
                -4.0 * i + 1.0,
            ]
        };
        let t = HermiteTable::build(g, (-1.0, 1.0), 5, (0.0, 1.5), 4);
        for &(v, i) in &[(0.13, 0.7), (-0.77, 1.41), (0.999, 0.01)] {
            let (y, yv) = t.eval(v, i);
            assert_eq!((y, yv), t.eval_row(&t.row(i), v));
            assert!((y - f(v, i)).abs() < 1e-12, "{y} vs {}", f(v, i));
            assert!((yv - (3.0 * v * v - 2.0 * i * i + i)).abs() < 1e-11);
        }
    }
}
