//! `hydrostrut vehicle`: the printed configuration reads back, a run writes its history,
//! metrics and plots, the sweep its table, and bad input is named with a non-zero exit.

mod common;

use common::{stderr, stdout, Dir};

fn metrics(d: &Dir, out: &str) -> serde_json::Value {
    serde_json::from_str(&d.read(&format!("{out}/metrics.json"))).unwrap()
}

/// The last row's value of `column` in the CSV `path`.
fn last_value(d: &Dir, path: &str, column: &str) -> f64 {
    let text = d.read(path);
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|c| *c == column).unwrap();
    text.lines()
        .last()
        .unwrap()
        .split(',')
        .nth(col)
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn the_printed_vehicle_reads_back_and_runs_with_events_and_plots() {
    let d = Dir::new();
    let o = d.ok(&["vehicle", "config"]);
    let text = stdout(&o);
    assert!(
        text.contains("sprung_mass_kg = 570.0") && text.contains("assumption"),
        "{text}"
    );
    d.write("v.toml", &text);
    d.ok(&[
        "vehicle",
        "run",
        "--vehicle",
        "v.toml",
        "--road",
        "iso:C:3",
        "--event",
        "bump:15,0.06,0.5",
        "--event",
        "pothole:30,0.05,0.6",
        "--duration",
        "3",
        "--out",
        "run",
        "--plots",
        "svg",
    ]);
    let history = d.read("run/history.csv");
    let mut lines = history.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time_s");
    assert!(header.contains(&"weighted_acceleration_m_s2") && header.contains(&"tyre_force_n"));
    assert_eq!(lines.count(), 3001, "the start and 3000 steps");
    let m = metrics(&d, "run");
    assert!(m["metrics"]["weighted_rms_m_s2"].as_f64().unwrap() > 0.1);
    assert!(m["energy"]["relative_gap"].as_f64().unwrap().abs() < 1e-3);
    assert!((m["static"]["static_force_n"].as_f64().unwrap() + 570.0 * 9.80665).abs() < 1e-3);
    for p in ["body_acceleration", "travel", "tyre_force", "currents"] {
        assert!(d.path().join(format!("run/{p}.svg")).exists(), "{p}");
    }
}

