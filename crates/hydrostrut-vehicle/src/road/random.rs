//! An ISO 8608 random road: the core's harmonic superposition on a uniform grid, with its
//! exact heights and slopes interpolated between the grid points by cubic Hermite polynomials
//! (`hydrostrut::interp::hermite`), so that height and slope are continuous at any distance.

use super::{Profile, RoadError};
use hydrostrut::input::road::{class_gd_n0, Road};

/// A random road profile.
#[derive(Debug, Clone)]
pub struct RandomRoad {
    road: Road,
}

impl RandomRoad {
    /// An ISO 8608 road of class `class` (A-H, the class's geometric mean `G_d(n0)`) with
    /// waviness `w`, at least `length_m` long on a grid of `dx_m`, with harmonics up to
    /// `n_max` cycles/m, phases from `seed`.
    pub fn iso(
        class: char,
        waviness: f64,
        length_m: f64,
        dx_m: f64,
        n_max: f64,
        seed: u64,
    ) -> Result<Self, RoadError> {
        let gd = class_gd_n0(class).ok_or_else(|| RoadError::Malformed {
            what: format!("class {class}"),
            reason: "is not an ISO 8608 class (A to H)".into(),
        })?;
        Self::from_spectrum(gd, waviness, length_m, dx_m, n_max, seed)
    }

    /// A road with `G_d(n0) = gd_n0` (m3), as [`RandomRoad::iso`].
    pub fn from_spectrum(
        gd_n0: f64,
        waviness: f64,
        length_m: f64,
        dx_m: f64,
        n_max: f64,
        seed: u64,
    ) -> Result<Self, RoadError> {
        Ok(Self {
            road: Road::generate(gd_n0, waviness, length_m, dx_m, n_max, seed)?,
        })
    }

    /// The left and right tracks, `track_m` apart, of an ISO 8608 road as [`RandomRoad::iso`]
    /// makes it (the left track is that road), with the isotropic surface's coherence between
    /// them ([`super::coherence::isotropic`]).
    pub fn iso_tracks(
        class: char,
        waviness: f64,
        length_m: f64,
        dx_m: f64,
        n_max: f64,
        seed: u64,
        track_m: f64,
    ) -> Result<(Self, Self), RoadError> {
        let gd = class_gd_n0(class).ok_or_else(|| RoadError::Malformed {
            what: format!("class {class}"),
            reason: "is not an ISO 8608 class (A to H)".into(),
        })?;
        let coherence = |n: f64| super::coherence::isotropic(n, track_m);
        let (l, r) =
            Road::generate_tracks(gd, waviness, length_m, dx_m, n_max, seed, Some(&coherence))?;
        Ok((Self { road: l }, Self { road: r }))
    }

    /// The generated grid profile.
    pub fn road(&self) -> &Road {
        &self.road
    }
}

impl Profile for RandomRoad {
    #[inline]
    fn at(&self, s_m: f64) -> (f64, f64) {
        let r = &self.road;
        super::envelope::grid_at(r.dx_m, &r.height_m, &r.slope, s_m)
    }

    fn length_m(&self) -> f64 {
        (self.road.height_m.len() - 1) as f64 * self.road.dx_m
    }
}
