//! The strut's characteristics as the paper draws them: quasi-static spring characteristics
//! (Figure 21) and damping characteristics extracted from the valve pressure drop of a sine
//! (Figure 22).

use hydrostrut::error::{ConfigError, StepError};
use hydrostrut::input::signal;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::Strut;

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
    strut: &Strut,
    amplitude: f64,
    speed: f64,
    dt: f64,
) -> Result<Vec<SpringCurve>, CharacteriseError> {
    let mut out = Vec::new();
    for &paths in Paths::all(strut.accumulators()) {
        let (i1, i2) = paths.currents(strut, 0.0);
        let a = if paths == Paths::None {
            use hydrostrut::strut::{StrutInput, StrutModel};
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
        let rows = simulate_collect(strut, &series).map_err(|error| CharacteriseError::Step {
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

/// A response time extracted from a recording, as the paper defines it (Section 2): the time
/// from the step to 63 % of the change of the signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponseTime {
    /// Signal before the step (mean over the window before it).
    pub before: f64,
    /// Signal after the step (mean over the last part of the record).
    pub after: f64,
    /// Time from the step to 63 % of the change, s.
    pub response_time_s: f64,
}

/// Fraction of the change that defines the response time (`1 - 1/e` rounded as the paper does).
pub const RESPONSE_FRACTION: f64 = 0.63;

/// The response time of `signal` (sampled at `time`, s) to a step at `t_step` (s): `before` is
/// the mean over `window` seconds before the step, `after` the mean over the last `window`
/// seconds of the record, and the response time the first crossing of
/// `before + 0.63 (after - before)` after the step (linear between samples). `None` when the
/// signal does not change by more than 1 % of its size, or never crosses.
pub fn response_time(
    time: &[f64],
    signal: &[f64],
    t_step: f64,
    window: f64,
) -> Option<ResponseTime> {
    let n = time.len().min(signal.len());
    let mean = |pred: &dyn Fn(f64) -> bool| {
        let (mut s, mut c) = (0.0, 0usize);
        for k in 0..n {
            if pred(time[k]) {
                s += signal[k];
                c += 1;
            }
        }
        if c > 0 {
            Some(s / c as f64)
        } else {
            None
        }
    };
    let t_end = *time.get(n.checked_sub(1)?)?;
    let before = mean(&|t| t < t_step && t >= t_step - window)?;
    let after = mean(&|t| t > t_end - window)?;
    if (after - before).abs() <= 0.01 * before.abs().max(after.abs()) {
        return None;
    }
    let target = before + RESPONSE_FRACTION * (after - before);
    let rising = after > before;
    let k0 = time.iter().position(|&t| t >= t_step)?;
    let mut prev = (t_step, before);
    for k in k0..n {
        let (t, y) = (time[k], signal[k]);
        if (rising && y >= target) || (!rising && y <= target) {
            let f = if y != prev.1 {
                (target - prev.1) / (y - prev.1)
            } else {
                1.0
            };
            let tc = prev.0 + f.clamp(0.0, 1.0) * (t - prev.0);
            return Some(ResponseTime {
                before,
                after,
                response_time_s: tc - t_step,
            });
        }
        prev = (t, y);
    }
    None
}

/// A simulated response-time test (the paper's Figure 8): a constant-velocity compression with
/// valve 1's damping current stepping from `from_a` to `to_a`.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseTest {
    /// Damping current before the step, A.
    pub from_a: f64,
    /// Damping current after the step, A.
    pub to_a: f64,
    /// Time of the step, s.
    pub step_time_s: f64,
    /// Time, s.
    pub time_s: Vec<f64>,
    /// Pressure drop across valve 1, Pa.
    pub dp_valve_pa: Vec<f64>,
    /// The extracted response, if the drop changed.
    pub response: Option<ResponseTime>,
}

/// Response-time tests between every ordered pair of `currents` (damping currents, A): a
/// compression at `velocity` (m/s) over `stroke` (m), the step half-way. In the full layout
/// valve 2 is blocked so that all the flow passes valve 1, as in the paper's test layout.
pub fn response(
    strut: &Strut,
    velocity: f64,
    stroke: f64,
    currents: &[f64],
    dt: f64,
) -> Result<Vec<ResponseTest>, CharacteriseError> {
    let mut out = Vec::new();
    for &from in currents {
        for &to in currents {
            if from == to {
                continue;
            }
            let (a, i2) = Paths::OnlyFirst.currents(strut, from);
            let (b, _) = Paths::OnlyFirst.currents(strut, to);
            let mut series = signal::current_step(stroke, velocity, a, b, None, dt)?;
            let step_time = stroke / velocity * 0.5;
            if strut.accumulators() == 2 {
                series.current_2_a = vec![i2; series.len()];
            }
            let rows =
                simulate_collect(strut, &series).map_err(|error| CharacteriseError::Step {
                    what: format!("response test {from} A to {to} A"),
                    error,
                })?;
            let time_s: Vec<f64> = rows.iter().map(|o| o.time_s).collect();
            let dp_valve_pa: Vec<f64> = rows.iter().map(|o| o.dp_valve_1_pa).collect();
            let window = (0.1 * step_time).max(2.0 * dt);
            let response = response_time(&time_s, &dp_valve_pa, step_time, window);
            out.push(ResponseTest {
                from_a: from,
                to_a: to,
                step_time_s: step_time,
                time_s,
                dp_valve_pa,
                response,
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod response_tests {
    use super::*;

    #[test]
    fn extraction_finds_the_time_constant_of_a_first_order_step() {
        let tau = 0.04;
        let time: Vec<f64> = (0..=1000).map(|k| k as f64 * 1e-3).collect();
        let sig: Vec<f64> = time
            .iter()
            .map(|&t| {
                if t < 0.3 {
                    5e5
                } else {
                    5e5 + 2e6 * (1.0 - (-(t - 0.3) / tau).exp())
                }
            })
            .collect();
        let r = response_time(&time, &sig, 0.3, 0.05).unwrap();
        // 63 % (not 1 - 1/e = 63.2 %): ln(1 / 0.37) tau, within the sampling
        let expect = -(1.0f64 - 0.63).ln() * tau;
        assert!(
            (r.response_time_s - expect).abs() < 2e-4,
            "{} vs {expect}",
            r.response_time_s
        );
        let falling: Vec<f64> = sig.iter().map(|s| 3e6 - s).collect();
        let r = response_time(&time, &falling, 0.3, 0.05).unwrap();
        assert!((r.response_time_s - expect).abs() < 2e-4);
        assert!(response_time(&time, &vec![1.0; time.len()], 0.3, 0.05).is_none());
    }

    #[test]
    fn a_map_linear_in_current_shows_the_valve_time_constant() {
        // dp = -k v (1 + i): the drop follows the current exactly, so its 63 % time is the
        // current's, 40 ms closing
        let mut csv = String::from("velocity_m_s,current_a,pressure_drop_pa\n");
        for i in [0.0, 0.4, 0.8, 1.2] {
            for v in [-0.2, -0.1, 0.0, 0.1, 0.2] {
                csv.push_str(&format!("{v},{i},{}\n", -2e6 * v * (1.0 + i)));
            }
        }
        let mut c = hydrostrut::config::StrutConfig::test_layout();
        c.valve_1.map_transform = hydrostrut::valve::TransformKind::None;
        let map = hydrostrut::io::valve_map_from_csv(
            &csv,
            "lin.csv",
            hydrostrut::valve::MapTransform::None,
            1.5,
        )
        .unwrap();
        let data = hydrostrut::config::StrutData {
            valve_maps: vec![map],
            friction: hydrostrut::io::embedded_friction(),
        };
        let tests = response(&c.build_with(&data).unwrap(), 0.1, 0.06, &[0.0, 1.2], 1e-3).unwrap();
        let closing = tests
            .iter()
            .find(|t| t.to_a > t.from_a)
            .unwrap()
            .response
            .unwrap();
        let opening = tests
            .iter()
            .find(|t| t.to_a < t.from_a)
            .unwrap()
            .response
            .unwrap();
        let expect = -(1.0f64 - 0.63).ln() * 0.04;
        for r in [closing, opening] {
            assert!(
                (r.response_time_s - expect).abs() < 1.5e-3,
                "{} vs {expect}",
                r.response_time_s
            );
        }
    }
}
