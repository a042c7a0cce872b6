//! The full vehicle driven, not held: the tyres' longitudinal forces move it, a speed-holding
//! driver asks for them.
//!
//! - Straight-line braking at a steady 3 m/s2: the front tyres gain `m a_x h_G / L` (the
//!   whole vehicle's moment balance, within 2 %), the body pitches nose down, the first law
//!   closes within 1e-3 of the turnover, and halving the step moves the measures by under 1 %.
//! - A full brake application: the mean deceleration stays below the tyres' peak friction
//!   (the demand beyond it is a physical limit), the vehicle stops in the distance its mean
//!   deceleration gives and never reverses.
//! - A driven run at a constant target is the held run: the ride on class C at 50 km/h within
//!   1 % (the road now read by distance), the lane change at 60 km/h within 3 % of its peak roll
//!   with the speed held within 3 %.
//!
//! `cargo test --release -p hydrostrut-vehicle --test full_driven -- --nocapture` prints the
//! figures.

use hydrostrut::config::StrutConfig;
use hydrostrut_vehicle::full::config::FullConfig;
use hydrostrut_vehicle::full::longitudinal::SpeedPlan;
use hydrostrut_vehicle::full::run::FullSummary;
use hydrostrut_vehicle::full::scenario::FullScenario;
use hydrostrut_vehicle::full::FullOutput;
use hydrostrut_vehicle::road::spec::Base;
use hydrostrut_vehicle::scenario::Course;

fn scenario(
    dt: f64,
    base: Base,
    speed_m_s: f64,
    duration_s: f64,
    manoeuvre: &str,
    plan: Option<SpeedPlan>,
) -> FullScenario {
    let mut v = FullConfig::default();
    v.run.dt_s = dt;
    v.drive.max_brake_m_s2 = 50.0;
    let course = Course {
        base,
        events: Vec::new(),
        speed_m_s,
        duration_s,
    };
    let mut s = FullScenario::driving(
        v,
        StrutConfig::full_layout(),
        course,
        [Vec::new(), Vec::new()],
        manoeuvre,
    )
    .unwrap();
    s.speed = plan;
    s
}

fn run(s: &FullScenario, mut each: impl FnMut(&FullOutput)) -> FullSummary {
    let params = s
        .strut
        .strut_params_from(std::path::Path::new("."))
        .unwrap();
    s.build(&params)
        .unwrap()
        .run(|o| {
            each(o);
            true
        })
        .unwrap()
}

/// What the steady part of a braking run measures.
#[derive(Debug, Default)]
struct Braking {
    deceleration_m_s2: f64,
    front_gain_n: f64,
    pitch_rad: f64,
    samples: f64,
    static_front_n: f64,
    speed_min_m_s: f64,
}

fn braking(dt: f64) -> (Braking, FullSummary, f64) {
    // 20 m/s held for 1 s, then 3 m/s2 down to 5 m/s at 6 s, held to 8 s
    let plan = SpeedPlan::new(vec![(0.0, 20.0), (1.0, 20.0), (6.0, 5.0)], "test").unwrap();
    let s = scenario(dt, Base::Flat, 20.0, 8.0, "none", Some(plan));
    let mut b = Braking {
        speed_min_m_s: f64::INFINITY,
        ..Default::default()
    };
    let mut first = true;
    let summary = run(&s, |o| {
        let front = o.corners[0].tyre.force_n + o.corners[1].tyre.force_n;
        if first {
            b.static_front_n = front;
            first = false;
        }
        let l = &o.lateral;
        b.speed_min_m_s = b.speed_min_m_s.min(l.u_m_s);
        if (3.5..=5.5).contains(&o.time_s) {
            b.deceleration_m_s2 -= l.ud_m_s2;
            b.front_gain_n += front - b.static_front_n;
            b.pitch_rad += o.q[0][1];
            b.samples += 1.0;
        }
    });
    b.deceleration_m_s2 /= b.samples;
    b.front_gain_n /= b.samples;
    b.pitch_rad /= b.samples;
    let d = s.vehicle.data();
    let want = d.total_mass_kg() * b.deceleration_m_s2 * d.mass_moment_kg_m()
        / d.total_mass_kg()
        / d.body.wheelbase_m;
    (b, summary, want)
}

