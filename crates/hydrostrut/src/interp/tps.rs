//! Thin-plate spline interpolation of scattered 2-D data.
//!
//! ```text
//! f(x) = sum_i w_i phi(|x - x_i|) + c_0 + c_1 x_1 + c_2 x_2,    phi(r) = r^2 ln r
//! [ K  P ] [w]   [y]
//! [ P' 0 ] [c] = [0],    K_ij = phi(|x_i - x_j|),  P_i = (1, x_i1, x_i2)
//! ```
//!
//! Duchon (1977); the interpolant of minimal bending energy through the data, the same as
//! SciPy's `RBFInterpolator(kernel="thin_plate_spline", smoothing=0)` (degree-1 polynomial tail)
//! and MATLAB's `tpaps` with smoothing 1. The polynomial columns are shifted and scaled for
//! conditioning (as SciPy does), which leaves the interpolant unchanged.

use nalgebra::{DMatrix, DVector};

/// A thin-plate spline through scattered points `(x1, x2) -> y`.
#[derive(Debug, Clone, PartialEq)]
pub struct ThinPlateSpline {
    centers: Vec<[f64; 2]>,
    weights: Vec<f64>,
    /// Polynomial coefficients on the shifted and scaled coordinates.
    poly: [f64; 3],
    shift: [f64; 2],
    scale: [f64; 2],
}

/// Why a thin-plate spline cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TpsError {
    /// Fewer than three points.
    #[error("a thin-plate spline needs at least 3 points, got {0}")]
    TooFewPoints(usize),
    /// Two points coincide.
    #[error("points {0} and {1} coincide")]
    Duplicate(usize, usize),
    /// The points are collinear or the system is singular.
    #[error("the interpolation system is singular (points collinear?)")]
    Singular,
    /// A value is not finite.
    #[error("point {0} is not finite")]
    NonFinite(usize),
}

#[inline]
fn phi(r2: f64) -> f64 {
    if r2 > 0.0 {
        0.5 * r2 * r2.ln()
    } else {
        0.0
    }
}

impl ThinPlateSpline {
    /// Fits the spline through `points` (`x1, x2`) with values `values`.
    ///
    /// ```
    /// use hydrostrut::interp::ThinPlateSpline;
    /// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0], [0.5, 0.3]];
    /// let vals = [1.0, 2.0, 0.0, 5.0, 1.5];
    /// let s = ThinPlateSpline::fit(&pts, &vals).unwrap();
    /// for (p, v) in pts.iter().zip(vals) {
    ///     assert!((s.eval(p[0], p[1]) - v).abs() < 1e-12);
    /// }
    /// ```
    pub fn fit(points: &[[f64; 2]], values: &[f64]) -> Result<Self, TpsError> {
        let n = points.len();
        assert_eq!(n, values.len(), "points and values differ in length");
        if n < 3 {
            return Err(TpsError::TooFewPoints(n));
        }
        for (i, (p, v)) in points.iter().zip(values).enumerate() {
            if !(p[0].is_finite() && p[1].is_finite() && v.is_finite()) {
                return Err(TpsError::NonFinite(i));
            }
        }
        for i in 0..n {
            for j in i + 1..n {
                if points[i] == points[j] {
                    return Err(TpsError::Duplicate(i, j));
                }
            }
        }
        let mut shift = [0.0; 2];
        let mut scale = [1.0; 2];
        for d in 0..2 {
            let lo = points.iter().map(|p| p[d]).fold(f64::INFINITY, f64::min);
            let hi = points
                .iter()
                .map(|p| p[d])
                .fold(f64::NEG_INFINITY, f64::max);
            shift[d] = 0.5 * (lo + hi);
            scale[d] = if hi > lo { 0.5 * (hi - lo) } else { 1.0 };
        }
        let m = n + 3;
        let mut a = DMatrix::<f64>::zeros(m, m);
        let mut b = DVector::<f64>::zeros(m);
        for i in 0..n {
            for j in 0..n {
                let dx = points[i][0] - points[j][0];
                let dy = points[i][1] - points[j][1];
                a[(i, j)] = phi(dx * dx + dy * dy);
            }
            let q = [
                1.0,
                (points[i][0] - shift[0]) / scale[0],
                (points[i][1] - shift[1]) / scale[1],
            ];
            for k in 0..3 {
                a[(i, n + k)] = q[k];
                a[(n + k, i)] = q[k];
            }
            b[i] = values[i];
        }
        let sol = a.lu().solve(&b).ok_or(TpsError::Singular)?;
        if sol.iter().any(|x| !x.is_finite()) {
            return Err(TpsError::Singular);
        }
        let s = Self {
            centers: points.to_vec(),
            weights: sol.as_slice()[..n].to_vec(),
            poly: [sol[n], sol[n + 1], sol[n + 2]],
            shift,
            scale,
        };
        // A singular system can pass LU with round-off: require exactness at the data.
        let span = values
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(1e-300);
        for (p, v) in points.iter().zip(values) {
            if (s.eval(p[0], p[1]) - v).abs() > 1e-6 * span {
                return Err(TpsError::Singular);
            }
        }
        Ok(s)
    }

