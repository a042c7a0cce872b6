//! The full vehicle's ride model against what it must reproduce:
//! - its linear modes against the eigenvalues of the linearised equations assembled here by
//!   hand (body heave, pitch and roll; each axle's hop and tramp) within 1 %;
//! - its free response in the time domain against those eigenvalues (the stepper, not only
//!   the matrices);
//! - each corner against the quarter car of the same corner mass when the body is symmetric,
//!   its pitch decoupled (`I_y = m_s a b`, equal corners) and both tracks alike, on the real
//!   strut, within 1 %;
//! - the first law over a rough two-track run on four struts within 1e-3 of the turnover, and
//!   step halving.
#![allow(clippy::needless_range_loop)]

use hydrostrut::config::StrutConfig;
use hydrostrut_vehicle::full::level::{level_struts, linear};
use hydrostrut_vehicle::full::modes::modes;
use hydrostrut_vehicle::full::side_tyre::SideTyre;
use hydrostrut_vehicle::full::{AxleParams, BodyParams, FullData, FullOutput};
use hydrostrut_vehicle::params::{Leveling, StrokeParams, TyreParams};
use hydrostrut_vehicle::road::{Drive, Profile, RandomRoad};
use nalgebra::DMatrix;

/// The ride model alone: the roll axis through the centre of gravity, the links at the
/// axles' centres and no side force, so that nothing lateral couples in (the handling tests
/// in `full_handling.rs` take the lateral motion).
fn data() -> FullData {
    let flat = AxleParams {
        roll_centre_height_m: 0.45,
        wheel_centre_height_m: 0.45,
        ..AxleParams::default()
    };
    FullData {
        body: BodyParams {
            cg_height_m: 0.45,
            ..BodyParams::default()
        },
        axles: [
            flat,
            AxleParams {
                mass_kg: 230.0,
                roll_inertia_kg_m2: 85.0,
                strut_spacing_m: 1.1,
                anti_roll_n_m_rad: 2e4,
                ..flat
            },
        ],
        tyre: TyreParams {
            contact_length_m: 0.0,
            ..TyreParams::default()
        },
        stroke: StrokeParams::default(),
        motion_ratio: 1.0,
        side_tyre: SideTyre::Linear {
            cornering_stiffness_n_rad: 0.0,
            relaxation_length_m: 0.0,
        },
        drive: Default::default(),
    }
}

/// `M`, `K`, `C` of the 7-DOF ride model written out by hand from the free-body diagrams
/// (ISO 8855 axes; pitch nose down, roll left side up positive).
fn matrices(d: &FullData, k: [f64; 4], c: [f64; 4]) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let b = &d.body;
    let (a, rr) = (b.cg_to_front_axle_m, b.wheelbase_m - b.cg_to_front_axle_m);
    let mut m = DMatrix::zeros(7, 7);
    for (i, x) in [
        b.sprung_mass_kg,
        b.pitch_inertia_kg_m2,
        b.roll_inertia_kg_m2,
        d.axles[0].mass_kg,
        d.axles[0].roll_inertia_kg_m2,
        d.axles[1].mass_kg,
        d.axles[1].roll_inertia_kg_m2,
    ]
    .into_iter()
    .enumerate()
    {
        m[(i, i)] = x;
    }
    // spring (or damper) n between body point (z - x theta + y phi) and axle point
    // (z_a + y phi_a): its energy k (e . q)^2 / 2 gives k e e^T
    let assemble = |rate: [f64; 4], tyre: f64| {
        let mut out = DMatrix::zeros(7, 7);
        for n in 0..4 {
            let axle = n / 2;
            let x = if axle == 0 { a } else { -rr };
            let y = if n % 2 == 0 { 0.5 } else { -0.5 } * d.axles[axle].strut_spacing_m;
            let mut e = nalgebra::DVector::zeros(7);
            e[0] = 1.0;
            e[1] = -x;
            e[2] = y;
            e[3 + 2 * axle] = -1.0;
            e[4 + 2 * axle] = -y;
            out += rate[n] * &e * e.transpose();
            // the tyre under the wheel
            let yw = if n % 2 == 0 { 0.5 } else { -0.5 } * d.axles[axle].track_m;
            let mut t = nalgebra::DVector::zeros(7);
            t[3 + 2 * axle] = 1.0;
            t[4 + 2 * axle] = yw;
            out += tyre * &t * t.transpose();
        }
        out
    };
    let mut kk = assemble(k, d.tyre.stiffness_n_m);
    for axle in 0..2 {
        let kb = d.axles[axle].anti_roll_n_m_rad;
        let j = 4 + 2 * axle;
        kk[(2, 2)] += kb;
        kk[(j, j)] += kb;
        kk[(2, j)] -= kb;
        kk[(j, 2)] -= kb;
    }
    let cc = assemble(c, d.tyre.damping_n_s_m);
    (m, kk, cc)
}

