//! The root finder of the flow split: Brent's method on the signed residual, or the paper's
//! bounded minimisation of its absolute value (see the [module docs](super)).

use crate::params::Bound;
use crate::solve::{brent, fminbnd, BrentError, BrentOptions, FminbndOptions};

/// How the flow split is solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum SplitMethod {
    /// Brent's method on the signed residual (default).
    Brent,
    /// The paper's bounded minimisation of the absolute residual, then inter-accumulator flow.
    Paper,
}

crate::choice_parameter!(SplitMethod, ["brent", "paper"]);

crate::parameters! {
    /// Numerical settings of the flow split.
    #[derive(Debug, Clone, Copy, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    pub struct SplitParams, keys SplitKeys {
        /// Method.
        method: SplitMethod = SplitMethod::Brent, "-", Bound::Any,
            "\"brent\": root of the signed equilibrium residual; \"paper\": fminbnd on |residual| over the flow fraction, then inter-accumulator flow (Eq. 14)",
            "brent";
        /// Equilibrium residual at which the solver stops.
        tolerance_pa: f64 = 0.01, "Pa", Bound::Between(0.0, 1000.0),
            "equilibrium residual at which the solver stops (below 1 kPa: a looser split is no equilibrium)",
            "0.01 Pa";
        /// Paper method: residual above which the inter-accumulator stage runs. Paper: 10 Pa.
        paper_threshold_pa: f64 = 10.0, "Pa", Bound::Between(0.0, 1e6),
            "paper method: residual above which the inter-accumulator stage runs",
            "paper, Section 5.2: 10 Pa";
        /// Paper method: largest number of evaluations of each minimisation. Paper: 500.
        paper_max_evaluations: usize = 500, "-", Bound::AtLeast(1.0),
            "paper method: evaluations of each minimisation at most",
            "paper, Section 5.1: 500";
    }
}

/// A solved flow split.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Split {
    /// Flow into accumulator 1, m3/s.
    pub q1: f64,
    /// Residual `R(q1)`, Pa.
    pub residual_pa: f64,
    /// Residual evaluations spent.
    pub evaluations: usize,
}

/// Why a split failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SplitError {
    /// No sign change of the residual was found: the residual is not monotonic (a valve map
    /// that is not monotonic in velocity) or not finite.
    NotBracketed {
        /// Flow at which the search stopped, m3/s.
        q1: f64,
        /// Residual there, Pa.
        residual_pa: f64,
    },
    /// The residual evaluation failed (an accumulator left its domain); the message is kept by
    /// the caller.
    Evaluation,
}

/// Finds a bracket `[lo, hi]` with `R(lo) <= 0 <= R(hi)` starting from `guess`, expanding
/// geometrically from the step `delta`. Returns the bracket and the residuals at its ends.
fn bracket<F: FnMut(f64) -> Option<f64>>(
    r: &mut F,
    guess: f64,
    r_guess: f64,
    delta: f64,
    evaluations: &mut usize,
) -> Result<(f64, f64, f64, f64), SplitError> {
    let dir = if r_guess > 0.0 { -1.0 } else { 1.0 };
    let mut step = delta;
    let (mut near, mut r_near) = (guess, r_guess);
    for _ in 0..80 {
        let far = guess + dir * step;
        let r_far = r(far).ok_or(SplitError::Evaluation)?;
        *evaluations += 1;
        if !r_far.is_finite() {
            return Err(SplitError::NotBracketed {
                q1: far,
                residual_pa: r_far,
            });
        }
        if (r_far > 0.0) != (r_guess > 0.0) || r_far == 0.0 {
            return Ok(if dir > 0.0 {
                (near, far, r_near, r_far)
            } else {
                (far, near, r_far, r_near)
            });
        }
        if (r_far - r_guess) * dir < 0.0 {
            // moving away from the root made the residual worse: not monotonic
            return Err(SplitError::NotBracketed {
                q1: far,
                residual_pa: r_far,
            });
        }
        near = far;
        r_near = r_far;
        step *= 4.0;
    }
    Err(SplitError::NotBracketed {
        q1: near,
        residual_pa: r_near,
    })
}

/// Solves the flow split. `r(q1)` evaluates the residual (`None` if an accumulator fails),
/// `q3` is the piston flow, `guess` a prediction of `q1`, `scale` a flow scale for the first
/// bracket (m3/s).
pub fn solve<F: FnMut(f64) -> Option<f64>>(
    mut r: F,
    q3: f64,
    guess: f64,
    scale: f64,
    p: &SplitParams,
) -> Result<Split, SplitError> {
    match p.method {
        SplitMethod::Brent => solve_brent(&mut r, guess, scale, p),
        SplitMethod::Paper => solve_paper(&mut r, q3, scale, p),
    }
}

