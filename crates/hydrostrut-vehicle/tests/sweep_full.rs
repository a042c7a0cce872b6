//! The sweep engine on the full vehicle: one study sweeps ride and handling together. A row
//! is the full vehicle's own run of the same settings, bit for bit; the manoeuvre is a column
//! and a dimension of the runs; what cannot be swept is refused before any run with a message
//! that names it; and a seeded fuzz of full-vehicle specs never panics.

use hydrostrut::input::road::SplitMix64;
use hydrostrut_vehicle::full::config::FullConfig;
use hydrostrut_vehicle::full::manoeuvre::steer::ManoeuvreSpec;
use hydrostrut_vehicle::full::scenario::FullScenario;
use hydrostrut_vehicle::road::spec::Base;
use hydrostrut_vehicle::scenario::Course;
use hydrostrut_vehicle::sweep::columns::values;
use hydrostrut_vehicle::sweep::load::load;
use hydrostrut_vehicle::sweep::{spec, Sweep};
use std::panic::{catch_unwind, AssertUnwindSafe};

const SPEC: &str = r#"model = "full"
metrics = ["driver.weighted_rms_m_s2", "roll_rad.max", "handling.load_transfer_ratio_max.0", "manoeuvre.lane_change.cones_hit", "corners.3.travel_m.rms"]
[run]
duration_s = 3.0
roads = ["iso:C"]
speeds_kmh = [60.0]
seeds = [3]
manoeuvres = ["none", "dlc"]
controllers = ["passive", "modal_skyhook"]
events = ["left:bump:20,0.04,0.5"]
[[factor]]
name = "body.sprung_mass_kg"
values = [1800.0, 2200.0]
[[factor]]
name = "accumulators.total_volume_m3"
values = [0.4e-3]
"#;

fn sweep(text: &str) -> Result<Sweep, String> {
    let s = spec::parse(text, "spec.toml")?;
    let strut = hydrostrut::config::StrutConfig::full_layout();
    let data = hydrostrut::io::load_data(&strut, std::path::Path::new(".")).unwrap();
    Sweep::new(s, FullConfig::default(), strut, data)
}

#[test]
fn a_row_is_the_full_vehicles_own_run_of_the_same_settings() {
    let sw = sweep(SPEC).unwrap();
    // 2 designs x 2 manoeuvres x 2 controllers, the controller fastest, then the manoeuvre
    assert_eq!(sw.len(), 8);
    let cols = sw.columns();
    let at = |c: &str| cols.iter().position(|x| x == c).unwrap();
    assert!(at("seed") + 1 == at("manoeuvre") && at("manoeuvre") + 1 == at("controller"));
    let row = sw.run(7);
    assert_eq!(
        (
            row.design,
            row.manoeuvre.as_deref(),
            row.controller.as_str()
        ),
        (1, Some("dlc"), "modal_skyhook")
    );
    assert!(row.error.is_none(), "{:?}", row.error);
    assert_eq!(row.cells().len(), cols.len());
    // the same run by hand
    let mut v = FullConfig::default();
    v.body.sprung_mass_kg = 2200.0;
    v.controller.kind = hydrostrut_vehicle::control::ControllerKind::ModalSkyhook;
    let mut strut = hydrostrut::config::StrutConfig::full_layout();
    let a2 = strut.accumulator_2.as_mut().unwrap();
    let (v1, v2) = (strut.accumulator_1.charge_volume_m3, a2.charge_volume_m3);
    a2.charge_volume_m3 = 0.4e-3 * v2 / (v1 + v2);
    strut.accumulator_1.charge_volume_m3 = 0.4e-3 * v1 / (v1 + v2);
    let params = strut.strut_params_from(std::path::Path::new(".")).unwrap();
    let u = 60.0 / 3.6;
    let spec = ManoeuvreSpec {
        name: "dlc".into(),
        ..Default::default()
    };
    let (both, sides) =
        hydrostrut_vehicle::road::spec::split_track_events(&["left:bump:20,0.04,0.5".into()])
            .unwrap();
    let s = FullScenario {
        vehicle: v,
        strut,
        course: Course {
            base: Base::Iso {
                class: 'C',
                seed: 3,
            },
            events: both,
            speed_m_s: u,
            duration_s: 3.0,
        },
        manoeuvre: spec.build(v.body.width_m, u).unwrap(),
        track_events: sides,
        speed: None,
    }
    .build(&params)
    .unwrap()
    .run(|_| true)
    .unwrap();
    let all = values(&serde_json::to_value(&s).unwrap());
    for (name, m) in sw.metric_names().iter().zip(&row.metrics) {
        let want = all.iter().find(|(n, _)| n == name).unwrap().1;
        assert_eq!(m.to_bits(), want.to_bits(), "{name}: {m} against {want}");
    }
    // a straight run has no lane change: its cones are NaN (an empty cell), the rest is there
    let straight = sw.run(5);
    assert_eq!(straight.manoeuvre.as_deref(), Some("none"));
    let cones = sw
        .metric_names()
        .iter()
        .position(|n| n == "manoeuvre.lane_change.cones_hit")
        .unwrap();
    for (k, m) in straight.metrics.iter().enumerate() {
        assert_eq!(m.is_nan(), k == cones, "{}", sw.metric_names()[k]);
    }
    // the heavier body rolls further in the lane change
    assert!(sw.run(6).metrics[1] > sw.run(2).metrics[1]);
}

