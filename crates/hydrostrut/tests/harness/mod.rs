//! The verification harness shared by the integration tests and
//! `examples/accuracy_report.rs`: each check pairs a scenario with its committed reference
//! (CoolProp for nitrogen, SciPy for the interpolants; made by `scripts/reference/`) and the
//! tolerance it must meet, so that the figures the report prints (and the README quotes) and the
//! limits the tests assert are one computation.
#![allow(dead_code, unused_imports)]
// index loops over reference rows mirror the tables they read
#![allow(clippy::needless_range_loop)]

mod checks;

pub use checks::{all, interpolants, isentropes, nitrogen, valve_table};

use hydrostrut::table::Table;

/// A measured deviation against its limit.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// What was compared.
    pub name: String,
    /// The deviation measured.
    pub measured: f64,
    /// The largest deviation allowed.
    pub limit: f64,
    /// Unit of both (`"-"` for a relative deviation).
    pub unit: &'static str,
}

impl Check {
    /// Whether the deviation is within the limit (NaN is not).
    pub fn passes(&self) -> bool {
        self.measured <= self.limit
    }

    /// Panics with the check's figures unless it passes.
    pub fn assert(&self) {
        assert!(self.passes(), "{}", self.line());
    }

    /// One line of the report: name, measured, limit.
    pub fn line(&self) -> String {
        let unit = if self.unit == "-" { "" } else { self.unit };
        format!(
            "{:<72} {:>10.3e} {unit:<2} (limit {:.1e}){}",
            self.name,
            self.measured,
            self.limit,
            if self.passes() { "" } else { "  FAILS" }
        )
    }
}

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
