//! The full vehicle: a rigid body on two beam axles (the Defender's live axles front and
//! rear), an element at each corner (the 4S4CVD strut by default, or a linear spring and
//! damper), a tyre under each wheel, driven over two tracks.
//!
//! - [`params`]: the body's and axles' parameter table (Defender 110 defaults, sources);
//! - [`kinematics`]: the vehicle's data, the corners' geometry and the generalised forces;
//! - [`vehicle`](mod@vehicle): the vehicle's types (the vehicle on its elements, its state, a
//!   step's outputs);
//! - [`model`]: the equations of motion and the coupled step (heave, pitch and roll of the
//!   body; heave and roll of each axle; the lateral motion of [`lateral`]);
//! - [`energy`]: the first law over a run, per strut too;
//! - [`run`](mod@run): a run under the corner controllers, with each corner's metrics, ISO
//!   2631-1 at the seats, roll and pitch;
//! - [`level`](mod@level): each corner's strut levelled for its share of the body;
//! - [`modes`]: the linearised vehicle's modes (frequency, damping ratio, shape).
//!
//! - [`lateral`]: the lateral and yaw motion: the body sideways at the held speed, each axle
//!   on its lateral links at the roll centre, the tyres' side forces (Magic Formula or
//!   linear), the steered front wheels;
//! - [`longitudinal`]: the driven run: the forward speed from the tyres' longitudinal forces
//!   under a speed-holding driver, the braking and driving load transfer;
//! - [`handling`]: lateral acceleration, yaw, load transfer, wheel lift over a run;
//! - [`seat`]: ISO 2631-1 at a seat on every axis (`W_k`, `W_d`, `W_e`) and the vector sums.
//!
//! - [`manoeuvre`]: what steers it (the ISO 3888-1 lane change and its driver, ISO 7401,
//!   ISO 4138, a recorded steer) and what each manoeuvre measures;
//! - [`side_tyre`]: the tyres' side force law (Magic Formula or linear).
//! - [`modal_skyhook`]: the vehicle-level law, skyhook on the body's heave, pitch and roll
//!   through the four struts' valves.

pub mod config;
pub mod energy;
pub mod handling;
pub mod history;
mod kick;
pub mod kinematics;
pub mod lateral;
pub mod level;
pub mod longitudinal;
pub mod manoeuvre;
pub mod modal_skyhook;
pub mod model;
pub mod modes;
mod newton;
pub mod params;
pub mod run;
pub mod scenario;
pub mod seat;
pub mod side_tyre;
mod start;
pub mod vehicle;

pub use kinematics::{FullData, CORNERS, DOF};
pub use model::{CornerOutput, FullOutput, FullState, FullVehicle};
pub use params::{AxleParams, BodyParams};
