//! Pressure drop across the valve and valve block as a function of strut velocity and current.
//!
//! ```text
//! dp(v, i) = p_strut - p_accumulator = T^-1( tps(v, i) ),   tps through (v_k, i_k, T(dp_k))
//! ```
//!
//! `tps` is the thin-plate spline through the characterisation data (the paper's choice, Section
//! 3.3) and `T` a transform of the pressure drop: the identity (`none`, the paper's direct
//! interpolation) or `T(dp) = asinh(dp / p_s)` (`asinh`, the default). The data of a
//! pressure-compensated flow-control valve span four decades (tens of kPa at low speed, tens of
//! MPa at lock-up); a spline of the raw values undulates between the current lines (the paper saw
//! this near -200 mm/s) and on such data even turns negative in compression. The transform is
//! linear below `p_s` and logarithmic above, so the spline interpolates the exponential rise
//! smoothly; both are exact at the data points.
//!
//! Domain: the current is clamped to the characterised range. At each current the spline is used
//! between the lowest and highest velocity measured (interpolated linearly between the current
//! lines of the data); beyond, the map continues along the tangent at that edge, so that it stays
//! monotonic where the bench could not measure (lock-up).
//!
//! No flow, no drop: the spline value at zero velocity is subtracted (in the transformed
//! coordinate) at every current, `y(v, i) = tps(v, i) - tps(0, i)`. On data that hold a point at
//! zero velocity on each current line (as a bench produces: the valve passes no flow at rest) this
//! changes nothing at the data points, and between the lines it removes a spurious standing force.
//!
//! Sign: `dp > 0` in compression (`v < 0`: oil flows into the accumulator), `dp < 0` in rebound.

use super::{HermiteTable, TableRow};
use crate::error::{ConfigError, DataError};
use crate::interp::ThinPlateSpline;
use crate::table::Table;

/// Transform applied to the pressure drop before spline interpolation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MapTransform {
    /// Interpolate the pressure drop itself (the paper's method).
    None,
    /// Interpolate `asinh(dp / scale_pa)`.
    Asinh {
        /// Scale `p_s`, Pa, below which the transform is linear.
        scale_pa: f64,
    },
}

impl MapTransform {
    #[inline]
    fn forward(&self, dp: f64) -> f64 {
        match *self {
            Self::None => dp,
            Self::Asinh { scale_pa } => (dp / scale_pa).asinh(),
        }
    }

    /// Inverse transform and its derivative `d dp / d y`.
    #[inline]
    fn inverse(&self, y: f64) -> (f64, f64) {
        match *self {
            Self::None => (y, 1.0),
            Self::Asinh { scale_pa } => {
                let (sh, ch) = sinh_cosh(y);
                (scale_pa * sh, scale_pa * ch)
            }
        }
    }
}

/// `(sinh y, cosh y)` from one exponential (a series near zero, where `e^y - e^-y` cancels);
/// within 2e-15 relative of the library functions.
#[inline]
fn sinh_cosh(y: f64) -> (f64, f64) {
    if y.abs() < 0.3 {
        // Taylor series to y^11 and y^12: the next terms are below 3e-17 relative
        let y2 = y * y;
        let sh = y
            * (1.0
                + y2 / 6.0
                    * (1.0
                        + y2 / 20.0 * (1.0 + y2 / 42.0 * (1.0 + y2 / 72.0 * (1.0 + y2 / 110.0)))));
        let ch = 1.0
            + y2 / 2.0
                * (1.0
                    + y2 / 12.0
                        * (1.0
                            + y2 / 30.0
                                * (1.0 + y2 / 56.0 * (1.0 + y2 / 90.0 * (1.0 + y2 / 132.0)))));
        (sh, ch)
    } else {
        let e = y.exp();
        let ie = 1.0 / e;
        (0.5 * (e - ie), 0.5 * (e + ie))
    }
}

/// The current-dependent data of a [`MapSlice`], from [`ValveMap::slice_key`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliceKey {
    /// The current it was made for, A.
    pub current_a: f64,
    row: TableRow,
    lo: f64,
    hi: f64,
}

/// The map at one current, from [`ValveMap::at_current`].
#[derive(Debug, Clone, Copy)]
pub struct MapSlice<'a> {
    map: &'a ValveMap,
    row: TableRow,
    lo: f64,
    hi: f64,
}

