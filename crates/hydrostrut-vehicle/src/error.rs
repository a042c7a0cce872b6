//! The errors of vehicle runs: each names the quantity and, in a run, the simulated time.

use hydrostrut::{ConfigError, StepError};

/// What can go wrong in a vehicle study.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VehicleError {
    /// A configuration value is out of range or inconsistent.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The road cannot be driven.
    #[error(transparent)]
    Road(#[from] crate::road::RoadError),
    /// The strut refused a step (its message names the simulated time).
    #[error("{error}")]
    Step {
        /// Simulated time of the vehicle, s.
        time_s: f64,
        /// What the strut said.
        error: StepError,
    },
    /// The corner cannot be brought to its static equilibrium.
    #[error("static equilibrium: {0}")]
    Level(String),
    /// Anything else, with its reason.
    #[error("{0}")]
    Other(String),
}
