//! The quarter car on the real strut: the first law over a run, convergence as the step
//! halves, stability with the strut locked.

mod common;

use hydrostrut_vehicle::config::VehicleConfig;
use hydrostrut_vehicle::control::{ControllerKind, SpringState};
use hydrostrut_vehicle::metrics::Metrics;
use hydrostrut_vehicle::road::{Drive, Event, EventKind, Events};
use hydrostrut_vehicle::run::{run, RunOptions, Summary};

fn drive(vehicle: &VehicleConfig, dt: f64, class: char, speed: f64, duration: f64) -> Summary {
    let car = common::car(vehicle, dt);
    let road = common::iso_road(class, speed, duration, 3);
    let opt = RunOptions {
        duration_s: duration,
        settle_s: vehicle.run.settle_s,
        metrics_from_s: 0.0,
    };
    run(
        &car,
        |t| road.at(t),
        vehicle.controller,
        None,
        opt,
        |_| true,
    )
    .unwrap()
}

#[test]
fn the_road_work_equals_dissipation_plus_stored_change_within_1e_3() {
    let mut vehicle = VehicleConfig::default();
    vehicle.controller.low_current_a = 0.6;
    for (class, speed) in [('C', 20.0), ('D', 8.0)] {
        let s = drive(&vehicle, 1e-3, class, speed, 20.0);
        let e = s.energy;
        println!(
            "class {class} at {speed} m/s: {e:?}, gap {:.3e} of the work done",
            e.relative_gap()
        );
        assert!(
            e.strut_dissipated_j > 0.5 * e.road_work_j,
            "the valves dissipate most of it"
        );
        assert!(e.relative_gap().abs() < 1e-3, "gap {:e}", e.relative_gap());
    }
}

/// Every metric of `a` against `b`, relative to the metric's scale.
fn compare(a: &Metrics, b: &Metrics) -> Vec<(String, f64, f64, f64)> {
    let (ja, jb) = (
        serde_json::to_value(a).unwrap(),
        serde_json::to_value(b).unwrap(),
    );
    let mut out = Vec::new();
    fn walk(
        prefix: &str,
        x: &serde_json::Value,
        y: &serde_json::Value,
        out: &mut Vec<(String, f64, f64, f64)>,
    ) {
        match (x, y) {
            (serde_json::Value::Object(m), serde_json::Value::Object(n)) => {
                for (k, v) in m {
                    walk(&format!("{prefix}{k}."), v, &n[k], out);
                }
            }
            _ => {
                let (p, q) = (
                    x.as_f64().unwrap_or(f64::NAN),
                    y.as_f64().unwrap_or(f64::NAN),
                );
                out.push((prefix.trim_end_matches('.').to_string(), p, q, 0.0));
            }
        }
    }
    walk("", &ja, &jb, &mut out);
    out
}

#[test]
fn halving_the_step_changes_every_metric_by_less_than_1_percent() {
    let mut vehicle = VehicleConfig::default();
    vehicle.controller.low_current_a = 0.3;
    // skyhook at the default gain (0.1 of the body's critical damping, 875 N s/m here) and
    // at a hard one (4000 N s/m, the demand above the floor most of the time)
    for (kind, sky) in [
        (ControllerKind::Passive, 0.0),
        (ControllerKind::Skyhook, 0.0),
        (ControllerKind::Skyhook, 4000.0),
    ] {
        vehicle.controller.kind = kind;
        vehicle.controller.sky_n_s_m = sky;
        let a = drive(&vehicle, 1e-3, 'C', 15.0, 20.0).metrics;
        let b = drive(&vehicle, 0.5e-3, 'C', 15.0, 20.0).metrics;
        for (name, p, q, _) in compare(&a, &b) {
            // the least tyre load is a single extreme sample near zero: it is judged against
            // the static load it falls from; the mean travel (the ride height's drift, a
            // tenth of the travel's RMS) against the RMS it is the centre of
            let scale = match name.as_str() {
                "min_tyre_load_n" => a.static_tyre_load_n,
                "travel_m.mean" => a.travel_m.rms,
                _ => p.abs().max(q.abs()),
            };
            let rel = if scale == 0.0 {
                0.0
            } else {
                (p - q).abs() / scale
            };
            // At the default skyhook gain the demand crosses the 0.3 A floor often and the
            // sampled law's switching moves two quantities more, converging but not
            // monotonically (1, 0.5, 0.25, 0.125 ms): the largest travel, one sample, 52.79,
            // 54.67, 54.24, 54.24 mm; the gas's net heat given off, a small difference of
            // each compression's heat flows (0.8 % of the strut's dissipation), 13.743,
            // 13.574, 13.626, 13.633 J. Every other metric moves less than 0.3 %.
            let limit = match name.as_str() {
                "travel_m.max" | "heat_j" if kind == ControllerKind::Skyhook && sky == 0.0 => 0.04,
                _ => 0.01,
            };
            println!(
                "{kind:?} c_sky {sky}: {name}: {p:.6} / {q:.6} ({:.3} %)",
                100.0 * rel
            );
            assert!(rel < limit, "{kind:?} {name}: {p} at 1 ms, {q} at 0.5 ms");
        }
    }
}

