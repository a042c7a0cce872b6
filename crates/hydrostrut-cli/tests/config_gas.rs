//! `hydrostrut config` and `hydrostrut gas`, and configuration errors named by field.

mod common;

use common::{stderr, Dir};

#[test]
fn config_prints_commented_toml_with_units() {
    let d = Dir::new();
    let o = d.run(&["config"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    for key in [
        "charge_pressure_pa",
        "charge_volume_m3",
        "thermal_time_constant_s",
        "ambient_temperature_k",
        "bulk_modulus_pa",
    ] {
        assert!(text.contains(&format!("\n{key} = ")), "{key} missing");
    }
    assert!(text.contains("[Pa]") && text.contains("[m3]"));
    // and it runs as a configuration
    d.write("c.toml", &text);
    d.sine_input();
    d.ok(&[
        "simulate", "--config", "c.toml", "--input", "in.csv", "--output", "out.csv",
    ]);
}

#[test]
fn gas_json_has_the_documented_keys() {
    let d = Dir::new();
    let o = d.ok(&[
        "gas",
        "--temperature",
        "293.15",
        "--density",
        "100",
        "--json",
    ]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let p = j["pressure_pa"].as_f64().unwrap();
    assert!((p / 8.68087e6 - 1.0).abs() < 0.006, "{p}");
    let cv = j["cv_j_kg_k"].as_f64().unwrap();
    assert!((cv / 763.31 - 1.0).abs() < 0.015);
    assert!(j["cv0_j_kg_k"].as_f64().unwrap() > 700.0);
    assert!(j["dp_dt_pa_k"].as_f64().unwrap() > 0.0);
    let o = d.run(&[
        "gas",
        "--temperature",
        "293.15",
        "--specific-volume",
        "0.01",
    ]);
    assert!(o.status.success());
    let o = d.run(&["gas", "--temperature", "-3", "--density", "100"]);
    assert!(!o.status.success() && stderr(&o).contains("temperature"));
}

#[test]
fn configuration_errors_name_the_field() {
    let d = Dir::new();
    let text = String::from_utf8(d.run(&["config"]).stdout).unwrap();
    std::fs::write(
        d.path().join("c.toml"),
        text.replace("charge_volume_m3 = 0.00016", "charge_volume_m3 = -1.0"),
    )
    .unwrap();
    d.sine_input();
    let o = d.run(&[
        "simulate", "--config", "c.toml", "--input", "in.csv", "--output", "o.csv",
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("accumulator_1.charge_volume_m3"),
        "{}",
        stderr(&o)
    );
    std::fs::write(
        d.path().join("c.toml"),
        text.replace("[oil]", "[oil]\nviscosity_pa_s = 0.04"),
    )
    .unwrap();
    let o = d.run(&[
        "simulate", "--config", "c.toml", "--input", "in.csv", "--output", "o.csv",
    ]);
    assert!(
        !o.status.success() && stderr(&o).contains("viscosity_pa_s"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn gas_states_outside_the_equation_of_state_are_refused() {
    let d = Dir::new();
    for (t, rho) in [("20", "100"), ("1500", "10"), ("293.15", "-1")] {
        let o = d.run(&["gas", "--temperature", t, "--density", rho]);
        assert!(!o.status.success(), "T {t} rho {rho}");
        assert!(stderr(&o).contains("outside the domain"), "{}", stderr(&o));
    }
}

#[test]
fn a_charge_pressure_below_atmospheric_is_refused() {
    let d = Dir::new();
    let text = common::stdout(&d.ok(&["config"]));
    d.write(
        "c.toml",
        text.replace(
            "charge_pressure_pa = 7000000.0",
            "charge_pressure_pa = 90000.0",
        ),
    );
    d.ok(&[
        "input",
        "sine",
        "--amplitude",
        "0.01",
        "--frequency",
        "1",
        "--output",
        "in.csv",
    ]);
    let o = d.run(&[
        "simulate", "--config", "c.toml", "--input", "in.csv", "--output", "o.csv",
    ]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("accumulator_1.charge_pressure_pa") && e.contains("atmospheric"),
        "{e}"
    );
}

#[test]
fn negative_values_reach_validation_instead_of_being_taken_for_flags() {
    let d = Dir::new();
    let o = d.run(&[
        "input",
        "sine",
        "--amplitude",
        "0.01",
        "--frequency",
        "1",
        "--dt",
        "-0.001",
        "--output",
        "x.csv",
    ]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("dt") && e.contains("positive") && !e.contains("unexpected argument"),
        "{e}"
    );
}

#[test]
fn the_papers_spline_is_usable_where_it_can_be_and_says_what_is_doubtful() {
    let d = Dir::new();
    d.run(&[
        "input",
        "sine",
        "--amplitude",
        "0.02",
        "--frequency",
        "1",
        "--current",
        "0.45",
        "--output",
        "in.csv",
    ]);
    let single = String::from_utf8(d.run(&["config"]).stdout).unwrap();
    // the thin-plate spline: the single layout runs, warning of the worst place where the
    // damping falls with current
    d.write(
        "tps.toml",
        single.replace("map_method = \"pchip\"", "map_method = \"thin_plate\""),
    );
    let o = d.ok(&[
        "simulate", "--config", "tps.toml", "--input", "in.csv", "--output", "o.csv",
    ]);
    let e = stderr(&o);
    assert!(
        e.contains("warning:")
            && e.contains("less damping at more current")
            && e.contains("valve_1.map_method"),
        "{e}"
    );
    // the default (pchip) says nothing
    let o = d.ok(&["simulate", "--input", "in.csv", "--output", "o.csv"]);
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
    // the spline of the raw drop rises with velocity: the single layout uses it (warned), the
    // full layout's flow split cannot, and says why and what to do
    let raw = |text: &str| {
        text.replace("map_method = \"pchip\"", "map_method = \"thin_plate\"")
            .replace("map_transform = \"asinh\"", "map_transform = \"none\"")
    };
    d.write("raw_single.toml", raw(&single));
    let o = d.ok(&[
        "simulate",
        "--config",
        "raw_single.toml",
        "--input",
        "in.csv",
        "--output",
        "o.csv",
    ]);
    assert!(stderr(&o).contains("rises with velocity"), "{}", stderr(&o));
    let full = String::from_utf8(d.run(&["config", "--layout", "full"]).stdout).unwrap();
    d.write("raw_full.toml", raw(&full));
    let o = d.run(&[
        "simulate",
        "--config",
        "raw_full.toml",
        "--input",
        "in.csv",
        "--output",
        "o.csv",
    ]);
    let e = stderr(&o);
    assert!(!o.status.success(), "{e}");
    assert!(
        e.contains("full layout's flow split") && e.contains("pchip"),
        "{e}"
    );
}

#[test]
fn values_the_model_cannot_use_are_refused_naming_the_key() {
    let d = Dir::new();
    d.sine_input();
    let full = String::from_utf8(d.run(&["config", "--layout", "full"]).stdout).unwrap();
    let set = |key: &str, value: &str| {
        full.lines()
            .map(|l| {
                if l.starts_with(&format!("{key} = ")) {
                    format!("{key} = {value}")
                } else {
                    l.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    for (key, value, named) in [
        (
            "ambient_temperature_k",
            "110.0",
            "accumulator_1.ambient_temperature_k",
        ),
        ("tolerance_pa", "1e300", "flow_split.tolerance_pa"),
        (
            "paper_max_evaluations",
            "0",
            "flow_split.paper_max_evaluations",
        ),
    ] {
        d.write("c.toml", set(key, value));
        let o = d.run(&[
            "simulate", "--config", "c.toml", "--input", "in.csv", "--output", "o.csv",
        ]);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{key}: {e}");
        assert!(
            e.contains(named) && !e.contains("bottoms out"),
            "{key}: {e}"
        );
    }
}
