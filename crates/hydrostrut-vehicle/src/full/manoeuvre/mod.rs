//! Manoeuvres: what steers the full vehicle, open loop or by a driver, and what each measures.
//!
//! - [`lane_change`]: the ISO 3888-1 double lane change's cones and path;
//! - [`driver`]: the pure-pursuit preview driver;
//! - [`steer`](mod@steer): the manoeuvres (straight, lane change, ISO 7401 step steer, ISO 4138
//!   constant-speed steer ramp and constant-radius method, a recorded steering-wheel angle)
//!   and the steering system that turns the steering wheel's angle into the road wheels'
//!   (ratio, lag);
//! - [`series`]: the check of a recorded series (a steering angle, a target speed);
//! - [`measure`]: cones hit and path deviation, step-steer response times, the steer ramp's
//!   gradients.

pub mod driver;
pub mod lane_change;
pub mod measure;
pub mod series;
pub mod steer;

pub use driver::DriverParams;
pub use lane_change::LaneChange;
pub use steer::{Manoeuvre, Steerer};
