//! The coupled step's velocity equation: damped Newton on four unknowns, allocation-free.

use nalgebra::{Matrix4, Vector4};

/// Damped Newton on `R(v) = 0` from `v0`: a step below 1e-10 (1 + |v|) m/s in every corner
/// ends it at the point last evaluated (with what `g` gave there besides `R` and its Jacobian,
/// the forces at that point, so that nothing is evaluated twice); a larger one is taken whole
/// while it lowers `|R|`, else halved (at most 40 times). `None` after 100 iterations, or at
/// once where `R`, its Jacobian or the step is not finite (the caller reports the step).
pub(crate) fn solve_newton<A>(
    mut g: impl FnMut(&Vector4<f64>) -> (Vector4<f64>, Matrix4<f64>, A),
    v0: Vector4<f64>,
) -> Option<(Vector4<f64>, A)> {
    let mut v = v0;
    let (mut res, mut jac, mut at) = g(&v);
    let mut norm = res.norm();
    if !norm.is_finite() {
        return None;
    }
    for _ in 0..100 {
        if norm == 0.0 {
            return Some((v, at));
        }
        let step = jac.lu().solve(&res)?;
        if !step.norm_squared().is_finite() {
            // a slope that is not a number: no step to take
            return None;
        }
        if (0..4).all(|k| step[k].abs() <= 1e-10 * (1.0 + v[k].abs())) {
            return Some((v, at));
        }
        let mut t = 1.0;
        let mut next = v - step;
        let (mut r1, mut j1, mut a1) = g(&next);
        let mut n1 = r1.norm();
        let mut halvings = 0;
        while n1.partial_cmp(&norm) != Some(std::cmp::Ordering::Less) && halvings < 40 {
            t *= 0.5;
            next = v - t * step;
            (r1, j1, a1) = g(&next);
            n1 = r1.norm();
            halvings += 1;
        }
        if !n1.is_finite() {
            return None;
        }
        v = next;
        (res, jac, at, norm) = (r1, j1, a1, n1);
    }
    None
}
