//! The `hydrostrut` command end to end: outputs, and clear errors with a non-zero exit and no
//! half-written output for bad input.

use std::path::Path;
use std::process::{Command, Output};

fn hydrostrut(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hydrostrut"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

#[test]
fn config_prints_commented_toml_with_units() {
    let d = tempfile::tempdir().unwrap();
    let o = hydrostrut(&["config"], d.path());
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
    std::fs::write(d.path().join("c.toml"), &text).unwrap();
    hydrostrut(
        &[
            "input",
            "sine",
            "--amplitude",
            "0.02",
            "--frequency",
            "1",
            "--output",
            "in.csv",
        ],
        d.path(),
    );
    let o = hydrostrut(
        &[
            "simulate", "--config", "c.toml", "--input", "in.csv", "--output", "out.csv",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn gas_json_has_the_documented_keys() {
    let d = tempfile::tempdir().unwrap();
    let o = hydrostrut(
        &[
            "gas",
            "--temperature",
            "293.15",
            "--density",
            "100",
            "--json",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let p = j["pressure_pa"].as_f64().unwrap();
    assert!((p / 8.68087e6 - 1.0).abs() < 0.006, "{p}");
    let cv = j["cv_j_kg_k"].as_f64().unwrap();
    assert!((cv / 763.31 - 1.0).abs() < 0.015);
    assert!(j["cv0_j_kg_k"].as_f64().unwrap() > 700.0);
    assert!(j["dp_dt_pa_k"].as_f64().unwrap() > 0.0);
    let o = hydrostrut(
        &[
            "gas",
            "--temperature",
            "293.15",
            "--specific-volume",
            "0.01",
        ],
        d.path(),
    );
    assert!(o.status.success());
    let o = hydrostrut(
        &["gas", "--temperature", "-3", "--density", "100"],
        d.path(),
    );
    assert!(!o.status.success() && stderr(&o).contains("temperature"));
}

#[test]
fn triangle_then_simulate_writes_every_column() {
    let d = tempfile::tempdir().unwrap();
    let o = hydrostrut(
        &[
            "input",
            "triangle",
            "--amplitude",
            "0.04",
            "--velocity",
            "0.4",
            "--cycles",
            "1",
            "--current",
            "0.6",
            "--output",
            "tri.csv",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = hydrostrut(
        &[
            "simulate", "--input", "tri.csv", "--output", "out.csv", "--plot", "f.svg",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(d.path().join("out.csv")).unwrap();
    let header = text.lines().next().unwrap();
    for c in [
        "time_s",
        "displacement_m",
        "velocity_m_s",
        "force_n",
        "p_strut_pa",
        "p_gas_1_pa",
        "t_gas_1_k",
        "dp_valve_1_pa",
        "current_eff_1_a",
        "friction_n",
    ] {
        assert!(
            header.split(',').any(|h| h == c),
            "{c} missing from {header}"
        );
    }
    assert_eq!(text.lines().count(), 402); // header + 0.4 s at 1 ms + 1
    assert!(d.path().join("f.svg").exists() && d.path().join("f_vs_displacement.svg").exists());
}

#[test]
fn simulate_derives_velocity_when_the_input_has_none() {
    let d = tempfile::tempdir().unwrap();
    let mut csv = String::from("time_s,displacement_m,current_1_a\n");
    for k in 0..=100 {
        let t = k as f64 * 0.001;
        csv.push_str(&format!("{t},{},0.3\n", -0.1 * t));
    }
    std::fs::write(d.path().join("in.csv"), csv).unwrap();
    let o = hydrostrut(
        &["simulate", "--input", "in.csv", "--output", "out.csv"],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("central differences"));
    let text = std::fs::read_to_string(d.path().join("out.csv")).unwrap();
    let row: Vec<f64> = text
        .lines()
        .nth(50)
        .unwrap()
        .split(',')
        .map(|s| s.parse().unwrap())
        .collect();
    assert!((row[2] + 0.1).abs() < 1e-9, "velocity {}", row[2]);
}

fn expect_failure(input: &str, needles: &[&str]) {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("bad.csv"), input).unwrap();
    let o = hydrostrut(
        &["simulate", "--input", "bad.csv", "--output", "out.csv"],
        d.path(),
    );
    assert!(!o.status.success());
    let e = stderr(&o);
    for n in needles {
        assert!(e.contains(n), "`{n}` not in: {e}");
    }
    assert!(!e.contains("panicked"), "{e}");
    // no output, not even a partial or temporary one
    let left: Vec<_> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left.len(), 1, "files left: {left:?}");
}

#[test]
fn bad_input_files_name_file_row_and_column() {
    expect_failure(
        "time_s,current_1_a\n0,0\n0.001,0\n",
        &["bad.csv", "missing column `displacement_m`"],
    );
    expect_failure(
        "time_s,displacement_m,current_1_a\n0,0,0\n0.001,x,0\n",
        &["bad.csv", "row 3", "displacement_m", "not a number"],
    );
    expect_failure(
        "time_s,displacement_m,current_1_a\n0,0,0\n0.001,inf,0\n",
        &["row 3", "not a finite number"],
    );
    expect_failure(
        "time_s,displacement_m,current_1_a\n0,0,0\n0.002,0,0\n0.001,0,0\n",
        &["row 4", "time_s", "does not increase"],
    );
    expect_failure(
        "time_s,displacement_m,current_1_a\n0,0,0\n0.001,0,2.0\n",
        &["t = 0.001 s", "current 2 A"],
    );
    // failing half-way through a run leaves no output either: cavitation in rebound at 1.2 A
    let mut csv = String::from("time_s,displacement_m,velocity_m_s,current_1_a\n");
    for k in 0..=100 {
        let t = k as f64 * 0.001;
        csv.push_str(&format!("{t},{},0.6,1.2\n", 0.6 * t));
    }
    expect_failure(&csv, &["cavitate", "t = "]);
}

#[test]
fn configuration_errors_name_the_field() {
    let d = tempfile::tempdir().unwrap();
    let text = String::from_utf8(hydrostrut(&["config"], d.path()).stdout).unwrap();
    std::fs::write(
        d.path().join("c.toml"),
        text.replace("charge_volume_m3 = 0.00016", "charge_volume_m3 = -1.0"),
    )
    .unwrap();
    hydrostrut(
        &[
            "input",
            "sine",
            "--amplitude",
            "0.02",
            "--frequency",
            "1",
            "--output",
            "in.csv",
        ],
        d.path(),
    );
    let o = hydrostrut(
        &[
            "simulate", "--config", "c.toml", "--input", "in.csv", "--output", "o.csv",
        ],
        d.path(),
    );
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
    let o = hydrostrut(
        &[
            "simulate", "--config", "c.toml", "--input", "in.csv", "--output", "o.csv",
        ],
        d.path(),
    );
    assert!(
        !o.status.success() && stderr(&o).contains("viscosity_pa_s"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn demo_writes_the_validation_scenarios() {
    let d = tempfile::tempdir().unwrap();
    let o = hydrostrut(&["demo", "--out", "demo"], d.path());
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "spring_1mm_s.csv",
        "spring_1mm_s.png",
        "spring_1mm_s_vs_displacement.png",
        "damping_600mm_s_0.6A.csv",
        "damping_600mm_s_0.6A.png",
    ] {
        let p = d.path().join("demo").join(f);
        assert!(p.metadata().map(|m| m.len() > 1000).unwrap_or(false), "{f}");
    }
}

#[test]
fn full_layout_simulation_writes_both_accumulators() {
    let d = tempfile::tempdir().unwrap();
    let o = hydrostrut(&["config", "--layout", "full"], d.path());
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("[accumulator_2]")
            && text.contains("normally = \"closed\"")
            && text.contains("[flow_split]")
    );
    std::fs::write(d.path().join("full.toml"), &text).unwrap();
    let o = hydrostrut(
        &[
            "input",
            "triangle",
            "--amplitude",
            "0.04",
            "--velocity",
            "0.4",
            "--current",
            "0.9",
            "--current-2",
            "0.6",
            "--output",
            "in.csv",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let input = std::fs::read_to_string(d.path().join("in.csv")).unwrap();
    assert!(input.lines().next().unwrap().ends_with(",current_2_a"));
    let o = hydrostrut(
        &[
            "simulate",
            "--config",
            "full.toml",
            "--input",
            "in.csv",
            "--output",
            "out.csv",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = std::fs::read_to_string(d.path().join("out.csv")).unwrap();
    let header: Vec<&str> = out.lines().next().unwrap().split(',').collect();
    for c in [
        "p_gas_2_pa",
        "t_gas_2_k",
        "dp_valve_2_pa",
        "q_1_m3_s",
        "q_2_m3_s",
        "equilibrium_error_pa",
    ] {
        assert!(header.contains(&c), "{c} missing");
    }
    let e = header
        .iter()
        .position(|h| *h == "equilibrium_error_pa")
        .unwrap();
    let worst = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(e).unwrap().parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    assert!(worst <= 0.1, "equilibrium error {worst}");
}

#[test]
fn characteristics_are_written() {
    let d = tempfile::tempdir().unwrap();
    let text =
        String::from_utf8(hydrostrut(&["config", "--layout", "full"], d.path()).stdout).unwrap();
    std::fs::write(d.path().join("full.toml"), &text).unwrap();
    let o = hydrostrut(
        &[
            "characterise",
            "spring",
            "--config",
            "full.toml",
            "--out",
            "ch",
            "--speed",
            "0.01",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let table = String::from_utf8(o.stdout).unwrap();
    assert!(
        table.contains("both accumulators") && table.contains("all valves blocked"),
        "{table}"
    );
    let o = hydrostrut(
        &[
            "characterise",
            "damping",
            "--config",
            "full.toml",
            "--out",
            "ch",
            "--currents",
            "0,0.6",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "spring_characteristics.csv",
        "spring_characteristics.png",
        "damping_characteristics.csv",
        "damping_characteristics.png",
    ] {
        assert!(d.path().join("ch").join(f).exists(), "{f}");
    }
    let csv = std::fs::read_to_string(d.path().join("ch/damping_characteristics.csv")).unwrap();
    assert_eq!(
        csv.lines().next().unwrap(),
        "stiff_spring,damping_current_a,frequency_hz,velocity_m_s,damping_force_n"
    );
}

#[test]
fn bench_json_reports_every_scenario() {
    let d = tempfile::tempdir().unwrap();
    let o = hydrostrut(&["bench", "--json"], d.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let s = j["scenarios"].as_array().unwrap();
    assert_eq!(s.len(), 3);
    let defaults = s.iter().filter(|x| x["default"].as_bool().unwrap()).count();
    assert_eq!(defaults, 2);
    for x in s {
        assert!(x["ns_per_step"].as_f64().unwrap() > 0.0);
        assert!(x["steps_per_second"].as_f64().unwrap() > 0.0);
        assert!(x["max_equilibrium_error_pa"].as_f64().unwrap() <= 0.1);
        assert!(x["steps"].as_u64().unwrap() >= 1_000_000);
        assert!(["single", "full"].contains(&x["model"].as_str().unwrap()));
    }
}

#[test]
fn road_input_is_reproducible_and_scaled() {
    let d = tempfile::tempdir().unwrap();
    let args = |out: &str, seed: &str| {
        vec![
            "input",
            "road",
            "--class",
            "D",
            "--length",
            "50",
            "--speed-kmh",
            "20",
            "--seed",
            seed,
            "--scale",
            "0.44",
            "--current",
            "0.3",
            "--output",
            out,
        ]
        .into_iter()
        .map(String::from)
        .collect::<Vec<_>>()
    };
    for (out, seed) in [("a.csv", "3"), ("b.csv", "3"), ("c.csv", "4")] {
        let a = args(out, seed);
        let o = hydrostrut(&a.iter().map(String::as_str).collect::<Vec<_>>(), d.path());
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let read = |f: &str| std::fs::read_to_string(d.path().join(f)).unwrap();
    assert_eq!(read("a.csv"), read("b.csv"));
    assert_ne!(read("a.csv"), read("c.csv"));
    let text = read("a.csv");
    assert!(text.starts_with("time_s,displacement_m,velocity_m_s,current_1_a\n0,0,"));
    // 50 m at 20 km/h: 9 s at 1 ms
    assert_eq!(text.lines().count(), 1 + 9001);
    let o = hydrostrut(
        &[
            "input",
            "road",
            "--class",
            "Z",
            "--length",
            "50",
            "--speed-kmh",
            "20",
            "--output",
            "z.csv",
        ],
        d.path(),
    );
    assert!(!o.status.success() && stderr(&o).contains("A to H"));
}

#[test]
fn response_times_are_simulated_and_extracted_from_recordings() {
    let d = tempfile::tempdir().unwrap();
    let o = hydrostrut(
        &[
            "characterise",
            "response",
            "--out",
            "r",
            "--currents",
            "0,1.2",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(d.path().join("r/response_times.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3);
    assert!(d.path().join("r/response_times.png").exists());
    // the same extraction on a recording: a first-order rise with a 40 ms time constant
    let mut rec = String::from("time_s,dp_valve_1_pa\n");
    for k in 0..=600 {
        let t = k as f64 * 1e-3;
        let dp = if t < 0.3 {
            1e5
        } else {
            1e5 + 9e5 * (1.0 - (-(t - 0.3) / 0.04).exp())
        };
        rec.push_str(&format!("{t},{dp}\n"));
    }
    std::fs::write(d.path().join("rec.csv"), rec).unwrap();
    let o = hydrostrut(
        &[
            "characterise",
            "response",
            "--measured",
            "rec.csv",
            "--step-time",
            "0.3",
            "--out",
            "r",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("response time (63 %) 39.8 ms")
            || text.contains("response time (63 %) 39.7 ms"),
        "{text}"
    );
}

#[test]
fn compare_reports_agreement_with_a_recording() {
    let d = tempfile::tempdir().unwrap();
    // a "measurement": the model's own run with noise on the force, and an extra column
    hydrostrut(
        &[
            "input",
            "triangle",
            "--amplitude",
            "0.03",
            "--velocity",
            "0.3",
            "--current",
            "0.6",
            "--output",
            "in.csv",
        ],
        d.path(),
    );
    hydrostrut(
        &["simulate", "--input", "in.csv", "--output", "sim.csv"],
        d.path(),
    );
    let sim = std::fs::read_to_string(d.path().join("sim.csv")).unwrap();
    let mut lines = sim.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let mut rec = String::from("time_s,displacement_m,current_1_a,force_n,p_gas_1_pa,channel_x\n");
    for (k, l) in lines.enumerate() {
        let v: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
        let noise = 20.0 * ((k as f64 * 1.7).sin());
        rec.push_str(&format!(
            "{},{},{},{},{},7\n",
            v[col("time_s")],
            v[col("displacement_m")],
            v[col("current_cmd_1_a")],
            v[col("force_n")] + noise,
            v[col("p_gas_1_pa")]
        ));
    }
    std::fs::write(d.path().join("rec.csv"), rec).unwrap();
    let o = hydrostrut(
        &["compare", "--measured", "rec.csv", "--out", "cmp", "--json"],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let m = j["metrics"].as_array().unwrap();
    let force = m.iter().find(|x| x["name"] == "force_n").unwrap();
    // the recording has no velocity: the model derives it by central differences, which at the
    // triangle's corners differs from the exact one; the rest is the 20 N noise
    assert!(force["correlation"].as_f64().unwrap() > 0.99, "{force}");
    assert!(force["nrmse"].as_f64().unwrap() < 0.05, "{force}");
    let gas = m.iter().find(|x| x["name"] == "p_gas_1_pa").unwrap();
    assert!(gas["nrmse"].as_f64().unwrap() < 1e-3, "{gas}");
    assert!(
        d.path().join("cmp/force_time.png").exists()
            && d.path().join("cmp/force_displacement.png").exists()
    );
    // a missing required column is named
    std::fs::write(
        d.path().join("bad.csv"),
        "time_s,displacement_m,current_1_a\n0,0,0\n0.001,0,0\n",
    )
    .unwrap();
    let o = hydrostrut(&["compare", "--measured", "bad.csv"], d.path());
    assert!(
        !o.status.success() && stderr(&o).contains("missing column `force_n`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn fits_write_tables_the_model_reads() {
    let d = tempfile::tempdir().unwrap();
    std::fs::create_dir(d.path().join("recs")).unwrap();
    for (i, v) in [("0", "0.1"), ("0", "0.2"), ("0.6", "0.1"), ("0.6", "0.3")] {
        hydrostrut(
            &[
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
            ],
            d.path(),
        );
        let out = format!("recs/rec_{i}_{v}.csv");
        assert!(hydrostrut(
            &["simulate", "--input", "in.csv", "--output", &out],
            d.path()
        )
        .status
        .success());
    }
    let o = hydrostrut(
        &[
            "fit",
            "valve",
            "--recordings",
            "recs",
            "--output",
            "map.csv",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let map = std::fs::read_to_string(d.path().join("map.csv")).unwrap();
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
    let o = hydrostrut(
        &[
            "fit",
            "friction",
            "--recordings",
            "recs",
            "--output",
            "friction.csv",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read_to_string(d.path().join("friction.csv"))
        .unwrap()
        .contains("velocity_m_s,friction_n"));
    std::fs::create_dir(d.path().join("empty")).unwrap();
    let o = hydrostrut(
        &[
            "fit",
            "valve",
            "--recordings",
            "empty",
            "--output",
            "m2.csv",
        ],
        d.path(),
    );
    assert!(!o.status.success() && stderr(&o).contains("no .csv recordings"));
    assert!(!d.path().join("m2.csv").exists());
}

#[test]
fn fit_spring_reports_field_names_and_writes_a_configuration() {
    let d = tempfile::tempdir().unwrap();
    // a recording made with a 0.15 l charge volume, fitted from the default 0.16 l
    let text = String::from_utf8(hydrostrut(&["config"], d.path()).stdout).unwrap();
    std::fs::write(
        d.path().join("truth.toml"),
        text.replace("charge_volume_m3 = 0.00016", "charge_volume_m3 = 0.00015"),
    )
    .unwrap();
    hydrostrut(
        &[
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
        ],
        d.path(),
    );
    assert!(hydrostrut(
        &[
            "simulate",
            "--config",
            "truth.toml",
            "--input",
            "in.csv",
            "--output",
            "rec.csv"
        ],
        d.path()
    )
    .status
    .success());
    let o = hydrostrut(
        &[
            "fit",
            "spring",
            "--recording",
            "rec.csv",
            "--parameters",
            "charge_volume_m3",
            "--json",
            "--output",
            "fitted.toml",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let v = j["charge_volume_m3"]["value"].as_f64().unwrap();
    assert!((v / 0.15e-3 - 1.0).abs() < 1e-4, "{v}");
    let fitted = std::fs::read_to_string(d.path().join("fitted.toml")).unwrap();
    assert!(
        fitted.contains("charge_volume_m3 = 0.0001499")
            || fitted.contains("charge_volume_m3 = 0.00015"),
        "{fitted}"
    );
    let o = hydrostrut(
        &[
            "fit",
            "spring",
            "--recording",
            "rec.csv",
            "--parameters",
            "volume_m3,bulk_modulus_pa",
        ],
        d.path(),
    );
    assert!(!o.status.success() && stderr(&o).contains("ratio"));
}