    /// Value of the spline at `(x1, x2)`. Allocates nothing; cost linear in the point count.
    #[inline]
    pub fn eval(&self, x1: f64, x2: f64) -> f64 {
        let mut sum = self.poly[0]
            + self.poly[1] * (x1 - self.shift[0]) / self.scale[0]
            + self.poly[2] * (x2 - self.shift[1]) / self.scale[1];
        for (c, w) in self.centers.iter().zip(&self.weights) {
            let dx = x1 - c[0];
            let dy = x2 - c[1];
            sum += w * phi(dx * dx + dy * dy);
        }
        sum
    }

    /// Partial derivatives `(df/dx1, df/dx2)` at `(x1, x2)`.
    pub fn gradient(&self, x1: f64, x2: f64) -> [f64; 2] {
        // d/dx (r^2 ln r) = x (2 ln r + 1) = x (ln r^2 + 1)
        let mut g = [self.poly[1] / self.scale[0], self.poly[2] / self.scale[1]];
        for (c, w) in self.centers.iter().zip(&self.weights) {
            let dx = x1 - c[0];
            let dy = x2 - c[1];
            let r2 = dx * dx + dy * dy;
            if r2 > 0.0 {
                let f = w * (r2.ln() + 1.0);
                g[0] += f * dx;
                g[1] += f * dy;
            }
        }
        g
    }

    /// Number of data points.
    pub fn len(&self) -> usize {
        self.centers.len()
    }

    /// Whether the spline has no points (never true for a fitted spline).
    pub fn is_empty(&self) -> bool {
        self.centers.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_linear_functions_exactly() {
        let pts: Vec<[f64; 2]> = (0..20)
            .map(|i| {
                let t = i as f64;
                [(t * 0.37).sin() * 3.0, (t * 0.91).cos() * 2.0 + t * 0.1]
            })
            .collect();
        let vals: Vec<f64> = pts.iter().map(|p| 2.0 - 3.0 * p[0] + 0.5 * p[1]).collect();
        let s = ThinPlateSpline::fit(&pts, &vals).unwrap();
        for &(x, y) in &[(0.3, 0.2), (-1.0, 1.5), (2.0, -0.5)] {
            assert!((s.eval(x, y) - (2.0 - 3.0 * x + 0.5 * y)).abs() < 1e-9);
        }
        assert!(s.weights.iter().all(|w| w.abs() < 1e-9));
    }

    #[test]
    fn gradient_equals_finite_differences() {
        let pts = [
            [0.0, 0.0],
            [1.0, 0.2],
            [0.1, 1.0],
            [1.0, 1.0],
            [0.5, 0.4],
            [0.8, 0.6],
        ];
        let vals = [1.0, 2.0, 0.0, 5.0, 1.5, -1.0];
        let s = ThinPlateSpline::fit(&pts, &vals).unwrap();
        let (x, y, h) = (0.33, 0.71, 1e-6);
        let g = s.gradient(x, y);
        let gx = (s.eval(x + h, y) - s.eval(x - h, y)) / (2.0 * h);
        let gy = (s.eval(x, y + h) - s.eval(x, y - h)) / (2.0 * h);
        assert!((g[0] - gx).abs() < 1e-6 && (g[1] - gy).abs() < 1e-6);
    }

    #[test]
    fn rejects_bad_point_sets() {
        assert!(matches!(
            ThinPlateSpline::fit(&[[0.0, 0.0], [1.0, 1.0]], &[0.0, 1.0]),
            Err(TpsError::TooFewPoints(2))
        ));
        assert!(matches!(
            ThinPlateSpline::fit(&[[0.0, 0.0], [1.0, 1.0], [0.0, 0.0]], &[0.0, 1.0, 2.0]),
            Err(TpsError::Duplicate(0, 2))
        ));
        assert!(
            ThinPlateSpline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]], &[0.0, 1.0, 3.0]).is_err()
        );
    }
}
