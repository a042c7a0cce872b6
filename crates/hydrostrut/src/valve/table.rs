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

use crate::interp::hermite::{basis, cell, Basis};
use std::cell::Cell;

/// The current-direction weights of a table evaluation, from [`HermiteTable::row`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableRow {
    b: usize,
    w: [(f64, f64); 2],
}

/// One velocity cell of a [`TableRow`]: its index and its ends `[y0, y1, m0, m1]` (values and
/// slopes times the node spacing), from [`HermiteTable::row_cell`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RowCell {
    cell: usize,
    ends: [f64; 4],
}

impl RowCell {
    /// No cell: what a cache of [`HermiteTable::eval_row_cached`] starts from.
    pub(crate) const NONE: Self = Self {
        cell: usize::MAX,
        ends: [f64::NAN; 4],
    };
}

/// A bicubic Hermite table on a uniform grid.
#[derive(Debug, Clone, PartialEq)]
pub struct HermiteTable {
    v0: f64,
    hv: f64,
    /// `1 / hv`, and the last velocity node's index as a float.
    inv_hv: f64,
    v_last: f64,
    nv: usize,
    i0: f64,
    hi: f64,
    /// `1 / hi`, and the last current node's index as a float.
    inv_hi: f64,
    i_last: f64,
    ni: usize,
    /// `[y, dy/dv, dy/di, d2y/dvdi]` per node, index `ii * nv + iv`.
    nodes: Vec<[f64; 4]>,
}

impl HermiteTable {
    /// Tabulates `f(v, i) -> [y, dy/dv, dy/di, d2y/dvdi]` on `nv x ni` nodes over
    /// `[v_lo, v_hi] x [i_lo, i_hi]`.
    pub fn build(
        f: impl Fn(f64, f64) -> [f64; 4],
        v_range: (f64, f64),
        nv: usize,
        i_range: (f64, f64),
        ni: usize,
    ) -> Self {
        let f = &f;
        Self::build_by_column(|v| move |i| f(v, i), v_range, nv, i_range, ni)
    }

