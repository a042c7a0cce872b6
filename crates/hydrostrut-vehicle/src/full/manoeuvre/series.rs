//! A recorded series `(t_s, value)` checked before a run (a steering-wheel angle, a target
//! speed): enough rows, every value finite and within its bounds, the times rising.

/// Checks a series `(t_s, value)` read from `source`: at least `least` rows, every time and
/// value finite, each value `ok` (`what` it must be), the times rising; the first row that
/// fails is named.
pub fn check_series(
    s: &[(f64, f64)],
    source: &str,
    least: usize,
    what: &str,
    ok: impl Fn(f64) -> bool,
) -> Result<(), crate::error::VehicleError> {
    let bad = |m: String| Err(crate::error::VehicleError::Other(m));
    if s.len() < least {
        return bad(format!(
            "{source}: {} rows; the series needs at least {least}",
            s.len()
        ));
    }
    for (i, p) in s.iter().enumerate() {
        if !p.0.is_finite() || !p.1.is_finite() || !ok(p.1) {
            return bad(format!(
                "{source}, row {}: ({}, {}) is not a finite time and {what}",
                i + 1,
                p.0,
                p.1
            ));
        }
    }
    for (i, w) in s.windows(2).enumerate() {
        if w[1].0 <= w[0].0 {
            return bad(format!(
                "{source}, row {}: time_s = {} does not rise above {}",
                i + 2,
                w[1].0,
                w[0].0
            ));
        }
    }
    Ok(())
}
