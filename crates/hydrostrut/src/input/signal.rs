//! Test signals of the paper's validation (Section 4): constant-velocity triangles, sines, and
//! current steps during a constant-velocity stroke (the response-time test of Figure 8).
//!
//! All start at zero displacement and compress first (negative displacement), as a bench test
//! of a strut would. Velocities are the exact derivatives of the displacement (a triangle's is
//! piecewise constant; at a vertex the sample takes the velocity of the segment that starts there).

use super::InputSeries;

/// Why a signal cannot be generated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("signal parameter `{name}` = {value} is invalid: {reason}")]
pub struct SignalError {
    /// Parameter name (as the CLI option).
    pub name: &'static str,
    /// Value.
    pub value: f64,
    /// Requirement.
    pub reason: &'static str,
}

fn need_positive(name: &'static str, value: f64) -> Result<(), SignalError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SignalError {
            name,
            value,
            reason: "must be finite and positive",
        })
    }
}

/// Checks that a current `value` (A) of the option `name` is a finite, non-negative current.
/// Its upper limit is the valve's own `max_current_a` (the parameter table), which the strut
/// checks at every step: a signal does not know which valve it will drive.
pub fn check_current(name: &'static str, value: f64) -> Result<(), SignalError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(SignalError {
            name,
            value,
            reason: "must be a finite current of at least 0 A",
        })
    }
}

/// Largest number of samples a signal may have (about 28 hours at 1 kHz).
pub const MAX_SAMPLES: usize = 100_000_000;

/// Sample times `0, dt, 2 dt, ...` up to `duration`, which is always the last sample (the last
/// step is shorter where `duration` is not a whole number of steps).
fn times(duration: f64, dt: f64) -> Result<Vec<f64>, SignalError> {
    need_positive("dt", dt)?;
    let n = (duration / dt * (1.0 - 1e-12)).ceil();
    if !(n >= 1.0 && (n as usize) < MAX_SAMPLES) {
        return Err(SignalError {
            name: "dt",
            value: dt,
            reason: "gives fewer than 1 or more than 1e8 samples",
        });
    }
    let n = n as usize;
    let mut t: Vec<f64> = (0..n).map(|k| grid_time(k, dt)).collect();
    // an end within rounding of the grid's next point is that point, as the grid writes it
    let end = grid_time(n, dt);
    t.push(if (end - duration).abs() <= 1e-9 * dt {
        end
    } else {
        duration
    });
    Ok(t)
}

/// The time of sample `k` on a uniform grid of step `dt` (s), as a decimal grid writes it: for a
/// step that is a short decimal `m / 10^d` (0.001, 0.00025, 0.003) the correctly rounded
/// `k m / 10^d` (sample 9 of a 1 ms grid is 0.009, not 0.009000000000000001); otherwise `k dt`.
///
/// ```
/// use hydrostrut::input::signal::grid_time;
/// assert_eq!(grid_time(9, 0.001).to_string(), "0.009");
/// assert_eq!(grid_time(400, 0.001), 0.4);
/// assert_eq!(grid_time(3, 0.1), 0.3);
/// assert_eq!(grid_time(7, 1.0 / 3.0), 7.0 * (1.0 / 3.0));
/// ```
pub fn grid_time(k: usize, dt: f64) -> f64 {
    let mut scale = 1.0;
    for _ in 0..=12 {
        let m = (dt * scale).round();
        if m / scale == dt && m < 1e6 {
            let km = k as f64 * m;
            if km < 9.0e15 {
                return km / scale;
            }
            break;
        }
        scale *= 10.0;
    }
    k as f64 * dt
}

fn series(
    t: Vec<f64>,
    x: Vec<f64>,
    v: Vec<f64>,
    i1: Vec<f64>,
    i2: Option<Vec<f64>>,
) -> InputSeries {
    let n = t.len();
    InputSeries {
        current_2_given: i2.is_some(),
        current_2_a: i2.unwrap_or_else(|| vec![0.0; n]),
        time_s: t,
        displacement_m: x,
        velocity_m_s: v,
        current_1_a: i1,
        velocity_given: true,
    }
}