impl MapSlice<'_> {
    /// Pressure drop, Pa, and its velocity derivative, Pa s/m, at strut velocity `v` (m/s).
    #[inline]
    pub fn pressure_drop_with_slope(&self, v: f64) -> (f64, f64) {
        let m = self.map;
        let edge = v.clamp(self.lo, self.hi);
        let (y, yv) = m.table.eval_row(&self.row, edge);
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
            let (y, yv) = m.table.eval_row(&self.row, edge);
            let (p, dpdy) = m.transform.inverse(y);
            p + dpdy * yv * (v - edge)
        } else {
            m.transform.inverse(m.table.eval_row(&self.row, v).0).0
        }
    }
}

/// One line of constant current in the data, with its measured velocity range.
#[derive(Debug, Clone, Copy, PartialEq)]
struct CurrentLine {
    current_a: f64,
    v_min: f64,
    v_max: f64,
}

/// The valve pressure-drop map `dp(v, i)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ValveMap {
    tps: ThinPlateSpline,
    table: HermiteTable,
    table_deviation: f64,
    transform: MapTransform,
    lines: Vec<CurrentLine>,
    current_min_a: f64,
    current_max_a: f64,
    source: String,
}

impl ValveMap {
    /// Column names of a valve map table.
    pub const COLUMNS: [&'static str; 3] = ["velocity_m_s", "current_a", "pressure_drop_pa"];

    /// Builds the map from a table with columns [`ValveMap::COLUMNS`].
    ///
    /// Each data point must have `dp * v <= 0` (the valve resists the flow: positive drop in
    /// compression); currents must be in `0..=max_current_a`.
    pub fn from_table(
        table: &Table,
        transform: MapTransform,
        max_current_a: f64,
    ) -> Result<Self, ConfigError> {
        table.require_rows(3)?;
        table.require_range("current_a", 0.0, max_current_a, "A")?;
        let v = table.column("velocity_m_s").unwrap_or(&[]);
        let i = table.column("current_a").unwrap_or(&[]);
        let dp = table.column("pressure_drop_pa").unwrap_or(&[]);
        for k in 0..v.len() {
            if dp[k] * v[k] > 0.0 {
                return Err(DataError::OutOfRange {
                    source_name: table.source.clone(),
                    row: table.lines[k],
                    column: "pressure_drop_pa".into(),
                    value: dp[k],
                    problem: format!(
                        "has the wrong sign for velocity {} m/s: the drop p_strut - p_accumulator is positive in compression (v < 0) and negative in rebound",
                        v[k]
                    ),
                }
                .into());
            }
        }
        if let MapTransform::Asinh { scale_pa } = transform {
            if !(scale_pa.is_finite() && scale_pa > 0.0) {
                return Err(ConfigError::Invalid {
                    name: "map_transform_scale_pa".into(),
                    value: scale_pa,
                    unit: "Pa",
                    reason: "must be finite and positive".into(),
                });
            }
        }
        let points: Vec<[f64; 2]> = v.iter().zip(i).map(|(&a, &b)| [a, b]).collect();
        let values: Vec<f64> = dp.iter().map(|&d| transform.forward(d)).collect();
        let tps = ThinPlateSpline::fit(&points, &values).map_err(|e| {
            let msg = match e {
                crate::interp::tps::TpsError::Duplicate(a, b) => format!(
                    "rows {} and {} hold the same (velocity, current) point",
                    table.lines[a], table.lines[b]
                ),
                other => other.to_string(),
            };
            ConfigError::Other(format!("{}: valve map: {msg}", table.source))
        })?;
        let lines = current_lines(v, i);
        let current_min_a = i.iter().copied().fold(f64::INFINITY, f64::min);
        let current_max_a = i.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut map = Self {
            tps,
            table: HermiteTable::build(|_, _| [0.0; 4], (-1.0, 1.0), 2, (0.0, 1.0), 2),
            table_deviation: f64::INFINITY,
            transform,
            lines,
            current_min_a,
            current_max_a,
            source: table.source.clone(),
        };
        map.build_table();
        Ok(map)
    }

    /// Tabulates the spline (see [`HermiteTable`]), refining the grid until the table is within
    /// 0.1 % of the spline's pressure drop (or 1 Pa where the drop is below 1 kPa).
    fn build_table(&mut self) {
        let (v_lo, v_hi) = self.velocity_span();
        let span = (v_hi - v_lo).max(1e-9);
        let (i_lo, i_hi) = self.current_range();
        // a grid with zero velocity on a node (where the corrected spline is zero)
        // the current direction needs the finer resolution (the map changes fastest across the
        // current lines near lock-up): refine it first
        for (per_side, ni) in [
            (120usize, 49usize),
            (120, 97),
            (120, 193),
            (240, 193),
            (240, 385),
        ] {
            let hv = span.max(v_hi.abs().max(v_lo.abs())) / per_side as f64;
            let a_lo = (v_lo / hv).floor();
            let a_hi = (v_hi / hv).ceil();
            let nv = (a_hi - a_lo) as usize + 1;
            let tps = &self.tps;
            let hc = 1e-4 * (i_hi - i_lo).max(1e-3);
            let node = |v: f64, i: f64| {
                let g = tps.gradient(v, i);
                let g0 = tps.gradient(0.0, i);
                let cross = (tps.gradient(v, i + hc)[0] - tps.gradient(v, i - hc)[0]) / (2.0 * hc);
                [tps.eval(v, i) - tps.eval(0.0, i), g[0], g[1] - g0[1], cross]
            };
            self.table = HermiteTable::build(node, (a_lo * hv, a_hi * hv), nv, (i_lo, i_hi), ni);
            self.table_deviation = self.measure_table_deviation();
            if std::env::var_os("HYDROSTRUT_TABLE_DEBUG").is_some() {
                eprintln!(
                    "table {:?}: deviation {:e}",
                    self.table.shape(),
                    self.table_deviation
                );
            }
            if self.table_deviation <= 1e-3 {
                break;
            }
        }
    }

    /// Largest deviation of the table from the spline on a check grid between the nodes over
    /// the measured range, relative to the local pressure drop (floor 1 kPa).
    fn measure_table_deviation(&self) -> f64 {
        let (i0, i1) = self.current_range();
        let mut worst: f64 = 0.0;
        for a in 0..=97 {
            let i = i0 + (i1 - i0) * (a as f64 + 0.37) / 98.0;
            let (lo, hi) = self.velocity_range(i);
            for b in 0..=400 {
                let v = lo + (hi - lo) * (b as f64 + 0.41) / 401.5;
                let exact = self.pressure_drop_spline(v, i);
                let fast = self.pressure_drop(v, i);
                worst = worst.max((fast - exact).abs() / exact.abs().max(1e3));
            }
        }
        worst
    }

    /// Largest relative deviation of the tabulated map from the spline, measured at build time
    /// (see [`ValveMap::pressure_drop`]).
    pub fn table_deviation(&self) -> f64 {
        self.table_deviation
    }

    /// Nodes of the table `(velocity, current)`.
    pub fn table_shape(&self) -> (usize, usize) {
        self.table.shape()
    }

    /// Reads a map from CSV text.
    pub fn from_csv(
        text: &str,
        source: &str,
        transform: MapTransform,
        max_current_a: f64,
    ) -> Result<Self, ConfigError> {
        let t = Table::read(text.as_bytes(), source, &Self::COLUMNS, &[])?;
        Self::from_table(&t, transform, max_current_a)
    }

    /// The embedded synthetic default ([`crate::data::VALVE_MAP_CSV`]) with the `asinh`
    /// transform at 0.1 MPa.
    ///
    /// ```
    /// let m = hydrostrut::valve::ValveMap::embedded_default();
    /// let area = std::f64::consts::PI * 0.016f64.powi(2);
    /// let f = area * m.pressure_drop(-0.4, 0.9); // damping force at 0.4 m/s, 0.9 A
    /// assert!(f > 2000.0 && f < 3000.0);
    /// ```
    pub fn embedded_default() -> Self {
        Self::from_csv(
            crate::data::VALVE_MAP_CSV,
            crate::data::VALVE_MAP_NAME,
            MapTransform::Asinh { scale_pa: 1e5 },
            1.5,
        )
        .expect("embedded valve map is valid")
    }

    /// Velocity range `(v_min, v_max)` measured at current `i` (clamped to the data range).
    fn velocity_range(&self, i: f64) -> (f64, f64) {
        let l = &self.lines;
        if l.len() == 1 {
            return (l[0].v_min, l[0].v_max);
        }
        let k = l
            .partition_point(|c| c.current_a <= i)
            .clamp(1, l.len() - 1);
        let (a, b) = (&l[k - 1], &l[k]);
        let t = ((i - a.current_a) / (b.current_a - a.current_a)).clamp(0.0, 1.0);
        (
            a.v_min + t * (b.v_min - a.v_min),
            a.v_max + t * (b.v_max - a.v_max),
        )
    }

    /// Pressure drop `dp = p_strut - p_accumulator`, Pa, at strut velocity `v` (m/s) and
    /// effective current `i` (A), from the precomputed table (within
    /// [`ValveMap::table_deviation`] of the spline). Allocates nothing.
    #[inline]
    pub fn pressure_drop(&self, v: f64, i: f64) -> f64 {
        self.at_current(i).pressure_drop(v)
    }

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
        }
    }

    /// As [`ValveMap::pressure_drop`], from the spline itself (slower: one kernel evaluation
    /// per data point).
    pub fn pressure_drop_spline(&self, v: f64, i: f64) -> f64 {
        let i = i.clamp(self.current_min_a, self.current_max_a);
        let (lo, hi) = self.velocity_range(i);
        if v < lo || v > hi {
            let edge = if v < lo { lo } else { hi };
            let (p, slope) = self.spline_with_slope(edge, i);
            p + slope * (v - edge)
        } else {
            self.transform
                .inverse(self.tps.eval(v, i) - self.tps.eval(0.0, i))
                .0
        }
    }

    fn spline_with_slope(&self, v: f64, i: f64) -> (f64, f64) {
        let y = self.tps.eval(v, i) - self.tps.eval(0.0, i);
        let (p, dpdy) = self.transform.inverse(y);
        (p, dpdy * self.tps.gradient(v, i)[0])
    }

    /// Current range `(min, max)` of the data, A.
    pub fn current_range(&self) -> (f64, f64) {
        (self.current_min_a, self.current_max_a)
    }

    /// Velocity range of the data at any current, m/s.
    pub fn velocity_span(&self) -> (f64, f64) {
        let lo = self
            .lines
            .iter()
            .map(|l| l.v_min)
            .fold(f64::INFINITY, f64::min);
        let hi = self
            .lines
            .iter()
            .map(|l| l.v_max)
            .fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    }

    /// The transform in use.
    pub fn transform(&self) -> MapTransform {
        self.transform
    }

    /// Where the data came from.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The first point of a 241 x 49 grid over the measured range at which the map increases
    /// with velocity (the drop must fall as the velocity rises: more compression speed, more
    /// drop), or `None` if it is monotonic. Returns `(velocity_m_s, current_a, increase_pa)`.
    pub fn monotonicity_violation(&self) -> Option<(f64, f64, f64)> {
        let (i0, i1) = self.current_range();
        for a in 0..49 {
            let i = i0 + (i1 - i0) * a as f64 / 48.0;
            let (lo, hi) = self.velocity_range(i);
            let mut last = self.pressure_drop(lo, i);
            for b in 1..241 {
                let v = lo + (hi - lo) * b as f64 / 240.0;
                let p = self.pressure_drop(v, i);
                // round-off allowance: 1e-9 of the local magnitude
                if p > last + 1e-9 * last.abs().max(1.0) {
                    return Some((v, i, p - last));
                }
                last = p;
            }
        }
        None
    }
}

