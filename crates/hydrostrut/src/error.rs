//! Error types of the physics core: configuration, data files and simulation steps.
//!
//! Every message carries the numbers that let the user find the cause: the parameter and its
//! value, the file, row and column of a data table, the simulated time of a failed step.

use thiserror::Error;

/// A simulated time for messages: rounded to the nanosecond, so that the sum of many steps reads
/// as the grid time it stands for (`1.6`, not `1.5999999999999999`).
pub fn seconds(t: f64) -> f64 {
    if t.is_finite() && t.abs() < 1e9 {
        let r = (t * 1e9).round() / 1e9;
        if r == 0.0 {
            0.0
        } else {
            r
        }
    } else {
        t
    }
}

/// A value for messages with at most 12 significant digits.
pub fn significant(v: f64) -> f64 {
    if v.is_finite() && v != 0.0 {
        let scale = 10f64.powi(11 - v.abs().log10().floor() as i32);
        if scale.is_finite() && scale > 0.0 {
            return (v * scale).round() / scale;
        }
    }
    v
}

/// A parameter or data set that cannot make a valid model, found when the model is built.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ConfigError {
    /// A parameter is outside its physical range.
    #[error("parameter `{name}` = {value} {unit} is invalid: {reason}")]
    Invalid {
        /// Parameter name as in the configuration file.
        name: String,
        /// Offending value.
        value: f64,
        /// Its unit.
        unit: &'static str,
        /// What is required.
        reason: String,
    },
    /// A data table cannot be used.
    #[error(transparent)]
    Data(#[from] DataError),
    /// A model could not be built for another reason.
    #[error("{0}")]
    Other(String),
}

/// A data table (CSV) with missing, malformed or inconsistent content.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DataError {
    /// The file could not be read.
    #[error("{source_name}: cannot read: {message}")]
    Io {
        /// File name or description of the data source.
        source_name: String,
        /// Operating-system message.
        message: String,
    },
    /// The CSV structure is broken (row length, quoting, encoding).
    #[error("{source_name}: row {row}: malformed CSV: {message}")]
    Malformed {
        /// File name.
        source_name: String,
        /// 1-based line number in the file.
        row: usize,
        /// Parser message.
        message: String,
    },
    /// A required column is absent.
    #[error("{source_name}: missing column `{column}` (columns present: {present})")]
    MissingColumn {
        /// File name.
        source_name: String,
        /// Required column.
        column: String,
        /// Columns in the header.
        present: String,
    },
    /// A cell is not a finite number.
    #[error("{source_name}: row {row}, column `{column}`: {problem} (`{text}`)")]
    BadValue {
        /// File name.
        source_name: String,
        /// 1-based line number in the file.
        row: usize,
        /// Column name.
        column: String,
        /// Cell text.
        text: String,
        /// What is wrong with it.
        problem: &'static str,
    },
    /// A column that must increase strictly does not.
    #[error("{source_name}: row {row}, column `{column}`: value {value} does not increase strictly (previous {previous})")]
    NotIncreasing {
        /// File name.
        source_name: String,
        /// 1-based line number in the file.
        row: usize,
        /// Column name.
        column: String,
        /// Value in this row.
        value: f64,
        /// Value in the previous row.
        previous: f64,
    },
    /// Too few rows for the use.
    #[error("{source_name}: {rows} data rows, at least {needed} needed")]
    TooFewRows {
        /// File name.
        source_name: String,
        /// Rows present.
        rows: usize,
        /// Rows needed.
        needed: usize,
    },
    /// A value is outside the range the use allows.
    #[error("{source_name}: row {row}, column `{column}`: {value} {problem}")]
    OutOfRange {
        /// File name.
        source_name: String,
        /// 1-based line number.
        row: usize,
        /// Column name.
        column: String,
        /// Value.
        value: f64,
        /// The allowed range, in words.
        problem: String,
    },
}

/// A simulation step that met a state the model does not cover.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StepError {
    /// The gas volume is exhausted: the strut bottoms out.
    #[error("t = {} s: accumulator {accumulator} bottoms out: gas volume {gas_volume_m3:.4e} m3 ({reason})", seconds(*time_s))]
    Bottoming {
        /// Simulated time, s.
        time_s: f64,
        /// Accumulator number (1 or 2).
        accumulator: usize,
        /// Gas volume that would be needed, m3.
        gas_volume_m3: f64,
        /// Why it is not possible.
        reason: String,
    },
    /// A command current is outside the valve's range.
    #[error("t = {} s: valve {valve} current {current_a} A is outside 0..={max_a} A", seconds(*time_s))]
    CurrentOutOfRange {
        /// Simulated time, s.
        time_s: f64,
        /// Valve number.
        valve: usize,
        /// Commanded current, A.
        current_a: f64,
        /// Largest allowed current, A.
        max_a: f64,
    },
    /// An input is not finite or a step is not positive.
    #[error("t = {} s: input `{name}` = {value} is invalid: {reason}", seconds(*time_s))]
    BadInput {
        /// Simulated time, s.
        time_s: f64,
        /// Input name.
        name: &'static str,
        /// Value.
        value: f64,
        /// What is required.
        reason: &'static str,
    },
    /// A quantity of the step came out non-finite (an input far outside what the model covers,
    /// such as a velocity of 1e308 m/s, or a state that is not finite).
    #[error("t = {} s: {quantity} = {value} is not finite: the step left what the model covers (check the inputs at this time)", seconds(*time_s))]
    NonFinite {
        /// Simulated time, s.
        time_s: f64,
        /// The quantity (an output column or a state).
        quantity: String,
        /// Its value.
        value: f64,
    },
    /// An internal iteration failed to converge.
    #[error("t = {} s: {what} did not converge in {iterations} iterations (residual {residual:.3e})", seconds(*time_s))]
    NoConvergence {
        /// Simulated time, s.
        time_s: f64,
        /// Which solver.
        what: &'static str,
        /// Iterations spent.
        iterations: usize,
        /// Last residual.
        residual: f64,
    },
}

/// A gas-property evaluation outside the domain of the equation of state.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum GasError {
    /// Temperature or specific volume not positive or not finite, or density too high.
    #[error(
        "{quantity} = {value} {unit} is outside the domain of the equation of state ({reason})"
    )]
    OutOfDomain {
        /// Quantity name.
        quantity: &'static str,
        /// Value.
        value: f64,
        /// Unit.
        unit: &'static str,
        /// Allowed range.
        reason: &'static str,
    },
    /// An inversion (pressure to volume, entropy to temperature) failed.
    #[error("{what} did not converge (residual {residual:.3e})")]
    NoConvergence {
        /// Which inversion.
        what: &'static str,
        /// Last residual.
        residual: f64,
    },
}
