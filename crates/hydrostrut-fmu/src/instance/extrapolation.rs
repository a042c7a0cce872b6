//! The velocity's rates from its last samples, for carrying the inputs over a step when the
//! master sends no derivatives (see the [instance docs](super)).

/// The first and second time derivatives at `t` of the polynomial through the velocity `v` at
/// `t` and the samples of `history` (newest first): a parabola through three, a line through
/// two, constant for one.
pub(super) fn velocity_rates(t: f64, v: f64, history: &[Option<(f64, f64, f64)>; 2]) -> (f64, f64) {
    match *history {
        [Some((t1, _, v1)), Some((t2, _, v2))] if t > t1 && t1 > t2 => {
            // Newton's divided differences, differentiated at t
            let d01 = (v - v1) / (t - t1);
            let d12 = (v1 - v2) / (t1 - t2);
            let d012 = (d01 - d12) / (t - t2);
            (d01 + d012 * (t - t1), 2.0 * d012)
        }
        [Some((t1, _, v1)), _] if t > t1 => ((v - v1) / (t - t1), 0.0),
        _ => (0.0, 0.0),
    }
}
