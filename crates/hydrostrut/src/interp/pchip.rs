//! Piecewise cubic Hermite interpolation with Fritsch-Carlson monotone slopes.
//!
//! Slopes at the knots (Fritsch & Carlson 1980, Fritsch & Butland 1984), as SciPy's
//! `PchipInterpolator` and MATLAB's `pchip` compute them, with `h_k = x_{k+1} - x_k` and
//! secants `m_k = (y_{k+1} - y_k) / h_k`:
//!
//! ```text
//! interior: d_k = 0                          if m_{k-1} m_k <= 0
//!           (w1 + w2) / d_k = w1 / m_{k-1} + w2 / m_k,  w1 = 2 h_k + h_{k-1},  w2 = h_k + 2 h_{k-1}
//! ends:     d_0 = ((2 h_0 + h_1) m_0 - h_0 m_1) / (h_0 + h_1), then
//!           d_0 = 0 if sign(d_0) != sign(m_0); d_0 = 3 m_0 if sign(m_0) != sign(m_1) and |d_0| > 3 |m_0|
//! ```
//!
//! The interpolant preserves the monotonicity of the data. Outside the knots the value is held at
//! the end value (the friction tables this serves are constant at high speed); SciPy extrapolates
//! the end cubic instead, so the tests compare inside the knot range.

/// A monotone piecewise cubic Hermite interpolant.
#[derive(Debug, Clone, PartialEq)]
pub struct Pchip {
    x: Vec<f64>,
    y: Vec<f64>,
    d: Vec<f64>,
    /// A uniform grid of bins over the knot range, each holding the interval of its left edge
    /// (a start for the search of [`Pchip::interval`], which walks from it to the interval):
    /// bins per unit of `x`, and the interval of each bin.
    bin_scale: f64,
    bins: Vec<u32>,
    last_bin: i32,
}

/// Bins per knot interval of the search grid.
const BINS_PER_INTERVAL: usize = 8;

/// Why a PCHIP interpolant cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PchipError {
    /// Fewer than two knots.
    #[error("at least 2 knots are needed, got {0}")]
    TooFewKnots(usize),
    /// Knots not strictly increasing at this index.
    #[error("knot {0} does not increase strictly")]
    NotIncreasing(usize),
    /// A value is not finite.
    #[error("knot {0} is not finite")]
    NonFinite(usize),
}

fn sign(a: f64) -> f64 {
    if a > 0.0 {
        1.0
    } else if a < 0.0 {
        -1.0
    } else {
        0.0
    }
}

fn edge_slope(h0: f64, h1: f64, m0: f64, m1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if sign(d) != sign(m0) {
        0.0
    } else if sign(m0) != sign(m1) && d.abs() > 3.0 * m0.abs() {
        3.0 * m0
    } else {
        d
    }
}

impl Pchip {
    /// Builds the interpolant through `(x_k, y_k)`; `x` must increase strictly.
    ///
    /// ```
    /// use hydrostrut::interp::Pchip;
    /// let p = Pchip::new(&[0.0, 1.0, 2.0, 3.0], &[0.0, 1.0, 1.0, 4.0]).unwrap();
    /// assert_eq!(p.eval(1.0), 1.0);
    /// assert!((p.eval(1.5) - 1.0).abs() < 1e-15); // flat between equal values: no overshoot
    /// ```
    pub fn new(x: &[f64], y: &[f64]) -> Result<Self, PchipError> {
        let n = x.len();
        assert_eq!(n, y.len(), "x and y differ in length");
        if n < 2 {
            return Err(PchipError::TooFewKnots(n));
        }
        for k in 0..n {
            if !(x[k].is_finite() && y[k].is_finite()) {
                return Err(PchipError::NonFinite(k));
            }
            if k > 0 && x[k] <= x[k - 1] {
                return Err(PchipError::NotIncreasing(k));
            }
        }
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let m: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
        let mut d = vec![0.0; n];
        if n == 2 {
            d[0] = m[0];
            d[1] = m[0];
        } else {
            for k in 1..n - 1 {
                let (ml, mr) = (m[k - 1], m[k]);
                if sign(ml) != sign(mr) || ml == 0.0 || mr == 0.0 {
                    d[k] = 0.0;
                } else {
                    let w1 = 2.0 * h[k] + h[k - 1];
                    let w2 = h[k] + 2.0 * h[k - 1];
                    d[k] = (w1 + w2) / (w1 / ml + w2 / mr);
                }
            }
            d[0] = edge_slope(h[0], h[1], m[0], m[1]);
            d[n - 1] = edge_slope(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
        }
        let m = (BINS_PER_INTERVAL * (n - 1)).min(1 << 16);
        let bin_scale = m as f64 / (x[n - 1] - x[0]);
        let bins = (0..m)
            .map(|j| {
                let edge = x[0] + j as f64 / bin_scale;
                (x.partition_point(|&xk| xk <= edge).clamp(1, n - 1) - 1) as u32
            })
            .collect();
        Ok(Self {
            x: x.to_vec(),
            y: y.to_vec(),
            d,
            bin_scale,
            bins,
            last_bin: m as i32 - 1,
        })
    }

    /// Interval index `k` with `x_k <= x < x_{k+1}` (clamped to the knot range).
    #[inline]
    fn interval(&self, x: f64) -> usize {
        let n = self.x.len();
        // the bin's interval, then a walk to the largest k <= n - 2 with x_k <= x (either way,
        // so that the rounding of a bin's edge cannot mislead it): the interval a binary
        // search gives, in a step or two where the search takes log2(n)
        let (j, _) = super::hermite::cell((x - self.x[0]) * self.bin_scale, self.last_bin);
        let mut k = self.bins[j] as usize;
        while k + 2 < n && self.x[k + 1] <= x {
            k += 1;
        }
        while k > 0 && self.x[k] > x {
            k -= 1;
        }
        k
    }

    /// Value and derivative at `x`; held constant (derivative 0) outside the knot range.
    #[inline]
    pub fn eval_with_derivative(&self, x: f64) -> (f64, f64) {
        let n = self.x.len();
        if x <= self.x[0] {
            return (self.y[0], 0.0);
        }
        if x >= self.x[n - 1] {
            return (self.y[n - 1], 0.0);
        }
        let k = self.interval(x);
        let h = self.x[k + 1] - self.x[k];
        let t = (x - self.x[k]) / h;
        let (y0, y1, d0, d1) = (self.y[k], self.y[k + 1], self.d[k] * h, self.d[k + 1] * h);
        let w = super::hermite::basis(t);
        let v = w.h[0] * y0 + w.d[0] * d0 + w.h[1] * y1 + w.d[1] * d1;
        let dv = (w.hp[0] * (y0 - y1) + w.dp[0] * d0 + w.dp[1] * d1) / h;
        (v, dv)
    }

    /// Value at `x`; held at the end value outside the knot range.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        self.eval_with_derivative(x).0
    }