/// `(natural frequency Hz, damping ratio)` of each conjugate pair, lowest first.
fn eigen(m: &DMatrix<f64>, k: &DMatrix<f64>, c: &DMatrix<f64>) -> Vec<(f64, f64)> {
    let minv = m.clone().try_inverse().unwrap();
    let mut a = DMatrix::zeros(14, 14);
    a.view_mut((0, 7), (7, 7))
        .copy_from(&DMatrix::identity(7, 7));
    a.view_mut((7, 0), (7, 7)).copy_from(&(-&minv * k));
    a.view_mut((7, 7), (7, 7)).copy_from(&(-&minv * c));
    let mut out: Vec<(f64, f64)> = a
        .complex_eigenvalues()
        .iter()
        .filter(|l| l.im >= 0.0)
        .map(|l| (l.norm() / (2.0 * std::f64::consts::PI), -l.re / l.norm()))
        .collect();
    out.sort_by(|x, y| x.0.total_cmp(&y.0));
    out
}

const K: [f64; 4] = [30e3, 30e3, 38e3, 38e3];
const C: [f64; 4] = [2.5e3, 2.5e3, 3.0e3, 3.0e3];

#[test]
fn the_linear_modes_are_the_eigenvalues_of_the_hand_assembled_equations() {
    let d = data();
    let (m, k, c) = matrices(&d, K, C);
    let want = eigen(&m, &k, &c);
    let got = modes(&d, K, C);
    assert_eq!(got.len(), 7, "{got:?}");
    for (g, w) in got.iter().zip(&want) {
        println!(
            "{:>16}: {:7.3} Hz (want {:7.3}), zeta {:.4} (want {:.4})",
            g.name, g.frequency_hz, w.0, g.damping_ratio, w.1
        );
        assert!(
            (g.frequency_hz / w.0 - 1.0).abs() < 0.01,
            "{g:?} against {w:?}"
        );
        assert!(
            (g.damping_ratio / w.1 - 1.0).abs() < 0.01,
            "{g:?} against {w:?}"
        );
    }
    // every coordinate names one mode: the body's three below 3 Hz, the axles' above 6 Hz
    let mut names: Vec<&str> = got.iter().map(|m| m.name).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), 7, "{got:?}");
    for g in &got {
        if g.name.starts_with("body") {
            assert!(g.frequency_hz < 3.0, "{g:?}");
        } else {
            assert!(g.frequency_hz > 6.0, "{g:?}");
        }
    }
}

