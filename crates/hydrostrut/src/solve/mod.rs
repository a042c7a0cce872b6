//! Scalar root finders, written by hand because no maintained crate offers a bracketed,
//! allocation-free solver usable in a hot loop: Brent's root finder (SciPy `brentq`) and Brent's
//! bounded minimiser (MATLAB `fminbnd`, SciPy `minimize_scalar(method="bounded")`), each tested
//! against SciPy's results.

mod brent;
mod fminbnd;

pub use brent::{brent, BrentError, BrentOptions, Root};
pub use fminbnd::{fminbnd, FminbndOptions, Minimum};
