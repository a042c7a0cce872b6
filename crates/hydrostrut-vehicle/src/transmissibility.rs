//! Transmissibility by a small-amplitude sine sweep: at each frequency the quarter car runs on
//! a sinusoidal road `z_r = a sin(w t)` until the start has died away, then the body's and the
//! wheel's steady responses are fitted by least squares (`c + p sin w t + q cos w t`) over
//! whole cycles and divided by the road's amplitude.
//!
//! The strut is nonlinear (friction, the valve's drop against velocity, the gas), so its
//! transmissibility depends on the amplitude; the linearised analytic response of its static
//! spring rate and a damping rate ([`linearise`]) is drawn beside it as a guide.

use crate::control::ControlParams;
use crate::error::VehicleError;
use crate::quarter_car::QuarterCar;
use crate::run::{run, RunOptions};
use crate::suspension::Suspension;
use crate::valves::Valves;
use nalgebra::{Complex, Matrix3, Vector3};
use serde::Serialize;
use std::f64::consts::TAU;

/// One frequency of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Point {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Body amplitude over road amplitude.
    pub body_gain: f64,
    /// Body phase against the road, degrees.
    pub body_phase_deg: f64,
    /// Wheel amplitude over road amplitude.
    pub wheel_gain: f64,
    /// Wheel phase against the road, degrees.
    pub wheel_phase_deg: f64,
}

/// How a sweep runs.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOptions {
    /// Road amplitude, m.
    pub amplitude_m: f64,
    /// The frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Time for the start to die away, s (at least 10 cycles are run).
    pub settle_s: f64,
    /// Time fitted, s (whole cycles, at least 5).
    pub measure_s: f64,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            amplitude_m: 0.005,
            frequencies_hz: log_frequencies(0.5, 20.0, 40),
            settle_s: 10.0,
            measure_s: 4.0,
        }
    }
}

/// `n` frequencies from `lo` to `hi` Hz, evenly spaced in logarithm.
pub fn log_frequencies(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| lo * (hi / lo).powf(k as f64 / (n.max(2) - 1) as f64))
        .collect()
}

/// The complex amplitude of `x` at angular frequency `w` by least squares on `c + p sin + q cos`:
/// `x ~ Im(Z e^{i w t})`, so that `Z = p + i q`.
fn fit(t: &[f64], x: &[f64], w: f64) -> Complex<f64> {
    let mut a = Matrix3::zeros();
    let mut b = Vector3::zeros();
    for (&t, &x) in t.iter().zip(x) {
        let row = Vector3::new(1.0, (w * t).sin(), (w * t).cos());
        a += row * row.transpose();
        b += row * x;
    }
    let s = a.lu().solve(&b).unwrap_or_else(Vector3::zeros);
    Complex::new(s[1], s[2])
}

/// The transmissibility of `car` under `control`.
pub fn sweep<S: Suspension + Valves>(
    car: &QuarterCar<S>,
    control: ControlParams,
    opt: &SweepOptions,
) -> Result<Vec<Point>, VehicleError> {
    if !(opt.amplitude_m.is_finite() && opt.amplitude_m > 0.0) {
        return Err(VehicleError::Other(format!(
            "amplitude {} m: must be finite and positive",
            opt.amplitude_m
        )));
    }
    let mut points = Vec::with_capacity(opt.frequencies_hz.len());
    for &f in &opt.frequencies_hz {
        if !(f.is_finite() && f > 0.0 && f < 0.25 / car.dt_s) {
            return Err(VehicleError::Other(format!(
                "frequency {f} Hz: must be positive and below a quarter of the step rate ({} Hz)",
                0.25 / car.dt_s
            )));
        }
        let w = TAU * f;
        let period = 1.0 / f;
        let settle = opt.settle_s.max(10.0 * period);
        let measure = (opt.measure_s / period).ceil().max(5.0) * period;
        let a = opt.amplitude_m;
        let road = move |t: f64| (a * (w * t).sin(), a * w * (w * t).cos());
        let (mut t, mut zs, mut zu) = (Vec::new(), Vec::new(), Vec::new());
        run(
            car,
            road,
            control,
            None,
            RunOptions {
                duration_s: settle + measure,
                settle_s: 0.5,
                metrics_from_s: 0.0,
            },
            |r| {
                if r.out.time_s > settle + 0.5 * car.dt_s {
                    t.push(r.out.time_s);
                    zs.push(r.out.body[0]);
                    zu.push(r.out.wheel[0]);
                }
                true
            },
        )?;
        let (b, u) = (fit(&t, &zs, w) / a, fit(&t, &zu, w) / a);
        points.push(Point {
            frequency_hz: f,
            body_gain: b.norm(),
            body_phase_deg: b.arg().to_degrees(),
            wheel_gain: u.norm(),
            wheel_phase_deg: u.arg().to_degrees(),
        });
    }
    Ok(points)
}