/// A series with constant currents (checked), valve 2's column only if `current_2` is given.
fn constant_currents(
    t: Vec<f64>,
    x: Vec<f64>,
    v: Vec<f64>,
    current_1: f64,
    current_2: Option<f64>,
) -> Result<InputSeries, SignalError> {
    check_current("current", current_1)?;
    let n = t.len();
    let s = series(t, x, v, vec![current_1; n], None);
    match current_2 {
        Some(c) => with_current_2(s, c),
        None => Ok(s),
    }
}

/// `series` with valve 2's current held at `current_2` (A, checked) and its column given.
pub fn with_current_2(mut series: InputSeries, current_2: f64) -> Result<InputSeries, SignalError> {
    check_current("current-2", current_2)?;
    series.current_2_a = vec![current_2; series.len()];
    series.current_2_given = true;
    Ok(series)
}

/// Constant-velocity triangle: 0 to `-amplitude`, to `+amplitude`, back to 0, `cycles` times,
/// at `velocity` (m/s), sampled every `dt` (s), with constant currents.
///
/// ```
/// use hydrostrut::input::signal::triangle;
/// let s = triangle(0.04, 0.001, 1.0, 0.01, 0.0, None).unwrap();
/// assert_eq!(s.len(), 16001); // 160 s at 10 ms
/// assert!((s.displacement_m[4000] + 0.04).abs() < 1e-12); // bottom after 40 s
/// ```
pub fn triangle(
    amplitude: f64,
    velocity: f64,
    cycles: f64,
    dt: f64,
    current_1: f64,
    current_2: Option<f64>,
) -> Result<InputSeries, SignalError> {
    need_positive("amplitude", amplitude)?;
    need_positive("velocity", velocity)?;
    need_positive("cycles", cycles)?;
    let quarter = amplitude / velocity;
    let period = 4.0 * quarter;
    let t = times(cycles * period, dt)?;
    let n = t.len() - 1;
    let (mut x, mut v) = (Vec::with_capacity(n + 1), Vec::with_capacity(n + 1));
    for (k, &tk) in t.iter().enumerate() {
        let phase = if k == n {
            4.0 * (cycles.fract())
        } else {
            (tk / period).fract() * 4.0
        }; // 0..4 quarters
        let (xk, vk) = if phase < 1.0 {
            (-amplitude * phase, -velocity)
        } else if phase < 3.0 {
            (-amplitude + amplitude * (phase - 1.0), velocity)
        } else {
            (amplitude - amplitude * (phase - 3.0), -velocity)
        };
        x.push(xk);
        v.push(if k == n {
            v.last().copied().unwrap_or(vk)
        } else {
            vk
        });
    }
    constant_currents(t, x, v, current_1, current_2)
}

/// Sine `x = -amplitude sin(2 pi f t)` for `cycles` periods, sampled every `dt`.
pub fn sine(
    amplitude: f64,
    frequency: f64,
    cycles: f64,
    dt: f64,
    current_1: f64,
    current_2: Option<f64>,
) -> Result<InputSeries, SignalError> {
    need_positive("amplitude", amplitude)?;
    need_positive("frequency", frequency)?;
    need_positive("cycles", cycles)?;
    let t = times(cycles / frequency, dt)?;
    let w = std::f64::consts::TAU * frequency;
    let x = t.iter().map(|t| -amplitude * (w * t).sin()).collect();
    let v = t.iter().map(|t| -amplitude * w * (w * t).cos()).collect();
    constant_currents(t, x, v, current_1, current_2)
}

/// A constant-velocity compression stroke of length `stroke` (m) at `velocity` (m/s), with the
/// current of valve 1 stepping from `current_from` to `current_to` at `step_time` (s; default
/// half-way), sampled every `dt`: the paper's response-time test (Figure 8).
pub fn current_step(
    stroke: f64,
    velocity: f64,
    current_from: f64,
    current_to: f64,
    step_time: Option<f64>,
    dt: f64,
) -> Result<InputSeries, SignalError> {
    need_positive("stroke", stroke)?;
    need_positive("velocity", velocity)?;
    check_current("from", current_from)?;
    check_current("to", current_to)?;
    let duration = stroke / velocity;
    let at = step_time.unwrap_or(0.5 * duration);
    if !(at.is_finite() && at >= 0.0 && at <= duration) {
        return Err(SignalError {
            name: "at",
            value: at,
            reason: "must lie within the stroke",
        });
    }
    let t = times(duration, dt)?;
    let n = t.len() - 1;
    let x = t.iter().map(|t| -velocity * t).collect();
    let v = vec![-velocity; n + 1];
    let i = t
        .iter()
        .map(|&t| if t < at { current_from } else { current_to })
        .collect();
    Ok(series(t, x, v, i, None))
}

