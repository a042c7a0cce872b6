//! A recorded road profile, `distance_m, elevation_m`, interpolated shape-preservingly (the
//! core's PCHIP: no overshoot between the measured points, a continuous slope).

use super::{Profile, RoadError};
use hydrostrut::interp::pchip::Pchip;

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
