//! A time series of strut inputs, and the velocity derived from sampled displacement.
//!
//! Velocity scheme (when the input has no `velocity_m_s` column): second-order central
//! differences on the non-uniform grid at interior samples, first-order one-sided differences at
//! the two ends (the scheme of `numpy.gradient` with `edge_order=1`):
//!
//! ```text
//! v_k = [h_{k-1}^2 x_{k+1} + (h_k^2 - h_{k-1}^2) x_k - h_k^2 x_{k-1}] / [h_{k-1} h_k (h_{k-1} + h_k)]
//! ```
//!
//! with `h_k = t_{k+1} - t_k`; exact for quadratics. Sampled noise is amplified by `1/dt`:
//! measured displacements should be filtered first, or the velocity given.

use super::StrutInput;

/// Why sample arrays do not make an input series.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SeriesError {
    /// Fewer than two samples.
    #[error("time_s has {samples} samples, at least 2 needed")]
    TooShort {
        /// Samples given.
        samples: usize,
    },
    /// An array of the wrong length.
    #[error("{name} has {samples} samples, time_s has {expected}")]
    Length {
        /// Array name.
        name: &'static str,
        /// Its length.
        samples: usize,
        /// The length of `time_s`.
        expected: usize,
    },
    /// A value that is not finite.
    #[error("{name}[{index}] = {value} is not finite")]
    NotFinite {
        /// Array name.
        name: &'static str,
        /// Index.
        index: usize,
        /// Value.
        value: f64,
    },
    /// Time that does not increase.
    #[error("time_s[{index}] = {value} does not increase strictly (previous {previous})")]
    NotIncreasing {
        /// Index.
        index: usize,
        /// Value.
        value: f64,
        /// The value before.
        previous: f64,
    },
}

/// Strut inputs at sample times.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InputSeries {
    /// Sample times, s, strictly increasing.
    pub time_s: Vec<f64>,
    /// Relative displacement, m.
    pub displacement_m: Vec<f64>,
    /// Relative velocity, m/s.
    pub velocity_m_s: Vec<f64>,
    /// Current command of valve 1, A.
    pub current_1_a: Vec<f64>,
    /// Current command of valve 2, A.
    pub current_2_a: Vec<f64>,
    /// Whether the velocity was given (true) or derived from the displacement (false).
    pub velocity_given: bool,
    /// Whether a `current_2_a` column was given.
    pub current_2_given: bool,
}

impl InputSeries {
    /// A series from sample arrays, checked: equal lengths, at least two samples, finite
    /// values, `time_s` strictly increasing, currents finite; the velocity derived from the
    /// displacement (module docs) when not given, and valve 2's current zero when not given.
    /// Errors name the array and the index.
    pub fn new(
        time_s: Vec<f64>,
        displacement_m: Vec<f64>,
        current_1_a: Vec<f64>,
        velocity_m_s: Option<Vec<f64>>,
        current_2_a: Option<Vec<f64>>,
    ) -> Result<Self, SeriesError> {
        let n = time_s.len();
        if n < 2 {
            return Err(SeriesError::TooShort { samples: n });
        }
        let check = |name: &'static str, v: &[f64]| -> Result<(), SeriesError> {
            if v.len() != n {
                return Err(SeriesError::Length {
                    name,
                    samples: v.len(),
                    expected: n,
                });
            }
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                return Err(SeriesError::NotFinite {
                    name,
                    index: k,
                    value: v[k],
                });
            }
            Ok(())
        };
        check("time_s", &time_s)?;
        check("displacement_m", &displacement_m)?;
        check("current_1_a", &current_1_a)?;
        if let Some(k) = (1..n).find(|&k| time_s[k] <= time_s[k - 1]) {
            return Err(SeriesError::NotIncreasing {
                index: k,
                value: time_s[k],
                previous: time_s[k - 1],
            });
        }
        let velocity_given = velocity_m_s.is_some();
        let velocity_m_s = match velocity_m_s {
            Some(v) => {
                check("velocity_m_s", &v)?;
                v
            }
            None => velocity_from_displacement(&time_s, &displacement_m),
        };
        let current_2_given = current_2_a.is_some();
        let current_2_a = match current_2_a {
            Some(v) => {
                check("current_2_a", &v)?;
                v
            }
            None => vec![0.0; n],
        };
        Ok(Self {
            time_s,
            displacement_m,
            velocity_m_s,
            current_1_a,
            current_2_a,
            velocity_given,
            current_2_given,
        })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time_s.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.time_s.is_empty()
    }

    /// The step input of sample `k`.
    pub fn input(&self, k: usize) -> StrutInput {
        StrutInput {
            displacement_m: self.displacement_m[k],
            velocity_m_s: self.velocity_m_s[k],
            current_1_a: self.current_1_a[k],
            current_2_a: self.current_2_a[k],
        }
    }
}

