//! Valve response times (the paper's Section 3.3): simulated current steps during a
//! constant-velocity stroke, and the 63 % extraction on any recording.

use super::{CharacteriseError, Paths};
use hydrostrut::input::signal;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::Strut;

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
    /// Whether the signal has settled by the end of the record: the two halves of the last
    /// window differ by at most 2 % of the change (else `after` is not the final value and the
    /// response time is too short).
    pub settled: bool,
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
    let late = mean(&|t| t > t_end - 0.5 * window)?;
    let early = mean(&|t| t > t_end - window && t <= t_end - 0.5 * window).unwrap_or(late);
    let settled = (late - early).abs() <= 0.02 * (after - before).abs();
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
                settled,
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
            hydrostrut::valve::MapOptions::of(&c.valve_1),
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

    #[test]
    fn on_the_default_data_every_current_step_gives_a_monotonic_response() {
        // damping that rises with current everywhere: the drop moves from its old value to its
        // new one without overshoot, for each of the 12 ordered steps
        let strut = hydrostrut::config::StrutConfig::test_layout()
            .build(std::path::Path::new("."))
            .unwrap();
        let tests = response(&strut, 0.1, 0.06, &[0.0, 0.6, 0.9, 1.2], 1e-3).unwrap();
        assert_eq!(tests.len(), 12);
        for t in &tests {
            let r = t.response.unwrap();
            assert!(r.settled, "{} -> {} A", t.from_a, t.to_a);
            let span = r.after - r.before;
            let (mut lo, mut hi) = (0.0f64, 0.0f64);
            for (time, dp) in t.time_s.iter().zip(&t.dp_valve_pa) {
                if *time >= t.step_time_s {
                    let f = (dp - r.before) / span;
                    lo = lo.min(f);
                    hi = hi.max(f);
                }
            }
            assert!(
                hi <= 1.02 && lo >= -0.02,
                "{} -> {} A: {lo} .. {hi}",
                t.from_a,
                t.to_a
            );
            // and the opening or closing time follows the 40 ms constant's order
            assert!(
                r.response_time_s > 1e-3 && r.response_time_s < 0.12,
                "{r:?}"
            );
        }
    }

    #[test]
    fn a_record_that_ends_before_the_drop_settles_says_so() {
        let strut = hydrostrut::config::StrutConfig::test_layout()
            .build(std::path::Path::new("."))
            .unwrap();
        // 0.3 m/s over 60 mm: 0.1 s after the step, short of a 0 -> 1.2 A closing
        let tests = response(&strut, 0.3, 0.06, &[0.0, 1.2], 1e-3).unwrap();
        let closing = tests.iter().find(|t| t.to_a > t.from_a).unwrap();
        assert!(!closing.response.unwrap().settled);
    }
}
