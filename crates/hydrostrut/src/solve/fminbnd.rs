//! Bounded scalar minimisation by Brent's method (golden section with parabolic interpolation;
//! Brent 1973, ch. 5; Forsythe, Malcolm & Moler's `fmin`): the algorithm behind MATLAB's
//! `fminbnd` and SciPy's `minimize_scalar(method="bounded")`, whose iteration this follows step
//! for step (same first point `a + 0.382 (b - a)`, same tolerances `sqrt(eps) |x| + xatol / 3`).
//!
//! The paper's flow split (Section 5.1) used `fminbnd` on the absolute equilibrium residual.

/// Options of [`fminbnd`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FminbndOptions {
    /// Absolute tolerance on `x` (MATLAB `TolX`, SciPy `xatol`).
    pub xatol: f64,
    /// Largest number of function evaluations (MATLAB `MaxFunEvals`, SciPy `maxiter`).
    pub max_evaluations: usize,
    /// Stop as soon as `f(x) <= fstop` (`-inf` disables; not in MATLAB or SciPy).
    pub fstop: f64,
}

impl Default for FminbndOptions {
    fn default() -> Self {
        Self {
            xatol: 1e-5,
            max_evaluations: 500,
            fstop: f64::NEG_INFINITY,
        }
    }
}

/// Result of [`fminbnd`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Minimum {
    /// Minimiser.
    pub x: f64,
    /// `f(x)`.
    pub f: f64,
    /// Function evaluations spent.
    pub evaluations: usize,
    /// Whether the tolerance (or `fstop`) was met within the evaluation limit.
    pub converged: bool,
}

/// Minimises `f` on `[a, b]`. Allocates nothing.
///
/// ```
/// use hydrostrut::solve::{fminbnd, FminbndOptions};
/// let m = fminbnd(|x| (x - 0.3).powi(2) + 1.0, 0.0, 1.0, FminbndOptions::default());
/// assert!((m.x - 0.3).abs() < 1e-5 && m.converged);
/// ```
pub fn fminbnd<F: FnMut(f64) -> f64>(mut f: F, a: f64, b: f64, opt: FminbndOptions) -> Minimum {
    let sqrt_eps = (2.2e-16f64).sqrt();
    let golden_mean = 0.5 * (3.0 - 5f64.sqrt());
    let (mut a, mut b) = (a, b);
    let mut fulc = a + golden_mean * (b - a);
    let (mut nfc, mut xf) = (fulc, fulc);
    let (mut rat, mut e) = (0.0f64, 0.0f64);
    let mut fx = f(xf);
    let mut num = 1;
    let (mut ffulc, mut fnfc) = (fx, fx);
    let mut xm = 0.5 * (a + b);
    let mut tol1 = sqrt_eps * xf.abs() + opt.xatol / 3.0;
    let mut tol2 = 2.0 * tol1;
    let mut converged = true;
    while (xf - xm).abs() > tol2 - 0.5 * (b - a) {
        if fx <= opt.fstop {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            golden = false;
            let mut r = (xf - nfc) * (fx - ffulc);
            let mut q = (xf - fulc) * (fx - fnfc);
            let mut p = (xf - fulc) * q - (xf - nfc) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            r = e;
            e = rat;
            if p.abs() < (0.5 * q * r).abs() && p > q * (a - xf) && p < q * (b - xf) {
                rat = p / q;
                let x = xf + rat;
                if (x - a) < tol2 || (b - x) < tol2 {
                    let si = if xm - xf >= 0.0 { 1.0 } else { -1.0 };
                    rat = tol1 * si;
                }
            } else {
                golden = true;
            }
        }
        if golden {
            e = if xf >= xm { a - xf } else { b - xf };
            rat = golden_mean * e;
        }
        let si = if rat >= 0.0 { 1.0 } else { -1.0 };
        let x = xf + si * rat.abs().max(tol1);
        let fu = f(x);
        num += 1;
        if fu <= fx {
            if x >= xf {
                a = xf;
            } else {
                b = xf;
            }
            fulc = nfc;
            ffulc = fnfc;
            nfc = xf;
            fnfc = fx;
            xf = x;
            fx = fu;
        } else {
            if x < xf {
                a = x;
            } else {
                b = x;
            }
            if fu <= fnfc || nfc == xf {
                fulc = nfc;
                ffulc = fnfc;
                nfc = x;
                fnfc = fu;
            } else if fu <= ffulc || fulc == xf || fulc == nfc {
                fulc = x;
                ffulc = fu;
            }
        }
        xm = 0.5 * (a + b);
        tol1 = sqrt_eps * xf.abs() + opt.xatol / 3.0;
        tol2 = 2.0 * tol1;
        if num >= opt.max_evaluations {
            converged = false;
            break;
        }
    }
    Minimum {
        x: xf,
        f: fx,
        evaluations: num,
        converged,
    }
}
