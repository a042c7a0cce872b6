//! The transform of the pressure drop before interpolation: the paper interpolates the drop
//! itself; hydrostrut by default interpolates `asinh(dp / p_s)`, linear below the scale `p_s` and
//! logarithmic above, which keeps the spline monotonic on lock-up data.

/// Which transform the map interpolates in, as the configuration names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum TransformKind {
    /// The paper's direct spline of the pressure drop.
    None,
    /// Spline of `asinh(dp / scale)`.
    Asinh,
}

crate::choice_parameter!(TransformKind, ["none", "asinh"]);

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
    /// The transform of `kind` with the scale `scale_pa` (Pa; used by `asinh`).
    pub fn new(kind: TransformKind, scale_pa: f64) -> Self {
        match kind {
            TransformKind::None => Self::None,
            TransformKind::Asinh => Self::Asinh { scale_pa },
        }
    }

    #[inline]
    pub(crate) fn forward(&self, dp: f64) -> f64 {
        match *self {
            Self::None => dp,
            Self::Asinh { scale_pa } => (dp / scale_pa).asinh(),
        }
    }

    /// Inverse transform and its derivative `d dp / d y`.
    #[inline]
    pub(crate) fn inverse(&self, y: f64) -> (f64, f64) {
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
