//! # hydrostrut
//!
//! The physics core of a hydropneumatic semi-active suspension strut with continuously variable
//! damping: the 4S4CVD of Vosloo & Els. A guided tour, in the order of the paper's Figure 6:
//!
//! 1. [`gas`]: nitrogen (BWR equation of state, heat capacity, entropy);
//! 2. [`accumulator`]: gas spring with heat transfer (energy equation, oil compressibility);
//! 3. [`valve`]: pressure-drop map (thin-plate spline, tabulated) and first-order current
//!    response;
//! 4. [`friction`]: force against velocity (PCHIP);
//! 5. [`strut`]: the cylinder, branches (accumulator + valve), the flow split, and the single
//!    and dual models stepped in time;
//! 6. [`input`]: step inputs, displacement and current signals, ISO 8608 roads;
//! 7. [`interp`], [`solve`]: the numerical tools written for it;
//! 8. [`simulate`]: the loop that owns time.
//!
//! [`config`] holds the configuration and its one parameter table; [`table`] numeric tables
//! with provenance; [`error`] the typed errors. Files (CSV, TOML, the embedded default data)
//! are read only in [`io`], behind the default `io` feature: the physics builds without it.
//!
//! Sign convention (the paper's, Section 3): compression (negative displacement and velocity)
//! and the force resisting it are negative; extension and the force resisting it are positive.
//! All quantities are SI.
#![warn(missing_docs)]
// Index loops over accumulators and nodes mirror the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod accumulator;
pub mod config;
pub mod error;
pub mod friction;
pub mod gas;
pub mod input;
pub mod interp;
#[cfg(feature = "io")]
pub mod io;
pub mod params;
pub mod simulate;
pub mod solve;
pub mod strut;
pub mod table;
pub mod valve;

pub use error::{ConfigError, DataError, GasError, StepError};
