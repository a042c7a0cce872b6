//! The valve map at one effective current: the current's part of a table evaluation done once,
//! for the many evaluations of one step (a flow split's iterations, a vehicle's velocity solve).
//!
//! ```text
//! dp(v) = T^-1( y(v, i) ),   y(v, i) = H(s; y0, y1, m0, m1),   [y0 y1 m0 m1] = W(i) N_cell
//! ```
//!
//! `W(i)` combines the four corner nodes `N_cell` of a velocity cell over the current
//! ([`super::HermiteTable::row_cell`]); `H` is the cubic Hermite interpolant in the cell's
//! fraction `s`. A slice keeps the combined ends of the cell it last evaluated in: the next
//! evaluation in the same cell skips the combination, bit for bit the same result.

use super::table::RowCell;
use super::{TableRow, ValveMap};
use std::cell::Cell;

/// The current-dependent data of a [`MapSlice`], from [`ValveMap::slice_key`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliceKey {
    /// The current it was made for, A.
    pub current_a: f64,
    row: TableRow,
    lo: f64,
    hi: f64,
}

/// The map at one current, from [`ValveMap::at_current`]. It keeps the velocity cell of its
/// last evaluation (so it is `Clone` but not `Copy`: a copy would keep its own).
#[derive(Debug, Clone)]
pub struct MapSlice<'a> {
    map: &'a ValveMap,
    row: TableRow,
    lo: f64,
    hi: f64,
    last: Cell<RowCell>,
}

impl MapSlice<'_> {
    /// Pressure drop, Pa, and its velocity derivative, Pa s/m, at strut velocity `v` (m/s).
    #[inline]
    pub fn pressure_drop_with_slope(&self, v: f64) -> (f64, f64) {
        let m = self.map;
        let edge = v.clamp(self.lo, self.hi);
        let (y, yv) = m.table.eval_row_cached(&self.row, &self.last, edge);
        let (p, dpdy) = m.transform.inverse(y);
        let slope = dpdy * yv;
        (p + slope * (v - edge), slope)
    }

    /// Pressure drop, Pa, at strut velocity `v` (m/s): the same as [`ValveMap::pressure_drop`]
    /// at the slice's current.
    #[inline]
    pub fn pressure_drop(&self, v: f64) -> f64 {
        let m = self.map;
        if v < self.lo || v > self.hi {
            let edge = if v < self.lo { self.lo } else { self.hi };
            let (y, yv) = m.table.eval_row_cached(&self.row, &self.last, edge);
            let (p, dpdy) = m.transform.inverse(y);
            p + dpdy * yv * (v - edge)
        } else {
            m.transform
                .inverse(m.table.eval_row_cached(&self.row, &self.last, v).0)
                .0
        }
    }
}

impl ValveMap {
    /// The map at one effective current `i` (A), for many evaluations at that current (a flow
    /// split): the current's part of the work is done once.
    #[inline]
    pub fn at_current(&self, i: f64) -> MapSlice<'_> {
        self.slice_from(self.slice_key(i))
    }

    /// The current-dependent part of [`ValveMap::at_current`] as plain data, to keep between
    /// steps while the current does not change ([`ValveMap::slice_from`]).
    #[inline]
    pub fn slice_key(&self, i: f64) -> SliceKey {
        let ic = i.clamp(self.current_min_a, self.current_max_a);
        let (lo, hi) = self.velocity_range(ic);
        SliceKey {
            current_a: i,
            row: self.table.row(ic),
            lo,
            hi,
        }
    }

    /// The slice of a key made by [`ValveMap::slice_key`] of this map.
    #[inline]
    pub fn slice_from(&self, key: SliceKey) -> MapSlice<'_> {
        MapSlice {
            map: self,
            row: key.row,
            lo: key.lo,
            hi: key.hi,
            last: Cell::new(RowCell::NONE),
        }
    }
}
