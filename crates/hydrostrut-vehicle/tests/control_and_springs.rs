//! The strut's four spring states and semi-active control, by sine sweeps of the quarter car
//! on the real strut, and the force tracking against the forward valve map.

mod common;

use hydrostrut_vehicle::config::VehicleConfig;
use hydrostrut_vehicle::control::tracking::invert;
use hydrostrut_vehicle::control::{ControllerKind, SpringState};
use hydrostrut_vehicle::transmissibility::{linearise, log_frequencies, sweep, SweepOptions};
use hydrostrut_vehicle::valves::Valves;

/// Frequency (Hz) and gain of the body's resonance peak of a sweep, refined by a parabola
/// through the three highest points in log frequency.
fn peak(points: &[hydrostrut_vehicle::transmissibility::Point]) -> (f64, f64) {
    let k = (1..points.len() - 1)
        .max_by(|&a, &b| points[a].body_gain.total_cmp(&points[b].body_gain))
        .unwrap();
    let (x, y): (Vec<f64>, Vec<f64>) = (k - 1..=k + 1)
        .map(|j| (points[j].frequency_hz.ln(), points[j].body_gain))
        .unzip();
    // the vertex of the parabola through three points evenly spaced by h
    let h = x[1] - x[0];
    let x_peak = x[1] + 0.5 * h * (y[0] - y[2]) / (y[0] - 2.0 * y[1] + y[2]);
    (x_peak.exp(), y[1])
}

/// The physical commands that put the strut in spring `state` at the softest damping, and
/// which valves are open.
fn state_commands(
    car: &hydrostrut_vehicle::quarter_car::QuarterCar<hydrostrut::strut::Strut>,
    state: SpringState,
) -> ([f64; 2], [bool; 2]) {
    let cmd = [0, 1].map(|k| {
        if state.blocks(k) {
            car.element.command(k, car.element.blocking_current(k))
        } else {
            car.element.command(k, 0.0)
        }
    });
    (cmd, [!state.blocks(0), !state.blocks(1)])
}

#[test]
fn the_four_spring_states_order_the_body_frequency_as_their_rates() {
    let mut results = Vec::new();
    for state in SpringState::ALL {
        let mut vehicle = VehicleConfig::default();
        vehicle.controller.spring_state = state;
        // the least damping and a road large enough for friction not to hold the strut, so
        // that the spring sets the frequency
        vehicle.controller.low_current_a = 0.0;
        let car = common::car(&vehicle, 1e-3);
        // the static rate of the strut in this state (valves at rest: blocked ones blocked)
        let x = car.offset_m + car.ride_height_m();
        let (cmd, open) = state_commands(&car, state);
        let (k, _) = linearise(&car.element, x, cmd, open, 0.1, 0.0).unwrap();
        // locked, the body bounces on the tyre through the oil column with a damping ratio of
        // about 0.01: a small road amplitude keeps the oil column from cavitating at resonance
        let amplitude_m = if state == SpringState::Locked {
            3e-4
        } else {
            5e-3
        };
        let opt = SweepOptions {
            amplitude_m,
            frequencies_hz: log_frequencies(0.6, 6.0, 40),
            settle_s: 6.0,
            measure_s: 3.0,
        };
        let points = sweep(&car, vehicle.controller, &opt).unwrap();
        let (f, g) = peak(&points);
        println!(
            "{state:?}: strut rate {:.1} kN/m, body peak {g:.3} at {f:.3} Hz",
            k / 1e3
        );
        results.push((state, k, f));
    }
    for w in results.windows(2) {
        let ((s0, k0, f0), (s1, k1, f1)) = (w[0], w[1]);
        assert!(k1 > 1.1 * k0, "{s1:?} rate {k1} not above {s0:?} rate {k0}");
        assert!(
            f1 > 1.03 * f0,
            "{s1:?} body frequency {f1} Hz not above {s0:?} {f0} Hz"
        );
    }
    // both accumulators: about the 4S4's soft ride spring (the rate sets it, the damping shifts
    // the peak a little)
    assert!(results[0].2 > 0.9 && results[0].2 < 1.6, "{}", results[0].2);
}

#[test]
fn skyhook_lowers_the_body_resonance_peak_against_passive_at_the_same_low_current() {
    let mut peaks = Vec::new();
    for kind in [
        ControllerKind::Passive,
        ControllerKind::Skyhook,
        ControllerKind::SkyhookOnOff,
    ] {
        let mut vehicle = VehicleConfig::default();
        vehicle.controller.kind = kind;
        vehicle.controller.low_current_a = 0.0;
        let car = common::car(&vehicle, 1e-3);
        let opt = SweepOptions {
            amplitude_m: 0.01,
            frequencies_hz: log_frequencies(0.6, 3.0, 20),
            settle_s: 8.0,
            measure_s: 3.0,
        };
        let points = sweep(&car, vehicle.controller, &opt).unwrap();
        let (f, g) = peak(&points);
        let high = points.last().unwrap().body_gain;
        println!("{kind:?}: body peak {g:.3} at {f:.3} Hz, {high:.3} at 3 Hz");
        peaks.push(g);
    }
    assert!(
        peaks[1] < 0.8 * peaks[0],
        "skyhook {} against passive {}",
        peaks[1],
        peaks[0]
    );
    assert!(
        peaks[2] < 0.8 * peaks[0],
        "on-off skyhook {} against passive {}",
        peaks[2],
        peaks[0]
    );
}

