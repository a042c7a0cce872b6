//! The full vehicle's lateral and yaw motion against what it must reproduce, in steady-state
//! circular driving with linear springs, dampers and tyres (constant steer at a held speed,
//! after the transient has died):
//! - the roll gradient against `m_s g h' / (K_phi,f + K_phi,r - m_s g h')` (stiff tyres, so
//!   the axles stay level as that formula assumes), and against the exact steady solution of
//!   the body's and both axles' roll balances with compliant tyres;
//! - each axle's lateral load transfer against `(K_phi,i phi + m_s,i a_y h_rc,i + m_a,i a_y R_i) / T_i`
//!   (Milliken & Milliken 1995, ch. 18);
//! - the understeer gradient and the yaw-rate gain against the linear single-track model,
//!   `delta = L / R + K a_y`, `K = m_f / C_f - m_r / C_r`, `r / delta = (u / L) / (1 + K u^2 / L)`;
//!   all within 2 % at 0.1, 0.2 and 0.3 g;
//! - the first law over a step steer on the default vehicle (Magic Formula tyres), and step
//!   halving.
#![allow(clippy::needless_range_loop)]

use hydrostrut_vehicle::full::level::linear;
use hydrostrut_vehicle::full::side_tyre::SideTyre;
use hydrostrut_vehicle::full::{AxleParams, BodyParams, FullData, FullOutput};
use hydrostrut_vehicle::params::{StrokeParams, TyreParams};

const C_TYRE: f64 = 6.0e4;
const K_STRUT: f64 = 5.0e4;
const BAR_REAR: f64 = 2.0e4;

fn data(tyre_stiffness: f64) -> FullData {
    FullData {
        body: BodyParams {
            cg_to_front_axle_m: 1.2,
            ..BodyParams::default()
        },
        axles: [
            AxleParams {
                roll_centre_height_m: 0.40,
                ..AxleParams::default()
            },
            AxleParams {
                mass_kg: 230.0,
                roll_centre_height_m: 0.55,
                strut_spacing_m: 1.1,
                anti_roll_n_m_rad: BAR_REAR,
                ..AxleParams::default()
            },
        ],
        tyre: TyreParams {
            contact_length_m: 0.0,
            stiffness_n_m: tyre_stiffness,
            ..TyreParams::default()
        },
        stroke: StrokeParams::default(),
        motion_ratio: 1.0,
        side_tyre: SideTyre::Linear {
            cornering_stiffness_n_rad: C_TYRE,
            relaxation_length_m: 0.4,
        },
        drive: Default::default(),
    }
}

/// The steady state under a steer ramped over 1 s and held: the last step's output.
fn steady(d: FullData, u: f64, steer: f64, dt: f64) -> FullOutput {
    let mut car = linear(d, [K_STRUT; 4], [4e3; 4], dt);
    car.speed_m_s = u;
    let (mut s, mut o) = car.start([[0.0; 2]; 4], [[0.0; 2]; 4], 0.0).unwrap();
    let n = (14.0 / dt).round() as usize;
    for i in 0..n {
        let t = (i as f64 + 0.5) * dt;
        let delta = steer * t.min(1.0);
        o = car
            .step(&mut s, [(0.0, 0.0); 4], [[0.0; 2]; 4], delta, None)
            .unwrap();
    }
    o
}

/// The understeer gradient of the single-track model, rad per m/s2.
fn understeer(d: &FullData) -> f64 {
    let b = &d.body;
    let (a, l) = (b.cg_to_front_axle_m, b.wheelbase_m);
    let mf = b.sprung_mass_kg * (l - a) / l + d.axles[0].mass_kg;
    let mr = b.sprung_mass_kg * a / l + d.axles[1].mass_kg;
    (mf - mr) / (2.0 * C_TYRE)
}

/// Each axle's suspension roll stiffness, N m/rad (two struts at +-s/2 and the bar).
fn roll_stiffness(d: &FullData) -> [f64; 2] {
    std::array::from_fn(|i| {
        let ax = &d.axles[i];
        K_STRUT * ax.strut_spacing_m.powi(2) / 2.0 + ax.anti_roll_n_m_rad
    })
}

