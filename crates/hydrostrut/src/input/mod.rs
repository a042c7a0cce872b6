//! Inputs of a simulation: the inputs of one step, displacement and current signals (the
//! paper's validation inputs) and input series.
//!
//! - [`StrutInput`]: the kinematics and current commands of one step.
//! - [`signal`]: constant-velocity triangles, sines and current steps during a stroke.
//! - [`road`]: random ISO 8608 road profiles, and the Welch spectral density that checks them.
//! - [`InputSeries`]: a time series of displacement, velocity and valve currents (read from a
//!   table by `InputSeries::from_table`, with the `io` feature).
//! - [`velocity_from_displacement`]: the velocity when a series gives only the displacement.
//! - [`VelocityFilter`]: the velocity of a noisy measured displacement (Savitzky-Golay).

pub mod road;
mod savitzky_golay;
mod series;
pub mod signal;
mod step_input;

pub use savitzky_golay::{FilterError, VelocityFilter};
pub use series::{
    central_velocity, one_sided_velocity, velocity_from_displacement, InputSeries, SeriesError,
};
pub use step_input::{StrutInput, INPUT_COLUMNS};
