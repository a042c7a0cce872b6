//! The proportional flow-control valve: its pressure-drop map and its response to the current.
//!
//! - [`ValveParams`] (`params`): the valve's parameters in the one parameter table;
//! - [`ValveMap`] (`map`): `dp = p_strut - p_accumulator` as a function of strut velocity and
//!   effective current, interpolated in the characterisation data (Section 3.3, Fig. 7) by a
//!   shape-preserving tensor PCHIP or the paper's thin-plate spline ([`MapMethod`], `surface`),
//!   in the [`MapTransform`] of `transform`, tabulated as a [`HermiteTable`] (`table`) for speed,
//!   evaluated at one current through a [`MapSlice`] (`map_slice`);
//! - [`CurrentResponse`] (`response`): the first-order delay of the current seen by the map
//!   (Section 3.3, Fig. 11: 40 ms by default, separate closing and opening time constants);
//! - [`Valve`] (`valve`): a map and a response with the normally-open / normally-closed
//!   convention, and an optional [`BlowOff`] valve in parallel (`blow_off`).

mod blow_off;
mod data_checks;
mod map;
mod map_slice;
mod params;
mod response;
mod surface;
mod table;
mod transform;
#[allow(clippy::module_inception)]
mod valve;

pub use blow_off::BlowOff;
pub use map::{MapOptions, ValveMap};
pub use map_slice::{MapSlice, SliceKey};
pub use params::{ValveKeys, ValveParams};
pub use response::CurrentResponse;
pub use surface::MapMethod;
pub use table::{HermiteTable, TableRow};
pub use transform::{MapTransform, TransformKind};
pub use valve::{Normally, Valve, ValveSlice};
