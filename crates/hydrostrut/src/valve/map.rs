//! Pressure drop across the valve and valve block as a function of strut velocity and current.
//!
//! ```text
//! dp(v, i) = p_strut - p_accumulator = T^-1( y(v, i) ),   y through (v_k, i_k, T(dp_k))
//! ```
//!
//! `y` is the interpolating surface through the characterisation data (`surface`): by default a
//! tensor PCHIP, monotone in velocity and current wherever the data are, or the paper's
//! thin-plate spline (`map_method = "thin_plate"`, Section 3.3), which does not keep the drop
//! rising with current between the current lines. `T` is a transform of the pressure drop: the
//! identity (`none`, the paper's direct interpolation) or `T(dp) = asinh(dp / p_s)` (`asinh`, the
//! default). The data of a pressure-compensated flow-control valve span four decades (tens of
//! kPa at low speed, tens of MPa at lock-up); a spline of the raw values undulates between the
//! current lines (the paper saw this near -200 mm/s) and on such data even turns negative in
//! compression. The transform is linear below `p_s` and logarithmic above, so the surface
//! follows the exponential rise smoothly; both are exact at the data points.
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

use super::surface::{MapMethod, Surface};
use super::transform::MapTransform;
use super::HermiteTable;
use crate::error::{ConfigError, DataError};
use crate::table::Origin;
use std::sync::Arc;

/// How a map is made from its data: the interpolation, the transform and the valve's current
/// range (from a valve's parameters: [`MapOptions::of`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapOptions {
    /// Interpolating surface.
    pub method: MapMethod,
    /// Transform of the pressure drop.
    pub transform: MapTransform,
    /// Largest current of the valve, A: the data's currents must lie in `0..=max_current_a`.
    pub max_current_a: f64,
}

impl Default for MapOptions {
    /// Tensor PCHIP of `asinh(dp / 0.1 MPa)`, 1.5 A valve: the defaults of the parameter table.
    fn default() -> Self {
        Self::of(&super::ValveParams::default())
    }
}