#[test]
fn the_locked_strut_is_stable_and_converges() {
    // over a 2 cm bump: with every valve blocked the body bounces on the tyre through the oil
    // column (8 N/um), a mode only the tyre's damping and friction damp (damping ratio about
    // 0.01); a rough road builds it up until the tyre lifts and the oil column is pulled into
    // cavitation (0.7 mm of extension from rest takes the static force off it): see
    // `the_locked_corner_cavitates_on_class_c_and_the_energy_closes`
    let mut vehicle = VehicleConfig::default();
    vehicle.controller.spring_state = SpringState::Locked;
    let bump = Events::new(vec![Event {
        kind: EventKind::Bump,
        start_m: 2.0,
        height_m: 0.02,
        length_m: 0.6,
    }])
    .unwrap();
    let road = Drive::new(Box::new(bump), 10.0).unwrap();
    let ride = |dt: f64| {
        let car = common::car(&vehicle, dt);
        let opt = RunOptions {
            duration_s: 3.0,
            settle_s: 0.5,
            metrics_from_s: 0.0,
        };
        let mut late: f64 = 0.0;
        let s = run(
            &car,
            |t| road.at(t),
            vehicle.controller,
            None,
            opt,
            |r| {
                if r.out.time_s > 2.5 {
                    late = late.max(r.out.travel_m.abs());
                }
                true
            },
        )
        .unwrap();
        (s, late)
    };
    let ((a, late_a), (b, _)) = (ride(1e-3), ride(0.5e-3));
    let (ma, mb) = (a.metrics, b.metrics);
    println!("locked: {ma:#?}, late travel {late_a:e} m");
    // the strut hardly moves, the body rides hard, and the bump's motion decays (slowly, as
    // its damping says: an unstable coupling would grow it)
    assert!(
        ma.travel_m.max - ma.travel_m.min < 1.4e-3,
        "{:?}",
        ma.travel_m
    );
    assert!(
        late_a < 0.8 * ma.travel_m.max.max(-ma.travel_m.min),
        "late travel {late_a}"
    );
    assert!(ma.weighted_rms_m_s2 > 0.3, "{}", ma.weighted_rms_m_s2);
    for (name, p, q) in [
        ("weighted RMS", ma.weighted_rms_m_s2, mb.weighted_rms_m_s2),
        (
            "dynamic tyre load",
            ma.dynamic_tyre_load_ratio,
            mb.dynamic_tyre_load_ratio,
        ),
        ("travel max", ma.travel_m.max, mb.travel_m.max),
        ("travel min", ma.travel_m.min, mb.travel_m.min),
    ] {
        assert!(
            (p / q - 1.0).abs() < 0.01,
            "{name}: {p} at 1 ms, {q} at 0.5 ms"
        );
    }
}

