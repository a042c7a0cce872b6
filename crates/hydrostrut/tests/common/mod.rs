//! Shared helpers of the integration tests: reading the committed reference data.
#![allow(dead_code)]

use hydrostrut::table::Table;

/// Reads a committed reference table from `tests/data/`.
pub fn reference(name: &str, columns: &[&str]) -> Table {
    reference_with(name, columns, &[])
}

/// As [`reference`], also reading the `optional` columns where the table has them.
pub fn reference_with(name: &str, columns: &[&str], optional: &[&str]) -> Table {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    Table::read(text.as_bytes(), name, columns, optional).unwrap()
}

/// Linear interpolation in a table sorted by `x`.
pub fn interp(x: &[f64], y: &[f64], at: f64) -> f64 {
    let k = x.partition_point(|&v| v <= at).clamp(1, x.len() - 1);
    let t = (at - x[k - 1]) / (x[k] - x[k - 1]);
    y[k - 1] + t * (y[k] - y[k - 1])
}
