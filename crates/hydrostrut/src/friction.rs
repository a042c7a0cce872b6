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
use crate::table::Origin;

/// Friction force against strut velocity.
#[derive(Debug, Clone, PartialEq)]
pub struct FrictionCurve {
    pchip: Pchip,
}

impl FrictionCurve {
    /// Builds the curve from measured points: velocity `v` (m/s, strictly increasing) and
    /// friction force `f` (N), one point per row of `origin`.
    pub fn new(origin: Origin<'_>, v: &[f64], f: &[f64]) -> Result<Self, ConfigError> {
        if v.len() != f.len() {
            return Err(ConfigError::Other(format!(
                "{}: friction table: {} velocities and {} forces",
                origin.source,
                v.len(),
                f.len()
            )));
        }
        origin.require_rows_of(v.len(), 2)?;
        origin.require_increasing("velocity_m_s", v)?;
        for k in 0..v.len() {
            if v[k] * f[k] < 0.0 {
                return Err(DataError::OutOfRange {
                    source_name: origin.source.to_string(),
                    row: origin.line(k),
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
            Pchip::new(v, f).map_err(|e| ConfigError::Other(format!("{}: {e}", origin.source)))?;
        Ok(Self { pchip })
    }

    /// Friction force `F_f`, N, at strut velocity `v` (m/s).
    #[inline]
    pub fn force(&self, v: f64) -> f64 {
        self.pchip.eval(v)
    }

    /// The same curve with every force multiplied by `factor` (> 0): another seal of the same
    /// kind (a larger piston's longer seal, a lighter damper's), as an assumption states it.
    pub fn scaled(&self, factor: f64) -> Result<Self, ConfigError> {
        if !(factor.is_finite() && factor > 0.0) {
            return Err(ConfigError::Other(format!(
                "friction scale factor {factor} must be finite and positive"
            )));
        }
        let f: Vec<f64> = self.pchip.values().iter().map(|f| f * factor).collect();
        let pchip = Pchip::new(self.pchip.knots(), &f)
            .map_err(|e| ConfigError::Other(format!("scaled friction: {e}")))?;
        Ok(Self { pchip })
    }

    /// The interpolant.
    pub fn pchip(&self) -> &Pchip {
        &self.pchip
    }
}
