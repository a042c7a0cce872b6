//! The cubic Hermite basis on the unit interval, shared by every piecewise cubic Hermite
//! interpolant of the crate (PCHIP, the tabulated ideal-gas heat capacity, the tabulated valve
//! map):
//!
//! ```text
//! p(s) = h0(s) y0 + h1(s) y1 + h [d0(s) y0' + d1(s) y1'],   s = (x - x0) / h in [0, 1]
//! h0 = 2s^3 - 3s^2 + 1,  h1 = -2s^3 + 3s^2,  d0 = s^3 - 2s^2 + s,  d1 = s^3 - s^2
//! ```

/// The four basis functions at `s` and their derivatives in `s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Basis {
    /// Value bases `h0, h1` (weights of the end values).
    pub h: [f64; 2],
    /// Derivative bases `d0, d1` (weights of the end slopes times the interval).
    pub d: [f64; 2],
    /// `dh0/ds, dh1/ds`.
    pub hp: [f64; 2],
    /// `dd0/ds, dd1/ds`.
    pub dp: [f64; 2],
}

/// The cell of a position `u` on a uniform grid of unit spacing whose last cell is `last`: the
/// index `k = floor(u)` of its left node, clamped to `0..=last`, and `u - k` (in `[0, 1)` inside
/// the grid, 1 at its last node), for `u < 2^31`; NaN gives the cell 0. The same as
/// `(u.floor() as usize).min(last)`, in a few instructions where that takes a call of `floor`
/// and saturating conversions to and from 64 bits (x86-64's baseline has no rounding and no
/// unsigned conversion instruction).
///
/// ```
/// use hydrostrut::interp::hermite::cell;
/// assert_eq!(cell(3.25, 9), (3, 0.25));
/// assert_eq!(cell(10.0, 9), (9, 1.0)); // the last node: the end of the last cell
/// assert_eq!(cell(-0.5, 9), (0, -0.5));
/// assert_eq!(cell(f64::NAN, 9).0, 0);
/// ```
#[inline(always)]
pub fn cell(u: f64, last: i32) -> (usize, f64) {
    let k = (u as i32).clamp(0, last);
    (k as usize, u - f64::from(k))
}

/// The basis at `s`.
///
/// ```
/// let b = hydrostrut::interp::hermite::basis(0.25);
/// // the value bases sum to one, their derivatives to zero
/// assert!((b.h[0] + b.h[1] - 1.0).abs() < 1e-15 && (b.hp[0] + b.hp[1]).abs() < 1e-15);
/// ```
#[inline]
pub fn basis(s: f64) -> Basis {
    let s2 = s * s;
    let s3 = s2 * s;
    Basis {
        h: [2.0 * s3 - 3.0 * s2 + 1.0, -2.0 * s3 + 3.0 * s2],
        d: [s3 - 2.0 * s2 + s, s3 - s2],
        hp: [6.0 * s2 - 6.0 * s, -6.0 * s2 + 6.0 * s],
        dp: [3.0 * s2 - 4.0 * s + 1.0, 3.0 * s2 - 2.0 * s],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_equal_finite_differences_and_ends_interpolate() {
        let b0 = basis(0.0);
        let b1 = basis(1.0);
        assert_eq!((b0.h, b0.d), ([1.0, 0.0], [0.0, 0.0]));
        assert_eq!((b1.h, b1.d), ([0.0, 1.0], [0.0, 0.0]));
        assert_eq!((b0.dp, b1.dp), ([1.0, 0.0], [0.0, 1.0]));
        let e = 1e-6;
        for s in [0.1, 0.37, 0.8] {
            let (a, b, c) = (basis(s - e), basis(s + e), basis(s));
            for k in 0..2 {
                assert!(((b.h[k] - a.h[k]) / (2.0 * e) - c.hp[k]).abs() < 1e-9);
                assert!(((b.d[k] - a.d[k]) / (2.0 * e) - c.dp[k]).abs() < 1e-9);
            }
        }
    }
}
