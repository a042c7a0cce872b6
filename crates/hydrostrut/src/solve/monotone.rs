//! The root of an increasing scalar function, `g(x) = 0`, by Newton's method safeguarded by
//! bisection inside a bracket that is found by expansion from a start (the `rtsafe` scheme of
//! Press et al., *Numerical Recipes*, 3rd ed., Section 9.4, with the bracket searched for as in
//! their `zbrac`).
//!
//! `g` returns its value and its slope `g'(x) >= 0`. A Newton step that would leave the bracket,
//! or that does not halve the step before it, is replaced by a bisection, so the iteration never
//! leaves the bracket and converges quadratically where `g` is smooth. A value of `+inf` (or
//! `-inf`) is taken as "beyond the root" on that side (a caller's domain limit, an accumulator
//! bottoming), NaN as an error. A jump of `g` across zero (a relief valve's cracking pressure)
//! is found as the point of the jump.

use super::Root;

/// Tolerances and limits of [`increasing_root`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MonotoneOptions {
    /// Absolute tolerance on the root, in the unit of `x`.
    pub xtol: f64,
    /// Relative tolerance on the root.
    pub rtol: f64,
    /// Stop as soon as `|g(x)| <= ftol`; 0 disables.
    pub ftol: f64,
    /// Largest number of evaluations.
    pub max_evaluations: usize,
}

impl Default for MonotoneOptions {
    fn default() -> Self {
        Self {
            xtol: 0.0,
            rtol: 1e-14,
            ftol: 0.0,
            max_evaluations: 200,
        }
    }
}

/// Why [`increasing_root`] failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MonotoneError {
    /// No sign change within `2^60` start steps of the start.
    NoBracket {
        /// The farthest point tried.
        x: f64,
        /// `g` there.
        g: f64,
    },
    /// `g` returned NaN at `x`.
    NotANumber {
        /// Where.
        x: f64,
    },
    /// The evaluation limit was reached; the best estimate so far (`g` was last called there).
    MaxEvaluations(Root),
}

