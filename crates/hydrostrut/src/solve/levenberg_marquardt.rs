//! Levenberg-Marquardt least squares with a central-difference Jacobian (Marquardt 1963):
//! minimise `|r(u)|^2` by steps `(J'J + lambda diag(J'J)) du = -J' r`, raising `lambda` tenfold
//! after a step that does not lower the cost and lowering it to 0.3x after one that does.
//!
//! Written here rather than taken from a crate because the residual is a whole simulation that
//! may fail (a parameter leaves the model's range): a failed trial is treated as a rise of the
//! cost, which the general-purpose crates do not offer.

use nalgebra::{DMatrix, DVector};

/// Settings of [`levenberg_marquardt`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LmOptions {
    /// Outer iterations at most.
    pub max_iterations: usize,
    /// Central-difference step of the Jacobian, in the units of `u`.
    pub jacobian_step: f64,
    /// Starting damping `lambda`.
    pub lambda: f64,
    /// Relative decrease of the cost below which the iteration stops.
    pub cost_rtol: f64,
    /// Largest step component below which the iteration stops.
    pub step_atol: f64,
}

impl Default for LmOptions {
    fn default() -> Self {
        Self {
            max_iterations: 60,
            jacobian_step: 1e-4,
            lambda: 1e-3,
            cost_rtol: 1e-10,
            step_atol: 1e-9,
        }
    }
}

/// The result of [`levenberg_marquardt`].
#[derive(Debug, Clone, PartialEq)]
pub struct LmResult {
    /// The minimiser.
    pub u: Vec<f64>,
    /// Residuals there.
    pub residuals: Vec<f64>,
    /// Cost `|r|^2` there.
    pub cost: f64,
    /// Cost at the start.
    pub initial_cost: f64,
    /// Jacobian of the last iteration.
    pub jacobian: DMatrix<f64>,
    /// Outer iterations spent.
    pub iterations: usize,
}

/// Minimises `|r(u)|^2` from `u0`. An error of the residual at the start or in a Jacobian
/// evaluation ends the fit with that error; at a trial step it counts as a rise of the cost.
///
/// ```
/// use hydrostrut::solve::{levenberg_marquardt, LmOptions};
/// // fit y = a exp(b t) to exact data with a = 2, b = -0.5
/// let t: Vec<f64> = (0..20).map(|k| k as f64 * 0.2).collect();
/// let r = |u: &[f64]| -> Result<Vec<f64>, ()> {
///     Ok(t.iter().map(|&t| u[0] * (u[1] * t).exp() - 2.0 * (-0.5 * t).exp()).collect())
/// };
/// let fit = levenberg_marquardt(r, vec![1.0, 0.0], &LmOptions::default()).unwrap();
/// assert!((fit.u[0] - 2.0).abs() < 1e-6 && (fit.u[1] + 0.5).abs() < 1e-6);
/// ```
pub fn levenberg_marquardt<E, F>(r: F, u0: Vec<f64>, o: &LmOptions) -> Result<LmResult, E>
where
    F: FnMut(&[f64]) -> Result<Vec<f64>, E>,
{
    levenberg_marquardt_with(r, u0, o, |_, _| {})
}

/// As [`levenberg_marquardt`], telling `progress` the iteration and the cost after each one.
pub fn levenberg_marquardt_with<E, F, P>(
    mut r: F,
    u0: Vec<f64>,
    o: &LmOptions,
    mut progress: P,
) -> Result<LmResult, E>
where
    F: FnMut(&[f64]) -> Result<Vec<f64>, E>,
    P: FnMut(usize, f64),
{
    let np = u0.len();
    let mut u = u0;
    let mut res = r(&u)?;
    let cost = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>();
    let mut c0 = cost(&res);
    let initial_cost = c0;
    let mut lambda = o.lambda;
    let mut iterations = 0;
    let mut jac = DMatrix::<f64>::zeros(res.len(), np);
    for it in 0..o.max_iterations {
        iterations = it + 1;
        let h = o.jacobian_step;
        for j in 0..np {
            let mut up = u.clone();
            up[j] += h;
            let mut um = u.clone();
            um[j] -= h;
            let (rp, rm) = (r(&up)?, r(&um)?);
            for k in 0..res.len() {
                jac[(k, j)] = (rp[k] - rm[k]) / (2.0 * h);
            }
        }
        let jt = jac.transpose();
        let jtj = &jt * &jac;
        let g = &jt * DVector::from_column_slice(&res);
        let mut improved = false;
        for _ in 0..20 {
            let mut a = jtj.clone();
            for j in 0..np {
                a[(j, j)] *= 1.0 + lambda;
                a[(j, j)] += 1e-30;
            }
            let Some(step) = a.lu().solve(&(-&g)) else {
                lambda *= 10.0;
                continue;
            };
            let trial: Vec<f64> = u.iter().zip(step.iter()).map(|(a, b)| a + b).collect();
            match r(&trial) {
                Ok(rt) if cost(&rt) < c0 => {
                    let rel = (c0 - cost(&rt)) / c0.max(1e-300);
                    u = trial;
                    res = rt;
                    c0 = cost(&res);
                    lambda = (lambda * 0.3).max(1e-12);
                    improved = !(rel < o.cost_rtol || step.amax() < o.step_atol);
                    break;
                }
                _ => lambda *= 10.0,
            }
        }
        progress(iterations, c0);
        if !improved {
            break;
        }
    }
    Ok(LmResult {
        u,
        residuals: res,
        cost: c0,
        initial_cost,
        jacobian: jac,
        iterations,
    })
}