    /// Knot abscissae.
    pub fn knots(&self) -> &[f64] {
        &self.x
    }

    /// Knot values.
    pub fn values(&self) -> &[f64] {
        &self.y
    }

    /// Slopes at the knots.
    pub fn slopes(&self) -> &[f64] {
        &self.d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn is_monotone_on_monotone_data() {
        let x = [-1.0, -0.1, -0.01, 0.0, 0.01, 0.1, 1.0];
        let y = [-150.0, -140.0, -100.0, 0.0, 100.0, 140.0, 150.0];
        let p = Pchip::new(&x, &y).unwrap();
        let mut last = f64::NEG_INFINITY;
        for i in 0..=2000 {
            let v = p.eval(-1.0 + 2.0 * i as f64 / 2000.0);
            assert!(v >= last - 1e-12);
            last = v;
        }
    }

    #[test]
    fn derivative_equals_finite_differences() {
        let p = Pchip::new(&[0.0, 0.3, 1.0, 1.7, 3.0], &[0.0, 2.0, 1.0, 1.5, 4.0]).unwrap();
        for &x in &[0.1, 0.5, 1.2, 2.5] {
            let h = 1e-6;
            let fd = (p.eval(x + h) - p.eval(x - h)) / (2.0 * h);
            assert!((p.eval_with_derivative(x).1 - fd).abs() < 1e-6);
        }
    }

    #[test]
    fn the_binned_search_finds_the_binary_searchs_interval() {
        // the interval of a binary search over the knots, clamped to the knot range
        let reference = |x: &[f64], v: f64| {
            let n = x.len();
            x.partition_point(|&xk| xk <= v).clamp(1, n - 1) - 1
        };
        // knots crowded near zero and sparse beyond (a friction table's), a uniform set, and
        // two knots far apart with one close to the first
        let sets: [&[f64]; 3] = [
            &[
                -1.0, -0.3, -0.05, -0.011, -0.01, -0.002, 0.0, 0.003, 0.02, 0.5, 1.0,
            ],
            &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
            &[-1e3, -1e3 + 1e-9, 7.0, 2e4],
        ];
        for x in sets {
            let y: Vec<f64> = x.iter().map(|v| v * v).collect();
            let p = Pchip::new(x, &y).unwrap();
            let (lo, hi) = (x[0], x[x.len() - 1]);
            let mut probes: Vec<f64> = (0..=20_000)
                .map(|i| lo + (hi - lo) * i as f64 / 20_000.0)
                .collect();
            for &k in x {
                // every knot, and the floats on either side of it
                probes.extend([
                    k,
                    f64::from_bits(k.to_bits().wrapping_sub(1)),
                    f64::from_bits(k.to_bits().wrapping_add(1)),
                ]);
            }
            for v in probes.into_iter().filter(|v| *v > lo && *v < hi) {
                assert_eq!(p.interval(v), reference(x, v), "x = {v:e} in {x:?}");
            }
        }
    }

    #[test]
    fn rejects_unsorted_knots() {
        assert_eq!(
            Pchip::new(&[0.0, 1.0, 1.0], &[0.0, 1.0, 2.0]),
            Err(PchipError::NotIncreasing(2))
        );
        assert_eq!(Pchip::new(&[0.0], &[0.0]), Err(PchipError::TooFewKnots(1)));
    }
}