impl MapOptions {
    /// The options a valve's parameters set.
    pub fn of(v: &super::ValveParams) -> Self {
        Self {
            method: v.map_method,
            transform: MapTransform::new(v.map_transform, v.map_transform_scale_pa),
            max_current_a: v.max_current_a,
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
    /// The surface and its table are shared between clones (a sweep's every run clones the
    /// map it was configured with): they never change after the map is built.
    surface: Arc<Surface>,
    method: MapMethod,
    pub(super) table: Arc<HermiteTable>,
    table_deviation: f64,
    pub(super) transform: MapTransform,
    lines: Vec<CurrentLine>,
    /// `(v_min, v_max)` over every line, m/s: asked for by every slice of a PCHIP surface.
    span: (f64, f64),
    pub(super) current_min_a: f64,
    pub(super) current_max_a: f64,
    source: String,
    velocity_violation: Option<(f64, f64, f64)>,
    current_violation: Option<(f64, f64, f64, f64)>,
    data_findings: Vec<String>,
}

impl ValveMap {
    /// Builds the map from characterisation points: velocity `v` (m/s), damping current `i`
    /// (A) and pressure drop `dp` (Pa), one point per row of `origin`.
    ///
    /// Each data point must have `dp * v <= 0` (the valve resists the flow: positive drop in
    /// compression); currents must be in `0..=max_current_a`; the data must hold two currents
    /// at least.
    pub fn new(
        origin: Origin<'_>,
        v: &[f64],
        i: &[f64],
        dp: &[f64],
        options: MapOptions,
    ) -> Result<Self, ConfigError> {
        let MapOptions {
            method,
            transform,
            max_current_a,
        } = options;
        if v.len() != i.len() || v.len() != dp.len() {
            return Err(ConfigError::Other(format!(
                "{}: valve map: {} velocities, {} currents and {} pressure drops",
                origin.source,
                v.len(),
                i.len(),
                dp.len()
            )));
        }
        origin.require_rows_of(v.len(), 3)?;
        origin.require_range("current_a", i, 0.0, max_current_a, "A")?;
        for k in 0..v.len() {
            if dp[k] * v[k] > 0.0 {
                return Err(DataError::OutOfRange {
                    source_name: origin.source.to_string(),
                    row: origin.line(k),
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
        let surface = Surface::fit(method, v, i, dp, transform, |k| origin.line(k))
            .map_err(|msg| ConfigError::Other(format!("{}: valve map: {msg}", origin.source)))?;
        let lines = current_lines(v, i);
        let span = lines_span(&lines);
        let current_min_a = i.iter().copied().fold(f64::INFINITY, f64::min);
        let current_max_a = i.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut map = Self {
            surface: Arc::new(surface),
            method,
            table: Arc::new(HermiteTable::build(
                |_, _| [0.0; 4],
                (-1.0, 1.0),
                2,
                (0.0, 1.0),
                2,
            )),
            table_deviation: f64::INFINITY,
            transform,
            lines,
            span,
            current_min_a,
            current_max_a,
            source: origin.source.to_string(),
            velocity_violation: None,
            current_violation: None,
            data_findings: Vec::new(),
        };
        map.build_table();
        // checked once here: every strut built from the map asks, and a study's every run
        // (23 000 look-ups each for the current's check, 18e6 instructions a run)
        map.velocity_violation = map.find_monotonicity_violation();
        map.current_violation = map.find_current_monotonicity_violation();
        map.data_findings = super::data_checks::findings(&origin, v, i, dp, &map);
        Ok(map)
    }

    /// Tabulates the surface (see [`HermiteTable`]), refining the grid until the table is within
    /// 0.1 % of the surface's pressure drop (floor 1 kPa).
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
            let surface = &self.surface;
            let column = |v: f64| {
                let nodes = surface.nodes_at(v, span, (i_lo, i_hi));
                move |i: f64| nodes.node(i)
            };
            self.table = Arc::new(HermiteTable::build_by_column(
                column,
                (a_lo * hv, a_hi * hv),
                nv,
                (i_lo, i_hi),
                ni,
            ));
            self.table_deviation = self.measure_table_deviation();
            if self.table_deviation <= 1e-3 {
                break;
            }
        }
    }

    /// Largest deviation of the table from the spline on a check grid between the nodes over
    /// the measured range, relative to the local pressure drop (floor 1 kPa).
    fn measure_table_deviation(&self) -> f64 {
        let (i0, i1) = self.current_range();
        let current = |a: usize| i0 + (i1 - i0) * (a as f64 + 0.37) / 98.0;
        let velocity = |(lo, hi): (f64, f64), b: usize| lo + (hi - lo) * (b as f64 + 0.41) / 401.5;
        let deviation = |v: f64, i: f64, exact: f64| {
            (self.pressure_drop(v, i) - exact).abs() / exact.abs().max(1e3)
        };
        let mut worst: f64 = 0.0;
        if self.surface.continues_lines() {
            // the same velocities at every current (the data's whole span, within which the
            // map is the surface itself): a column of the surface serves every current
            let span = self.velocity_span();
            for b in 0..=400 {
                let v = velocity(span, b);
                let column = self.surface.column(v);
                for a in 0..=97 {
                    let i = current(a);
                    let ic = i.clamp(self.current_min_a, self.current_max_a);
                    let exact = if (span.0..=span.1).contains(&v) {
                        self.transform.inverse(column.eval(ic)).0
                    } else {
                        self.pressure_drop_spline(v, i)
                    };
                    worst = worst.max(deviation(v, i, exact));
                }
            }
        } else {
            for a in 0..=97 {
                let i = current(a);
                let range = self.velocity_range(i);
                for b in 0..=400 {
                    let v = velocity(range, b);
                    worst = worst.max(deviation(v, i, self.pressure_drop_spline(v, i)));
                }
            }
        }
        worst
    }

    /// What the data say about themselves (inversions in current, points the map does not
    /// reproduce), one message each, found when the map was built.
    pub fn data_findings(&self) -> &[String] {
        &self.data_findings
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

    /// Velocity range `(v_min, v_max)` over which the map uses its surface at current `i`
    /// (beyond it, the tangent): for the spline, the range measured at `i` (interpolated
    /// between the current lines, clamped to the data range); for PCHIP, which continues each
    /// line itself, the data's whole velocity span.
    pub fn velocity_range(&self, i: f64) -> (f64, f64) {
        if self.surface.continues_lines() {
            return self.velocity_span();
        }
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

    /// As [`ValveMap::pressure_drop`], from the interpolating surface itself (slower: the
    /// spline's kernel at every data point, or a PCHIP across the current lines).
    pub fn pressure_drop_spline(&self, v: f64, i: f64) -> f64 {
        let i = i.clamp(self.current_min_a, self.current_max_a);
        let (lo, hi) = self.velocity_range(i);
        if v < lo || v > hi {
            let edge = if v < lo { lo } else { hi };
            let (p, slope) = self.spline_with_slope(edge, i);
            p + slope * (v - edge)
        } else {
            self.transform.inverse(self.surface.eval(v, i)).0
        }
    }

    fn spline_with_slope(&self, v: f64, i: f64) -> (f64, f64) {
        let (lo, hi) = self.current_range();
        let n = self.surface.node(v, i, 1.0, (lo, hi));
        let (p, dpdy) = self.transform.inverse(n[0]);
        (p, dpdy * n[1])
    }

    /// Current range `(min, max)` of the data, A.
    pub fn current_range(&self) -> (f64, f64) {
        (self.current_min_a, self.current_max_a)
    }

    /// Velocity range of the data at any current, m/s.
    #[inline]
    pub fn velocity_span(&self) -> (f64, f64) {
        self.span
    }

    /// The transform in use.
    pub fn transform(&self) -> MapTransform {
        self.transform
    }

    /// The interpolation in use.
    pub fn method(&self) -> MapMethod {
        self.method
    }

    /// Where the data came from.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The first point of a 241 x 49 grid over the measured range at which the map increases
    /// with velocity (the drop must fall as the velocity rises: more compression speed, more
    /// drop), or `None` if it is monotonic. Returns `(velocity_m_s, current_a, increase_pa)`.
    pub fn monotonicity_violation(&self) -> Option<(f64, f64, f64)> {
        self.velocity_violation
    }

    fn find_monotonicity_violation(&self) -> Option<(f64, f64, f64)> {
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

impl ValveMap {
    /// The worst place of a 241 x 97 grid over the data's velocity span and current range at
    /// which the drop's magnitude falls as the current rises (less damping at more current),
    /// or `None` if it never does. Returns `(velocity_m_s, current_a, next_current_a,
    /// decrease_pa)`: from `current_a` to `next_current_a` the drop falls by `decrease_pa`.
    pub fn current_monotonicity_violation(&self) -> Option<(f64, f64, f64, f64)> {
        self.current_violation
    }

    fn find_current_monotonicity_violation(&self) -> Option<(f64, f64, f64, f64)> {
        let (i0, i1) = self.current_range();
        let (v0, v1) = self.velocity_span();
        let mut worst: Option<(f64, f64, f64, f64)> = None;
        for b in 0..241 {
            let v = v0 + (v1 - v0) * b as f64 / 240.0;
            let mut last = self.pressure_drop(v, i0).abs();
            for a in 1..97 {
                let (ia, ib) = (
                    i0 + (i1 - i0) * (a - 1) as f64 / 96.0,
                    i0 + (i1 - i0) * a as f64 / 96.0,
                );
                let p = self.pressure_drop(v, ib).abs();
                // round-off allowance of the table: 1e-7 of the local magnitude
                let fall = last - p;
                if fall > 1e-7 * last.max(1.0) && worst.map_or(true, |w| fall > w.3) {
                    worst = Some((v, ia, ib, fall));
                }
                last = p;
            }
        }
        worst
    }
}

/// The velocity range `(v_min, v_max)` of the lines together, m/s.
fn lines_span(lines: &[CurrentLine]) -> (f64, f64) {
    let lo = lines.iter().map(|l| l.v_min).fold(f64::INFINITY, f64::min);
    let hi = lines
        .iter()
        .map(|l| l.v_max)
        .fold(f64::NEG_INFINITY, f64::max);
    (lo, hi)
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
