//! The velocity of a measured displacement by a Savitzky-Golay derivative filter.
//!
//! A bench's displacement transducer is noisy; the central difference
//! `v_k = (x_{k+1} - x_{k-1}) / (t_{k+1} - t_{k-1})` amplifies that noise by `1/dt` (10 um of
//! noise at 1 kHz is 7 mm/s of velocity noise), enough to flip the sign of the friction force
//! near the reversals. The filter fits, at every sample `k`, the polynomial of degree `p`
//!
//! `x(t) ~ c_0 + c_1 (t - t_k) + ... + c_p (t - t_k)^p`
//!
//! to the `2m + 1` samples of a window around `t_k` by least squares and takes `v_k = c_1`
//! (Savitzky & Golay 1964, Anal. Chem. 36(8), 1627-1639). Near the ends the window is the first
//! (last) `2m + 1` samples, evaluated at `t_k`: SciPy's
//! `savgol_filter(x, 2m + 1, p, deriv=1, delta=dt, mode="interp")` on a uniform grid, which the
//! tests reproduce (`scripts/reference/savgol.py`). On a non-uniform grid the same fit is made
//! with the samples' own times, so a polynomial of degree `<= p` gives its exact derivative.
//!
//! The filter's frequency response: for `p = 2` or `3` it passes the derivative of signals
//! well below `f_s / (2m + 1)` (a 1.5 Hz stroke at 1 kHz with `2m + 1 = 51`: 0.4 % gain loss)
//! and suppresses noise above it.

use nalgebra::{DMatrix, DVector};

/// A window or order the filter cannot use, or a series too short for it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FilterError {
    /// The window is not an odd number of samples of at least 3.
    #[error("velocity filter window {window}: must be an odd number of samples, at least 3")]
    Window {
        /// Samples asked for.
        window: usize,
    },
    /// The polynomial order does not fit the window.
    #[error(
        "velocity filter order {order}: must be at least 1 and below the window ({window} samples)"
    )]
    Order {
        /// Order asked for.
        order: usize,
        /// Window, samples.
        window: usize,
    },
    /// Fewer samples than the window.
    #[error("velocity filter: the series has {samples} samples, fewer than the window ({window})")]
    TooShort {
        /// Samples in the series.
        samples: usize,
        /// Window, samples.
        window: usize,
    },
}

/// A Savitzky-Golay derivative filter: window `2m + 1` samples, polynomial order `p`.
///
/// ```
/// use hydrostrut::input::VelocityFilter;
/// let f = VelocityFilter::new(7, 2).unwrap();
/// let t: Vec<f64> = (0..20).map(|k| 0.001 * k as f64).collect();
/// let x: Vec<f64> = t.iter().map(|t| 0.5 * t * t - 0.2 * t).collect(); // v = t - 0.2
/// let v = f.velocity(&t, &x).unwrap();
/// assert!(v.iter().zip(&t).all(|(v, t)| (v - (t - 0.2)).abs() < 1e-12));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VelocityFilter {
    /// Window, samples (odd, at least 3).
    pub window: usize,
    /// Polynomial order `p` (at least 1, below the window).
    pub order: usize,
}

impl VelocityFilter {
    /// A filter of `window` samples and polynomial `order`, checked.
    pub fn new(window: usize, order: usize) -> Result<Self, FilterError> {
        if window < 3 || window % 2 == 0 {
            return Err(FilterError::Window { window });
        }
        if order < 1 || order >= window {
            return Err(FilterError::Order { order, window });
        }
        Ok(Self { window, order })
    }

    /// The velocity `dx/dt` at every sample of `x(t)`, m/s for m and s (`t` increasing).
    pub fn velocity(&self, t: &[f64], x: &[f64]) -> Result<Vec<f64>, FilterError> {
        let (n, w) = (t.len().min(x.len()), self.window);
        if n < w {
            return Err(FilterError::TooShort {
                samples: n,
                window: w,
            });
        }
        let m = w / 2;
        let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
        let uniform = t
            .windows(2)
            .all(|p| ((p[1] - p[0]) - dt).abs() <= 1e-9 * dt.abs());
        // interior weights of a uniform grid, the same at every sample
        let interior = uniform.then(|| {
            let offsets: Vec<f64> = (0..w).map(|j| (j as f64 - m as f64) * dt).collect();
            derivative_weights(&offsets, self.order)
        });
        let mut v = vec![0.0; n];
        let mut offsets = vec![0.0; w];
        for k in 0..n {
            let start = k.saturating_sub(m).min(n - w);
            let own;
            let weights = match &interior {
                Some(c) if start + m == k => c,
                _ => {
                    for (o, tj) in offsets.iter_mut().zip(&t[start..start + w]) {
                        *o = tj - t[k];
                    }
                    own = derivative_weights(&offsets, self.order);
                    &own
                }
            };
            v[k] = weights
                .iter()
                .zip(&x[start..start + w])
                .map(|(c, x)| c * x)
                .sum();
        }
        Ok(v)
    }
}

/// The weights `c_j` with `dx/dt(0) ~ sum_j c_j x(o_j)`: row 1 of the least-squares solution
/// of the Vandermonde system in the offsets `o_j` (scaled to [-1, 1], QR).
fn derivative_weights(offsets: &[f64], order: usize) -> Vec<f64> {
    let scale = offsets.iter().fold(0.0f64, |a, o| a.max(o.abs()));
    let vander = DMatrix::from_fn(offsets.len(), order + 1, |i, j| {
        (offsets[i] / scale).powi(j as i32)
    });
    let qr = vander.qr();
    let (q, r) = (qr.q(), qr.r());
    // w^T = e_1^T R^-1 Q^T: solve R^T z = e_1, then w = Q z
    let mut e1 = DVector::zeros(order + 1);
    e1[1] = 1.0;
    let z = r
        .transpose()
        .solve_lower_triangular(&e1)
        .unwrap_or_else(|| DVector::zeros(order + 1));
    (q * z).iter().map(|c| c / scale).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomials_up_to_the_order_are_differentiated_exactly_on_any_grid() {
        // a non-uniform grid: the fit uses the samples' own times
        let t: Vec<f64> = (0..60)
            .map(|k| 0.002 * k as f64 + 3e-4 * (k as f64 * 0.7).sin())
            .collect();
        let x: Vec<f64> = t
            .iter()
            .map(|t| 0.01 - 0.3 * t + 2.0 * t * t - 4.0 * t * t * t)
            .collect();
        let f = VelocityFilter::new(9, 3).unwrap();
        let v = f.velocity(&t, &x).unwrap();
        for (k, t) in t.iter().enumerate() {
            let exact = -0.3 + 4.0 * t - 12.0 * t * t;
            assert!((v[k] - exact).abs() < 1e-9, "{k}: {} {exact}", v[k]);
        }
        // a cubic is not exact for order 2 away from the centre of symmetry
        let v2 = VelocityFilter::new(9, 2).unwrap().velocity(&t, &x).unwrap();
        assert!((v2[0] - (-0.3)).abs() > 1e-6);
    }

    #[test]
    fn bad_windows_orders_and_short_series_are_named() {
        assert!(VelocityFilter::new(4, 2).is_err());
        assert!(VelocityFilter::new(1, 0).is_err());
        let e = VelocityFilter::new(5, 5).unwrap_err();
        assert!(e.to_string().contains("order 5"), "{e}");
        let e = VelocityFilter::new(5, 2)
            .unwrap()
            .velocity(&[0.0, 1.0], &[0.0, 1.0])
            .unwrap_err();
        assert!(e.to_string().contains("2 samples"), "{e}");
    }
}
