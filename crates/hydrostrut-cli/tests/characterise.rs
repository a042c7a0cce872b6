//! `hydrostrut characterise`: spring and damping characteristics, response times.

mod common;

use common::Dir;

#[test]
fn characteristics_are_written() {
    let d = Dir::new();
    let text = String::from_utf8(d.run(&["config", "--layout", "full"]).stdout).unwrap();
    d.write("full.toml", &text);
    let o = d.ok(&[
        "characterise",
        "spring",
        "--config",
        "full.toml",
        "--out",
        "ch",
        "--speed",
        "0.01",
    ]);
    let table = String::from_utf8(o.stdout).unwrap();
    assert!(
        table.contains("both accumulators") && table.contains("all valves blocked"),
        "{table}"
    );
    d.ok(&[
        "characterise",
        "damping",
        "--config",
        "full.toml",
        "--out",
        "ch",
        "--currents",
        "0,0.6",
    ]);
    for f in [
        "spring_characteristics.csv",
        "spring_characteristics.png",
        "damping_characteristics.csv",
        "damping_characteristics.png",
    ] {
        assert!(d.path().join("ch").join(f).exists(), "{f}");
    }
    let csv = d.read("ch/damping_characteristics.csv");
    assert_eq!(
        csv.lines().next().unwrap(),
        "stiff_spring,damping_current_a,frequency_hz,velocity_m_s,damping_force_n"
    );
}

#[test]
fn response_times_are_simulated_and_extracted_from_recordings() {
    let d = Dir::new();
    d.ok(&[
        "characterise",
        "response",
        "--out",
        "r",
        "--currents",
        "0,1.2",
    ]);
    let csv = d.read("r/response_times.csv");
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
    d.write("rec.csv", rec);
    let o = d.ok(&[
        "characterise",
        "response",
        "--measured",
        "rec.csv",
        "--step-time",
        "0.3",
        "--out",
        "r",
    ]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("response time (63 %) 39.8 ms")
            || text.contains("response time (63 %) 39.7 ms"),
        "{text}"
    );
}

#[test]
fn spring_characteristics_of_the_full_layout_with_the_lock_up_rate() {
    let d = Dir::new();
    let o = d.ok(&["characterise", "spring", "--layout", "full", "--out", "s"]);
    let text = common::stdout(&o);
    assert_eq!(text.matches("N/mm at -10..-20 mm").count(), 3, "{text}");
    // the locked strut: A^2 beta / V_strut_side = 8.1 N/um
    assert!(
        text.contains("all valves blocked") && text.contains("8.09 N/um"),
        "{text}"
    );
}
