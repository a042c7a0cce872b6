//! Friction of the strut's seals and bearings: force against velocity, by piecewise cubic
//! Hermite interpolation of a measured table (the paper's Section 3.4, after Van den Bergh
//! 2014: a look-up model rather than a dynamic friction model).
//!
//! ```text
//! F_f = pchip(v_table, F_table)(v)        (constant beyond the table)
//! ```
//!
//! `F_f` is positive in extension (`v > 0`) and negative in compression, so that it always
//! opposes the motion: `F_f v >= 0` at every knot, checked when the table is loaded.

use crate::error::{ConfigError, DataError};
use crate::interp::Pchip;
use crate::table::Table;

/// Friction force against strut velocity.
#[derive(Debug, Clone, PartialEq)]
pub struct FrictionCurve {
    pchip: Pchip,
}

impl FrictionCurve {
    /// Column names of a friction table.
    pub const COLUMNS: [&'static str; 2] = ["velocity_m_s", "friction_n"];

    /// Builds the curve from a table with columns `velocity_m_s` (strictly increasing) and
    /// `friction_n`.
    pub fn from_table(table: &Table) -> Result<Self, ConfigError> {
        table.require_rows(2)?;
        table.require_increasing("velocity_m_s")?;
        let v = table.column("velocity_m_s").unwrap_or(&[]);
        let f = table.column("friction_n").unwrap_or(&[]);
        for k in 0..v.len() {
            if v[k] * f[k] < 0.0 {
                return Err(DataError::OutOfRange {
                    source_name: table.source.clone(),
                    row: table.lines[k],
                    column: "friction_n".into(),
                    value: f[k],
                    problem: format!(
                        "has the wrong sign for velocity {} m/s: friction must oppose the motion (same sign as the velocity)",
                        v[k]
                    ),
                }
                .into());
            }
        }
        let pchip =
            Pchip::new(v, f).map_err(|e| ConfigError::Other(format!("{}: {e}", table.source)))?;
        Ok(Self { pchip })
    }

    /// Reads a friction table from CSV text.
    pub fn from_csv(text: &str, source: &str) -> Result<Self, ConfigError> {
        let t = Table::read(text.as_bytes(), source, &Self::COLUMNS, &[])?;
        Self::from_table(&t)
    }

    /// The embedded synthetic default ([`crate::data::FRICTION_CSV`]).
    ///
    /// ```
    /// let f = hydrostrut::friction::FrictionCurve::embedded_default();
    /// assert!(f.force(0.3) > 100.0 && f.force(-0.3) < -100.0);
    /// ```
    pub fn embedded_default() -> Self {
        Self::from_csv(crate::data::FRICTION_CSV, crate::data::FRICTION_NAME)
            .expect("embedded friction table is valid")
    }

    /// Friction force `F_f`, N, at strut velocity `v` (m/s).
    #[inline]
    pub fn force(&self, v: f64) -> f64 {
        self.pchip.eval(v)
    }

    /// The interpolant.
    pub fn pchip(&self) -> &Pchip {
        &self.pchip
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn friction_opposes_motion_and_is_bounded() {
        let f = FrictionCurve::embedded_default();
        for i in -1000..=1000 {
            let v = i as f64 * 1e-3;
            let ff = f.force(v);
            assert!(ff * v >= 0.0, "friction {ff} at {v}");
            assert!(ff.abs() < 250.0);
        }
        // constant beyond the table
        assert_eq!(f.force(5.0), f.force(1.0));
    }

    #[test]
    fn rejects_friction_that_drives_the_motion() {
        let csv = "velocity_m_s,friction_n\n-0.1,-100\n0,0\n0.1,-5\n";
        let e = FrictionCurve::from_csv(csv, "f.csv").unwrap_err();
        assert!(e.to_string().contains("f.csv: row 4"), "{e}");
    }
}
