//! Data tables of the laws: valve maps and friction tables read from CSV, and the default data
//! sets embedded in the library. The defaults are SYNTHETIC (the paper's measurements are not
//! published), made by `scripts/generate_default_data.py`, whose provenance header each file
//! carries.

use crate::error::ConfigError;
use crate::friction::FrictionCurve;
use crate::table::Table;
use crate::valve::{MapOptions, ValveMap};

/// Column names of a valve map table.
pub const VALVE_MAP_COLUMNS: [&str; 3] = ["velocity_m_s", "current_a", "pressure_drop_pa"];

/// Column names of a friction table.
pub const FRICTION_COLUMNS: [&str; 2] = ["velocity_m_s", "friction_n"];

/// Valve pressure-drop map of the test layout: `velocity_m_s,current_a,pressure_drop_pa`.
pub const VALVE_MAP_CSV: &str = include_str!("../../data/valve_map_synthetic.csv");

/// File name shown in messages about [`VALVE_MAP_CSV`].
pub const VALVE_MAP_NAME: &str = "<embedded valve_map_synthetic.csv>";

/// Friction table of the test layout: `velocity_m_s,friction_n`.
pub const FRICTION_CSV: &str = include_str!("../../data/friction_synthetic.csv");

/// File name shown in messages about [`FRICTION_CSV`].
pub const FRICTION_NAME: &str = "<embedded friction_synthetic.csv>";

/// Builds a valve map from a table with columns [`VALVE_MAP_COLUMNS`] (damping current).
pub fn valve_map_from_table(table: &Table, options: MapOptions) -> Result<ValveMap, ConfigError> {
    let col = |name: &str| table.column(name).unwrap_or(&[]);
    ValveMap::new(
        table.origin(),
        col(VALVE_MAP_COLUMNS[0]),
        col(VALVE_MAP_COLUMNS[1]),
        col(VALVE_MAP_COLUMNS[2]),
        options,
    )
}

/// Reads a valve map from CSV text.
pub fn valve_map_from_csv(
    text: &str,
    source: &str,
    options: MapOptions,
) -> Result<ValveMap, ConfigError> {
    let t = Table::read(text.as_bytes(), source, &VALVE_MAP_COLUMNS, &[])?;
    valve_map_from_table(&t, options)
}

/// The embedded synthetic valve map ([`VALVE_MAP_CSV`]) with the default options (tensor
/// PCHIP of `asinh(dp / 0.1 MPa)`, 1.5 A valve).
///
/// ```
/// let m = hydrostrut::io::embedded_valve_map();
/// let area = std::f64::consts::PI * 0.016f64.powi(2);
/// let f = area * m.pressure_drop(-0.4, 0.9); // damping force at 0.4 m/s, 0.9 A
/// assert!(f > 2000.0 && f < 3000.0);
/// ```
pub fn embedded_valve_map() -> ValveMap {
    valve_map_from_csv(VALVE_MAP_CSV, VALVE_MAP_NAME, MapOptions::default())
        .expect("embedded valve map is valid")
}

/// Builds a friction curve from a table with columns [`FRICTION_COLUMNS`].
pub fn friction_from_table(table: &Table) -> Result<FrictionCurve, ConfigError> {
    let col = |name: &str| table.column(name).unwrap_or(&[]);
    FrictionCurve::new(
        table.origin(),
        col(FRICTION_COLUMNS[0]),
        col(FRICTION_COLUMNS[1]),
    )
}

/// Reads a friction table from CSV text.
pub fn friction_from_csv(text: &str, source: &str) -> Result<FrictionCurve, ConfigError> {
    let t = Table::read(text.as_bytes(), source, &FRICTION_COLUMNS, &[])?;
    friction_from_table(&t)
}

/// The embedded synthetic friction table ([`FRICTION_CSV`]).
///
/// ```
/// let f = hydrostrut::io::embedded_friction();
/// assert!(f.force(0.3) > 100.0 && f.force(-0.3) < -100.0);
/// ```
pub fn embedded_friction() -> FrictionCurve {
    friction_from_csv(FRICTION_CSV, FRICTION_NAME).expect("embedded friction table is valid")
}
