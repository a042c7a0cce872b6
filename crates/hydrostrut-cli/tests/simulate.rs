//! `hydrostrut simulate`: every column, the derived velocity, the full layout, and input files that fail with file, row and column named and nothing written.

mod common;

use common::{stderr, Dir};

#[test]
fn triangle_then_simulate_writes_every_column() {
    let d = Dir::new();
    d.ok(&[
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
    ]);
    d.ok(&[
        "simulate", "--input", "tri.csv", "--output", "out.csv", "--plot", "f.svg",
    ]);
    let text = d.read("out.csv");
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
    // the single layout's oil account is written too (chosen by branch, not by position), and
    // it balances: displaced = received + stored + cavity
    let names: Vec<&str> = header.split(',').collect();
    assert!(!names.contains(&"p_gas_2_pa") && !names.contains(&"oil_received_2_m3"));
    let col = |n: &str| names.iter().position(|h| *h == n).unwrap();
    let (dis, rec, sto, cav) = (
        col("oil_displaced_m3"),
        col("oil_received_1_m3"),
        col("oil_stored_m3"),
        col("cavity_m3"),
    );
    let mut largest: f64 = 0.0;
    for line in text.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        largest = largest.max(v[dis].abs());
        let gap = v[dis] - v[rec] - v[sto] - v[cav];
        assert!(
            gap.abs() <= 1e-9 * v[dis].abs().max(1e-9),
            "oil gap {gap:e} at t = {} s",
            v[0]
        );
    }
    assert!(largest > 1e-5, "the piston displaced {largest:e} m3 of oil");
}

#[test]
fn simulate_derives_velocity_when_the_input_has_none() {
    let d = Dir::new();
    let mut csv = String::from("time_s,displacement_m,current_1_a\n");
    for k in 0..=100 {
        let t = k as f64 * 0.001;
        csv.push_str(&format!("{t},{},0.3\n", -0.1 * t));
    }
    d.write("in.csv", csv);
    let o = d.ok(&["simulate", "--input", "in.csv", "--output", "out.csv"]);
    assert!(stderr(&o).contains("central differences"));
    let text = d.read("out.csv");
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
    let d = Dir::new();
    d.write("bad.csv", input);
    let o = d.run(&["simulate", "--input", "bad.csv", "--output", "out.csv"]);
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
    // failing half-way through a run leaves no output either: the accumulator bottoms out
    let mut csv = String::from("time_s,displacement_m,velocity_m_s,current_1_a\n");
    for k in 0..=100 {
        let t = k as f64 * 0.001;
        csv.push_str(&format!("{t},{},-5,0\n", -5.0 * t));
    }
    expect_failure(&csv, &["no gas volume left", "t = "]);
}

#[test]
fn full_layout_simulation_writes_both_accumulators() {
    let d = Dir::new();
    let o = d.run(&["config", "--layout", "full"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("[accumulator_2]")
            && text.contains("normally = \"closed\"")
            && text.contains("[flow_split]")
    );
    d.write("full.toml", &text);
    d.ok(&[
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
    ]);
    let input = d.read("in.csv");
    assert!(input.lines().next().unwrap().ends_with(",current_2_a"));
    d.ok(&[
        "simulate",
        "--config",
        "full.toml",
        "--input",
        "in.csv",
        "--output",
        "out.csv",
    ]);
    let out = d.read("out.csv");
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
fn an_input_that_overflows_the_model_is_a_step_error_not_an_infinite_force() {
    let d = Dir::new();
    d.write(
        "in.csv",
        "time_s,displacement_m,velocity_m_s,current_1_a\n0,0,0,0\n0.001,0,-1e308,0\n0.002,0,0,0\n",
    );
    let o = d.run(&["simulate", "--input", "in.csv", "--output", "o.csv"]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("t = 0.001 s") && e.contains("not finite"), "{e}");
    assert!(!d.path().join("o.csv").exists());
}

#[test]
fn a_described_circuit_of_three_branches_simulates_and_writes_every_branch() {
    let d = Dir::new();
    let o = d.ok(&["config", "--topology", "4s4cvd", "--as-circuit"]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("layout = \"circuit\"") && text.contains("[[branch]]"));
    // a third accumulator, 0.1 l at 3 MPa, behind a shim pack and a floating piston's seal
    let acc1 = text.split("[accumulator_1]").nth(1).unwrap();
    let acc1 = acc1.split("\n[").next().unwrap();
    let acc3 = acc1
        .replace(
            "charge_pressure_pa = 3650000.0",
            "charge_pressure_pa = 3000000.0",
        )
        .replace("charge_volume_m3 = 0.00011", "charge_volume_m3 = 0.0001");
    assert_ne!(acc3, acc1, "the third accumulator differs from the first");
    let three = format!(
        "{text}\n[accumulator_3]{acc3}\n[[branch]]\nname = \"third\"\npath = [\n  {{ kind = \"shim_pack\", bleed_m2 = 3e-6, crack_pa = 8e5, resistance_pa_s_m3 = 4e9 }},\n  {{ kind = \"seal\", breakaway_pa = 2e4, smoothing_m3_s = 5e-6 }},\n]\n"
    );
    d.write("three.toml", &three);
    d.ok(&[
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
    ]);
    d.ok(&[
        "simulate",
        "--config",
        "three.toml",
        "--input",
        "in.csv",
        "--output",
        "out.csv",
    ]);
    let out = d.read("out.csv");
    let header: Vec<&str> = out.lines().next().unwrap().split(',').collect();
    for c in [
        "p_gas_3_pa",
        "q_3_m3_s",
        "valve_power_3_w",
        "oil_received_3_m3",
    ] {
        assert!(header.contains(&c), "{c} missing from {header:?}");
    }
    assert!(!header.contains(&"p_gas_4_pa"));
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let cols: Vec<usize> = [
        "oil_received_1_m3",
        "oil_received_2_m3",
        "oil_received_3_m3",
        "oil_stored_m3",
        "cavity_m3",
        "oil_displaced_m3",
    ]
    .iter()
    .map(|c| col(c))
    .collect();
    let (mut worst, mut third) = (0.0f64, 0.0f64);
    for line in out.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let oil = v[cols[0]] + v[cols[1]] + v[cols[2]] + v[cols[3]] - v[cols[4]] - v[cols[5]];
        worst = worst.max(oil.abs());
        third = third.max(v[cols[2]].abs());
    }
    assert!(third > 1e-6, "the third accumulator took oil ({third} m3)");
    assert!(worst < 1e-12, "oil balance from the CSV {worst} m3");
    // its accumulator removed: refused by name, nothing written
    let broken = three.replacen("[accumulator_3]", "[accumulator_x]", 1);
    d.write("broken.toml", &broken);
    let o = d.run(&[
        "simulate",
        "--config",
        "broken.toml",
        "--input",
        "in.csv",
        "--output",
        "b.csv",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("accumulator_x"), "{}", stderr(&o));
    assert!(!d.path().join("b.csv").exists());
}
