//! The quarter car with a linear spring and damper in place of the strut against the analytic
//! two-degree-of-freedom response: the sine sweep's transmissibility and, on an ISO 8608 class
//! C road at 72 km/h, the RMS responses of a long run against the spectral integral.

use hydrostrut_vehicle::control::ControlParams;
use hydrostrut_vehicle::linear::LinearCorner;
use hydrostrut_vehicle::quarter_car::{CornerData, QuarterCar};
use hydrostrut_vehicle::road::{Drive, RandomRoad};
use hydrostrut_vehicle::run::{run, RunOptions};
use hydrostrut_vehicle::suspension::LinearSuspension;
use hydrostrut_vehicle::transmissibility::{log_frequencies, sweep, SweepOptions};

const K: f64 = 32e3;
const C: f64 = 2500.0;

fn car(dt: f64) -> QuarterCar<LinearSuspension> {
    let data = CornerData::default();
    let c = &data.corner;
    QuarterCar {
        element: LinearSuspension {
            stiffness_n_m: K,
            damping_n_s_m: C,
            reference_m: data.stroke.ride_height_m,
            reference_force_n: -c.sprung_mass_kg * c.gravity_m_s2 / c.motion_ratio,
        },
        data,
        offset_m: 0.0,
        dt_s: dt,
    }
}

#[test]
fn transmissibility_equals_the_analytic_response_within_1_percent() {
    let car = car(1e-3);
    let lin = LinearCorner::new(&car.data, K, C);
    let opt = SweepOptions {
        amplitude_m: 0.005,
        frequencies_hz: log_frequencies(0.5, 20.0, 25),
        settle_s: 8.0,
        measure_s: 3.0,
    };
    let points = sweep(&car, ControlParams::default(), &opt).unwrap();
    let mut worst: f64 = 0.0;
    for p in &points {
        let r = lin.response(p.frequency_hz);
        let (eb, ew) = (
            p.body_gain / r.body.norm() - 1.0,
            p.wheel_gain / r.wheel.norm() - 1.0,
        );
        println!(
            "{:7.3} Hz body {:.5} (analytic {:.5}, {:+.4} %), wheel {:.5} ({:.5}, {:+.4} %)",
            p.frequency_hz,
            p.body_gain,
            r.body.norm(),
            100.0 * eb,
            p.wheel_gain,
            r.wheel.norm(),
            100.0 * ew
        );
        worst = worst.max(eb.abs()).max(ew.abs());
        // phases too, within 1 degree
        let db = (p.body_phase_deg - r.body.arg().to_degrees() + 540.0) % 360.0 - 180.0;
        assert!(
            db.abs() < 1.0,
            "{} Hz body phase off by {db} deg",
            p.frequency_hz
        );
    }
    println!("worst {:.4} %", 100.0 * worst);
    assert!(worst < 0.01, "worst gain error {:.3} %", 100.0 * worst);
}

#[test]
fn class_c_road_rms_responses_equal_the_spectral_integral_within_3_percent() {
    let dt = 1e-3;
    let car = car(dt);
    let lin = LinearCorner::new(&car.data, K, C);
    let speed = 20.0; // 72 km/h
    let dx = speed * dt;
    // one period of the generated road (2^17 grid intervals): over it the harmonics are
    // orthogonal, so the time averages are the spectral sums
    let intervals = (1usize << 17) - 1;
    let length = intervals as f64 * dx;
    let (n_max, class_c, w) = (2.83, 256e-6, 2.0);
    let road = RandomRoad::iso('C', w, length, dx, n_max, 7).unwrap();
    let drive = Drive::new(Box::new(road), speed).unwrap();
    let duration = length / speed;
    let opt = RunOptions {
        duration_s: duration,
        settle_s: 0.0,
        metrics_from_s: 0.0,
    };
    let s = run(
        &car,
        |t| drive.at(t),
        ControlParams::default(),
        None,
        opt,
        |_| true,
    )
    .unwrap();
    let m = s.metrics;
    let f_lo = speed / ((intervals + 1) as f64 * dx);
    let f_hi = n_max * speed;
    let spectral = |h: &dyn Fn(&hydrostrut_vehicle::linear::Response) -> nalgebra::Complex<f64>| {
        lin.spectral_rms(h, class_c, w, speed, f_lo, f_hi)
    };
    let acc = spectral(&|r| r.body_acceleration);
    let tyre = spectral(&|r| r.tyre_force);
    let travel = spectral(&|r| r.travel);
    let cases = [
        (
            "body acceleration RMS, m/s2",
            m.body_acceleration_rms_m_s2,
            acc,
        ),
        (
            "dynamic tyre load RMS, N",
            m.dynamic_tyre_load_ratio * m.static_tyre_load_n,
            tyre,
        ),
        ("travel RMS, m", m.travel_m.rms, travel),
    ];
    for (name, run, spec) in cases {
        println!(
            "{name}: run {run:.6}, spectral {spec:.6}, {:+.3} %",
            100.0 * (run / spec - 1.0)
        );
        assert!(
            (run / spec - 1.0).abs() < 0.03,
            "{name}: {run} against {spec}"
        );
    }
    // the run never touches a stop nor leaves the ground: the linear reference holds
    assert_eq!(
        m.time_on_bump_stop_s + m.time_on_rebound_stop_s + m.time_off_ground_s,
        0.0
    );
}

#[test]
fn scaled_gains_are_damping_ratios_of_the_corners_modes() {
    use hydrostrut_vehicle::control::{ControllerKind, Gains};
    let mut car = car(1e-3);
    car.data.corner.motion_ratio = 0.8;
    let (r, m_s, m_u, k_t) = (
        0.8,
        car.data.corner.sprung_mass_kg,
        car.data.corner.unsprung_mass_kg,
        car.data.tyre.stiffness_n_m,
    );
    let k_s = r * r * K;
    let mut p = ControlParams {
        kind: ControllerKind::Hybrid,
        sky_zeta: 0.3,
        ground_zeta: 0.15,
        ..Default::default()
    };
    let g = Gains::scaled(&p, &car, [0.0; 2], [0.0; 2]).unwrap();
    let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-9;
    assert!(close(g.suspension_rate_n_m.unwrap(), k_s), "{g:?}");
    assert!(close(g.sky_n_s_m, 0.3 * 2.0 * (k_s * m_s).sqrt()), "{g:?}");
    assert!(
        close(g.ground_n_s_m, 0.15 * 2.0 * ((k_s + k_t) * m_u).sqrt()),
        "{g:?}"
    );
    // a gain given in N s/m is used as it is; a law without reference dampers measures nothing
    p.sky_n_s_m = 1234.0;
    let g = Gains::scaled(&p, &car, [0.0; 2], [0.0; 2]).unwrap();
    assert_eq!(g.sky_n_s_m, 1234.0);
    assert!(close(
        g.ground_n_s_m,
        0.15 * 2.0 * ((k_s + k_t) * m_u).sqrt()
    ));
    p.kind = ControllerKind::SkyhookOnOff;
    let g = Gains::scaled(&p, &car, [0.0; 2], [0.0; 2]).unwrap();
    assert_eq!(g.suspension_rate_n_m, None);
    assert_eq!(g.describe(p.kind), None);
}
