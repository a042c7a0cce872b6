//! The vehicle-level law: skyhook on the body's heave, pitch and roll through the four
//! struts' valves, on the default 4S4CVD full vehicle. Its gains are what its definition
//! gives from the corners' rates; in the lane change it damps the roll rate below the soft
//! passive setting's while keeping the ride comfort the hardest current loses; over a bump
//! under both front wheels it damps the pitch; the first law closes and halving the step
//! agrees.

use hydrostrut_vehicle::control::{ControllerKind, SpringState};
use hydrostrut_vehicle::full::config::FullConfig;
use hydrostrut_vehicle::full::run::FullSummary;
use hydrostrut_vehicle::full::scenario::FullScenario;
use hydrostrut_vehicle::road::spec::{parse_event, Base};
use hydrostrut_vehicle::scenario::Course;

fn run(
    set: impl Fn(&mut FullConfig),
    manoeuvre: &str,
    road: &str,
    events: &str,
    speed_m_s: f64,
    duration_s: f64,
    dt: f64,
) -> FullSummary {
    let strut = hydrostrut::config::StrutConfig::full_layout();
    let params = strut.strut_params_from(std::path::Path::new(".")).unwrap();
    let mut v = FullConfig::default();
    v.run.dt_s = dt;
    set(&mut v);
    let course = Course {
        base: Base::parse(road).unwrap(),
        events: events
            .split(';')
            .filter(|e| !e.is_empty())
            .map(|e| parse_event(e).unwrap())
            .collect(),
        speed_m_s,
        duration_s,
    };
    let scenario = FullScenario::driving(v, strut, course, Default::default(), manoeuvre).unwrap();
    scenario.build(&params).unwrap().run(|_| true).unwrap()
}

fn modal(v: &mut FullConfig) {
    v.controller.kind = ControllerKind::ModalSkyhook;
}