    /// As [`HermiteTable::build`], a velocity column at a time: `column(v)` gives the nodes'
    /// function of the current at velocity `v`, so that what depends on the velocity alone is
    /// done once per column. The same nodes as `build` with `f(v, i) = column(v)(i)`.
    pub fn build_by_column<G: Fn(f64) -> [f64; 4]>(
        column: impl Fn(f64) -> G,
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
        let mut nodes = vec![[0.0; 4]; nv * ni];
        for a in 0..nv {
            let g = column(v_lo + a as f64 * hv);
            for b in 0..ni {
                nodes[b * nv + a] = g(i_lo + b as f64 * hi);
            }
        }
        Self {
            v0: v_lo,
            hv,
            inv_hv: 1.0 / hv,
            v_last: (nv - 1) as f64,
            nv,
            i0: i_lo,
            hi,
            inv_hi: 1.0 / hi,
            i_last: (ni - 1) as f64,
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
        let si = ((i - self.i0) * self.inv_hi).clamp(0.0, self.i_last);
        let (b, t) = cell(si, self.ni as i32 - 2);
        let Basis { h: ht, d: dt, .. } = basis(t);
        TableRow {
            b,
            w: [(ht[0], dt[0] * self.hi), (ht[1], dt[1] * self.hi)],
        }
    }

    /// As [`HermiteTable::eval`] at the current of `row`: the four corners of the cell
    /// combined over the current into the values `y0, y1` and the scaled slopes `m0, m1` at the
    /// cell's velocity ends (`row_cell`), then the cubic Hermite interpolant in
    /// `s`, in the factored form of [`basis`] (`h1 = s^2 (3 - 2 s)`, `d0 = s (1 - s)^2`,
    /// `d1 = -s^2 (1 - s)`).
    #[inline]
    pub fn eval_row(&self, row: &TableRow, v: f64) -> (f64, f64) {
        let (a, s) = self.velocity_cell(v);
        self.hermite(&self.row_cell(row, a).ends, s)
    }

    /// As [`HermiteTable::eval_row`], with the cell's combined ends kept in `last`: a row's
    /// evaluations mostly fall in the cell of the one before (a flow split's iterations, a
    /// vehicle's velocity solve), and then the combination over the current is not repeated.
    /// The same arithmetic on the same numbers, so bit for bit [`HermiteTable::eval_row`].
    #[inline]
    pub(crate) fn eval_row_cached(
        &self,
        row: &TableRow,
        last: &Cell<RowCell>,
        v: f64,
    ) -> (f64, f64) {
        let (a, s) = self.velocity_cell(v);
        let kept = last.get();
        let c = if kept.cell == a {
            kept
        } else {
            let c = self.row_cell(row, a);
            last.set(c);
            c
        };
        self.hermite(&c.ends, s)
    }

    /// The velocity cell of `v` and the fraction `s` in it (clamped to the grid).
    #[inline]
    fn velocity_cell(&self, v: f64) -> (usize, f64) {
        let sv = ((v - self.v0) * self.inv_hv).clamp(0.0, self.v_last);
        cell(sv, self.nv as i32 - 2)
    }

    /// The ends `[y0, y1, m0, m1]` of velocity cell `a` at the current of `row`: the cell's
    /// four corner nodes combined over the current, the slopes scaled by the node spacing.
    #[inline]
    pub(crate) fn row_cell(&self, row: &TableRow, a: usize) -> RowCell {
        let k = row.b * self.nv + a;
        let (r0, r1) = (
            &self.nodes[k..k + 2],
            &self.nodes[k + self.nv..k + self.nv + 2],
        );
        let [(w0, u0), (w1, u1)] = row.w;
        let hv = self.hv;
        let y0 = w0 * r0[0][0] + u0 * r0[0][2] + w1 * r1[0][0] + u1 * r1[0][2];
        let y1 = w0 * r0[1][0] + u0 * r0[1][2] + w1 * r1[1][0] + u1 * r1[1][2];
        let m0 = hv * (w0 * r0[0][1] + u0 * r0[0][3] + w1 * r1[0][1] + u1 * r1[0][3]);
        let m1 = hv * (w0 * r0[1][1] + u0 * r0[1][3] + w1 * r1[1][1] + u1 * r1[1][3]);
        RowCell {
            cell: a,
            ends: [y0, y1, m0, m1],
        }
    }

    /// The cubic Hermite interpolant of the ends `[y0, y1, m0, m1]` at fraction `s`, and its
    /// velocity derivative.
    #[inline]
    fn hermite(&self, &[y0, y1, m0, m1]: &[f64; 4], s: f64) -> (f64, f64) {
        let (t, dy) = (1.0 - s, y1 - y0);
        let y = y0 + s * s * (3.0 - 2.0 * s) * dy + s * t * (t * m0 - s * m1);
        let yv = 6.0 * s * t * dy + t * (1.0 - 3.0 * s) * m0 + s * (3.0 * s - 2.0) * m1;
        (y, yv * self.inv_hv)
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

    #[test]
    fn the_kept_cell_gives_the_uncached_evaluation_bit_for_bit() {
        // a walk to and fro across cells, with repeats in one cell and a jump back to the first
        // one: every evaluation equals the one without the cache, which fails if a kept cell
        // were used outside itself or a changed cell not kept
        let f = |v: f64, i: f64| {
            [
                (3.0 * v).sin() * i,
                3.0 * (3.0 * v).cos() * i,
                (3.0 * v).sin(),
                3.0 * (3.0 * v).cos(),
            ]
        };
        let t = HermiteTable::build(f, (-1.0, 1.0), 9, (0.0, 1.5), 4);
        let row = t.row(0.83);
        let last = Cell::new(RowCell::NONE);
        let mut cells = Vec::new();
        for &v in &[
            0.1, 0.11, 0.12, 0.3, 0.31, -0.9, -0.91, 0.105, 1.0, 1.2, -1.5, 0.1,
        ] {
            assert_eq!(
                t.eval_row_cached(&row, &last, v),
                t.eval_row(&row, v),
                "v = {v}"
            );
            cells.push(last.get().cell);
        }
        assert_eq!(cells, [4, 4, 4, 5, 5, 0, 0, 4, 7, 7, 0, 4]);
    }
}
