//! The likely reaction of passengers to a frequency-weighted RMS acceleration `a_w`, ISO 2631-1
//! (1997), Annex C.2.3 (public transport), whose bands overlap:
//!
//! ```text
//! a_w < 0.315 m/s2          not uncomfortable
//! 0.315 to 0.63 m/s2        a little uncomfortable
//! 0.5 to 1 m/s2             fairly uncomfortable
//! 0.8 to 1.6 m/s2           uncomfortable
//! 1.25 to 2.5 m/s2          very uncomfortable
//! a_w > 2 m/s2              extremely uncomfortable
//! ```
//!
//! The standard gives these as approximate indications; where two bands overlap both are named.

/// The bands: lower and upper limit of `a_w`, m/s2, and the reaction.
pub const BANDS: [(f64, f64, &str); 6] = [
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, f64::INFINITY, "extremely uncomfortable"),
];

/// The reaction of ISO 2631-1 Annex C to the weighted RMS `a_w` (m/s2): one band, or two
/// joined by "to" where they overlap (`0.55` -> "a little to fairly uncomfortable").
///
/// ```
/// use hydrostrut_vehicle::comfort::reaction;
/// assert_eq!(reaction(0.2), "not uncomfortable");
/// assert_eq!(reaction(0.55), "a little to fairly uncomfortable");
/// assert_eq!(reaction(3.0), "extremely uncomfortable");
/// ```
pub fn reaction(a_w: f64) -> String {
    if !a_w.is_finite() || a_w < 0.0 {
        return "no reaction (not a weighted RMS)".into();
    }
    let on: Vec<&str> = BANDS
        .iter()
        .filter(|(lo, hi, _)| a_w >= *lo && a_w < *hi)
        .map(|b| b.2)
        .collect();
    match on.as_slice() {
        [one] => (*one).to_string(),
        [first, .., last] => format!("{} to {}", first.trim_end_matches(" uncomfortable"), last),
        [] => BANDS[5].2.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_level_has_the_standards_band_and_overlaps_name_both() {
        assert_eq!(reaction(0.0), "not uncomfortable");
        assert_eq!(reaction(0.314), "not uncomfortable");
        assert_eq!(reaction(0.315), "a little uncomfortable");
        assert_eq!(reaction(0.7), "fairly uncomfortable");
        assert_eq!(reaction(0.9), "fairly to uncomfortable");
        assert_eq!(reaction(1.3), "uncomfortable to very uncomfortable");
        assert_eq!(reaction(2.2), "very to extremely uncomfortable");
        assert_eq!(reaction(f64::NAN), "no reaction (not a weighted RMS)");
    }
}
