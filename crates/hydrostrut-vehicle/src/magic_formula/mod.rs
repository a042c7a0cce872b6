//! The Magic Formula tyre (Pacejka's MF 5.2): the side and longitudinal forces of a tyre from
//! its slip angle, longitudinal slip and load, combined slip, the load's effect on friction
//! and stiffness, and the lateral relaxation length.
//!
//! - [`coefficients`]: the coefficients' table (TNO names; the 235/85R16 default set, marked
//!   as assumptions);
//! - [`forces`]: the formula;
//! - [`slip`]: the longitudinal slip that delivers a demanded force (a driven or braked wheel);
//! - [`tir`]: the reader of TNO `.tir` property files.

pub mod coefficients;
pub mod forces;
pub mod slip;
pub mod tir;

pub use coefficients::MfParams;
pub use forces::TyreForces;
#[cfg(feature = "io")]
pub use tir::read_tir;
pub use tir::{parse_tir, TirError, TirFile};
