//! Vehicle-level studies with the hydrostrut strut: what the strut does to the people and the
//! tyre of the vehicle it carries.
//!
//! - [`weighting`]: the ISO 2631-1 `W_k` frequency weighting of vertical whole-body vibration, as
//!   the standard's analogue transfer function and as a digital filter for time histories.
//!
//! The quarter car, controllers and road-holding metrics of issue 11 build on this crate.

pub mod weighting;
