//! The strut's characteristics as the paper draws them: quasi-static spring characteristics
//! (Figure 21) and damping characteristics extracted from the valve pressure drop of a sine
//! (Figure 22).

use crate::config::StrutConfig;
use crate::error::{ConfigError, StepError};
use crate::input::signal;
use crate::simulate::simulate_collect;
use crate::strut::Strut;
use std::path::Path;

/// Which flow paths are open.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Paths {
    /// Both accumulators (the soft spring of the full layout, or the one of the test layout).
    Both,
    /// Accumulator 1 alone (valve 2 blocked).
    OnlyFirst,
    /// Accumulator 2 alone (valve 1 blocked).
    OnlySecond,
    /// No accumulator: every valve blocked, only the oil's compressibility.
    None,
}

impl Paths {
    /// A short label.
    pub fn label(self, accumulators: usize) -> &'static str {
        match (self, accumulators) {
            (Paths::Both, 1) | (Paths::OnlyFirst, 1) => "accumulator 1",
            (Paths::Both, _) => "both accumulators",
            (Paths::OnlyFirst, _) => "accumulator 1 alone",
            (Paths::OnlySecond, _) => "accumulator 2 alone",
            (Paths::None, _) => "all valves blocked",
        }
    }

    /// The spring characteristics a strut with `accumulators` accumulators has.
    pub fn all(accumulators: usize) -> &'static [Paths] {
        if accumulators == 1 {
            &[Paths::OnlyFirst, Paths::None]
        } else {
            &[
                Paths::Both,
                Paths::OnlySecond,
                Paths::OnlyFirst,
                Paths::None,
            ]
        }
    }

    /// Physical currents `(valve 1, valve 2)` that open the paths with damping current `i_d`
    /// on the open valves and block the others.
    pub fn currents(self, strut: &Strut, i_d: f64) -> (f64, f64) {
        let block = |k: usize| {
            strut
                .valve(k)
                .physical_current(strut.valve(k).params().max_current_a)
        };
        let open = |k: usize| strut.valve(k).physical_current(i_d);
        let two = strut.accumulators() == 2;
        let second = |o: bool| {
            if two {
                if o {
                    open(1)
                } else {
                    block(1)
                }
            } else {
                0.0
            }
        };
        match self {
            Paths::Both => (open(0), second(true)),
            Paths::OnlyFirst => (open(0), second(false)),
            Paths::OnlySecond => (block(0), second(true)),
            Paths::None => (block(0), second(false)),
        }
    }
}

/// A spring characteristic: force against displacement, without friction.
#[derive(Debug, Clone, PartialEq)]
pub struct SpringCurve {
    /// Which paths are open.
    pub paths: Paths,
    /// Displacement, m.
    pub displacement_m: Vec<f64>,
    /// Force without friction, `-A (p_strut - p_atm)`, N.
    pub force_n: Vec<f64>,
}

