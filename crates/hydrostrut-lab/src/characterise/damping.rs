//! Damping characteristics (the paper's Figure 22): the force against velocity over a sine at
//! each damping current, for the soft and (full layout) the stiff spring.

use super::{CharacteriseError, Paths};
use hydrostrut::input::signal;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::Strut;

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
    /// Damping force, N: the step output `damping_force_n`, whose power is the valves'
    /// dissipation (`-A dp_valve_1` in the single layout).
    pub force_n: Vec<f64>,
    /// Largest cavity of the recorded period, m3 (0: the column stayed whole; otherwise the
    /// curve shows the cavitation plateau even at the lowest frequency tried).
    pub largest_cavity_m3: f64,
    /// Time the recorded period spent cavitating, s.
    pub cavitating_s: f64,
}

/// Damping characteristics (Figure 22): for the soft spring (every path open; the single path
/// of the test layout) and, in the full layout, the stiff spring (accumulator 1 alone), at each
/// damping current, the damping force of the step output over one period of a sine of `amplitude` (m) at
/// `frequency` (Hz). A sine whose rebound would cavitate the oil is repeated at half the
/// frequency, up to four times.
pub fn damping(
    strut: &Strut,
    amplitude: f64,
    frequency: f64,
    currents: &[f64],
    dt: f64,
) -> Result<Vec<DampingCurve>, CharacteriseError> {
    let springs: &[Paths] = if strut.accumulators() == 1 {
        &[Paths::OnlyFirst]
    } else {
        &[Paths::Both, Paths::OnlyFirst]
    };
    let mut out = Vec::new();
    for &paths in springs {
        for &i_d in currents {
            let (i1, i2) = paths.currents(strut, i_d);
            let mut f = frequency;
            let mut attempt = 0;
            loop {
                // settle one period, then record one
                let series = signal::sine(amplitude, f, 2.0, dt, i1, Some(i2))?;
                match simulate_collect(strut, &series) {
                    Ok(rows) => {
                        let half = rows.len() / 2;
                        let recorded = &rows[half..];
                        let largest = recorded.iter().map(|o| o.cavity_m3).fold(0.0, f64::max);
                        if largest > 0.0 && attempt < 4 {
                            // the column separates in rebound: a slower sine shows the valve
                            attempt += 1;
                            f *= 0.5;
                            continue;
                        }
                        out.push(DampingCurve {
                            paths,
                            current_a: i_d,
                            frequency_hz: f,
                            velocity_m_s: recorded.iter().map(|o| o.velocity_m_s).collect(),
                            // the step's own definition of the damping force (one definition)
                            force_n: recorded.iter().map(|o| o.damping_force_n).collect(),
                            largest_cavity_m3: largest,
                            cavitating_s: recorded.iter().filter(|o| o.cavity_m3 > 0.0).count()
                                as f64
                                * dt,
                        });
                        break;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damping_force_sign_and_order() {
        let c = hydrostrut::config::StrutConfig::full_layout();
        let strut = c.build(std::path::Path::new(".")).unwrap();
        let curves = damping(&strut, 0.05, 1.0, &[0.0, 0.9], 1e-3).unwrap();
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
