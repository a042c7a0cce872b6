//! Scalar root finders, written by hand because no maintained crate offers a bracketed,
//! allocation-free solver usable in a hot loop. Tested against SciPy's `brentq` semantics.

mod brent;

pub use brent::{brent, BrentError, BrentOptions, Root};
