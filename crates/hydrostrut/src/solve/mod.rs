//! Solvers written by hand because no maintained crate offers them with the semantics needed:
//! Brent's root finder (SciPy `brentq`) and Brent's bounded minimiser (MATLAB `fminbnd`, SciPy
//! `minimize_scalar(method="bounded")`), bracketed and allocation-free for the hot loop and each
//! tested against SciPy's results; a safeguarded Newton root of an increasing function (the
//! strut circuit's flow split); and Levenberg-Marquardt least squares for fits whose residual
//! is a whole simulation.

mod brent;
mod fminbnd;
mod levenberg_marquardt;
mod monotone;

pub use brent::{brent, BrentError, BrentOptions, Root};
pub use fminbnd::{fminbnd, FminbndOptions, Minimum};
pub use levenberg_marquardt::{levenberg_marquardt, levenberg_marquardt_with, LmOptions, LmResult};
pub use monotone::{increasing_root, MonotoneError, MonotoneOptions};
