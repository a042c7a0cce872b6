//! Inputs of a simulation: displacement and current signals (the paper's validation inputs) and
//! input series read from tables.
//!
//! - [`signal`]: constant-velocity triangles, sines and current steps during a stroke.
//! - [`road`]: random ISO 8608 road profiles, and the Welch spectral density that checks them.
//! - [`InputSeries`]: a time series of displacement, velocity and valve currents.
//! - [`velocity_from_displacement`]: the velocity when a series gives only the displacement.

pub mod road;
mod series;
pub mod signal;

pub use series::{velocity_from_displacement, InputSeries};
