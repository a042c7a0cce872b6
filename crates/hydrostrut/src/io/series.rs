//! Input series from tables: the columns an input CSV (or a recording) carries.

use crate::error::DataError;
use crate::input::{velocity_from_displacement, InputSeries};
use crate::table::Table;

impl InputSeries {
    /// Required columns of an input table.
    pub const REQUIRED: [&'static str; 3] = ["time_s", "displacement_m", "current_1_a"];
    /// Optional columns of an input table.
    pub const OPTIONAL: [&'static str; 2] = ["velocity_m_s", "current_2_a"];

    /// Reads a series from a table with at least `time_s, displacement_m, current_1_a` and
    /// optionally `velocity_m_s, current_2_a`. `time_s` must increase strictly.
    pub fn from_table(t: &Table) -> Result<Self, DataError> {
        t.require_rows(2)?;
        t.require_increasing("time_s")?;
        let col = |n: &str| t.column(n).map(|c| c.to_vec());
        let time_s = col("time_s").unwrap_or_default();
        let displacement_m = col("displacement_m").unwrap_or_default();
        let velocity_given = t.column("velocity_m_s").is_some();
        let velocity_m_s = col("velocity_m_s")
            .unwrap_or_else(|| velocity_from_displacement(&time_s, &displacement_m));
        let current_2_given = t.column("current_2_a").is_some();
        let n = time_s.len();
        Ok(Self {
            current_1_a: col("current_1_a").unwrap_or_default(),
            current_2_a: col("current_2_a").unwrap_or_else(|| vec![0.0; n]),
            time_s,
            displacement_m,
            velocity_m_s,
            velocity_given,
            current_2_given,
        })
    }

    /// Reads a series from CSV text.
    pub fn from_csv(text: &str, source: &str) -> Result<Self, DataError> {
        let t = Table::read(text.as_bytes(), source, &Self::REQUIRED, &Self::OPTIONAL)?;
        Self::from_table(&t)
    }
}
