//! Brent's method for a root of a scalar function in a bracket `[a, b]` with
//! `f(a) f(b) <= 0` (Brent 1973, *Algorithms for Minimization without Derivatives*, ch. 4;
//! the same algorithm as SciPy's `brentq`): inverse quadratic interpolation and secant steps,
//! safeguarded by bisection, so it never leaves the bracket and converges superlinearly.

/// Tolerances and iteration limit of [`brent`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrentOptions {
    /// Absolute tolerance on the root, in the unit of `x`.
    pub xtol: f64,
    /// Relative tolerance on the root.
    pub rtol: f64,
    /// Stop as soon as `|f(x)| <= ftol` (in the unit of `f`); 0 disables.
    pub ftol: f64,
    /// Largest number of iterations.
    pub max_iter: usize,
}

impl Default for BrentOptions {
    fn default() -> Self {
        Self {
            xtol: 2e-12,
            rtol: 4.0 * f64::EPSILON,
            ftol: 0.0,
            max_iter: 100,
        }
    }
}

/// A root found by [`brent`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// The root, in the unit of `x`.
    pub x: f64,
    /// `f(x)`.
    pub f: f64,
    /// Function evaluations spent.
    pub evaluations: usize,
}

/// Why [`brent`] failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BrentError {
    /// `f(a)` and `f(b)` have the same sign.
    NotBracketed {
        /// `f(a)`.
        fa: f64,
        /// `f(b)`.
        fb: f64,
    },
    /// The function returned a non-finite value at `x`.
    NonFinite {
        /// Where.
        x: f64,
    },
    /// The iteration limit was reached; the best estimate so far.
    MaxIterations(Root),
}

/// Finds a root of `f` in `[a, b]` by Brent's method. Allocates nothing.
///
/// ```
/// use hydrostrut::solve::{brent, BrentOptions};
/// let r = brent(|x| x * x - 2.0, 0.0, 2.0, BrentOptions::default()).unwrap();
/// assert!((r.x - 2f64.sqrt()).abs() < 1e-12);
/// ```
pub fn brent<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    opt: BrentOptions,
) -> Result<Root, BrentError> {
    let (mut xpre, mut xcur) = (a, b);
    let mut fpre = f(xpre);
    let mut fcur = f(xcur);
    let mut evaluations = 2;
    if !fpre.is_finite() {
        return Err(BrentError::NonFinite { x: xpre });
    }
    if !fcur.is_finite() {
        return Err(BrentError::NonFinite { x: xcur });
    }
    if fpre == 0.0 {
        return Ok(Root {
            x: xpre,
            f: fpre,
            evaluations,
        });
    }
    if fcur == 0.0 {
        return Ok(Root {
            x: xcur,
            f: fcur,
            evaluations,
        });
    }
    if fpre.signum() == fcur.signum() {
        return Err(BrentError::NotBracketed { fa: fpre, fb: fcur });
    }
    let (mut xblk, mut fblk) = (0.0, 0.0);
    let (mut spre, mut scur) = (0.0, 0.0);
    for _ in 0..opt.max_iter {
        if fpre != 0.0 && fcur != 0.0 && fpre.signum() != fcur.signum() {
            xblk = xpre;
            fblk = fpre;
            spre = xcur - xpre;
            scur = spre;
        }
        if fblk.abs() < fcur.abs() {
            xpre = xcur;
            xcur = xblk;
            xblk = xpre;
            fpre = fcur;
            fcur = fblk;
            fblk = fpre;
        }
        let delta = (opt.xtol + opt.rtol * xcur.abs()) / 2.0;
        let sbis = (xblk - xcur) / 2.0;
        if fcur == 0.0 || sbis.abs() < delta || (opt.ftol > 0.0 && fcur.abs() <= opt.ftol) {
            return Ok(Root {
                x: xcur,
                f: fcur,
                evaluations,
            });
        }
        if spre.abs() > delta && fcur.abs() < fpre.abs() {
            let stry = if xpre == xblk {
                // secant
                -fcur * (xcur - xpre) / (fcur - fpre)
            } else {
                // inverse quadratic interpolation
                let dpre = (fpre - fcur) / (xpre - xcur);
                let dblk = (fblk - fcur) / (xblk - xcur);
                -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            };
            if 2.0 * stry.abs() < spre.abs().min(3.0 * sbis.abs() - delta) {
                spre = scur;
                scur = stry;
            } else {
                spre = sbis;
                scur = sbis;
            }
        } else {
            spre = sbis;
            scur = sbis;
        }
        xpre = xcur;
        fpre = fcur;
        if scur.abs() > delta {
            xcur += scur;
        } else {
            xcur += if sbis > 0.0 { delta } else { -delta };
        }
        fcur = f(xcur);
        evaluations += 1;
        if !fcur.is_finite() {
            return Err(BrentError::NonFinite { x: xcur });
        }
    }
    Err(BrentError::MaxIterations(Root {
        x: xcur,
        f: fcur,
        evaluations,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_of_standard_problems() {
        let o = BrentOptions::default();
        let r = brent(|x: f64| x.cos() - x, 0.0, 1.0, o).unwrap();
        assert!((r.x - 0.739_085_133_215_160_6).abs() < 1e-12);
        // SciPy: brentq(lambda x: x**3 - 2*x - 5, 2, 3) = 2.094551481542327
        let r = brent(|x: f64| x * x * x - 2.0 * x - 5.0, 2.0, 3.0, o).unwrap();
        assert!((r.x - 2.094_551_481_542_327).abs() < 1e-12);
        let r = brent(|x: f64| x.exp() - 1e3, 0.0, 20.0, o).unwrap();
        assert!((r.x - 1e3f64.ln()).abs() < 1e-11);
        assert!(r.evaluations < 20);
    }

    #[test]
    fn rejects_a_missing_bracket() {
        let e = brent(|x| x * x + 1.0, -1.0, 1.0, BrentOptions::default()).unwrap_err();
        assert!(matches!(e, BrentError::NotBracketed { .. }));
    }
}
