//! # hydrostrut
//!
//! The physics core of a hydropneumatic semi-active suspension strut with continuously variable
//! damping: the 4S4CVD of Vosloo & Els. Modules follow the paper's Figure 6:
//!
//! - [`gas`]: nitrogen (BWR equation of state, heat capacity, entropy),
//! - [`accumulator`]: gas spring with heat transfer (energy equation, oil compressibility),
//! - [`valve`]: pressure-drop map (thin-plate spline) and first-order current response,
//! - [`friction`]: force against velocity (PCHIP),
//! - [`strut`]: the strut that combines them and is stepped in time,
//! - [`input`]: displacement and current signals,
//! - [`interp`], [`solve`]: the numerical tools written for it.
//!
//! Sign convention (the paper's, Section 3): compression (negative displacement and velocity)
//! and the force resisting it are negative; extension and the force resisting it are positive.
//! All quantities are SI.
#![warn(missing_docs)]
// Index loops over accumulators and nodes mirror the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod error;
pub mod fit;
pub mod gas;
pub mod simulate;
pub mod solve;
pub mod strut;

pub use error::{ConfigError, DataError, GasError, StepError};
pub mod accumulator;
pub mod bench;
pub mod characterise;
pub mod compare;
pub mod config;
pub mod data;
pub mod friction;
pub mod input;
pub mod interp;
pub mod table;
pub mod valve;
