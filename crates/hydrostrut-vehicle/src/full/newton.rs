//! The coupled step's velocity equation: damped Newton on four unknowns, allocation-free.

use nalgebra::{Matrix4, Vector4};

/// Damped Newton on `R(v) = 0` from `v0`: a step below 1e-10 (1 + |v|) m/s in every corner
/// ends it; a larger one is taken whole while it lowers `|R|`, else halved (at most 40 times).
/// `None` after 100 iterations.
pub(crate) fn solve_newton(
    mut g: impl FnMut(&Vector4<f64>) -> (Vector4<f64>, Matrix4<f64>),
    v0: Vector4<f64>,
) -> Option<Vector4<f64>> {
    let mut v = v0;
    let (mut res, mut jac) = g(&v);
    for _ in 0..100 {
        if res.amax() == 0.0 {
            return Some(v);
        }
        let step = jac.lu().solve(&res)?;
        if (0..4).all(|k| step[k].abs() <= 1e-10 * (1.0 + v[k].abs())) {
            return Some(v - step);
        }
        let norm = res.norm();
        let mut t = 1.0;
        let mut next = v - step;
        let (mut r1, mut j1) = g(&next);
        let mut halvings = 0;
        while r1.norm().partial_cmp(&norm) != Some(std::cmp::Ordering::Less) && halvings < 40 {
            t *= 0.5;
            next = v - t * step;
            (r1, j1) = g(&next);
            halvings += 1;
        }
        v = next;
        (res, jac) = (r1, j1);
    }
    None
}