#[test]
fn axles_alike_share_their_hop_and_tramp_modes_and_are_named_by_how_they_move() {
    use hydrostrut_vehicle::full::modes::{
        COORDINATES, HOP_ANTI_PHASE, HOP_IN_PHASE, TRAMP_ANTI_PHASE, TRAMP_IN_PHASE,
    };
    // both axles alike (the front's mass, inertia and spacing, no anti-roll bar, the same
    // rates at every corner): the axles share each hop and tramp mode, and the in-phase hop
    // takes the body's heave, the anti-phase hop its pitch
    let mut d = data();
    d.axles[1] = d.axles[0];
    let same = [K[0]; 4];
    let damp = [C[0]; 4];
    let got = modes(&d, same, damp);
    let find = |name: &str| {
        got.iter()
            .find(|m| m.name == name)
            .unwrap_or_else(|| panic!("no mode {name} in {got:?}"))
    };
    for name in [
        HOP_IN_PHASE,
        HOP_ANTI_PHASE,
        TRAMP_IN_PHASE,
        TRAMP_ANTI_PHASE,
    ] {
        let m = find(name);
        let (hop, tramp) = (
            m.energy_share[3] + m.energy_share[5],
            m.energy_share[4] + m.energy_share[6],
        );
        let (f, r) = if name.contains("hop") { (3, 5) } else { (4, 6) };
        assert!(hop.max(tramp) > 0.9, "{m:?}");
        assert!(
            (m.energy_share[f] - m.energy_share[r]).abs() < 1e-6,
            "alike axles share equally: {m:?}"
        );
    }
    let (inp, anti) = (find(HOP_IN_PHASE), find(HOP_ANTI_PHASE));
    assert!(inp.energy_share[0] > inp.energy_share[1], "{inp:?}");
    assert!(anti.energy_share[1] > anti.energy_share[0], "{anti:?}");
    assert!(find(TRAMP_IN_PHASE).energy_share[2] > find(TRAMP_ANTI_PHASE).energy_share[2]);
    // the test's own vehicle (a lighter rear axle with an anti-roll bar, stiffer rear rates)
    // keeps an axle's name for each: its energy is mostly in that axle
    let got = modes(&data(), K, C);
    for (k, name) in COORDINATES.iter().enumerate().skip(3) {
        let m = got.iter().find(|m| m.name == *name).unwrap();
        let other = if k % 2 == 1 { 8 - k } else { 10 - k };
        assert!(m.energy_share[k] > m.energy_share[other], "{name}: {m:?}");
    }
}

/// The free response of the stepped linear vehicle released from the static state displaced
/// by `q0`: the coordinate `i` against time.
fn free_response(d: &FullData, q0: [f64; 7], i: usize, seconds: f64, dt: f64) -> Vec<f64> {
    let car = linear(*d, K, C, dt);
    let (mut s, _) = car.start([[0.0; 2]; 4], [[0.0; 2]; 4], 0.0).unwrap();
    // displaced from rest: the forces there accelerate it back
    s.q = q0;
    let flat = [(0.0, 0.0); 4];
    let mut out = Vec::new();
    let steps = (seconds / dt) as usize;
    for _ in 0..steps {
        let o: FullOutput = car.step(&mut s, flat, [[0.0; 2]; 4], 0.0, None).unwrap();
        out.push(o.q[0][i]);
    }
    out
}