#[test]
fn what_a_full_vehicle_sweep_cannot_run_is_refused_by_name() {
    for (edit, says) in [
        (
            (
                "manoeuvres = [\"none\", \"dlc\"]",
                "manoeuvres = [\"steer-file\"]",
            ),
            "steer-file",
        ),
        (
            ("manoeuvres = [\"none\", \"dlc\"]", "manoeuvres = []"),
            "one at least",
        ),
        (
            (
                "manoeuvres = [\"none\", \"dlc\"]",
                "manoeuvres = [\"dlc\", \"dlc\"]",
            ),
            "twice",
        ),
        (
            (
                "manoeuvres = [\"none\", \"dlc\"]",
                "manoeuvres = [\"slalom\"]",
            ),
            "slalom",
        ),
        (
            ("body.sprung_mass_kg", "corner.sprung_mass_kg"),
            "corner.sprung_mass_kg",
        ),
        (
            ("\"roll_rad.max\"", "\"weighted_rms_m_s2\""),
            "weighted_rms_m_s2",
        ),
        (("left:bump", "middle:bump"), "middle"),
        (("model = \"full\"", "model = \"quarter\""), "model"),
        (
            ("values = [1800.0, 2200.0]", "values = [1800.0, -5.0]"),
            "sprung_mass_kg",
        ),
    ] {
        let text = SPEC.replace(edit.0, edit.1);
        assert_ne!(text, SPEC, "{edit:?}");
        let e = match sweep(&text) {
            Err(e) => e,
            // a value out of bounds is a failed row, with the reason
            Ok(sw) => (0..sw.len())
                .filter_map(|i| sw.run(i).error)
                .next()
                .unwrap_or_else(|| panic!("{edit:?} ran")),
        };
        assert!(e.contains(says), "{edit:?}: {e}");
    }
    // the quarter car is not steered
    let s = spec::parse(
        "[run]\nduration_s = 1.0\nroads = [\"flat\"]\nspeeds_kmh = [36.0]\nmanoeuvres = [\"dlc\"]\n",
        "q.toml",
    )
    .unwrap();
    let strut = hydrostrut::config::StrutConfig::full_layout();
    let data = hydrostrut::io::load_data(&strut, std::path::Path::new(".")).unwrap();
    let e = Sweep::new(
        s,
        hydrostrut_vehicle::config::VehicleConfig::default(),
        strut,
        data,
    )
    .unwrap_err();
    assert!(e.contains("quarter car is not steered"), "{e}");
}