/// Why a characterisation failed.
#[derive(Debug, thiserror::Error)]
pub enum CharacteriseError {
    /// The configuration cannot make a strut.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A run met a state the model does not cover.
    #[error("{what}: {error}")]
    Step {
        /// Which run.
        what: String,
        /// The error.
        error: StepError,
    },
    /// A signal parameter is invalid.
    #[error(transparent)]
    Signal(#[from] signal::SignalError),
}

/// Spring characteristics: a triangle from 0 to `-amplitude`, to `+amplitude` and back at
/// `speed` (m/s, slow: quasi-static), for each combination of open paths, with the valves
/// open at damping current 0. With every valve blocked only the oil is compressed, which allows
/// a fraction of a millimetre: that characteristic's amplitude is limited to 80 % of the
/// extension that would bring the strut pressure to zero.
pub fn spring(
    config: &StrutConfig,
    base_dir: &Path,
    amplitude: f64,
    speed: f64,
    dt: f64,
) -> Result<Vec<SpringCurve>, CharacteriseError> {
    let strut = config.build(base_dir)?;
    let mut out = Vec::new();
    for &paths in Paths::all(strut.accumulators()) {
        let (i1, i2) = paths.currents(&strut, 0.0);
        let a = if paths == Paths::None {
            use crate::strut::{StrutInput, StrutModel};
            let rest = StrutInput {
                current_1_a: i1,
                current_2_a: i2,
                ..StrutInput::default()
            };
            let (_, o) = strut
                .start(0.0, &rest)
                .map_err(|error| CharacteriseError::Step {
                    what: "spring characteristic at rest".into(),
                    error,
                })?;
            amplitude
                .min(0.8 * o.p_strut_pa * strut.strut_side_compliance_m3_pa() / strut.area_m2())
        } else {
            amplitude
        };
        let series = signal::triangle(a, speed.min(a / 4.0), 1.0, dt, i1, Some(i2))?;
        let rows = simulate_collect(&strut, &series).map_err(|error| CharacteriseError::Step {
            what: format!(
                "spring characteristic `{}`",
                paths.label(strut.accumulators())
            ),
            error,
        })?;
        out.push(SpringCurve {
            paths,
            displacement_m: rows.iter().map(|o| o.displacement_m).collect(),
            force_n: rows.iter().map(|o| o.force_n - o.friction_n).collect(),
        });
    }
    Ok(out)
}

/// A damping characteristic: force against velocity from the valve pressure drop.
#[derive(Debug, Clone, PartialEq)]
pub struct DampingCurve {
    /// Which paths are open.
    pub paths: Paths,
    /// Damping current of the open valves, A.
    pub current_a: f64,
    /// Sine frequency used, Hz (lowered where a faster sine would cavitate).
    pub frequency_hz: f64,
    /// Velocity, m/s.
    pub velocity_m_s: Vec<f64>,
    /// Damping force `-A dp_valve`, N.
    pub force_n: Vec<f64>,
}

/// Damping characteristics (Figure 22): for the soft spring (every path open; the single path
/// of the test layout) and, in the full layout, the stiff spring (accumulator 1 alone), at each
/// damping current, the force `-A dp_valve` over one period of a sine of `amplitude` (m) at
/// `frequency` (Hz). A sine whose rebound would cavitate the oil is repeated at half the
/// frequency, up to four times.
pub fn damping(
    config: &StrutConfig,
    base_dir: &Path,
    amplitude: f64,
    frequency: f64,
    currents: &[f64],
    dt: f64,
) -> Result<Vec<DampingCurve>, CharacteriseError> {
    let strut = config.build(base_dir)?;
    let springs: &[Paths] = if strut.accumulators() == 1 {
        &[Paths::OnlyFirst]
    } else {
        &[Paths::Both, Paths::OnlyFirst]
    };
    let mut out = Vec::new();
    for &paths in springs {
        for &i_d in currents {
            let (i1, i2) = paths.currents(&strut, i_d);
            let mut f = frequency;
            let mut attempt = 0;
            loop {
                // settle one period, then record one
                let series = signal::sine(amplitude, f, 2.0, dt, i1, Some(i2))?;
                match simulate_collect(&strut, &series) {
                    Ok(rows) => {
                        let half = rows.len() / 2;
                        let a = strut.area_m2();
                        out.push(DampingCurve {
                            paths,
                            current_a: i_d,
                            frequency_hz: f,
                            velocity_m_s: rows[half..].iter().map(|o| o.velocity_m_s).collect(),
                            force_n: rows[half..]
                                .iter()
                                .map(|o| {
                                    -a * (o.p_strut_pa
                                        - if o.q_1_m3_s != 0.0 || strut.accumulators() == 1 {
                                            o.p_gas_1_pa
                                        } else {
                                            o.p_gas_2_pa
                                        })
                                })
                                .collect(),
                        });
                        break;
                    }
                    Err(StepError::Cavitation { .. }) if attempt < 4 => {
                        attempt += 1;
                        f *= 0.5;
                    }
                    Err(error) => {
                        return Err(CharacteriseError::Step {
                            what: format!(
                                "damping characteristic `{}` at {i_d} A",
                                paths.label(strut.accumulators())
                            ),
                            error,
                        })
                    }
                }
            }
        }
    }
    Ok(out)
}

/// The spring rate of a characteristic between two displacements on the compression stroke,
/// N/m (positive: the force grows in compression).
pub fn spring_rate(curve: &SpringCurve, x_a: f64, x_b: f64) -> Option<f64> {
    let at = |x: f64| {
        let k = curve.displacement_m.iter().position(|&d| d <= x)?;
        Some(curve.force_n[k])
    };
    Some((at(x_b)? - at(x_a)?) / (x_b - x_a))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damping_force_sign_and_order() {
        let c = StrutConfig::full_layout();
        let curves = damping(&c, Path::new("."), 0.05, 1.0, &[0.0, 0.9], 1e-3).unwrap();
        assert_eq!(curves.len(), 4);
        // the valves dissipate: away from the reversals (where the accumulators exchange oil
        // through the valves) the damping force has the sign of the velocity
        for cv in &curves {
            for (v, f) in cv.velocity_m_s.iter().zip(&cv.force_n) {
                if v.abs() > 0.05 {
                    assert!(
                        f * v > 0.0,
                        "{:?} {} A: force {f} N at {v} m/s",
                        cv.paths,
                        cv.current_a
                    );
                }
            }
        }
        // the stiff spring (one path) damps more than the soft one at the same current (Fig. 22)
        let peak = |c: &DampingCurve| c.force_n.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        assert!(peak(&curves[3]) > peak(&curves[1]));
        assert!(peak(&curves[1]) > peak(&curves[0]));
    }
}