#[test]
fn a_recorded_profile_and_the_switch_on_a_handling_signal() {
    let d = Dir::new();
    let profile: String = std::iter::once("distance_m,elevation_m\n".to_string())
        .chain(
            (0..=400).map(|k| format!("{},{}\n", k as f64 * 0.25, 0.02 * (k as f64 * 0.3).sin())),
        )
        .collect();
    d.write("road.csv", profile);
    d.write(
        "lat.csv",
        "time_s,lateral_acceleration_m_s2\n0,0\n0.5,0\n0.6,4\n1.2,4\n1.3,0\n2,0\n",
    );
    d.ok(&[
        "vehicle",
        "run",
        "--road",
        "profile:road.csv",
        "--speed-kmh",
        "36",
        "--duration",
        "2",
        "--controller",
        "switch",
        "--handling",
        "lat.csv",
        "--out",
        "sw",
        "--plots",
        "none",
        // the default map's 1.2 A cavitates in rebound near 0.24 m/s: handle at 0.9 A
        "--set",
        "controller.high_current_a=0.9",
    ]);
    let history = d.read("sw/history.csv");
    let mut lines = history.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header.iter().position(|c| *c == "spring_state").unwrap();
    let states: Vec<f64> = lines
        .map(|l| l.split(',').nth(col).unwrap().parse().unwrap())
        .collect();
    assert_eq!(states[100], 0.0, "ride mode first");
    assert_eq!(states[1000], 1.0, "handling mode: accumulator 1 alone");
    assert_eq!(states[1900], 0.0, "back to ride mode below handling_off");
    // the profile is 100 m: a longer run is refused with the file named
    let o = d.run(&[
        "vehicle",
        "run",
        "--road",
        "profile:road.csv",
        "--duration",
        "20",
        "--out",
        "x",
    ]);
    assert!(
        !o.status.success() && stderr(&o).contains("road.csv"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn transmissibility_writes_its_table_beside_the_linearised_response() {
    let d = Dir::new();
    d.ok(&[
        "vehicle",
        "transmissibility",
        "--f-min",
        "1",
        "--f-max",
        "8",
        "--points",
        "3",
        "--out",
        "t",
        "--plots",
        "none",
    ]);
    let t = d.read("t/transmissibility.csv");
    let rows: Vec<Vec<f64>> = t
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 3);
    assert!(t.starts_with(
        "frequency_hz,body_gain,body_phase_deg,wheel_gain,wheel_phase_deg,linear_body_gain"
    ));
    // above the body resonance the body is isolated, the strut and its linearisation agree on it
    assert!(rows[2][1] < 0.3 && rows[2][5] < 0.3, "{:?}", rows[2]);
}

#[test]
fn bad_input_is_named_with_a_non_zero_exit() {
    let d = Dir::new();
    // a recorded profile with one absurd point (before: ran, exit 0, W_k 6.84 m/s2)
    d.write(
        "absurd.csv",
        "distance_m,elevation_m\n0,0\n50,1e308\n100,0\n",
    );
    let cases: [(&[&str], &str); 7] = [
        (&["--road", "iso:Z"], "A to H"),
        (
            &["--set", "corner.sprung_mass_kg=-5"],
            "corner.sprung_mass_kg",
        ),
        (&["--event", "bump:1,2"], "KIND:START"),
        (&["--road", "profile:missing.csv"], "missing.csv"),
        (&["--controller", "magic"], "magic"),
        (&["--speed-kmh", "-3"], "speed"),
        (
            &["--road", "profile:absurd.csv"],
            "absurd.csv: point 2 elevation_m = 1e308",
        ),
    ];
    for (args, needle) in cases {
        let mut all = vec![
            "vehicle",
            "run",
            "--duration",
            "0.5",
            "--out",
            "bad",
            "--plots",
            "none",
        ];
        all.extend_from_slice(args);
        let o = d.run(&all);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
    assert!(
        !d.path().join("bad/history.csv").exists(),
        "nothing half-written"
    );
    // a load the strut cannot carry between its stops, configuration kept: the charge it needs
    let text = stdout(&d.ok(&["vehicle", "config"]))
        .replace("leveling = \"charge_pressure\"", "leveling = \"keep\"")
        .replace("sprung_mass_kg = 570.0", "sprung_mass_kg = 1500.0");
    d.write("heavy.toml", text);
    let o = d.run(&[
        "vehicle",
        "run",
        "--vehicle",
        "heavy.toml",
        "--duration",
        "0.5",
        "--out",
        "h",
    ]);
    let e = stderr(&o);
    assert!(
        !o.status.success() && e.contains("between its stops") && e.contains("charge pressure"),
        "{e}"
    );
}

#[test]
fn set_takes_a_word_for_a_choice_and_names_a_wrong_one() {
    // before: `--set controller.spring_state=both` failed with "not a number"
    let d = Dir::new();
    d.ok(&[
        "vehicle",
        "run",
        "--duration",
        "0.2",
        "--plots",
        "none",
        "--set",
        "controller.spring_state=accumulator1",
        "--set",
        "valve_1.map_method=thin_plate",
        "--out",
        "a",
    ]);
    let m = metrics(&d, "a");
    assert_eq!(
        m["run"]["controller"]["spring_state"], "accumulator1",
        "{m}"
    );
    for (set, needle) in [
        ("controller.spring_state=magic", "expected one of `both`"),
        ("controller.rate_hz=fast", "`fast` is not a number"),
        ("controller.no_such=word", "no parameter `no_such`"),
    ] {
        let o = d.run(&[
            "vehicle",
            "run",
            "--duration",
            "0.2",
            "--set",
            set,
            "--out",
            "b",
        ]);
        assert_eq!(o.status.code(), Some(1), "{set}");
        assert!(stderr(&o).contains(needle), "{set}: {}", stderr(&o));
    }
}

#[test]
fn metrics_record_what_ran_and_the_standards_comfort_band() {
    let d = Dir::new();
    let vehicle = String::from_utf8(d.ok(&["vehicle", "config"]).stdout).unwrap();
    d.write("v.toml", &vehicle);
    let o = d.ok(&[
        "vehicle",
        "run",
        "--vehicle",
        "v.toml",
        "--duration",
        "1",
        "--plots",
        "none",
        "--set",
        "corner.sprung_mass_kg=600",
        "--out",
        "a",
    ]);
    let m = metrics(&d, "a");
    let p = &m["provenance"];
    assert_eq!(p["hydrostrut_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(
        p["vehicle"]["corner"]["sprung_mass_kg"], 600.0,
        "the settings applied"
    );
    assert!(p["strut"]["accumulator_2"].is_object(), "the full layout");
    // the vehicle file by its content's FNV-1a
    let h = vehicle.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    assert_eq!(p["inputs"][0]["role"], "vehicle");
    assert_eq!(p["inputs"][0]["fnv1a_64"], format!("{h:016x}"));
    let a_w = m["metrics"]["weighted_rms_m_s2"].as_f64().unwrap();
    let band = m["iso2631_comfort"]["annex_c_reaction"].as_str().unwrap();
    assert!(
        stdout(&o).contains(&format!("({band} by Annex C)")),
        "{}",
        stdout(&o)
    );
    // ISO 2631-1 Annex C: 0.315 to 0.63 m/s2 "a little uncomfortable", 0.5 to 1 "fairly"
    let expected = match a_w {
        x if x < 0.315 => "not uncomfortable",
        x if x < 0.5 => "a little uncomfortable",
        x if x < 0.63 => "a little to fairly uncomfortable",
        x if x < 0.8 => "fairly uncomfortable",
        _ => "fairly to uncomfortable",
    };
    assert!(a_w < 1.0, "{a_w}");
    assert_eq!(band, expected, "{a_w}");
}

#[test]
fn the_full_vehicle_prints_reads_back_runs_and_reports_its_modes() {
    let d = Dir::new();
    let text = String::from_utf8(d.ok(&["vehicle", "config", "--model", "full"]).stdout).unwrap();
    for section in [
        "[body]",
        "[front_axle]",
        "[rear_axle]",
        "[tyre]",
        "[controller]",
    ] {
        assert!(text.contains(section), "{section}");
    }
    d.write(
        "f.toml",
        text.replace("anti_roll_n_m_rad = 0.0", "anti_roll_n_m_rad = 30000.0"),
    );
    // the modes: seven, each named by its own coordinate
    let o = d.ok(&["vehicle", "modes", "--vehicle", "f.toml"]);
    let out = stdout(&o);
    let names: Vec<&str> = out
        .lines()
        .filter(|l| l.contains(" Hz "))
        .map(|l| l.split("  ").next().unwrap().trim())
        .collect();
    let mut unique = names.clone();
    unique.sort();
    unique.dedup();
    assert_eq!((names.len(), unique.len()), (7, 7), "{out}");
    assert_eq!(out.matches("static: 5590 N").count(), 4, "{out}");
    // before: a reference velocity of 0 never returned (the eigenvalues of NaN rates)
    for v in ["0", "-1", "nan", "1e308", "1e-300"] {
        let o = d.run(&["vehicle", "modes", "--reference-velocity", v]);
        let ok = v == "1e-300" && o.status.success();
        assert!(ok || o.status.code() == Some(1), "{v}: {}", stderr(&o));
        assert!(
            ok || stderr(&o).contains("reference velocity"),
            "{v}: {}",
            stderr(&o)
        );
    }
    // a run over a bump under both tracks
    d.ok(&[
        "vehicle",
        "run",
        "--model",
        "full",
        "--vehicle",
        "f.toml",
        "--road",
        "iso:C",
        "--event",
        "bump:20,0.05,0.5",
        "--speed-kmh",
        "40",
        "--duration",
        "3",
        "--plots",
        "png",
        "--controller",
        "skyhook",
        "--out",
        "a",
    ]);
    let m = metrics(&d, "a");
    let corners = m["metrics"]["corners"].as_array().unwrap();
    assert_eq!(corners.len(), 4);
    for c in corners {
        assert!(c["weighted_rms_m_s2"].as_f64().unwrap() > 0.1, "{c}");
        assert!(c["strut_dissipated_j"].as_f64().unwrap() > 0.0, "{c}");
    }
    assert!(
        m["energy"]["relative_gap"].as_f64().unwrap().abs() < 1e-3,
        "{m}"
    );
    assert!(
        m["metrics"]["driver"]["weighted_rms_m_s2"]
            .as_f64()
            .unwrap()
            > 0.1
    );
    assert_eq!(m["modes"].as_array().unwrap().len(), 7);
    assert_eq!(
        m["provenance"]["vehicle"]["front_axle"]["anti_roll_n_m_rad"],
        30000.0
    );
    assert_eq!(m["provenance"]["inputs"][0]["role"], "vehicle");
    let history = d.read("a/history.csv");
    let header: Vec<&str> = history.lines().next().unwrap().split(',').collect();
    assert!(header.contains(&"rear_right_tyre_force_n") && header.contains(&"body_roll_rad"));
    assert_eq!(
        history.lines().count(),
        3002,
        "a row per step and the start"
    );
    for plot in [
        "roll_pitch",
        "travel",
        "strut_force",
        "tyre_force",
        "seat_psd",
    ] {
        assert!(d.path().join(format!("a/{plot}.png")).exists(), "{plot}");
    }
    // bad settings are named, nothing is written
    refused_by_the_full_vehicle(
        &d,
        &[
            (vec!["--set", "body.cg_to_front_axle_m=5"], "wheelbase"),
            (vec!["--set", "front_axle.mass_kg=-1"], "front_axle.mass_kg"),
            (vec!["--set", "body.no_such=1"], "no_such"),
            (vec!["--handling", "h.csv"], "--handling"),
        ],
    );
}

/// Each `(arguments, needle)` added to a short full-vehicle run fails with exit code 1, names
/// `needle` on standard error and leaves no output folder.
fn refused_by_the_full_vehicle(d: &Dir, cases: &[(Vec<&str>, &str)]) {
    for (args, needle) in cases {
        let mut all = vec![
            "vehicle",
            "run",
            "--model",
            "full",
            "--duration",
            "0.2",
            "--out",
            "b",
        ];
        all.extend(args);
        let o = d.run(&all);
        assert_eq!(o.status.code(), Some(1), "{needle}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{needle}: {}", stderr(&o));
        assert!(!d.path().join("b").exists());
    }
}

#[test]
fn the_full_vehicle_drives_the_manoeuvres_and_refuses_bad_steering() {
    let d = Dir::new();
    let base = |out: &'static str, extra: &[&'static str]| {
        let mut v = vec![
            "vehicle", "run", "--model", "full", "--road", "flat", "--out", out,
        ];
        v.extend_from_slice(extra);
        v
    };
    // the lane change at 60 km/h: through without a cone, seen from above
    d.ok(&base(
        "dlc",
        &["--manoeuvre", "dlc", "--speed-kmh", "60", "--duration", "9"],
    ));
    let m = metrics(&d, "dlc");
    let lc = &m["metrics"]["manoeuvre"]["lane_change"];
    assert_eq!(lc["completed"], true, "{lc}");
    assert_eq!(lc["cones_hit"], 0, "{lc}");
    assert!(lc["path_deviation_max_m"].as_f64().unwrap() < 1.0, "{lc}");
    assert!(m["energy"]["relative_gap"].as_f64().unwrap().abs() < 1e-4);
    let h = &m["metrics"]["handling"];
    assert!(
        h["lateral_acceleration_m_s2"]["max"].as_f64().unwrap() > 3.0,
        "{h}"
    );
    assert!(d.path().join("dlc/plan.png").exists() && d.path().join("dlc/lateral.png").exists());
    let history = d.read("dlc/history.csv");
    let header: Vec<&str> = history.lines().next().unwrap().split(',').collect();
    for c in [
        "x_m",
        "y_m",
        "yaw_rate_rad_s",
        "steer_rad",
        "front_left_side_force_n",
    ] {
        assert!(header.contains(&c), "{c}");
    }
    // the step steer and the constant-speed ramp report their measures
    d.ok(&base(
        "step",
        &[
            "--manoeuvre",
            "step-steer",
            "--steer-deg",
            "40",
            "--speed-kmh",
            "80",
            "--duration",
            "5",
            "--plots",
            "none",
        ],
    ));
    let s = &metrics(&d, "step")["metrics"]["manoeuvre"]["step_steer"];
    let gain = s["yaw_rate_gain_1_s"].as_f64().unwrap();
    assert!(gain > 0.05 && gain < 1.0, "{s}");
    assert!(s["yaw_rate_response_time_s"].as_f64().unwrap() > 0.0, "{s}");
    d.ok(&base(
        "circle",
        &[
            "--manoeuvre",
            "circle",
            "--speed-kmh",
            "50",
            "--duration",
            "25",
            "--plots",
            "none",
        ],
    ));
    let c = &metrics(&d, "circle")["metrics"]["manoeuvre"]["circle"];
    let (k, roll) = (
        c["understeer_gradient_deg_g"].as_f64().unwrap(),
        c["roll_gradient_deg_g"].as_f64().unwrap(),
    );
    assert!(k > -5.0 && k < 10.0 && roll > 1.0 && roll < 60.0, "{c}");
    // the constant-radius method measures the same vehicle alike (a faster ramp: a shorter run)
    d.ok(&base(
        "radius",
        &[
            "--manoeuvre",
            "circle-radius",
            "--radius-m",
            "40",
            "--speed-ramp-m-s2",
            "0.15",
            "--speed-kmh",
            "25",
            "--duration",
            "40",
            "--plots",
            "none",
        ],
    ));
    let cr = &metrics(&d, "radius")["metrics"]["manoeuvre"]["circle"];
    let roll_r = cr["roll_gradient_deg_g"].as_f64().unwrap();
    assert!((roll_r - roll).abs() < 0.1 * roll, "{cr} against {c}");
    // a recorded steering-wheel angle: the road wheels follow it through the ratio
    d.write(
        "steer.csv",
        "time_s,steering_wheel_rad\n0,0\n1,0\n1.5,0.34\n4,0.34\n",
    );
    d.ok(&base(
        "file",
        &[
            "--manoeuvre",
            "steer-file",
            "--steer-file",
            "steer.csv",
            "--speed-kmh",
            "40",
            "--duration",
            "3",
            "--plots",
            "none",
        ],
    ));
    let last = last_value(&d, "file/history.csv", "steer_rad");
    assert!((last - 0.34 / 17.0).abs() < 1e-9, "{last}");
    let fm = metrics(&d, "file");
    let roles: Vec<&str> = fm["provenance"]["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["role"].as_str().unwrap())
        .collect();
    assert!(roles.contains(&"steering-wheel angle"), "{roles:?}");
    // a driven run follows a target speed, and the speed file is part of its identity
    d.write("speed.csv", "time_s,speed_m_s\n0,15\n1,15\n2.5,10\n");
    d.ok(&base(
        "driven",
        &[
            "--speed-file",
            "speed.csv",
            "--speed-kmh",
            "54",
            "--duration",
            "3",
            "--plots",
            "none",
        ],
    ));
    let last = last_value(&d, "driven/history.csv", "speed_m_s");
    assert!((last - 10.0).abs() < 0.3, "the speed at the end {last} m/s");
    let dm = metrics(&d, "driven");
    assert!(dm["provenance"]["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .any(|i| i["role"] == "target speed"));
    // a .tir file replaces the Magic Formula coefficients and says what it leaves out
    let tir = "[UNITS]\nLENGTH = 'meter'\nFORCE = 'newton'\nANGLE = 'radian'\n[MODEL]\nFITTYP = 61\n[LATERAL_COEFFICIENTS]\nPKY1 = -20\nPKY2 = 2.2\nPDY1 = 0.95\nPKY3 = 0.3\n";
    d.write("t.tir", tir);
    let o = d.ok(&base(
        "tir",
        &[
            "--manoeuvre",
            "step-steer",
            "--tir",
            "t.tir",
            "--duration",
            "2",
            "--plots",
            "none",
        ],
    ));
    assert!(stderr(&o).contains("PKY3"), "{}", stderr(&o));
    let tm = metrics(&d, "tir");
    assert_eq!(tm["provenance"]["vehicle"]["magic_formula"]["pky1"], -20.0);
    // what is refused, by name, with nothing written
    d.write(
        "back.csv",
        "time_s,steering_wheel_rad\n0,0\n1,0.1\n0.5,0.2\n",
    );
    d.write("bad.tir", tir.replace("'meter'", "'inch'"));
    d.write("reverse.csv", "time_s,speed_m_s\n0,10\n1,-5\n");
    refused_by_the_full_vehicle(
        &d,
        &[
            (vec!["--steer-file", "steer.csv"], "steer-file"),
            (vec!["--manoeuvre", "steer-file"], "steer-file"),
            (
                vec!["--manoeuvre", "steer-file", "--steer-file", "back.csv"],
                "back.csv",
            ),
            (
                vec!["--manoeuvre", "step-steer", "--steer-deg", "nan"],
                "steer_deg",
            ),
            (
                vec!["--manoeuvre", "circle", "--steer-rate-deg-s", "0"],
                "steer_rate_deg_s",
            ),
            (
                vec!["--manoeuvre", "circle", "--steer-rate-deg-s", "1e300"],
                "steer_rate_deg_s",
            ),
            (vec!["--tir", "bad.tir"], "bad.tir, line 2"),
            (vec!["--speed-file", "back.csv"], "speed_m_s"),
            (vec!["--speed-file", "missing.csv"], "missing.csv"),
            (vec!["--speed-file", "reverse.csv"], "reverse.csv"),
            (
                vec!["--manoeuvre", "circle-radius", "--radius-m", "1"],
                "radius_m",
            ),
            (
                vec!["--manoeuvre", "circle-radius", "--speed-ramp-m-s2", "-1"],
                "speed_ramp_m_s2",
            ),
            (
                vec!["--set", "drive.front_brake_share=1.5"],
                "drive.front_brake_share",
            ),
            (vec!["--tir", "missing.tir"], "missing.tir"),
            (
                vec!["--set", "driver.preview_time_s=0"],
                "driver.preview_time_s",
            ),
            (vec!["--set", "magic_formula.pky2=0"], "magic_formula.pky2"),
        ],
    );
    let o = d.run(&[
        "vehicle",
        "run",
        "--manoeuvre",
        "dlc",
        "--duration",
        "0.2",
        "--out",
        "bad",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("--model full"), "{}", stderr(&o));
    // a run too short for the lane change says so
    let o = d.ok(&base(
        "short",
        &[
            "--manoeuvre",
            "dlc",
            "--speed-kmh",
            "60",
            "--duration",
            "2",
            "--plots",
            "none",
        ],
    ));
    assert!(
        stderr(&o).contains("before the lane change"),
        "{}",
        stderr(&o)
    );
}
