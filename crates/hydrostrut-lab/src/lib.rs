//! # hydrostrut-lab
//!
//! The test-bench workflows around the [`hydrostrut`] strut model, on data rather than paths:
//! a built [`hydrostrut::strut::Strut`], recordings as tables.
//!
//! - [`characterise`]: spring and damping characteristics (the paper's Figures 21 and 22) and
//!   valve response times (Section 3.3);
//! - [`fit`]: the valve map, the friction table and the spring parameters from recordings
//!   (Sections 3.3-3.4), with the one recording reader;
//! - [`compare`]: the model against a measured recording;
//! - [`bench`](mod@bench): the fixed benchmark scenario behind `hydrostrut bench` and the criterion
//!   benchmarks.
#![warn(missing_docs)]

pub mod bench;
pub mod characterise;
pub mod compare;
pub mod energy;
pub mod fit;