fn peak(s: &hydrostrut_vehicle::stats::Stats) -> f64 {
    s.max.max(-s.min)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn the_modal_gains_are_their_definitions_on_the_corners_rates() {
    let s = run(modal, "none", "flat", "", 10.0, 0.2, 1e-3);
    let g = s.modal_gains.expect("the modal law reports its gains");
    let d = FullConfig::default().data();
    let c = FullConfig::default().controller;
    let k: Vec<f64> = s
        .gains
        .iter()
        .map(|g| g.suspension_rate_n_m.unwrap())
        .collect();
    let k_phi: f64 = (0..4).map(|i| k[i] * d.strut_y_m(i).powi(2)).sum();
    let k_theta: f64 = (0..4).map(|i| k[i] * d.axle_x_m(i / 2).powi(2)).sum();
    let hp = d.roll_arm_m();
    let i_phi = d.body.roll_inertia_kg_m2 + d.body.sprung_mass_kg * hp * hp;
    let expect = [
        s.gains.iter().map(|g| g.sky_n_s_m).sum::<f64>(),
        2.0 * c.pitch_sky_zeta * (k_theta * d.body.pitch_inertia_kg_m2).sqrt(),
        2.0 * c.roll_sky_zeta * (k_phi * i_phi).sqrt(),
    ];
    for (got, want) in [g.heave_n_s_m, g.pitch_n_m_s_rad, g.roll_n_m_s_rad]
        .into_iter()
        .zip(expect)
    {
        assert!(rel(got, want) < 1e-12 && want > 0.0, "{got} against {want}");
    }
    assert!(rel(g.roll_stiffness_n_m_rad.unwrap(), k_phi) < 1e-12);
    // every corner carries the same share at rest here: c_z is four corner gains
    assert!(rel(g.heave_n_s_m, 4.0 * s.gains[0].sky_n_s_m) < 1e-9);
}

#[test]
fn in_the_lane_change_it_damps_the_roll_rate_and_keeps_the_ride() {
    let u = 60.0 / 3.6;
    let passive = run(|_| {}, "dlc", "iso:C", "", u, 9.0, 1e-3);
    let hardest = run(
        |v| v.controller.low_current_a = 1.2,
        "dlc",
        "iso:C",
        "",
        u,
        9.0,
        1e-3,
    );
    let roll = |zeta: f64, dt: f64| {
        run(
            move |v| {
                modal(v);
                v.controller.roll_sky_zeta = zeta;
            },
            "dlc",
            "iso:C",
            "",
            u,
            9.0,
            dt,
        )
    };
    let (sky, sky_h) = (roll(1.0, 1e-3), roll(1.0, 5e-4));
    for s in [&passive, &hardest, &sky, &sky_h] {
        let lc = s.manoeuvre.lane_change.as_ref().unwrap();
        assert!(lc.completed && lc.cones == 18, "{lc:?}");
        assert!(s.energy.relative_gap().abs() < 1e-4, "{:?}", s.energy);
    }
    let rate = |s: &FullSummary| s.roll_rate_rad_s.rms;
    let comfort = |s: &FullSummary| s.driver.weighted_rms_m_s2;
    println!(
        "lane change at 60 km/h on class C, soft spring: roll rate RMS passive 0 A {:.4}, 1.2 A {:.4}, modal skyhook (roll 1.0) {:.4} (halved step {:.4}) rad/s; peak roll {:.2} / {:.2} / {:.2} deg; driver W_k {:.3} / {:.3} / {:.3} m/s2",
        rate(&passive),
        rate(&hardest),
        rate(&sky),
        rate(&sky_h),
        peak(&passive.roll_rad).to_degrees(),
        peak(&hardest.roll_rad).to_degrees(),
        peak(&sky.roll_rad).to_degrees(),
        comfort(&passive),
        comfort(&hardest),
        comfort(&sky)
    );
    assert!(rate(&sky) < 0.92 * rate(&passive));
    assert!(peak(&sky.roll_rad) < peak(&passive.roll_rad));
    // the law damps the body where it moves and leaves the valves soft where it does not: the
    // ride stays near the soft setting's, well below the hardest current's
    assert!(comfort(&sky) < 1.05 * comfort(&passive));
    assert!(comfort(&sky) < 0.9 * comfort(&hardest));
    assert!(rel(rate(&sky), rate(&sky_h)) < 0.01);
    assert!(rel(peak(&sky.roll_rad), peak(&sky_h.roll_rad)) < 0.01);
    // the soft spring's roll is the spring's, not the damping's: no damping law makes it the
    // stiff spring's
    let stiff = run(
        |v| v.controller.spring_state = SpringState::Accumulator1,
        "dlc",
        "iso:C",
        "",
        u,
        9.0,
        1e-3,
    );
    assert!(peak(&stiff.roll_rad) < 0.5 * peak(&sky.roll_rad));
}

#[test]
fn over_a_bump_under_both_front_wheels_it_damps_the_pitch() {
    // 50 mm, 0.5 m long, at 10 m/s: the front axle is kicked and the body pitches
    let bump = "bump:5,0.05,0.5";
    let passive = run(|_| {}, "none", "flat", bump, 10.0, 4.0, 1e-3);
    let sky = |dt: f64| {
        run(
            |v| {
                modal(v);
                v.controller.pitch_sky_zeta = 0.5;
            },
            "none",
            "flat",
            bump,
            10.0,
            4.0,
            dt,
        )
    };
    let (a, b) = (sky(1e-3), sky(5e-4));
    for s in [&passive, &a, &b] {
        assert!(s.energy.relative_gap().abs() < 1e-4, "{:?}", s.energy);
    }
    let pitch = |s: &FullSummary| s.pitch_rate_rad_s.rms;
    println!(
        "bump under both front wheels at 10 m/s: pitch rate RMS passive 0 A {:.4}, modal skyhook (pitch 0.5) {:.4} (halved step {:.4}) rad/s; peak pitch {:.3} / {:.3} deg",
        pitch(&passive),
        pitch(&a),
        pitch(&b),
        peak(&passive.pitch_rad).to_degrees(),
        peak(&a.pitch_rad).to_degrees()
    );
    assert!(pitch(&a) < 0.9 * pitch(&passive));
    // the tracked force switches between the current limits wherever the demand and the
    // strut's velocity disagree in sign, so a run moves with perturbations of its switching
    // instants (1e-10 in the Newton solve's end point moved this RMS by 1 %): 2 %
    assert!(rel(pitch(&a), pitch(&b)) < 0.02);
    // a symmetric bump does not roll the body, whatever the law
    assert!(peak(&a.roll_rad) < 1e-6, "{:?}", a.roll_rad);
}