#[test]
fn mutated_full_vehicle_specs_are_refused_or_run_never_panic() {
    let dir = std::env::temp_dir().join(format!("hydrostrut-fuzz-full-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = SPEC
        .replace("duration_s = 3.0", "duration_s = 0.05")
        .replace(
            "metrics = [\"driver.weighted_rms_m_s2\", \"roll_rad.max\", \"handling.load_transfer_ratio_max.0\", \"manoeuvre.lane_change.cones_hit\", \"corners.3.travel_m.rms\"]",
            "metrics = [\"driver.weighted_rms_m_s2\", \"roll_rad.max\", \"corners.3.travel_m.rms\"]",
        );
    // hostile values, and plausible ones a user types (so that many mutants run)
    let hostile = [
        "0",
        "-1",
        "1e308",
        "nan",
        "inf",
        "\"x\"",
        "[]",
        "1e-9",
        "\"full\"",
        "[\"circle\"]",
        "[\"step-steer\", \"none\"]",
        "[\"right:pothole:0.1,0.1,0.3\"]",
        "[\"left:step:0.01,0.2,0.3\", \"bump:0.02,0.3,0.1\"]",
        "[\"switch\", \"skyhook_on_off\"]",
        "[\"flat\"]",
        "[\"iso:H\"]",
        "[1.0, 500.0, 1e5]",
        "[0.0, 1e-7]",
        "[120.0]",
        "0.03",
    ];
    let typed: [(&str, &[&str]); 10] = [
        ("duration_s", &["0.02", "1e-9", "0", "1e9"]),
        (
            "roads",
            &[
                "[\"flat\"]",
                "[\"iso:H\"]",
                "[\"iso:Q\"]",
                "[\"profile:none.csv\"]",
            ],
        ),
        ("speeds_kmh", &["[120.0]", "[0.0]", "[1e9]", "[5.0, 200.0]"]),
        ("seeds", &["[0]", "[18446744073709551615]"]),
        (
            "manoeuvres",
            &[
                "[\"circle\"]",
                "[\"step-steer\", \"none\"]",
                "[\"steer-file\"]",
            ],
        ),
        (
            "controllers",
            &[
                "[\"switch\", \"skyhook_on_off\"]",
                "[\"fail_safe\"]",
                "[\"hybrid\"]",
            ],
        ),
        (
            "events",
            &[
                "[\"right:pothole:0.1,0.1,0.3\"]",
                "[\"left:step:0.01,0.2,0.3\", \"bump:0.02,0.3,0.1\"]",
                "[\"up:bump:1,1,1\"]",
            ],
        ),
        (
            "values",
            &["[1.0, 500.0, 1e5]", "[0.0, 1e-7]", "[1e308]", "[0.3]"],
        ),
        (
            "name",
            &[
                "\"controller.roll_sky_zeta\"",
                "\"front_axle.track_m\"",
                "\"valve_1.max_current_a\"",
                "\"run.dt_s\"",
                "\"magic_formula.pdy1\"",
            ],
        ),
        (
            "metrics",
            &[
                "[\"nope\"]",
                "[\"driver_seat.vector_sum_m_s2\", \"handling.two_wheel_lift_s\"]",
            ],
        ),
    ];
    std::fs::write(dir.join("s.toml"), &base).unwrap();
    let (whole, _) = load(&dir.join("s.toml")).expect("the unmutated spec loads");
    assert!(whole.run(0).error.is_none());
    let mut rng = SplitMix64::new(20261217);
    let (mut refused, mut ran, mut panics) = (0, 0, Vec::new());
    for case in 0..400 {
        let mut lines: Vec<String> = base.lines().map(String::from).collect();
        for _ in 0..1 + (rng.next_f64() * 1.5) as usize {
            let k = ((rng.next_f64() * lines.len() as f64) as usize).min(lines.len() - 1);
            if let Some((key, _)) = lines[k].clone().split_once(" = ") {
                // half the time a value of the key's own kind, else anything
                let own = typed
                    .iter()
                    .find(|(k, _)| *k == key)
                    .map_or(&[][..], |(_, v)| *v);
                let from: &[&str] = if rng.next_f64() < 0.5 && !own.is_empty() {
                    own
                } else {
                    &hostile
                };
                let h = from[((rng.next_f64() * from.len() as f64) as usize).min(from.len() - 1)];
                lines[k] = format!("{key} = {h}");
            } else {
                lines.remove(k);
            }
        }
        let text = lines.join("\n") + "\n";
        std::fs::write(dir.join("s.toml"), &text).unwrap();
        let pick = rng.next_f64();
        let outcome = catch_unwind(AssertUnwindSafe(|| match load(&dir.join("s.toml")) {
            Err(e) => {
                assert!(!e.trim().is_empty());
                (1, 0)
            }
            Ok((sw, _)) => {
                if sw.steps_per_run() > 200 || sw.len() > 1000 {
                    return (0, 0);
                }
                let i = ((pick * sw.len() as f64) as usize).min(sw.len() - 1);
                let row = sw.run(i);
                match &row.error {
                    None => {
                        // what a run may not have: another manoeuvre's part, the modal law's
                        // gains under another law, gains no ratio needed, the side work of a
                        // straight run (left out at zero)
                        let optional = [
                            "manoeuvre.",
                            "modal_gains.",
                            "gains.",
                            "energy.side_work_j",
                            "energy.link_dissipated_j",
                        ];
                        for (n, m) in sw.metric_names().iter().zip(&row.metrics) {
                            assert!(
                                m.is_finite() || optional.iter().any(|o| n.starts_with(o)),
                                "{n} = {m} in an ok row"
                            );
                        }
                    }
                    Some(e) => assert!(!e.trim().is_empty()),
                }
                (0, 1)
            }
        }));
        match outcome {
            Ok((r, n)) => {
                refused += r;
                ran += n;
            }
            Err(_) => {
                if panics.is_empty() {
                    eprintln!("case {case} panicked:\n{text}");
                }
                panics.push(case)
            }
        }
    }
    std::fs::remove_dir_all(&dir).ok();
    eprintln!(
        "full-vehicle sweep fuzz: 400 cases, {refused} refused, {ran} ran, {} panics",
        panics.len()
    );
    assert!(panics.is_empty(), "{panics:?}");
    assert!(refused > 100 && ran > 60, "{refused} {ran}");
}
