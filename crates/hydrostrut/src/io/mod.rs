//! Files: CSV tables, the data sets the laws are built from, configuration files. The only
//! module of the physics core that touches the file system; behind the default `io` feature
//! (`--no-default-features` builds the physics alone, with no CSV or TOML dependency).
//!
//! - `table`: [`Table::read`](crate::table::Table::read), the one CSV reader, whose errors
//!   name the file, row and column;
//! - [`data`]: valve maps and friction tables from CSV, and the embedded default data;
//! - [`config`]: the one configuration loader and printer behind every adapter;
//! - `series`: input series from tables.

pub mod config;
pub mod data;
mod series;
mod table;

pub use config::{load_config, load_data, parse_config, render_config};
pub use data::{
    embedded_friction, embedded_valve_map, friction_from_csv, friction_from_table,
    valve_map_from_csv, valve_map_from_table,
};
pub use series::{InputStream, Sample};
pub use table::Rows;
