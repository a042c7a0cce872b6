//! `hydrostrut compare`: agreement with a recording.

mod common;

use common::{stderr, Dir};

#[test]
fn compare_reports_agreement_with_a_recording() {
    let d = Dir::new();
    // a "measurement": the model's own run with noise on the force, and an extra column
    d.run(&[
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
    ]);
    d.run(&["simulate", "--input", "in.csv", "--output", "sim.csv"]);
    let sim = d.read("sim.csv");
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
    d.write("rec.csv", rec);
    let o = d.ok(&["compare", "--measured", "rec.csv", "--out", "cmp", "--json"]);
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
        j["velocity"]
            .as_str()
            .unwrap()
            .contains("central differences"),
        "{j}"
    );
    // the filter, asked for, is named in the table and the JSON; a bad window is refused
    let o = d.ok(&[
        "compare",
        "--measured",
        "rec.csv",
        "--out",
        "cmp",
        "--velocity-window",
        "21",
    ]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("velocity: derived from the displacement by a Savitzky-Golay filter (21 samples, order 3)"), "{text}");
    let e = d.run(&[
        "compare",
        "--measured",
        "rec.csv",
        "--out",
        "cmp",
        "--velocity-window",
        "20",
    ]);
    assert!(
        !e.status.success() && stderr(&e).contains("must be an odd number"),
        "{}",
        stderr(&e)
    );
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
    let o = d.run(&["compare", "--measured", "bad.csv"]);
    assert!(
        !o.status.success() && stderr(&o).contains("missing column `force_n`"),
        "{}",
        stderr(&o)
    );
}