/// Velocity from sampled displacement by the scheme in the module docs.
///
/// ```
/// use hydrostrut::input::velocity_from_displacement;
/// let t = [0.0, 0.1, 0.3, 0.6];
/// let x: Vec<f64> = t.iter().map(|t| 2.0 * t * t).collect();
/// let v = velocity_from_displacement(&t, &x);
/// assert!((v[1] - 0.4).abs() < 1e-12 && (v[2] - 1.2).abs() < 1e-12); // exact for quadratics
/// ```
pub fn velocity_from_displacement(t: &[f64], x: &[f64]) -> Vec<f64> {
    let n = t.len();
    let mut v = vec![0.0; n];
    if n < 2 {
        return v;
    }
    v[0] = one_sided_velocity((t[0], x[0]), (t[1], x[1]));
    v[n - 1] = one_sided_velocity((t[n - 2], x[n - 2]), (t[n - 1], x[n - 1]));
    for k in 1..n - 1 {
        v[k] = central_velocity((t[k - 1], x[k - 1]), (t[k], x[k]), (t[k + 1], x[k + 1]));
    }
    v
}

/// The velocity at the middle of three samples `(t, x)`: the second-order central difference
/// on a non-uniform grid (module docs). The one formula of the series and of streamed inputs.
#[inline]
pub fn central_velocity(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    let hl = b.0 - a.0;
    let hr = c.0 - b.0;
    (hl * hl * c.1 + (hr * hr - hl * hl) * b.1 - hr * hr * a.1) / (hl * hr * (hl + hr))
}

/// The velocity between two samples `(t, x)`: the first-order difference at an end.
#[inline]
pub fn one_sided_velocity(a: (f64, f64), b: (f64, f64)) -> f64 {
    (b.1 - a.1) / (b.0 - a.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_velocity_of_a_sine_is_second_order() {
        let err = |dt: f64| {
            let n = (1.0 / dt) as usize;
            let t: Vec<f64> = (0..=n).map(|k| k as f64 * dt).collect();
            let x: Vec<f64> = t.iter().map(|t| (6.0 * t).sin()).collect();
            let v = velocity_from_displacement(&t, &x);
            (1..n)
                .map(|k| (v[k] - 6.0 * (6.0 * t[k]).cos()).abs())
                .fold(0.0, f64::max)
        };
        let ratio = err(2e-3) / err(1e-3);
        assert!((ratio - 4.0).abs() < 0.1, "ratio {ratio}");
    }

    #[test]
    fn series_without_velocity_derives_it_and_names_bad_rows() {
        let s = InputSeries::from_csv(
            "time_s,displacement_m,current_1_a\n0,0,0\n0.001,-0.0001,0\n0.002,-0.0002,0\n",
            "in.csv",
        )
        .unwrap();
        assert!(!s.velocity_given);
        assert!((s.velocity_m_s[1] + 0.1).abs() < 1e-12);
        let e = InputSeries::from_csv("time_s,displacement_m\n0,0\n", "in.csv").unwrap_err();
        assert!(e.to_string().contains("missing column `current_1_a`"));
        let e = InputSeries::from_csv(
            "time_s,displacement_m,current_1_a\n0,0,0\n0,0,0\n",
            "in.csv",
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("in.csv: row 3, column `time_s`"),
            "{e}"
        );
    }
}