/// The steer for a lateral acceleration `ay` at speed `u` by the single-track model.
fn steer_for(d: &FullData, u: f64, ay: f64) -> f64 {
    let l = d.body.wheelbase_m;
    ay * (l / (u * u) + understeer(d))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn roll_gradient_load_transfer_and_understeer_match_the_linear_analysis() {
    let u = 20.0;
    let g = 9.80665;
    for (tyres, label) in [
        (2.0e7, "stiff tyres"),
        (TyreParams::default().stiffness_n_m, "tyres"),
    ] {
        let d = data(tyres);
        let kphi = roll_stiffness(&d);
        let b = &d.body;
        let (m_s, hp) = (b.sprung_mass_kg, d.roll_arm_m());
        let (a, l) = (b.cg_to_front_axle_m, b.wheelbase_m);
        for target in [0.1, 0.2, 0.3] {
            let delta = steer_for(&d, u, target * g);
            let o = steady(d, u, delta, 1e-3);
            let lat = &o.lateral;
            let ay = o.lateral_acceleration_m_s2;
            assert!(
                rel(ay, u * lat.r_rad_s) < 1e-6,
                "not steady: a_y {ay} vs u r"
            );
            assert!(lat.rd_rad_s2.abs() < 1e-6 && o.q[1][2].abs() < 1e-6);
            let phi = o.q[0][2];
            // the exact steady roll balances: body, front axle, rear axle
            let fl = [m_s * ay * (l - a) / l, m_s * ay * a / l];
            let kt: [f64; 2] = std::array::from_fn(|i| tyres * d.axles[i].track_m.powi(2) / 2.0);
            let mut mat = nalgebra::Matrix3::zeros();
            let mut rhs = nalgebra::Vector3::zeros();
            mat[(0, 0)] = kphi[0] + kphi[1] - m_s * g * hp;
            mat[(0, 1)] = -kphi[0];
            mat[(0, 2)] = -kphi[1];
            rhs[0] = m_s * ay * hp;
            for i in 0..2 {
                let ax = &d.axles[i];
                let e = ax.roll_centre_height_m - ax.wheel_centre_height_m;
                let side = fl[i] + ax.mass_kg * ay;
                mat[(1 + i, 0)] = -kphi[i];
                mat[(1 + i, 1 + i)] = kphi[i] + kt[i];
                rhs[1 + i] = e * fl[i] + ax.wheel_centre_height_m * side;
            }
            let exact = mat.lu().solve(&rhs).unwrap();
            assert!(
                rel(phi, exact[0]) < 0.02 && rel(o.q[0][4], exact[1]) < 0.02,
                "{label} {target} g: roll {phi} vs {}, front axle {} vs {}",
                exact[0],
                o.q[0][4],
                exact[1]
            );
            let gradient = phi / (ay / g);
            let closed = m_s * g * hp / (kphi[0] + kphi[1] - m_s * g * hp);
            // each axle's load transfer (outer, right, less inner, left, halved)
            for i in 0..2 {
                let ax = &d.axles[i];
                let c = &o.corners;
                let dfz = 0.5 * (c[2 * i + 1].tyre.force_n - c[2 * i].tyre.force_n);
                let analytic = (kphi[i] * (phi - o.q[0][4 + 2 * i])
                    + fl[i] * ax.roll_centre_height_m
                    + ax.mass_kg * ay * ax.wheel_centre_height_m)
                    / ax.track_m;
                assert!(
                    rel(dfz, analytic) < 0.02,
                    "{label} {target} g axle {i}: {dfz} vs {analytic}"
                );
                if tyres > 1e7 {
                    let milliken = (kphi[i] * closed * ay / g
                        + fl[i] * ax.roll_centre_height_m
                        + ax.mass_kg * ay * ax.wheel_centre_height_m)
                        / ax.track_m;
                    assert!(rel(dfz, milliken) < 0.02, "axle {i}: {dfz} vs {milliken}");
                }
            }
            if tyres > 1e7 {
                assert!(
                    rel(gradient, closed) < 0.02,
                    "{target} g: roll gradient {gradient} vs {closed} rad/g"
                );
            }
            // the single-track model
            let r = lat.r_rad_s;
            let k_meas = (delta - l * r / u) / ay;
            let k = understeer(&d);
            let gain = r / delta;
            let gain_model = (u / l) / (1.0 + k * u * u / l);
            println!(
                "{label}, {target} g: a_y {ay:.4} m/s2, roll gradient {:.5} rad/g (formula {:.5}), understeer {:.6e} rad/(m/s2) (model {:.6e}), yaw-rate gain {gain:.5} 1/s (model {gain_model:.5})",
                gradient, closed, k_meas, k
            );
            assert!(
                rel(k_meas, k) < 0.02,
                "{target} g: understeer {k_meas} vs {k}"
            );
            assert!(
                rel(gain, gain_model) < 0.02,
                "{target} g: gain {gain} vs {gain_model}"
            );
            assert!(rel(ay, target * g) < 0.05, "{ay} for {target} g");
        }
    }
}

/// A step steer at 60 km/h on the default vehicle (4S4CVD struts, Magic Formula tyres): the
/// energy balance, the peak roll and lateral acceleration.
fn step_steer(dt: f64, steer: f64) -> (hydrostrut_vehicle::energy::EnergyBalance, f64, f64, f64) {
    use hydrostrut_vehicle::full::config::FullConfig;
    let cfg = FullConfig::default();
    let params = hydrostrut::config::StrutConfig::full_layout()
        .strut_params_from(std::path::Path::new("."))
        .unwrap();
    let (mut car, _) =
        hydrostrut_vehicle::full::level::level_struts(&params, cfg.data(), cfg.run.leveling, dt)
            .unwrap();
    car.speed_m_s = 60.0 / 3.6;
    let opt = hydrostrut_vehicle::run::RunOptions {
        duration_s: 4.0,
        settle_s: 0.2,
        metrics_from_s: 0.0,
    };
    let (mut roll, mut ay, mut lift) = (0.0f64, 0.0f64, f64::INFINITY);
    let summary = hydrostrut_vehicle::full::run::run(
        &car,
        |_, _, _| [(0.0, 0.0); 4],
        |o: &FullOutput| (if o.time_s >= 0.5 { steer } else { 0.0 }, None),
        cfg.controller,
        cfg.signal(),
        opt,
        |o: &FullOutput| {
            roll = roll.max(o.q[0][2].abs());
            ay = ay.max(o.lateral_acceleration_m_s2.abs());
            for c in &o.corners {
                lift = lift.min(c.tyre.force_n);
            }
            true
        },
    )
    .unwrap();
    (summary.energy, roll, ay, lift)
}

#[test]
fn a_step_steer_closes_the_first_law_and_halving_the_step_agrees() {
    for steer in [0.02, 0.06] {
        let (e, roll, ay, lift) = step_steer(1e-3, steer);
        let (eh, roll_h, ay_h, _) = step_steer(5e-4, steer);
        println!(
            "step steer {steer} rad: peak roll {:.3} deg, peak a_y {ay:.3} m/s2, least tyre load {lift:.0} N, side work {:.1} J, gap {:.2e} of {:.0} J (halved: {:.3} deg, {ay_h:.3} m/s2, gap {:.2e})",
            roll.to_degrees(),
            e.side_work_j,
            e.relative_gap(),
            e.turnover_j(),
            roll_h.to_degrees(),
            eh.relative_gap()
        );
        assert!(e.relative_gap().abs() < 1e-6, "{e:?}");
        assert!(eh.relative_gap().abs() < 1e-6, "{eh:?}");
        assert!(rel(roll, roll_h) < 0.01 && rel(ay, ay_h) < 0.01);
        assert!(
            e.side_work_j.abs() > 10.0,
            "the turn exchanged work: {}",
            e.side_work_j
        );
    }
}

/// The ISO 4138 constant-speed ramp on the linear vehicle: its least-squares gradients against
/// the same analysis (stiff tyres): the ramp is quasi-steady enough at 5 deg/s of steering
/// wheel.
#[test]
fn the_steer_ramp_measures_the_understeer_and_roll_gradients() {
    use hydrostrut_vehicle::full::manoeuvre::measure::RampAccount;
    use hydrostrut_vehicle::full::manoeuvre::{DriverParams, Manoeuvre, Steerer};
    use hydrostrut_vehicle::full::params::SteeringParams;
    let d = data(2.0e7);
    let (u, g, dt) = (20.0, 9.80665, 1e-3);
    let mut car = linear(d, [K_STRUT; 4], [4e3; 4], dt);
    car.speed_m_s = u;
    let steering = SteeringParams::default();
    let mut steer = Steerer::new(
        Manoeuvre::SteerRamp {
            rate_rad_s: 5f64.to_radians(),
            start_s: 0.5,
        },
        steering,
        DriverParams::default(),
        d.body.wheelbase_m,
        u,
    );
    let (mut s, mut o) = car.start([[0.0; 2]; 4], [[0.0; 2]; 4], 0.0).unwrap();
    let mut ramp = RampAccount::default();
    while o.lateral_acceleration_m_s2 < 0.32 * g {
        let delta = steer.next(&o, dt);
        o = car
            .step(&mut s, [(0.0, 0.0); 4], [[0.0; 2]; 4], delta, None)
            .unwrap();
        ramp.push(&o, delta, steer.steering_wheel_rad(), g);
        assert!(o.time_s < 60.0, "the ramp never reached 0.3 g");
    }
    let r = ramp.result(d.body.wheelbase_m, u, g, None).unwrap();
    let kphi = roll_stiffness(&d);
    let (m_s, hp) = (d.body.sprung_mass_kg, d.roll_arm_m());
    let roll = m_s * hp / (kphi[0] + kphi[1] - m_s * g * hp);
    println!(
        "{r:?}; analytic understeer {:.6e}, roll {roll:.6e}",
        understeer(&d)
    );
    assert!(r.samples > 1000);
    assert!(
        rel(r.understeer_gradient_rad_m_s2, understeer(&d)) < 0.03,
        "{r:?}"
    );
    assert!(rel(r.roll_gradient_rad_m_s2, roll) < 0.03, "{r:?}");
    assert!(
        rel(
            r.steering_wheel_gradient_rad_m_s2,
            steering.ratio * (understeer(&d) + d.body.wheelbase_m / (u * u))
        ) < 0.03
    );
}

/// The ISO 4138 constant-radius method on the linear vehicle: the driver holds a 60 m circle
/// while the driven speed rises at 0.02 m/s2; the steer's gradient over 0.1-0.3 g is the
/// understeer gradient (the Ackermann angle `L / R` does not move), the same analysis as the
/// constant-speed method, and the roll gradient with it. The gradient measured grows with the
/// ramp (measured: +9 % at 0.1 m/s2, +19 % at 0.2, +4 % at 0.05): the method is quasi-steady
/// only for a slow rise.
#[test]
fn the_constant_radius_method_measures_the_same_gradients() {
    use hydrostrut_vehicle::full::manoeuvre::measure::RampAccount;
    use hydrostrut_vehicle::full::manoeuvre::{DriverParams, Manoeuvre, Steerer};
    use hydrostrut_vehicle::full::params::SteeringParams;
    let d = data(2.0e7);
    let (u0, g, dt, radius) = (8.0, 9.80665, 1e-3, 60.0);
    let mut car = linear(d, [K_STRUT; 4], [4e3; 4], dt);
    car.speed_m_s = u0;
    let m = Manoeuvre::ConstantRadius {
        radius_m: radius,
        ramp_m_s2: 0.02,
        start_s: 3.0,
    };
    let mut steer = Steerer::new(
        m.clone(),
        SteeringParams::default(),
        DriverParams::default(),
        d.body.wheelbase_m,
        u0,
    );
    steer.speed = m.speed_plan(u0, 1000.0);
    let (mut s, mut o) = car.start([[0.0; 2]; 4], [[0.0; 2]; 4], 0.0).unwrap();
    let mut ramp = RampAccount::default();
    let mut off_circle: f64 = 0.0;
    while o.lateral_acceleration_m_s2 < 0.32 * g {
        let delta = steer.next(&o, dt);
        let drive = steer.drive_n(&car.data, &o, dt);
        o = car
            .step(&mut s, [(0.0, 0.0); 4], [[0.0; 2]; 4], delta, drive)
            .unwrap();
        if o.lateral_acceleration_m_s2 > 0.1 * g {
            let [x, y] = o.lateral.position_m;
            off_circle = off_circle.max(((x * x + (y - radius).powi(2)).sqrt() - radius).abs());
        }
        ramp.push(&o, delta, steer.steering_wheel_rad(), g);
        assert!(o.time_s < 1000.0, "the ramp never reached 0.3 g");
    }
    let r = ramp
        .result(d.body.wheelbase_m, o.lateral.u_m_s, g, Some(radius))
        .unwrap();
    let kphi = roll_stiffness(&d);
    let (m_s, hp) = (d.body.sprung_mass_kg, d.roll_arm_m());
    let roll = m_s * hp / (kphi[0] + kphi[1] - m_s * g * hp);
    println!(
        "constant radius {radius} m: {r:?}; analytic understeer {:.6e}, roll {roll:.6e}; off the circle by at most {off_circle:.3} m; {:.1} km/h at the end",
        understeer(&d),
        o.lateral.u_m_s * 3.6
    );
    assert!(r.samples > 1000);
    assert!(
        off_circle < 0.5,
        "the driver left the circle by {off_circle} m"
    );
    assert!(
        rel(r.understeer_gradient_rad_m_s2, understeer(&d)) < 0.03,
        "{r:?}"
    );
    assert!(rel(r.roll_gradient_rad_m_s2, roll) < 0.03, "{r:?}");
}

/// The ISO 7401 step on the linear vehicle: the steady yaw-rate gain the single-track model
/// gives, response times of a well-damped vehicle.
#[test]
fn the_step_steer_gives_the_single_track_gain_and_its_response_times() {
    use hydrostrut_vehicle::full::manoeuvre::measure::StepAccount;
    use hydrostrut_vehicle::full::manoeuvre::{DriverParams, Manoeuvre, Steerer};
    use hydrostrut_vehicle::full::params::SteeringParams;
    let d = data(TyreParams::default().stiffness_n_m);
    let (u, dt, angle) = (22.0, 1e-3, 30f64.to_radians());
    let mut car = linear(d, [K_STRUT; 4], [4e3; 4], dt);
    car.speed_m_s = u;
    let steering = SteeringParams::default();
    let m = Manoeuvre::StepSteer {
        angle_rad: angle,
        start_s: 0.5,
        rate_rad_s: 400f64.to_radians(),
    };
    let mut steer = Steerer::new(m, steering, DriverParams::default(), d.body.wheelbase_m, u);
    let end = 6.0;
    let mut acc = StepAccount::new(angle, end);
    let (mut s, mut o) = car.start([[0.0; 2]; 4], [[0.0; 2]; 4], 0.0).unwrap();
    while o.time_s < end - 1e-9 {
        let delta = steer.next(&o, dt);
        o = car
            .step(&mut s, [(0.0, 0.0); 4], [[0.0; 2]; 4], delta, None)
            .unwrap();
        acc.push(&o, steer.steering_wheel_rad());
    }
    let r = acc.result().unwrap();
    let l = d.body.wheelbase_m;
    let gain = (u / l) / (1.0 + understeer(&d) * u * u / l) / steering.ratio;
    println!("{r:?}; single-track gain {gain:.5} 1/s");
    assert!(rel(r.yaw_rate_gain_1_s, gain) < 0.02, "{r:?}");
    assert!(
        r.yaw_rate_response_time_s > 0.05 && r.yaw_rate_response_time_s < 0.5,
        "{r:?}"
    );
    assert!(r.yaw_rate_peak_time_s >= r.yaw_rate_response_time_s);
    assert!(r.yaw_rate_overshoot >= 0.0 && r.yaw_rate_overshoot < 0.5);
}

/// The lane change on the default vehicle at 60 km/h through the scenario layer: the course
/// completed, the first law through wheel lift and the stops, step halving, and the stiff
/// handling setting (the small accumulator alone, the hardest current) rolling less than the
/// soft ride setting.
#[test]
fn the_lane_change_rolls_the_soft_setting_more_and_closes_the_first_law() {
    use hydrostrut_vehicle::control::SpringState;
    use hydrostrut_vehicle::full::config::FullConfig;
    use hydrostrut_vehicle::full::scenario::FullScenario;
    use hydrostrut_vehicle::road::spec::Base;
    use hydrostrut_vehicle::scenario::Course;
    let strut = hydrostrut::config::StrutConfig::full_layout();
    let params = strut.strut_params_from(std::path::Path::new(".")).unwrap();
    let run = |stiff: bool, dt: f64| {
        let mut v = FullConfig::default();
        v.run.dt_s = dt;
        if stiff {
            v.controller.spring_state = SpringState::Accumulator1;
            v.controller.low_current_a = 1.2;
        }
        let course = Course {
            base: Base::Flat,
            events: Vec::new(),
            speed_m_s: 60.0 / 3.6,
            duration_s: 9.0,
        };
        let scenario =
            FullScenario::driving(v, strut.clone(), course, Default::default(), "dlc").unwrap();
        let built = scenario.build(&params).unwrap();
        assert!(built.warnings.iter().all(|w| !w.contains("lane change")));
        built.run(|_| true).unwrap()
    };
    let (soft, soft_h, stiff) = (run(false, 1e-3), run(false, 5e-4), run(true, 1e-3));
    let peak = |s: &hydrostrut_vehicle::full::run::FullSummary| s.roll_rad.max.max(-s.roll_rad.min);
    for s in [&soft, &soft_h, &stiff] {
        let lc = s.manoeuvre.lane_change.as_ref().unwrap();
        assert!(lc.completed && lc.cones == 18, "{lc:?}");
        assert!(s.energy.relative_gap().abs() < 1e-4, "{:?}", s.energy);
    }
    println!(
        "lane change at 60 km/h: peak roll soft {:.2} deg (halved step {:.2}), stiff {:.2} deg; wheel lift soft {:?} s, stiff {:?} s",
        peak(&soft).to_degrees(),
        peak(&soft_h).to_degrees(),
        peak(&stiff).to_degrees(),
        soft.handling.wheel_lift_s,
        stiff.handling.wheel_lift_s
    );
    assert!(rel(peak(&soft), peak(&soft_h)) < 0.02);
    // ISO 2631-1 at the driver's seat: the lane change is lateral vibration above all, and the
    // vector sum takes every axis
    for s in [&soft, &stiff] {
        let seat = &s.driver_seat;
        let lat = seat.lateral.weighted_rms_m_s2;
        println!(
            "driver's seat: W_d lateral {lat:.3}, fore-aft {:.3}, W_k vertical {:.3} m/s2, W_e roll {:.3} rad/s2; vector sum {:.3} m/s2",
            seat.longitudinal.weighted_rms_m_s2,
            seat.vertical.weighted_rms_m_s2,
            seat.roll.weighted_rms_m_s2,
            seat.vector_sum_m_s2
        );
        assert!(
            lat > 0.3 && lat > 3.0 * seat.vertical.weighted_rms_m_s2,
            "{seat:?}"
        );
        assert!(seat.vector_sum_m_s2 >= lat && seat.health_sum_m_s2 > 1.39 * lat);
        assert_eq!(seat.vertical, s.driver);
    }
    assert!(peak(&stiff) < 0.7 * peak(&soft));
    assert!(stiff.handling.load_transfer_ratio_max[0] < soft.handling.load_transfer_ratio_max[0]);
}

/// The full vehicle where it is hard: a 100 mm step up under the left wheels only at 60 km/h
/// while the lane change's driver steers, with the struts locked (both valves shut: the oil
/// column is the spring; wheel lift and cavitation), at the hardest current (the stiff spring,
/// 1.2 A: lock-up in the valves), and on the soft spring at 0 A over a 120 mm pothole under the
/// right wheels only (wheel lift). Each agrees with itself at half the step, and the
/// first law closes or converges as the step is halved.
#[test]
fn the_extremes_keep_the_first_law_and_agree_at_half_the_step() {
    use hydrostrut_vehicle::control::SpringState;
    use hydrostrut_vehicle::full::config::FullConfig;
    use hydrostrut_vehicle::full::run::FullSummary;
    use hydrostrut_vehicle::full::scenario::FullScenario;
    use hydrostrut_vehicle::road::spec::{split_track_events, Base};
    use hydrostrut_vehicle::scenario::Course;
    let strut = hydrostrut::config::StrutConfig::full_layout();
    let params = strut.strut_params_from(std::path::Path::new(".")).unwrap();
    let run = |setting: &str, event: &str, dt: f64| -> FullSummary {
        let mut v = FullConfig::default();
        v.run.dt_s = dt;
        match setting {
            "locked" => v.controller.spring_state = SpringState::Locked,
            "hardest" => {
                v.controller.spring_state = SpringState::Accumulator1;
                v.controller.low_current_a = 1.2;
            }
            _ => {}
        }
        let course = Course {
            base: Base::Flat,
            events: Vec::new(),
            speed_m_s: 60.0 / 3.6,
            duration_s: 4.0,
        };
        let sides = split_track_events(&[event.to_string()]).unwrap().1;
        let scenario = FullScenario::driving(v, strut.clone(), course, sides, "dlc").unwrap();
        scenario.build(&params).unwrap().run(|_| true).unwrap()
    };
    for (setting, event) in [
        ("locked", "left:step:40,0.1,0.3"),
        ("hardest", "left:step:40,0.1,0.3"),
        ("soft", "right:pothole:40,0.12,0.6"),
    ] {
        let (a, b) = (run(setting, event, 1e-3), run(setting, event, 5e-4));
        let peak = |s: &FullSummary| s.roll_rate_rad_s.max.max(-s.roll_rate_rad_s.min);
        // the largest dynamic tyre load (RMS over static) of the four wheels
        let force = |s: &FullSummary| {
            s.corners
                .iter()
                .map(|c| c.dynamic_tyre_load_ratio)
                .fold(0.0f64, f64::max)
        };
        let lift: f64 = a.corners.iter().map(|c| c.time_off_ground_s).sum();
        let cav: f64 = a.corners.iter().map(|c| c.cavitating_s).sum();
        println!(
            "{setting} over {event}: gap {:.1e} (halved {:.1e}), peak roll rate {:.4} / {:.4} rad/s, largest dynamic tyre load {:.4} / {:.4}, wheels off the ground {lift:.3} s, cavitating {cav:.3} s",
            a.energy.relative_gap(),
            b.energy.relative_gap(),
            peak(&a),
            peak(&b),
            force(&a),
            force(&b)
        );
        // lock-up through lift-off is where the step matters: the stiff force re-solved with
        // what the element gave keeps the first law within 1e-3 at 1 ms and better at half
        // of it (measured at the hardest current: 1.7e-4 -> 1.8e-5; with the force only
        // extrapolated it was 3.8e-2 -> 2.1e-3)
        let (ga, gb) = (a.energy.relative_gap().abs(), b.energy.relative_gap().abs());
        assert!(ga < 1e-3 && gb < ga, "{setting}: gap {ga} -> {gb}");
        // and a run that does not close is warned about, with the step to halve
        assert_eq!(a.energy.warning(1e-3).is_some(), ga > 1e-3, "{setting}");
        assert!(rel(peak(&a), peak(&b)) < 0.03, "{setting}: roll rate");
        assert!(rel(force(&a), force(&b)) < 0.03, "{setting}: tyre load");
        assert!(!a.handling.beyond_small_angles);
    }
}
