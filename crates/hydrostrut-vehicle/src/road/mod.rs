//! Roads under the tyre: profiles `z(s)` over the distance travelled and their slopes, driven
//! at a constant speed `V`:
//!
//! ```text
//! z_r(t) = z(V t) - z(0),   z_r'(t) = V dz/ds(V t)
//! ```
//!
//! - [`RandomRoad`]: an ISO 8608 random profile (the core's [`hydrostrut::input::road::Road`]),
//!   interpolated by cubic Hermite polynomials through its exact heights and slopes;
//! - [`Event`]: discrete obstacles (half-sine bump, pothole, step), each with height and length;
//! - [`RecordedRoad`]: a measured profile (`distance_m, elevation_m`), shape-preserving;
//! - [`Enveloped`]: the tyre's enveloping, the profile averaged over the contact length;
//! - [`Drive`]: any of them (or their sum) at a speed, as the quarter car reads it;
//! - [`spec`]: a road in a few words (`iso:C`, `bump:10,0.05,0.5`), as the front ends take it;
//! - `profile_file` (feature `io`): `profile:FILE.csv`, a recorded profile read from a file.

pub mod coherence;
mod envelope;
mod events;
#[cfg(feature = "io")]
pub mod profile_file;
mod random;
mod recorded;
pub mod spec;

pub use envelope::{Enveloped, Tabulated, MAX_SAMPLES};
pub use events::{Event, EventKind, Events};
pub use random::RandomRoad;
pub use recorded::RecordedRoad;

/// A road that cannot be driven.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RoadError {
    /// A parameter is out of range.
    #[error("road: {name} = {} {reason}", short(*.value))]
    Invalid {
        /// What is wrong.
        name: String,
        /// Its value.
        value: f64,
        /// What is required.
        reason: String,
    },
    /// A road or event text that does not parse: no value to show, only what it should be.
    #[error("road: {what} {reason}")]
    Malformed {
        /// The text, quoted.
        what: String,
        /// What is required.
        reason: String,
    },
    /// A speed out of range, given back in km/h as users give it.
    #[error("road: speed {} km/h ({speed_m_s} m/s) must be positive and at most 1000 km/h", speed_m_s * 3.6)]
    Speed {
        /// The speed, m/s.
        speed_m_s: f64,
    },
    /// The core's generator refused the road.
    #[error(transparent)]
    Generator(#[from] hydrostrut::input::road::RoadError),
}

/// A road profile: height `z` (m) and slope `dz/ds` at distance `s` (m).
pub trait Profile: Send + Sync {
    /// Height and slope at `s_m`.
    fn at(&self, s_m: f64) -> (f64, f64);
    /// Distance over which the profile is defined, m (`inf` for events on a flat road).
    fn length_m(&self) -> f64;
}

/// The sum of profiles (a random road with events on it).
pub struct Sum(pub Vec<Box<dyn Profile>>);

impl Profile for Sum {
    fn at(&self, s_m: f64) -> (f64, f64) {
        self.0.iter().fold((0.0, 0.0), |(z, d), p| {
            let (a, b) = p.at(s_m);
            (z + a, d + b)
        })
    }
    fn length_m(&self) -> f64 {
        self.0
            .iter()
            .map(|p| p.length_m())
            .fold(f64::INFINITY, f64::min)
    }
}

/// A profile driven at a constant speed from its start, heights taken from the start's.
pub struct Drive {
    profile: Box<dyn Profile>,
    speed_m_s: f64,
    z0: f64,
}

impl std::fmt::Debug for Drive {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Drive")
            .field("speed_m_s", &self.speed_m_s)
            .field("length_m", &self.profile.length_m())
            .finish()
    }
}

impl Drive {
    /// `profile` at `speed_m_s` (positive, at most 1000 km/h).
    pub fn new(profile: Box<dyn Profile>, speed_m_s: f64) -> Result<Self, RoadError> {
        check_speed(speed_m_s)?;
        let z0 = profile.at(0.0).0;
        Ok(Self {
            profile,
            speed_m_s,
            z0,
        })
    }

    /// Speed, m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_m_s
    }

    /// Longest time the profile can be driven, s.
    pub fn duration_s(&self) -> f64 {
        self.profile.length_m() / self.speed_m_s
    }

    /// Road height (m) and its rate (m/s) under the tyre at `t_s`.
    #[inline]
    pub fn at(&self, t_s: f64) -> (f64, f64) {
        let (z, slope) = self.profile.at(self.speed_m_s * t_s);
        (z - self.z0, self.speed_m_s * slope)
    }

    /// Height (m, from the start's) and rate (m/s) of the road `x_m` along it, passed at
    /// `u_m_s` (a driven run's varying speed).
    pub fn at_distance(&self, x_m: f64, u_m_s: f64) -> (f64, f64) {
        let (z, slope) = self.profile.at(x_m);
        (z - self.z0, u_m_s * slope)
    }
}

/// A speed must be finite, positive and at most 1000 km/h.
pub(crate) fn check_speed(speed_m_s: f64) -> Result<(), RoadError> {
    if speed_m_s.is_finite() && speed_m_s > 0.0 && speed_m_s <= 1000.0 / 3.6 {
        Ok(())
    } else {
        Err(RoadError::Speed { speed_m_s })
    }
}

/// `value` must be finite and positive; the error names it.
pub(crate) fn positive(name: &str, value: f64) -> Result<f64, RoadError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RoadError::Invalid {
            name: name.into(),
            value,
            reason: "must be finite and positive".into(),
        })
    }
}

/// `x` as a message shows it: in exponent form when very large or small.
fn short(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-4..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
