//! Nitrogen: equation of state, heat capacity and entropy (the paper's Eqs. 2, 4, 5).
//!
//! - [`bwr`]: the Benedict-Webb-Rubin equation of state with its derivatives, the real-gas part
//!   of `c_v` derived from it, and the real-gas part of the entropy.
//! - [`ideal`]: the ideal-gas heat capacity `c_v0(T)` and its entropy integral.
//! - [`Nitrogen`]: both together, with the inversions the accumulator needs (specific volume from
//!   pressure, temperature from entropy).
//!
//! The energy equation of the gas (the paper's Eq. 3) is solved in [`crate::accumulator`].

pub mod bwr;
pub mod ideal;
mod nitrogen;

pub use bwr::{BwrConstants, BwrPoint};
pub use ideal::IdealHeatCapacity;
pub use nitrogen::{GasPoint, Nitrogen, Volume};