/// Groups the data by current; a current with fewer than 2 points does not make a line, and if
/// no current does, one line spans the whole data.
fn current_lines(v: &[f64], i: &[f64]) -> Vec<CurrentLine> {
    let mut currents: Vec<f64> = i.to_vec();
    currents.sort_by(|a, b| a.total_cmp(b));
    currents.dedup();
    let mut lines = Vec::new();
    for &c in &currents {
        let vs: Vec<f64> = v
            .iter()
            .zip(i)
            .filter(|(_, &ii)| ii == c)
            .map(|(&vv, _)| vv)
            .collect();
        if vs.len() >= 2 {
            lines.push(CurrentLine {
                current_a: c,
                v_min: vs.iter().copied().fold(f64::INFINITY, f64::min),
                v_max: vs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            });
        }
    }
    if lines.is_empty() {
        lines.push(CurrentLine {
            current_a: currents[0],
            v_min: v.iter().copied().fold(f64::INFINITY, f64::min),
            v_max: v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        });
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area() -> f64 {
        std::f64::consts::PI * 0.016f64.powi(2)
    }

    #[test]
    fn sinh_cosh_matches_the_library() {
        for &y in &[
            -12.0, -1.0, -0.31, -0.2999, -0.011, -1e-7, 0.0, 3e-4, 0.0099, 0.29, 0.3, 0.5, 20.0,
        ] {
            let (s, c) = sinh_cosh(y);
            assert!(
                (s - f64::sinh(y)).abs() <= 2e-15 * f64::sinh(y).abs(),
                "sinh {y}"
            );
            assert!((c - f64::cosh(y)).abs() <= 2e-15 * f64::cosh(y), "cosh {y}");
        }
    }

    #[test]
    fn default_map_has_the_papers_shape() {
        let m = ValveMap::embedded_default();
        let a = area();
        // 0 A: the lowest damping, a few hundred newtons at 0.5 m/s
        let f0 = a * m.pressure_drop(-0.5, 0.0);
        assert!((150.0..600.0).contains(&f0), "{f0}");
        // 0.9 A: roughly 2-3 kN at 0.4 m/s
        let f9 = a * m.pressure_drop(-0.4, 0.9);
        assert!((2000.0..3000.0).contains(&f9), "{f9}");
        // 1.2 A: almost none below 0.15 m/s, lock-up above 0.2 m/s
        let f12_slow = a * m.pressure_drop(-0.1, 1.2);
        let f12_fast = a * m.pressure_drop(-0.25, 1.2);
        assert!(f12_slow < 200.0, "{f12_slow}");
        assert!(f12_fast > 10_000.0, "{f12_fast}");
        // damping rises with current at 0.4 m/s in both directions
        let mut last = 0.0;
        for k in 0..=12 {
            let p = m.pressure_drop(-0.4, 0.1 * k as f64);
            assert!(p > last);
            last = p;
        }
    }

    #[test]
    fn default_map_is_monotonic_in_velocity_and_passes_zero() {
        let m = ValveMap::embedded_default();
        assert_eq!(m.monotonicity_violation(), None);
        for k in 0..=12 {
            let p0 = m.pressure_drop(0.0, 0.1 * k as f64);
            assert!(p0.abs() < 1e-6, "{p0}");
        }
    }

    #[test]
    fn map_is_exact_at_the_data_points() {
        let t = Table::read(
            crate::data::VALVE_MAP_CSV.as_bytes(),
            "m",
            &ValveMap::COLUMNS,
            &[],
        )
        .unwrap();
        for tr in [MapTransform::None, MapTransform::Asinh { scale_pa: 1e5 }] {
            let m = ValveMap::from_table(&t, tr, 1.5).unwrap();
            let (v, i, dp) = (
                t.column("velocity_m_s").unwrap(),
                t.column("current_a").unwrap(),
                t.column("pressure_drop_pa").unwrap(),
            );
            for k in 0..t.len() {
                let got = m.pressure_drop_spline(v[k], i[k]);
                assert!(
                    (got - dp[k]).abs() <= 1e-7 * dp[k].abs().max(1e3),
                    "{tr:?} row {k}: {got} vs {}",
                    dp[k]
                );
            }
        }
    }

    #[test]
    fn table_is_within_a_tenth_of_a_percent_of_the_spline() {
        let m = ValveMap::embedded_default();
        assert!(m.table_deviation() <= 1e-3, "{}", m.table_deviation());
        // independent check at random points inside the measured range
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..5000 {
            let i = 1.2 * rnd();
            let (lo, hi) = m.velocity_range(i);
            let v = lo + (hi - lo) * rnd();
            let (a, b) = (m.pressure_drop(v, i), m.pressure_drop_spline(v, i));
            assert!(
                (a - b).abs() <= 1e-3 * b.abs().max(1e3),
                "v {v} i {i}: {a} vs {b}"
            );
        }
    }

    #[test]
    fn the_papers_direct_spline_undulates_on_lock_up_data() {
        // Documents why `asinh` is the default: the raw spline is not monotonic on these data.
        let t = Table::read(
            crate::data::VALVE_MAP_CSV.as_bytes(),
            "m",
            &ValveMap::COLUMNS,
            &[],
        )
        .unwrap();
        let m = ValveMap::from_table(&t, MapTransform::None, 1.5).unwrap();
        assert!(m.monotonicity_violation().is_some());
    }

    #[test]
    fn rejects_bad_maps() {
        let e = ValveMap::from_csv(
            "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0,100\n0.1,0,100\n0,0.5,0\n",
            "m.csv",
            MapTransform::None,
            1.5,
        )
        .unwrap_err();
        assert!(e.to_string().contains("m.csv: row 3"), "{e}");
        let e = ValveMap::from_csv(
            "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0,100\n0.1,2.0,-100\n0,0.5,0\n",
            "m.csv",
            MapTransform::None,
            1.5,
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("row 3") && e.to_string().contains("current_a"),
            "{e}"
        );
        let e = ValveMap::from_csv(
            "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0,100\n-0.1,0,100\n0,0.5,0\n0.1,1,-5\n",
            "m.csv",
            MapTransform::None,
            1.5,
        )
        .unwrap_err();
        assert!(e.to_string().contains("rows 2 and 3"), "{e}");
    }
}