#[test]
fn steady_braking_moves_the_load_forward_by_the_vehicles_moment_balance() {
    let (b, summary, want) = braking(1e-3);
    let (h, _, _) = braking(5e-4);
    println!(
        "braking: {:.4} m/s2, front gain {:.1} N (analytic {want:.1} N), pitch {:.5} rad; halved step {:.4} m/s2, {:.1} N, {:.5} rad; energy gap {:.2e}",
        b.deceleration_m_s2,
        b.front_gain_n,
        b.pitch_rad,
        h.deceleration_m_s2,
        h.front_gain_n,
        h.pitch_rad,
        summary.energy.relative_gap()
    );
    assert!(
        (b.deceleration_m_s2 - 3.0).abs() < 0.02 * 3.0,
        "the driver brakes at {} m/s2 for 3",
        b.deceleration_m_s2
    );
    assert!(
        (b.front_gain_n - want).abs() < 0.02 * want,
        "front gain {} N against {want} N",
        b.front_gain_n
    );
    assert!(
        b.pitch_rad > 1e-3,
        "nose down under braking: {}",
        b.pitch_rad
    );
    assert!(
        summary.energy.relative_gap().abs() < 1e-3,
        "{:?}",
        summary.energy
    );
    for (x, y, what) in [
        (b.deceleration_m_s2, h.deceleration_m_s2, "deceleration"),
        (b.front_gain_n, h.front_gain_n, "front gain"),
        (b.pitch_rad, h.pitch_rad, "pitch"),
    ] {
        assert!((x - y).abs() < 0.01 * y.abs(), "{what}: {x} against {y}");
    }
}

#[test]
fn a_full_brake_application_stops_within_the_tyres_grip_and_never_reverses() {
    let plan = SpeedPlan::new(vec![(0.0, 20.0), (1.0, 20.0), (1.001, 0.0)], "test").unwrap();
    let mut s = scenario(1e-3, Base::Flat, 20.0, 6.0, "none", Some(plan));
    // a driver who brakes as hard as asked until the last few centimetres a second
    s.vehicle.drive.speed_time_constant_s = 0.005;
    let mu = s.vehicle.magic_formula.pdx1;
    let (mut peak, mut stop_at, mut x_brake, mut x_stop) = (0.0f64, None, 0.0, 0.0);
    let mut least = f64::INFINITY;
    let summary = run(&s, |o| {
        let l = &o.lateral;
        peak = peak.max(-l.ud_m_s2);
        least = least.min(l.u_m_s);
        if o.time_s <= 1.0 {
            x_brake = l.distance_m;
        }
        if stop_at.is_none() && o.time_s > 1.0 && l.u_m_s <= 0.01 {
            stop_at = Some(o.time_s);
            x_stop = l.distance_m;
        }
    });
    let t_stop = stop_at.expect("the vehicle stops") - 1.0;
    let distance = x_stop - x_brake;
    let mean = 20.0 / t_stop;
    let g = s.vehicle.body.gravity_m_s2;
    println!(
        "full brake: stops in {t_stop:.3} s over {distance:.2} m, mean {mean:.3} m/s2 ({:.3} g), peak {peak:.3} m/s2; friction {mu}",
        mean / g
    );
    assert!(least >= 0.0, "the speed went to {least}");
    // over the stop the tyres give at most their peak friction on the weight (the bouncing
    // body loads them beyond it for moments: the peak deceleration is printed, not bounded)
    assert!(mean <= mu * g, "{mean} m/s2 beyond the grip {}", mu * g);
    assert!(mean > 0.75 * mu * g, "{mean} m/s2: the brakes hardly bit");
    // u^2 / (2 a) with the mean deceleration: a constant one gives it exactly
    let want = 20.0 * 20.0 / (2.0 * mean);
    assert!(
        (distance - want).abs() < 0.05 * want,
        "{distance} m against {want} m"
    );
    assert!(summary.energy.relative_gap().abs() < 1e-3);
}

#[test]
fn a_driven_run_at_a_constant_target_is_the_held_run() {
    let u = 50.0 / 3.6;
    let ride = |plan| {
        let s = scenario(
            1e-3,
            Base::Iso {
                class: 'C',
                seed: 5,
            },
            u,
            8.0,
            "none",
            plan,
        );
        run(&s, |_| {})
    };
    let held = ride(None);
    let driven = ride(Some(SpeedPlan::constant(u).unwrap()));
    let (a, b) = (
        held.driver.weighted_rms_m_s2,
        driven.driver.weighted_rms_m_s2,
    );
    println!("ride class C 50 km/h: driver W_k held {a:.4}, driven {b:.4} m/s2");
    assert!((a - b).abs() < 0.01 * a, "{a} against {b}");
    let u = 60.0 / 3.6;
    let lane = |plan| {
        let s = scenario(1e-3, Base::Flat, u, 8.0, "dlc", plan);
        let mut least = f64::INFINITY;
        let summary = run(&s, |o| least = least.min(o.lateral.u_m_s));
        (summary.roll_rad.max.max(-summary.roll_rad.min), least)
    };
    let (held, _) = lane(None);
    let (driven, least) = lane(Some(SpeedPlan::constant(u).unwrap()));
    println!(
        "lane change 60 km/h: peak roll held {held:.5}, driven {driven:.5} rad; least speed {:.2} km/h",
        least * 3.6
    );
    assert!(
        (held - driven).abs() < 0.03 * held,
        "{held} against {driven}"
    );
    assert!(least > 0.97 * u, "the speed fell to {least} m/s");
}