#[test]
fn force_tracking_inverts_the_forward_map() {
    let car = common::car(&VehicleConfig::default(), 1e-3);
    let map = car.element.valve(0).map();
    let (lo, hi) = (0.0, map.current_range().1);
    let mut worst: f64 = 0.0;
    for v in [-0.8, -0.3, -0.1, -0.02, 0.02, 0.1, 0.3, 0.8] {
        for i in [0.05, 0.3, 0.45, 0.75, 1.0, 1.15] {
            let dp = map.pressure_drop(v, i);
            let back = invert(map, v, dp, lo, hi);
            // the current found gives the drop asked for
            let err = (map.pressure_drop(v, back) - dp).abs() / dp.abs();
            worst = worst.max(err);
            assert!(err < 1e-5, "v {v}, i {i}: back {back}, drop error {err:e}");
        }
        // out of reach: the nearer end; a demand that would push: the low current
        let soft = map.pressure_drop(v, lo);
        let hard = map.pressure_drop(v, hi);
        assert_eq!(invert(map, v, 0.5 * soft, lo, hi), lo);
        assert_eq!(invert(map, v, 2.0 * hard, lo, hi), hi);
        assert_eq!(invert(map, v, -hard, lo, hi), lo);
    }
    println!("worst relative drop error {worst:e}");
    // through the strut: the demanded damping force, F = -A dp at the velocity, comes back
    let f = -car.element.area_m2() * map.pressure_drop(-0.2, 0.7);
    let i =
        hydrostrut_vehicle::control::tracking::track(&car.element, f, -0.2, [true, false], lo, hi);
    assert!((i[0] - 0.7).abs() < 1e-4, "{i:?}");
}

#[test]
fn fail_safe_commands_no_current_and_leaves_accumulator_1_alone_at_its_softest() {
    use hydrostrut_vehicle::road::{Drive, Event, EventKind, Events};
    use hydrostrut_vehicle::run::{run, RunOptions};
    let mut vehicle = VehicleConfig::default();
    vehicle.controller.kind = ControllerKind::FailSafe;
    let car = common::car(&vehicle, 1e-3);
    let bump = Events::new(vec![Event {
        kind: EventKind::Bump,
        start_m: 3.0,
        height_m: 0.03,
        length_m: 1.0,
    }])
    .unwrap();
    let road = Drive::new(Box::new(bump), 10.0).unwrap();
    let opt = RunOptions {
        duration_s: 1.5,
        settle_s: 0.5,
        metrics_from_s: 0.0,
    };
    let mut moved: [f64; 2] = [0.0; 2];
    run(
        &car,
        |t| road.at(t),
        vehicle.controller,
        None,
        opt,
        |r| {
            let s = r.out.element.strut.unwrap();
            assert_eq!(r.out.current_cmd_a, [0.0, 0.0]);
            // valve 1 (normally open) at its softest, valve 2 (normally closed) blocked
            assert_eq!(car.element.valve(0).damping_current(s.current_eff_1_a), 0.0);
            assert!(car
                .element
                .valve(1)
                .is_blocked(car.element.valve(1).damping_current(s.current_eff_2_a)));
            moved[0] = moved[0].max(s.q_1_m3_s.abs());
            moved[1] = moved[1].max(s.q_2_m3_s.abs());
            true
        },
    )
    .unwrap();
    assert!(moved[0] > 1e-5 && moved[1] == 0.0, "flows {moved:?}");
}

/// The strut's rate measured as a bench would: a 1 Hz, 2 mm sine about the levelled
/// position, the least-squares slope of the conservative force against displacement over the
/// second period, N/m.
fn measured_rate(
    car: &hydrostrut_vehicle::quarter_car::QuarterCar<hydrostrut::strut::Strut>,
    current_a: [f64; 2],
) -> f64 {
    use hydrostrut_vehicle::suspension::Suspension;
    let x0 = car.offset_m + car.ride_height_m();
    let open_a = hydrostrut_vehicle::valves::Valves::open_at(&car.element, 0.0);
    let (mut s, _) = car.element.start(0.0, x0, open_a).unwrap();
    for _ in 0..500 {
        car.element.step(&mut s, 1e-3, x0, 0.0, current_a).unwrap();
    }
    let (a, w, dt) = (2e-3, 2.0 * std::f64::consts::PI, 1e-4);
    let (mut sx, mut sf, mut sxx, mut sxf, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for k in 1..=20_000 {
        let t = k as f64 * dt;
        let (x, v) = (a * (w * t).sin(), a * w * (w * t).cos());
        let o = car.element.step(&mut s, dt, x0 + x, v, current_a).unwrap();
        if t > 1.0 {
            let f = o.strut.unwrap().spring_force_n;
            sx += x;
            sf += f;
            sxx += x * x;
            sxf += x * f;
            n += 1.0;
        }
    }
    (n * sxf - sx * sf) / (n * sxx - sx * sx)
}

#[test]
fn the_linearised_rate_is_the_rate_a_sine_measures() {
    // before: the soft spring (both accumulators) read 28.8 kN/m against 33.6 measured
    // (CoolProp isentropic with the oil's compliance: 33.7)
    for state in [
        SpringState::Both,
        SpringState::Accumulator1,
        SpringState::Accumulator2,
    ] {
        let mut vehicle = VehicleConfig::default();
        vehicle.controller.spring_state = state;
        let car = common::car(&vehicle, 1e-3);
        let x = car.offset_m + car.ride_height_m();
        let (cmd, open) = state_commands(&car, state);
        let (k, _) = linearise(&car.element, x, cmd, open, 0.1, 0.0).unwrap();
        let measured = measured_rate(&car, cmd);
        println!(
            "{state:?}: linearised {:.2} kN/m, 1 Hz 2 mm sine {:.2} kN/m ({:+.2} %)",
            k / 1e3,
            measured / 1e3,
            100.0 * (k / measured - 1.0)
        );
        assert!(
            (k / measured - 1.0).abs() < 0.03,
            "{state:?}: {k} against {measured}"
        );
    }
}
