//! Numeric tables with named columns and their provenance (source name and the line of each
//! row), so that every data error names the file, the row and the column. Reading them from CSV
//! is the job of [`crate::io`] (`Table::read`, behind the default `io` feature).

use crate::error::DataError;

/// The value of a data-file field (`map_file`, `table_file`) that selects the embedded default
/// data set.
pub const EMBEDDED: &str = "embedded";

/// Numeric columns with their provenance.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Where the data came from (a file name), for messages.
    pub source: String,
    /// Names of the columns read, in the order requested (required first, then optional ones
    /// that were present).
    pub names: Vec<String>,
    /// Column values, one vector per name.
    pub columns: Vec<Vec<f64>>,
    /// Line number in the file of each data row (1-based), for messages.
    pub lines: Vec<usize>,
    /// Every column the file has, read or not (for messages about a missing one).
    pub file_columns: Vec<String>,
}

impl Table {
    /// The values of column `name`, if it was read.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// Renames column `from` to `to` if `to` was not read and `from` was (the model's output
    /// names `current_cmd_1_a` what inputs name `current_1_a`).
    pub fn alias(&mut self, from: &str, to: &str) {
        if self.column(to).is_none() {
            if let Some(k) = self.names.iter().position(|n| n == from) {
                self.names[k] = to.to_string();
            }
        }
    }

    /// Number of data rows.
    pub fn len(&self) -> usize {
        self.lines.len()
    }

    /// Whether the table has no data rows.
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }

    /// Where the rows came from.
    pub fn origin(&self) -> Origin<'_> {
        Origin {
            source: &self.source,
            lines: &self.lines,
        }
    }

    /// Requires at least `needed` rows.
    pub fn require_rows(&self, needed: usize) -> Result<(), DataError> {
        self.origin().require_rows(needed)
    }

    /// Requires column `name` to increase strictly from row to row.
    pub fn require_increasing(&self, name: &str) -> Result<(), DataError> {
        self.origin()
            .require_increasing(name, self.column(name).unwrap_or(&[]))
    }

    /// Requires every value of column `name` to lie in `[lo, hi]`.
    pub fn require_range(&self, name: &str, lo: f64, hi: f64, unit: &str) -> Result<(), DataError> {
        self.origin()
            .require_range(name, self.column(name).unwrap_or(&[]), lo, hi, unit)
    }
}

/// Where data rows came from: the source's name and each row's line, for messages. Data made
/// in code (a fit) numbers its rows from 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Origin<'a> {
    /// Source name (a file name).
    pub source: &'a str,
    /// Line of each row (1-based); empty: rows numbered from 1.
    pub lines: &'a [usize],
}

impl Origin<'_> {
    /// The line of row `k` (0-based).
    pub fn line(&self, k: usize) -> usize {
        self.lines.get(k).copied().unwrap_or(k + 1)
    }

    /// Requires at least `needed` rows of `rows`.
    pub fn require_rows_of(&self, rows: usize, needed: usize) -> Result<(), DataError> {
        if rows < needed {
            return Err(DataError::TooFewRows {
                source_name: self.source.to_string(),
                rows,
                needed,
            });
        }
        Ok(())
    }

    fn require_rows(&self, needed: usize) -> Result<(), DataError> {
        self.require_rows_of(self.lines.len(), needed)
    }

    /// Requires the values of quantity `name` to increase strictly from row to row.
    pub fn require_increasing(&self, name: &str, values: &[f64]) -> Result<(), DataError> {
        for k in 1..values.len() {
            if values[k] <= values[k - 1] {
                return Err(DataError::NotIncreasing {
                    source_name: self.source.to_string(),
                    row: self.line(k),
                    column: name.to_string(),
                    value: values[k],
                    previous: values[k - 1],
                });
            }
        }
        Ok(())
    }

    /// Requires every value of quantity `name` to lie in `[lo, hi]`.
    pub fn require_range(
        &self,
        name: &str,
        values: &[f64],
        lo: f64,
        hi: f64,
        unit: &str,
    ) -> Result<(), DataError> {
        for (k, &v) in values.iter().enumerate() {
            if !(lo..=hi).contains(&v) {
                return Err(DataError::OutOfRange {
                    source_name: self.source.to_string(),
                    row: self.line(k),
                    column: name.to_string(),
                    value: v,
                    problem: format!("is outside {lo}..={hi} {unit}"),
                });
            }
        }
        Ok(())
    }
}