#[test]
fn the_stepped_body_roll_rings_at_the_roll_modes_frequency() {
    // symmetric roll alone: the body's and both axles' roll couple, nothing else moves
    let d = data();
    let (m, k, c) = matrices(&d, K, C);
    let want = eigen(&m, &k, &c);
    let roll = modes(&d, K, C)
        .into_iter()
        .find(|x| x.name == "body roll")
        .unwrap();
    assert!(want
        .iter()
        .any(|w| (w.0 / roll.frequency_hz - 1.0).abs() < 1e-6));
    let dt = 1e-4;
    let x = free_response(&d, [0.0, 0.0, 0.02, 0.0, 0.0, 0.0, 0.0], 2, 3.0, dt);
    // downward zero crossings a damped period apart, once the axles' tramp (near 9 Hz, damped
    // within a few cycles) has died out
    let crossings: Vec<f64> = (1..x.len())
        .filter(|&n| x[n - 1] > 0.0 && x[n] <= 0.0)
        .map(|n| (n as f64 - x[n] / (x[n] - x[n - 1])) * dt)
        .filter(|&t| t > 0.5)
        .collect();
    assert!(crossings.len() >= 2, "{crossings:?}");
    let period = crossings[1] - crossings[0];
    let wn = 2.0 * std::f64::consts::PI * roll.frequency_hz;
    let damped = wn * (1.0 - roll.damping_ratio * roll.damping_ratio).sqrt();
    let want_period = 2.0 * std::f64::consts::PI / damped;
    println!("roll: period {period:.5} s, the mode's {want_period:.5} s");
    assert!(
        (period / want_period - 1.0).abs() < 0.01,
        "{period} against {want_period}"
    );
    // nothing but roll moves
    let heave = free_response(&d, [0.0, 0.0, 0.02, 0.0, 0.0, 0.0, 0.0], 0, 1.0, dt);
    assert!(
        heave.iter().all(|z| z.abs() < 1e-9),
        "{:?}",
        heave.iter().fold(0.0f64, |a, z| a.max(z.abs()))
    );
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

fn class_c(seed: u64, length_m: f64, dx: f64) -> RandomRoad {
    RandomRoad::iso('C', 2.0, length_m, dx, 2.83, seed).unwrap()
}

/// The symmetric vehicle with its pitch decoupled (`a = b`, `I_y = m_s a b`, equal axles) on
/// the default struts (as `adjust` leaves it), the quarter car of its front left corner, and a
/// class C road of `seed` at 50 km/h for `seconds`.
fn decoupled(
    seed: u64,
    seconds: f64,
    adjust: impl Fn(&mut FullData),
) -> (
    FullData,
    hydrostrut_vehicle::full::FullVehicle<hydrostrut::strut::Strut>,
    hydrostrut_vehicle::quarter_car::QuarterCar<hydrostrut::strut::Strut>,
    Drive,
) {
    let mut d = data();
    d.axles = [AxleParams::default(); 2];
    let b = &mut d.body;
    b.cg_to_front_axle_m = 0.5 * b.wheelbase_m;
    b.pitch_inertia_kg_m2 = b.sprung_mass_kg * b.cg_to_front_axle_m.powi(2);
    adjust(&mut d);
    let params = StrutConfig::full_layout()
        .strut_params_from(std::path::Path::new("."))
        .unwrap();
    let dt = 1e-3;
    let (full, _) = level_struts(&params, d, Leveling::ChargePressure, dt).unwrap();
    let corner =
        hydrostrut_vehicle::level::level(&params, d.corner_data(0), Leveling::ChargePressure)
            .unwrap();
    let (car, _) = corner.into_car(dt);
    let speed = 50.0 / 3.6;
    let road = Drive::new(Box::new(class_c(seed, speed * seconds + 10.0, 0.01)), speed).unwrap();
    (d, full, car, road)
}

#[test]
fn each_corner_of_a_symmetric_decoupled_body_is_the_quarter_car() {
    let seconds = 6.0;
    let (d, full, car, road) = decoupled(3, seconds, |_| {});
    let (speed, dt) = (road.speed_m_s(), full.dt_s);
    let lag = d.body.wheelbase_m / speed;
    let under = |t: f64| {
        let f = road.at(t);
        let r = if t >= lag {
            road.at(t - lag)
        } else {
            (0.0, 0.0)
        };
        [f, f, r, r]
    };
    let i = [0.6, 0.6];
    let (mut fs, _) = full.start([[0.0; 2]; 4], [i; 4], 0.5).unwrap();
    let (mut qs, _) = car.start([0.0; 2], i, 0.5).unwrap();
    let (mut zf, mut zq, mut af, mut aq, mut tf, mut tq) =
        (vec![], vec![], vec![], vec![], vec![], vec![]);
    let steps = (seconds / dt) as usize;
    for n in 0..steps {
        let t1 = (n + 1) as f64 * dt;
        let o = full.step(&mut fs, under(t1), [i; 4], 0.0, None).unwrap();
        let p = car.step(&mut qs, road.at(t1), i).unwrap();
        zf.push(o.body_point_m(&d, 0));
        zq.push(p.body[0]);
        af.push(o.q[0][3]);
        aq.push(p.wheel[0]);
        tf.push(o.corners[0].tyre.force_n);
        tq.push(p.tyre.force_n);
        // symmetric: no roll of body or axles
        assert!(
            o.q[0][2].abs() < 1e-12 && o.q[0][4].abs() < 1e-12,
            "roll at {t1}"
        );
    }
    let gap = |a: &[f64], b: &[f64]| {
        let diff: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
        rms(&diff) / rms(b)
    };
    let mean = tq.iter().sum::<f64>() / tq.len() as f64;
    let dyn_f: Vec<f64> = tf.iter().map(|x| x - mean).collect();
    let dyn_q: Vec<f64> = tq.iter().map(|x| x - mean).collect();
    let (body, axle, tyre) = (gap(&zf, &zq), gap(&af, &aq), gap(&dyn_f, &dyn_q));
    println!("front left against the quarter car: body {body:.2e}, axle {axle:.2e}, dynamic tyre load {tyre:.2e} (relative RMS)");
    assert!(
        body < 0.01 && axle < 0.01 && tyre < 0.01,
        "{body} {axle} {tyre}"
    );
    assert!(rms(&zq) > 1e-3, "the road moved the body: {}", rms(&zq));
}

/// Runs the four-strut vehicle over two independent class C tracks with a bump under the
/// left wheels: the energy balance and what the run measured.
fn rough_run(dt: f64) -> (hydrostrut_vehicle::energy::EnergyBalance, [f64; 4], f64) {
    let d = data();
    let params = StrutConfig::full_layout()
        .strut_params_from(std::path::Path::new("."))
        .unwrap();
    let (full, _) = level_struts(&params, d, Leveling::ChargePressure, dt).unwrap();
    let speed = 40.0 / 3.6;
    let seconds = 4.0;
    let length = speed * seconds + 10.0;
    let left = class_c(5, length, 0.01);
    let right = class_c(6, length, 0.01);
    let bump = hydrostrut_vehicle::road::Events::new(vec![hydrostrut_vehicle::road::Event {
        kind: hydrostrut_vehicle::road::EventKind::Bump,
        start_m: 15.0,
        height_m: 0.06,
        length_m: 0.8,
    }])
    .unwrap();
    let left: Box<dyn Profile> = Box::new(hydrostrut_vehicle::road::Sum(vec![
        Box::new(left),
        Box::new(bump),
    ]));
    let (l, r) = (
        Drive::new(left, speed).unwrap(),
        Drive::new(Box::new(right), speed).unwrap(),
    );
    let lag = d.body.wheelbase_m / speed;
    let at = |drive: &Drive, t: f64| {
        if t >= lag {
            drive.at(t - lag)
        } else {
            (0.0, 0.0)
        }
    };
    let under = |t: f64| [l.at(t), r.at(t), at(&l, t), at(&r, t)];
    let i = [[0.6, 0.6]; 4];
    let (mut s, o0) = full.start([[0.0; 2]; 4], i, 0.5).unwrap();
    let mut account = hydrostrut_vehicle::full::energy::FullEnergyAccount::new(&o0);
    let steps = (seconds / dt).round() as usize;
    let mut roll_max = 0.0f64;
    for n in 0..steps {
        let o = full
            .step(&mut s, under((n + 1) as f64 * dt), i, 0.0, None)
            .unwrap();
        account.push(&o);
        roll_max = roll_max.max(o.q[0][2].abs());
    }
    (account.balance(), account.per_strut_j(), roll_max)
}

#[test]
fn the_first_law_closes_over_a_rough_two_track_run_and_halving_the_step_agrees() {
    let (e, per, roll) = rough_run(1e-3);
    println!(
        "balance: road {:.2} J, strut {:.2} J ({per:.2?}), tyre {:.2} J, heat {:.3} J, stored change {:.2} J, gap {:.2e} of the turnover; peak roll {:.3} deg",
        e.road_work_j, e.strut_dissipated_j, e.tyre_dissipated_j, e.heat_j, e.stored_change_j,
        e.relative_gap(), roll.to_degrees()
    );
    assert!(e.relative_gap().abs() < 1e-3, "{e:?}");
    assert!(per.iter().all(|&x| x > 0.0));
    // the bump under the left wheels rolls the body
    assert!(roll.to_degrees() > 0.2, "{}", roll.to_degrees());
    let (h, per_h, roll_h) = rough_run(5e-4);
    println!(
        "halved: strut {:.3} J, peak roll {:.4} deg",
        h.strut_dissipated_j,
        roll_h.to_degrees()
    );
    assert!((h.strut_dissipated_j / e.strut_dissipated_j - 1.0).abs() < 0.01);
    for k in 0..4 {
        assert!(
            (per_h[k] / per[k] - 1.0).abs() < 0.01,
            "{k}: {} {}",
            per_h[k],
            per[k]
        );
    }
    assert!((roll_h / roll - 1.0).abs() < 0.01, "{roll_h} {roll}");
}

#[test]
fn a_full_run_under_skyhook_gives_each_corner_the_quarter_cars_metrics_when_decoupled() {
    use hydrostrut_vehicle::control::{ControlParams, ControllerKind};
    use hydrostrut_vehicle::run::RunOptions;
    let seconds = 8.0;
    // the driver sits over the front left strut
    let (d, full, car, road) = decoupled(9, seconds, |d| {
        d.body.driver_x_m = d.body.cg_to_front_axle_m;
        d.body.driver_y_m = 0.5 * d.axles[0].strut_spacing_m;
    });
    let speed = road.speed_m_s();
    let lag = d.body.wheelbase_m / speed;
    let under = |t: f64| {
        let f = road.at(t);
        let r = if t >= lag {
            road.at(t - lag)
        } else {
            (0.0, 0.0)
        };
        [f, f, r, r]
    };
    let control = ControlParams {
        kind: ControllerKind::Skyhook,
        ..ControlParams::default()
    };
    let opt = RunOptions {
        duration_s: seconds,
        settle_s: 0.5,
        metrics_from_s: 1.0,
    };
    let f = hydrostrut_vehicle::full::run::run(
        &full,
        |t, _, _| under(t),
        |_: &FullOutput| (0.0, None),
        control,
        hydrostrut_vehicle::full::config::FullConfig::default().signal(),
        opt,
        |_| true,
    )
    .unwrap();
    let q =
        hydrostrut_vehicle::run::run(&car, |t| road.at(t), control, None, opt, |_| true).unwrap();
    let (fm, qm) = (&f.corners[0], &q.metrics);
    let pairs = [
        (
            "weighted_rms_m_s2",
            fm.weighted_rms_m_s2,
            qm.weighted_rms_m_s2,
        ),
        (
            "driver seat W_k",
            f.driver.weighted_rms_m_s2,
            qm.weighted_rms_m_s2,
        ),
        ("vdv_m_s1_75", fm.vdv_m_s1_75, qm.vdv_m_s1_75),
        (
            "dynamic_tyre_load_ratio",
            fm.dynamic_tyre_load_ratio,
            qm.dynamic_tyre_load_ratio,
        ),
        ("travel_m.rms", fm.travel_m.rms, qm.travel_m.rms),
        (
            "strut_dissipated_j",
            fm.strut_dissipated_j,
            qm.strut_dissipated_j,
        ),
        (
            "current_cmd_1_a.mean",
            fm.current_cmd_1_a.mean,
            qm.current_cmd_1_a.mean,
        ),
    ];
    for (name, a, b) in pairs {
        println!("{name}: full {a:.6}, quarter car {b:.6}");
        assert!((a / b - 1.0).abs() < 0.01, "{name}: {a} against {b}");
    }
    assert_eq!(f.gains[0], q.gains);
    assert!(f.roll_rad.max.abs() < 1e-9, "{:?}", f.roll_rad);
    assert!(f.energy.relative_gap().abs() < 1e-3, "{:?}", f.energy);
}