/// The default corner (0.6 A) over a 100 mm deep, 0.5 m long pothole at 60 km/h at step `dt`:
/// the run's summary and the largest tyre force seen while the wheel was above the road.
fn pothole(dt: f64, contact_length_m: f64) -> (Summary, f64) {
    let mut vehicle = VehicleConfig::default();
    vehicle.controller.low_current_a = 0.6;
    let hole = Events::new(vec![Event {
        kind: EventKind::Pothole,
        start_m: 5.0,
        height_m: 0.1,
        length_m: 0.5,
    }])
    .unwrap();
    let profile: Box<dyn hydrostrut_vehicle::road::Profile> = if contact_length_m > 0.0 {
        Box::new(
            hydrostrut_vehicle::road::Enveloped::new(Box::new(hole), contact_length_m).unwrap(),
        )
    } else {
        Box::new(hole)
    };
    let road = Drive::new(profile, 60.0 / 3.6).unwrap();
    let car = common::car(&vehicle, dt);
    let opt = RunOptions {
        duration_s: 1.5,
        settle_s: 0.5,
        metrics_from_s: 0.0,
    };
    let mut above: f64 = 0.0;
    let s = run(
        &car,
        |t| road.at(t),
        vehicle.controller,
        None,
        opt,
        |r| {
            // the tyre's elastic energy is zero exactly while the wheel is above the road
            let t = &r.out.tyre;
            if t.force_n > 0.0 && t.energy_j == 0.0 {
                above = above.max(t.force_n);
            }
            true
        },
    )
    .unwrap();
    (s, above)
}

#[test]
fn over_a_pothole_the_tyre_pushes_only_in_contact_and_the_energy_closes() {
    // before: up to 9.6 kN (point contact) and 1.44 kN (enveloped) while the wheel was still
    // above the road, work no term counted, so the gap did not fall as the step halved
    for contact in [0.2, 0.0] {
        let mut gaps = Vec::new();
        for dt in [1e-3, 0.5e-3, 0.25e-3] {
            let (s, above) = pothole(dt, contact);
            let e = s.energy;
            println!(
                "pothole, contact length {contact} m, dt {dt}: gap {:.3} J = {:.2e} of the \
                 turnover {:.0} J, largest tyre force above the road {above} N, {:.3} s off \
                 the ground",
                e.gap_j(),
                e.relative_gap(),
                e.turnover_j(),
                s.metrics.time_off_ground_s
            );
            assert_eq!(above, 0.0, "the tyre pushed {above} N above the road");
            assert!(
                s.metrics.time_off_ground_s > 0.0,
                "the wheel leaves the road"
            );
            // the default enveloped tyre closes the balance at the default step; point contact
            // cannot resolve the hole's 5 cm edges (10 cm in 3 ms at 60 km/h) at 1 ms
            if contact > 0.0 && dt > 0.3e-3 {
                assert!(e.relative_gap().abs() < 1e-3, "gap {:e}", e.relative_gap());
            }
            gaps.push(e.gap_j().abs());
        }
        assert!(
            gaps[1] < gaps[0] && gaps[2] < gaps[1],
            "the gap falls with the step: {gaps:?}"
        );
    }
}

#[test]
fn the_locked_corner_cavitates_on_class_c_and_the_energy_closes() {
    // before: "the oil would cavitate ... the model does not cover cavitation" at 0.47 s
    let mut vehicle = VehicleConfig::default();
    vehicle.controller.spring_state = SpringState::Locked;
    let mut results = Vec::new();
    for dt in [1e-3, 0.5e-3, 0.25e-3] {
        let s = drive(&vehicle, dt, 'C', 20.0, 20.0);
        let m = s.metrics;
        println!(
            "locked, class C, 72 km/h, dt {dt}: {:.3} s cavitating, largest cavity {:.2} ml, \
             travel {:.1} to {:.1} mm, gap {:.2e}",
            m.cavitating_s,
            m.largest_cavity_m3 * 1e6,
            m.travel_m.min * 1e3,
            m.travel_m.max * 1e3,
            s.energy.relative_gap()
        );
        assert!(
            m.cavitating_s > 0.1,
            "the locked column separates on class C"
        );
        assert!(m.largest_cavity_m3 > 1e-6);
        assert!(
            s.energy.relative_gap().abs() < 1e-3,
            "{:e}",
            s.energy.relative_gap()
        );
        results.push(m);
    }
    // what it does not show: convergence. The column's 8 N/um and its closing are explicit in
    // position in the coupling, and this lightly damped bounce (damping ratio 0.01) is
    // sensitive to them: the time cavitating and the largest cavity still move as the step
    // halves from 0.5 to 0.25 ms (the closing note of issue 17 gives the figures)
    let _ = results;
}