/// The strut's static rates for the linearised response: the spring rate `dF_s/dx` of the
/// conservative force over a 0.1 mm ramp in 10 ms at the matching velocity, held 10 ms for the
/// open valves to even out the accumulators' pressures (too short for the gas to exchange
/// heat: the dynamic rate), and the damping rate as the secant of the damping force and
/// friction at `v_ref` (m/s) with the valves at the damping current `i_d` (A), in N/m and
/// N s/m. The strut starts at rest at `x_m` with every valve open and then holds `current_a`
/// for 0.5 s (as a levelled corner does), so that a valve the command blocks keeps the oil it
/// had.
///
/// A probe that moved the strut in one step with no velocity would route the displaced oil
/// by the flow split's end flows, which are zero: the soft spring read 28.8 kN/m against the
/// 33.6 kN/m a 1 Hz sine measures.
pub fn linearise(
    strut: &hydrostrut::strut::Strut,
    x_m: f64,
    current_a: [f64; 2],
    open: [bool; 2],
    v_ref: f64,
    i_d: f64,
) -> Result<(f64, f64), VehicleError> {
    let e = |error| VehicleError::Step { time_s: 0.0, error };
    let open_a = crate::valves::Valves::open_at(strut, 0.0);
    let k = crate::suspension::dynamic_rate(strut, x_m, open_a, current_a).map_err(e)?;
    if strut.circuit().is_some() {
        // a circuit: the secant of its velocity-dependent force (friction and every open
        // path) about rest, under the commands
        use hydrostrut::strut::{StrutInput, StrutModel};
        let input = StrutInput {
            displacement_m: x_m,
            velocity_m_s: 0.0,
            current_1_a: current_a[0],
            current_2_a: current_a[1],
        };
        let (mut s, _) = StrutModel::start(strut, 0.0, &input).map_err(e)?;
        let f = strut.velocity_force(&mut s, 1e-3, current_a);
        let c = (f.eval(v_ref).0 - f.eval(-v_ref).0) / (2.0 * v_ref);
        return Ok((k, c));
    }
    let n = (0..strut.accumulators())
        .filter(|&k| open[k])
        .count()
        .max(1);
    let mut c = 0.0;
    for j in 0..strut.accumulators() {
        if open[j] {
            let map = strut.valve(j).map();
            let v = v_ref / n as f64;
            // F_d = -A dp; both valves carry the same drop, each its share of the flow
            c += strut.area_m2() * (map.pressure_drop(-v, i_d) - map.pressure_drop(v, i_d))
                / (2.0 * v_ref)
                / n as f64;
        }
    }
    let fr = strut.friction();
    c += (fr.force(v_ref) - fr.force(-v_ref)) / (2.0 * v_ref);
    Ok((k, c))
}

/// The strut's rates for the linearised response under `control`: [`linearise`] with the
/// valves its first spring state opens at its low current `i_d` and the others blocked, at
/// the reference velocity `v_ref` (m/s); the strut at displacement `x_m`. In N/m and N s/m.
pub fn controller_rates(
    strut: &hydrostrut::strut::Strut,
    x_m: f64,
    control: &crate::control::ControlParams,
    v_ref: f64,
) -> Result<(f64, f64), VehicleError> {
    use crate::valves::Valves;
    let spring = control.spring_state;
    let n = strut.accumulators();
    let open = [n > 0 && !spring.blocks(0), n > 1 && !spring.blocks(1)];
    let i_d = control.low_current_a;
    let mut cmd = [0.0; 2];
    for k in 0..n {
        cmd[k] = if open[k] {
            strut.command(k, i_d)
        } else {
            strut.command(k, strut.blocking_current(k))
        };
    }
    linearise(strut, x_m, cmd, open, v_ref, i_d)
}
