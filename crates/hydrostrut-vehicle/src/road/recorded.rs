//! A recorded road profile, `distance_m, elevation_m`, interpolated shape-preservingly (the
//! core's PCHIP: no overshoot between the measured points, a continuous slope).
//!
//! Bounded as a road under a wheel is: from one point to the next the elevation changes by at
//! most [`MAX_STEP_M`] or [`MAX_GRADE`] times the distance, whichever is more (a step or pothole
//! as high as an event may be, a grade steeper than any road), and it stays within
//! [`MAX_RELIEF_M`] of the first point.

use super::{Profile, RoadError};
use hydrostrut::interp::pchip::Pchip;

/// The largest elevation change between adjacent points at any spacing, m (an event's bound).
pub const MAX_STEP_M: f64 = 2.0;
/// The largest grade between adjacent points farther apart than `MAX_STEP_M / MAX_GRADE`.
pub const MAX_GRADE: f64 = 0.5;
/// The largest elevation from the first point's, m.
pub const MAX_RELIEF_M: f64 = 1e4;

/// A measured profile.
#[derive(Debug, Clone)]
pub struct RecordedRoad {
    pchip: Pchip,
    length_m: f64,
}

impl RecordedRoad {
    /// The profile through the points; distances strictly increasing from 0 or above,
    /// elevations finite. `source` names the data in messages.
    pub fn new(distance_m: &[f64], elevation_m: &[f64], source: &str) -> Result<Self, RoadError> {
        let bad = |name: String, value: f64, reason: &str| RoadError::Invalid {
            name,
            value,
            reason: reason.into(),
        };
        if distance_m.len() != elevation_m.len() || distance_m.len() < 2 {
            return Err(bad(
                format!("{source}: the profile"),
                distance_m.len() as f64,
                "points: needs two or more, as many distances as elevations",
            ));
        }
        for (k, (&s, &z)) in distance_m.iter().zip(elevation_m).enumerate() {
            if !s.is_finite() || (k == 0 && s < 0.0) || (k > 0 && s <= distance_m[k - 1]) {
                return Err(bad(
                    format!("{source}: point {} distance_m", k + 1),
                    s,
                    "must be finite, at least 0 and strictly increasing",
                ));
            }
            if !z.is_finite() {
                return Err(bad(
                    format!("{source}: point {} elevation_m", k + 1),
                    z,
                    "must be finite",
                ));
            }
            if (z - elevation_m[0]).abs() > MAX_RELIEF_M {
                return Err(bad(
                    format!("{source}: point {} elevation_m", k + 1),
                    z,
                    &format!(
                        "must be within {MAX_RELIEF_M} m of the first point's {} m",
                        elevation_m[0]
                    ),
                ));
            }
            if k > 0 {
                let (dz, ds) = (z - elevation_m[k - 1], s - distance_m[k - 1]);
                if dz.abs() > MAX_STEP_M.max(MAX_GRADE * ds) {
                    return Err(bad(
                        format!("{source}: point {} elevation_m", k + 1),
                        z,
                        &format!(
                            "changes by {dz} m from the point before over {ds} m: at most {MAX_STEP_M} m or a grade of {MAX_GRADE}"
                        ),
                    ));
                }
            }
        }
        let pchip = Pchip::new(distance_m, elevation_m).map_err(|e| RoadError::Malformed {
            what: format!("{source}: the profile"),
            reason: format!("cannot be interpolated ({e})"),
        })?;
        Ok(Self {
            pchip,
            length_m: distance_m[distance_m.len() - 1],
        })
    }
}

impl Profile for RecordedRoad {
    fn at(&self, s_m: f64) -> (f64, f64) {
        self.pchip.eval_with_derivative(s_m)
    }
    fn length_m(&self) -> f64 {
        self.length_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(s: &[f64], z: &[f64]) -> String {
        RecordedRoad::new(s, z, "p.csv").unwrap_err().to_string()
    }

    #[test]
    fn elevations_are_bounded_as_a_road_under_a_wheel() {
        // before: a 100 m profile with one point at 1e308 m ran (W_k 6.84 m/s2, exit 0)
        let e = err(&[0.0, 50.0, 100.0], &[0.0, 1e308, 0.0]);
        assert!(
            e.contains("p.csv: point 2 elevation_m = 1e308 must be within 10000 m"),
            "{e}"
        );
        let e = err(&[0.0, 1.0, 1.01], &[0.0, 0.0, 3.0]);
        assert!(e.contains("point 3") && e.contains("at most 2 m"), "{e}");
        let e = err(&[0.0, 100.0], &[0.0, 60.0]);
        assert!(e.contains("grade of 0.5"), "{e}");
        // a curb, a 10 % grade, a long climb
        RecordedRoad::new(&[0.0, 1.0, 1.001, 2.0], &[0.0, 0.0, 0.15, 0.15], "curb").unwrap();
        RecordedRoad::new(&[0.0, 100.0, 200.0], &[0.0, 10.0, 20.0], "grade").unwrap();
        let s: Vec<f64> = (0..300).map(|k| k as f64 * 100.0).collect();
        let z: Vec<f64> = s.iter().map(|s| 0.45 * s).collect();
        let e = err(&s, &z);
        assert!(e.contains("within 10000 m of the first point"), "{e}");
    }
}
