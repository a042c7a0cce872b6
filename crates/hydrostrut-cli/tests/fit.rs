//! `hydrostrut fit`: valve, friction and spring fits that the model reads back.

mod common;

use common::{stderr, Dir};

#[test]
fn fits_write_tables_the_model_reads() {
    let d = Dir::new();
    std::fs::create_dir(d.path().join("recs")).unwrap();
    for (i, v) in [("0", "0.1"), ("0", "0.2"), ("0.6", "0.1"), ("0.6", "0.3")] {
        d.run(&[
            "input",
            "triangle",
            "--amplitude",
            "0.03",
            "--velocity",
            v,
            "--current",
            i,
            "--output",
            "in.csv",
        ]);
        let out = format!("recs/rec_{i}_{v}.csv");
        assert!(d
            .run(&["simulate", "--input", "in.csv", "--output", &out])
            .status
            .success());
    }
    d.ok(&[
        "fit",
        "valve",
        "--recordings",
        "recs",
        "--output",
        "map.csv",
    ]);
    let map = d.read("map.csv");
    assert!(
        map.starts_with("# Fitted by `hydrostrut fit valve`")
            && map.contains("velocity_m_s,current_a,pressure_drop_pa")
    );
    // 0 A at -0.2 m/s: the synthetic map's orifice law, 1.6e6 * 0.04 Pa
    let row = map
        .lines()
        .find(|l| l.starts_with("-0.19999") || l.starts_with("-0.2,"))
        .unwrap();
    let dp: f64 = row.split(',').nth(2).unwrap().parse().unwrap();
    assert!((dp / 64_000.0 - 1.0).abs() < 1e-6, "{row}");
    d.ok(&[
        "fit",
        "friction",
        "--recordings",
        "recs",
        "--output",
        "friction.csv",
    ]);
    assert!(std::fs::read_to_string(d.path().join("friction.csv"))
        .unwrap()
        .contains("velocity_m_s,friction_n"));
    std::fs::create_dir(d.path().join("empty")).unwrap();
    let o = d.run(&[
        "fit",
        "valve",
        "--recordings",
        "empty",
        "--output",
        "m2.csv",
    ]);
    assert!(!o.status.success() && stderr(&o).contains("no .csv recordings"));
    assert!(!d.path().join("m2.csv").exists());
}

#[test]
fn fit_spring_reports_field_names_and_writes_a_configuration() {
    let d = Dir::new();
    // a recording made with a 0.15 l charge volume, fitted from the default 0.16 l
    let text = String::from_utf8(d.run(&["config"]).stdout).unwrap();
    std::fs::write(
        d.path().join("truth.toml"),
        text.replace("charge_volume_m3 = 0.00016", "charge_volume_m3 = 0.00015"),
    )
    .unwrap();
    d.run(&[
        "input",
        "triangle",
        "--amplitude",
        "0.03",
        "--velocity",
        "0.02",
        "--dt",
        "0.002",
        "--output",
        "in.csv",
    ]);
    assert!(d
        .run(&[
            "simulate",
            "--config",
            "truth.toml",
            "--input",
            "in.csv",
            "--output",
            "rec.csv"
        ])
        .status
        .success());
    let o = d.ok(&[
        "fit",
        "spring",
        "--recording",
        "rec.csv",
        "--parameters",
        "charge_volume_m3",
        "--json",
        "--output",
        "fitted.toml",
    ]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let v = j["charge_volume_m3"]["value"].as_f64().unwrap();
    assert!((v / 0.15e-3 - 1.0).abs() < 1e-4, "{v}");
    let fitted = d.read("fitted.toml");
    assert!(
        fitted.contains("charge_volume_m3 = 0.0001499")
            || fitted.contains("charge_volume_m3 = 0.00015"),
        "{fitted}"
    );
    let o = d.run(&[
        "fit",
        "spring",
        "--recording",
        "rec.csv",
        "--parameters",
        "volume_m3,bulk_modulus_pa",
    ]);
    assert!(!o.status.success() && stderr(&o).contains("ratio"));
}

#[test]
fn fit_response_recovers_the_time_constants_the_recordings_were_made_with() {
    let d = Dir::new();
    std::fs::create_dir(d.path().join("steps")).unwrap();
    for (k, (a, b)) in [("0", "0.9"), ("0.9", "0"), ("1.2", "0.6")]
        .iter()
        .enumerate()
    {
        d.ok(&[
            "input", "steps", "--from", a, "--to", b, "--output", "in.csv",
        ]);
        d.ok(&[
            "simulate",
            "--input",
            "in.csv",
            "--output",
            &format!("steps/s{k}.csv"),
        ]);
    }
    let o = d.ok(&[
        "fit",
        "response",
        "--recordings",
        "steps",
        "--json",
        "--output",
        "fitted.toml",
    ]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // the model's own runs at the default 40 ms constants
    for key in ["closing_time_constant_s", "opening_time_constant_s"] {
        let t = j[key].as_f64().unwrap();
        assert!((t / 0.04 - 1.0).abs() < 0.01, "{key} {t}");
    }
    assert_eq!(j["steps"].as_array().unwrap().len(), 3);
    assert!(d
        .read("fitted.toml")
        .contains("closing_time_constant_s = 0.0"));
}

#[test]
fn fit_valve_names_what_is_missing_and_needs_two_currents() {
    let d = Dir::new();
    std::fs::create_dir(d.path().join("rec")).unwrap();
    d.ok(&[
        "input",
        "triangle",
        "--amplitude",
        "0.03",
        "--velocity",
        "0.2",
        "--current",
        "0.6",
        "--output",
        "in.csv",
    ]);
    d.ok(&["simulate", "--input", "in.csv", "--output", "rec/a.csv"]);
    // one current only: the fit says a map needs two
    let o = d.run(&["fit", "valve", "--recordings", "rec", "--output", "map.csv"]);
    assert!(
        !o.status.success() && stderr(&o).contains("two currents"),
        "{}",
        stderr(&o)
    );
    assert!(!d.path().join("map.csv").exists());
    // force only: the missing drop is named, and every column of the file is listed
    let sim = d.read("rec/a.csv");
    let mut lines = sim.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let mut text = String::from("time_s,displacement_m,current_1_a,force_n\n");
    for l in lines {
        let v: Vec<&str> = l.split(',').collect();
        text.push_str(&format!(
            "{},{},{},{}\n",
            v[col("time_s")],
            v[col("displacement_m")],
            v[col("current_cmd_1_a")],
            v[col("force_n")]
        ));
    }
    std::fs::remove_file(d.path().join("rec/a.csv")).unwrap();
    d.write("rec/force.csv", text);
    let o = d.run(&["fit", "valve", "--recordings", "rec", "--output", "map.csv"]);
    let e = stderr(&o);
    assert!(
        !o.status.success() && e.contains("dp_valve_1_pa") && e.contains("force_n"),
        "{e}"
    );
}