/// Finds the root of the increasing function `g` (value and slope), starting from `x0` and
/// expanding by steps of at least `step` (> 0, the scale of `x`) until the root is bracketed.
/// The last call of `g` is at the root returned, so a caller may keep what that call computed.
/// Allocates nothing.
///
/// ```
/// use hydrostrut::solve::{increasing_root, MonotoneOptions};
/// // x^3 + x = 10 has the root 2
/// let r = increasing_root(|x| (x * x * x + x - 10.0, 3.0 * x * x + 1.0), 0.0, 1.0,
///                         MonotoneOptions::default()).unwrap();
/// assert!((r.x - 2.0).abs() < 1e-13);
/// ```
pub fn increasing_root<F: FnMut(f64) -> (f64, f64)>(
    mut g: F,
    x0: f64,
    step: f64,
    opts: MonotoneOptions,
) -> Result<Root, MonotoneError> {
    let mut evaluations = 0;
    let mut eval = |x: f64, n: &mut usize| -> Result<(f64, f64), MonotoneError> {
        *n += 1;
        let (v, s) = g(x);
        if v.is_nan() {
            Err(MonotoneError::NotANumber { x })
        } else {
            Ok((v, s))
        }
    };
    let done = |x: f64, v: f64, n: usize| Root {
        x,
        f: v,
        evaluations: n,
    };
    let (g0, s0) = eval(x0, &mut evaluations)?;
    if g0 == 0.0 || g0.abs() <= opts.ftol {
        return Ok(done(x0, g0, evaluations));
    }
    // bracket: a first Newton step, then doubling steps away from the start
    let dir = if g0 < 0.0 { 1.0 } else { -1.0 };
    let (mut lo, mut hi) = (x0, x0);
    let (mut glo, mut ghi) = (g0, g0);
    let newton = x0 - g0 / s0;
    let mut far = if s0 > 0.0 && newton.is_finite() && (newton - x0) * dir > 0.0 {
        newton + dir * 0.01 * (newton - x0).abs()
    } else {
        x0 + dir * step
    };
    let mut reach = (far - x0).abs().max(step);
    let mut last = (x0, g0, s0);
    for _ in 0..64 {
        let (v, s) = eval(far, &mut evaluations)?;
        last = (far, v, s);
        if v == 0.0 {
            return Ok(done(far, v, evaluations));
        }
        if (v > 0.0) == (dir > 0.0) {
            if dir > 0.0 {
                (hi, ghi) = (far, v);
            } else {
                (lo, glo) = (far, v);
            }
            break;
        }
        if dir > 0.0 {
            (lo, glo) = (far, v);
        } else {
            (hi, ghi) = (far, v);
        }
        reach *= 2.0;
        far = x0 + dir * reach;
    }
    if !(glo < 0.0 && ghi > 0.0) {
        // never bracketed
        return Err(MonotoneError::NoBracket {
            x: last.0,
            g: last.1,
        });
    }
    // safeguarded Newton from the better end
    let (mut x, mut v, mut s) = if last.1.is_finite() && last.1.abs() < g0.abs() {
        last
    } else {
        (x0, g0, s0)
    };
    if !v.is_finite() {
        x = 0.5 * (lo + hi);
        (v, s) = eval(x, &mut evaluations)?;
    }
    let mut dx_old = hi - lo;
    // |g| before the last Newton step (a step that does not halve it gives way to bisection)
    let mut v_before = f64::INFINITY;
    loop {
        if v == 0.0 || v.abs() <= opts.ftol {
            return Ok(done(x, v, evaluations));
        }
        if v < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let newton_ok = s > 0.0 && v.is_finite() && v.abs() <= 0.5 * v_before && {
            let xn = x - v / s;
            xn > lo && xn < hi && (2.0 * v / s).abs() <= dx_old.abs()
        };
        let (next, dx) = if newton_ok {
            v_before = v.abs();
            (x - v / s, -v / s)
        } else {
            v_before = f64::INFINITY;
            (0.5 * (lo + hi), 0.5 * (hi - lo))
        };
        dx_old = dx;
        let tol = opts.xtol + opts.rtol * next.abs();
        if evaluations >= opts.max_evaluations {
            let (vv, _) = eval(next, &mut evaluations)?;
            return Err(MonotoneError::MaxEvaluations(done(next, vv, evaluations)));
        }
        let (vv, ss) = eval(next, &mut evaluations)?;
        // converged: the bracket is within the tolerance, or a Newton step within it that
        // crossed the root or at least halved |g| (a step from a point of infinite slope,
        // an orifice's at zero flow, is tiny without being close)
        let converged = (hi - lo) <= tol
            || (newton_ok
                && dx.abs() <= tol
                && ((vv > 0.0) != (v > 0.0) || vv.abs() <= 0.5 * v.abs()));
        (x, v, s) = (next, vv, ss);
        if converged {
            return Ok(done(x, v, evaluations));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_of_smooth_steep_and_jumping_functions() {
        let o = MonotoneOptions::default();
        // smooth, warm start far away
        let r = increasing_root(|x| (x.exp() - 5.0, x.exp()), -30.0, 0.1, o).unwrap();
        assert!((r.x - 5f64.ln()).abs() < 1e-13, "{r:?}");
        // square-root law (infinite slope at 0), as an orifice's flow
        let r = increasing_root(
            |x| {
                (
                    x.signum() * x.abs().sqrt() - 0.3,
                    0.5 / x.abs().sqrt().max(1e-300),
                )
            },
            0.0,
            1e-3,
            o,
        )
        .unwrap();
        assert!((r.x - 0.09).abs() < 1e-14, "{r:?}");
        // a jump across zero (relief cracking): the jump's place
        let r = increasing_root(
            |x| (if x < 1.5 { -1.0 + 0.01 * x } else { 2.0 + x }, 0.0),
            0.0,
            0.1,
            o,
        )
        .unwrap();
        assert!((r.x - 1.5).abs() < 1e-12, "{r:?}");
        // a domain limit beyond the root reads as +inf
        let r = increasing_root(
            |x| {
                if x >= 1.0 {
                    (f64::INFINITY, 0.0)
                } else {
                    (1.0 / (1.0 - x) - 4.0, 1.0 / (1.0 - x).powi(2))
                }
            },
            0.0,
            0.5,
            o,
        )
        .unwrap();
        assert!((r.x - 0.75).abs() < 1e-14, "{r:?}");
        // no root
        assert!(matches!(
            increasing_root(|x| (x.atan() - 2.0, 1.0 / (1.0 + x * x)), 0.0, 1.0, o),
            Err(MonotoneError::NoBracket { .. })
        ));
        assert!(matches!(
            increasing_root(|_| (f64::NAN, 0.0), 0.0, 1.0, o),
            Err(MonotoneError::NotANumber { .. })
        ));
    }

    #[test]
    fn the_last_evaluation_is_at_the_root() {
        let mut at = f64::NAN;
        let r = increasing_root(
            |x| {
                at = x;
                (x * x * x - 8.0, 3.0 * x * x)
            },
            10.0,
            1.0,
            MonotoneOptions::default(),
        )
        .unwrap();
        assert_eq!(at, r.x);
        assert!((r.x - 2.0).abs() < 1e-13);
    }
}