/// `series` cut at the first sample at or after `t_stop` (s), where the velocity is set to zero,
/// then held there at rest for `hold` (s) in steps of `dt` with the last currents: a stroke that
/// stops (the paper's Section 5.2 scenario: the accumulators equalise after the piston stops).
pub fn stop_and_hold(
    mut series: InputSeries,
    t_stop: f64,
    hold: f64,
    dt: f64,
) -> Result<InputSeries, SignalError> {
    need_positive("hold", hold)?;
    need_positive("dt", dt)?;
    let keep = series
        .time_s
        .iter()
        .position(|&t| t >= t_stop)
        .unwrap_or(series.len() - 1);
    for v in [
        &mut series.time_s,
        &mut series.displacement_m,
        &mut series.velocity_m_s,
        &mut series.current_1_a,
        &mut series.current_2_a,
    ] {
        v.truncate(keep + 1);
    }
    let (t_end, x_end, i1, i2) = (
        series.time_s[keep],
        series.displacement_m[keep],
        series.current_1_a[keep],
        series.current_2_a[keep],
    );
    series.velocity_m_s[keep] = 0.0;
    let n = (hold / dt).round() as usize;
    for k in 1..=n {
        series.time_s.push(t_end + dt * k as f64);
        series.displacement_m.push(x_end);
        series.velocity_m_s.push(0.0);
        series.current_1_a.push(i1);
        series.current_2_a.push(i2);
    }
    Ok(series)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_compresses_first_at_constant_speed() {
        let s = triangle(0.04, 0.6, 2.0, 0.001, 0.6, None).unwrap();
        assert!(s.displacement_m[1] < 0.0 && s.velocity_m_s[1] == -0.6);
        let xmin = s
            .displacement_m
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let xmax = s
            .displacement_m
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        // 0.04 m at 0.6 m/s is not a whole number of 1 ms steps: the vertices fall between samples
        assert!((xmin + 0.04).abs() <= 0.6e-3 && (xmax - 0.04).abs() <= 0.6e-3);
        assert!(s.displacement_m.last().unwrap().abs() < 1e-9);
        // velocity is the derivative of the displacement between samples (away from vertices)
        let mut checked = 0;
        for k in 0..s.len() - 1 {
            if s.velocity_m_s[k] == s.velocity_m_s[k + 1] {
                let dx = s.displacement_m[k + 1] - s.displacement_m[k];
                let h = s.time_s[k + 1] - s.time_s[k];
                assert!((dx - s.velocity_m_s[k] * h).abs() < 1e-12, "sample {k}");
                checked += 1;
            }
        }
        assert!(checked > s.len() - 10);
        let exact = triangle(0.04, 0.001, 1.0, 0.01, 0.0, None).unwrap();
        assert!((exact.displacement_m[4000] + 0.04).abs() < 1e-12);
        assert!((exact.displacement_m[12000] - 0.04).abs() < 1e-12);
    }

    #[test]
    fn step_changes_the_current_half_way() {
        let s = current_step(0.06, 0.1, 0.0, 1.2, None, 0.001).unwrap();
        assert_eq!(s.current_1_a[299], 0.0);
        assert_eq!(s.current_1_a[300], 1.2);
        // the signal takes any current a valve may have; the valve's own range is checked by the
        // strut at every step (a 2 A valve can get 1.8 A)
        assert!(current_step(0.06, 0.1, 0.0, 1.8, None, 0.001).is_ok());
        assert!(current_step(0.06, 0.1, 0.0, -0.1, None, 0.001).is_err());
        assert!(current_step(0.06, 0.1, 0.0, f64::NAN, None, 0.001).is_err());
    }
}
