//! Interpolation schemes written by hand (no maintained crate offers them with SciPy's exact
//! semantics), each tested against SciPy on the same data:
//!
//! - [`ThinPlateSpline`]: scattered 2-D data, `scipy.interpolate.RBFInterpolator(kernel="thin_plate_spline")`.
//! - [`Pchip`]: 1-D monotone piecewise cubic Hermite, `scipy.interpolate.PchipInterpolator`
//!   (Fritsch-Carlson, MATLAB's `pchip`).
//! - [`hermite`]: the cubic Hermite basis that PCHIP and the crate's tables share.

pub mod hermite;
pub mod pchip;
pub mod tps;

pub use pchip::Pchip;
pub use tps::ThinPlateSpline;
