//! Default data sets embedded in the library. They are SYNTHETIC (the paper's measurements are
//! not published), made by `scripts/generate_default_data.py`, whose provenance header each file
//! carries.

/// Valve pressure-drop map of the test layout: `velocity_m_s,current_a,pressure_drop_pa`.
pub const VALVE_MAP_CSV: &str = include_str!("../data/valve_map_synthetic.csv");

/// File name shown in messages about [`VALVE_MAP_CSV`].
pub const VALVE_MAP_NAME: &str = "<embedded valve_map_synthetic.csv>";

/// Friction table of the test layout: `velocity_m_s,friction_n`.
pub const FRICTION_CSV: &str = include_str!("../data/friction_synthetic.csv");

/// File name shown in messages about [`FRICTION_CSV`].
pub const FRICTION_NAME: &str = "<embedded friction_synthetic.csv>";