fn solve_brent<F: FnMut(f64) -> Option<f64>>(
    r: &mut F,
    guess: f64,
    scale: f64,
    p: &SplitParams,
) -> Result<Split, SplitError> {
    let mut evaluations = 1;
    let r0 = r(guess).ok_or(SplitError::Evaluation)?;
    if !r0.is_finite() {
        return Err(SplitError::NotBracketed {
            q1: guess,
            residual_pa: r0,
        });
    }
    if r0.abs() <= p.tolerance_pa {
        return Ok(Split {
            q1: guess,
            residual_pa: r0,
            evaluations,
        });
    }
    let (lo, hi, _, _) = bracket(r, guess, r0, scale, &mut evaluations)?;
    let mut failed = false;
    let opts = BrentOptions {
        xtol: 1e-300,
        rtol: 4.0 * f64::EPSILON,
        ftol: p.tolerance_pa,
        max_iter: 200,
    };
    let out = brent(
        |q| match r(q) {
            Some(v) => v,
            None => {
                failed = true;
                f64::NAN
            }
        },
        lo,
        hi,
        opts,
    );
    if failed {
        return Err(SplitError::Evaluation);
    }
    match out {
        Ok(root) => Ok(Split {
            q1: root.x,
            residual_pa: root.f,
            evaluations: evaluations + root.evaluations,
        }),
        Err(BrentError::MaxIterations(root)) => Ok(Split {
            q1: root.x,
            residual_pa: root.f,
            evaluations: evaluations + root.evaluations,
        }),
        Err(BrentError::NotBracketed { fa, .. }) => Err(SplitError::NotBracketed {
            q1: lo,
            residual_pa: fa,
        }),
        Err(BrentError::NonFinite { x }) => Err(SplitError::NotBracketed {
            q1: x,
            residual_pa: f64::NAN,
        }),
    }
}

fn solve_paper<F: FnMut(f64) -> Option<f64>>(
    r: &mut F,
    q3: f64,
    scale: f64,
    p: &SplitParams,
) -> Result<Split, SplitError> {
    let mut failed = false;
    let mut evaluations = 0;
    let mut eval = |q: f64, evaluations: &mut usize, failed: &mut bool| -> f64 {
        *evaluations += 1;
        match r(q) {
            Some(v) => v,
            None => {
                *failed = true;
                f64::NAN
            }
        }
    };
    // Stage 1: the flow fraction, first trial 0.5, then fminbnd on [0, 1].
    let mut q1 = 0.5 * q3;
    let mut on_bound = q3 == 0.0;
    let mut res = eval(q1, &mut evaluations, &mut failed);
    if failed {
        return Err(SplitError::Evaluation);
    }
    if res.abs() > p.tolerance_pa && q3 != 0.0 {
        let m = fminbnd(
            |f| eval(f * q3, &mut evaluations, &mut failed).abs(),
            0.0,
            1.0,
            FminbndOptions {
                xatol: 1e-12,
                max_evaluations: p.paper_max_evaluations,
                fstop: p.tolerance_pa,
            },
        );
        if failed {
            return Err(SplitError::Evaluation);
        }
        if m.f < res.abs() {
            q1 = m.x * q3;
            res = eval(q1, &mut evaluations, &mut failed);
        }
        // fminbnd resolves x only to sqrt(eps) |x| + xatol / 3 (1.5e-8 near 1): a minimum
        // within a few of those of a bound is on it
        on_bound = m.x <= 1e-6 || m.x >= 1.0 - 1e-6;
    }
    // Stage 2 (Eq. 14): inter-accumulator flow when equilibrium is not met: the residual is above
    // the threshold, or the minimum lies on a bound of the fraction (the equilibrium needs flow
    // from one accumulator to the other, Section 5.2) and misses the tolerance.
    if res.abs() > p.paper_threshold_pa || (on_bound && res.abs() > p.tolerance_pa) {
        let base = q1;
        let mut rr = |q21: f64| -> Option<f64> {
            evaluations += 1;
            r(base + q21)
        };
        let mut ev = 0;
        let (lo, hi, _, _) = bracket(&mut rr, 0.0, res, scale, &mut ev)?;
        let mut failed2 = false;
        let m = fminbnd(
            |q21| match rr(q21) {
                Some(v) => v.abs(),
                None => {
                    failed2 = true;
                    f64::NAN
                }
            },
            lo,
            hi,
            FminbndOptions {
                xatol: 1e-300,
                max_evaluations: p.paper_max_evaluations,
                fstop: p.tolerance_pa,
            },
        );
        if failed2 {
            return Err(SplitError::Evaluation);
        }
        q1 = base + m.x;
        res = r(q1).ok_or(SplitError::Evaluation)?;
        evaluations += 1;
    }
    if failed {
        return Err(SplitError::Evaluation);
    }
    Ok(Split {
        q1,
        residual_pa: res,
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    // A linear-plus-cubic stand-in for the residual: root at q = 2e-4.
    fn residual(q: f64) -> Option<f64> {
        let d = q - 2e-4;
        Some(3e9 * d + 1e18 * d * d * d)
    }

    #[test]
    fn both_methods_find_the_root_inside_and_outside_the_piston_flow() {
        for method in [SplitMethod::Brent, SplitMethod::Paper] {
            let p = SplitParams {
                method,
                ..SplitParams::default()
            };
            // root inside [0, q3]
            let s = solve(residual, 5e-4, 1e-4, 1e-6, &p).unwrap();
            assert!(s.residual_pa.abs() <= 0.1, "{method:?}: {s:?}");
            // root outside [0, q3] (inter-accumulator flow), and with the piston at rest
            for q3 in [1e-4, 0.0, -3e-4] {
                let s = solve(residual, q3, 0.0, 1e-6, &p).unwrap();
                assert!(
                    s.residual_pa.abs() <= 0.1 && (s.q1 - 2e-4).abs() < 1e-10,
                    "{method:?} q3 {q3}: {s:?}"
                );
            }
        }
    }

    #[test]
    fn a_residual_that_is_not_monotonic_is_reported() {
        let bumpy = |q: f64| Some(1.0 + (q * 1e4).sin() * 0.5 + 0.6 * (q * 1e4).cos().abs());
        let p = SplitParams::default();
        assert!(matches!(
            solve(bumpy, 1e-4, 0.0, 1e-6, &p),
            Err(SplitError::NotBracketed { .. })
        ));
    }
}
