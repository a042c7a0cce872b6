//! `fit_response` recovers the valve's closing and opening time constants from current-step
//! recordings that the model made with other constants (and pressure noise).

use hydrostrut::config::StrutConfig;
use hydrostrut::input::road::SplitMix64;
use hydrostrut::input::signal;
use hydrostrut::simulate::simulate_collect;
use hydrostrut_lab::fit::fit_response;
use std::path::Path;

fn recording(truth: &StrutConfig, from: f64, to: f64, seed: u64) -> String {
    let strut = truth.build(Path::new(".")).unwrap();
    let s = signal::current_step(0.06, 0.1, from, to, None, 1e-3).unwrap();
    let rows = simulate_collect(&strut, &s).unwrap();
    let mut rng = SplitMix64::new(seed);
    let mut csv = String::from("time_s,displacement_m,velocity_m_s,current_1_a,dp_valve_1_pa\n");
    for o in &rows {
        // 0.2 % noise on the drop
        let n = 1.0 + 0.002 * (((0..12).map(|_| rng.next_f64()).sum::<f64>()) - 6.0);
        csv.push_str(&format!(
            "{},{},{},{},{}\n",
            o.time_s,
            o.displacement_m,
            o.velocity_m_s,
            o.current_cmd_1_a,
            o.dp_valve_1_pa * n
        ));
    }
    csv
}

#[test]
fn closing_and_opening_time_constants_are_recovered() {
    let mut truth = StrutConfig::test_layout();
    truth.valve_1.closing_time_constant_s = 0.025;
    truth.valve_1.opening_time_constant_s = 0.010;
    let steps = [
        (0.0, 0.9),
        (0.0, 1.2),
        (0.3, 0.9),
        (0.9, 0.0),
        (1.2, 0.0),
        (1.2, 0.6),
    ];
    let recordings: Vec<(String, String)> = steps
        .iter()
        .enumerate()
        .map(|(k, &(a, b))| {
            (
                format!("step_{a}_{b}.csv"),
                recording(&truth, a, b, k as u64 + 1),
            )
        })
        .collect();
    // start from the defaults (40 ms both)
    let start = StrutConfig::test_layout();
    let data = hydrostrut::io::load_data(&start, Path::new(".")).unwrap();
    let fit = fit_response(&start, &data, &recordings, "dp_valve_1_pa", 0.03).unwrap();
    let closing = fit.closing_time_constant_s.unwrap();
    let opening = fit.opening_time_constant_s.unwrap();
    eprintln!("closing {closing:.5} s (truth 0.025), opening {opening:.5} s (truth 0.010)");
    assert!((closing / 0.025 - 1.0).abs() < 0.03, "{closing}");
    assert!((opening / 0.010 - 1.0).abs() < 0.05, "{opening}");
    for s in &fit.steps {
        assert!((s.model_s - s.measured_s).abs() < 1.5e-3, "{s:?}");
    }
    // a recording with two steps is refused, naming it
    let two = &recordings[0].1;
    let mut lines: Vec<String> = two.lines().map(String::from).collect();
    for l in lines.iter_mut().skip(10).take(5) {
        let mut c: Vec<String> = l.split(',').map(String::from).collect();
        c[3] = "0.6".into();
        *l = c.join(",");
    }
    let bad = vec![("two.csv".to_string(), lines.join("\n"))];
    let e = fit_response(&start, &data, &bad, "dp_valve_1_pa", 0.03).unwrap_err();
    assert!(
        e.to_string().contains("two.csv") && e.to_string().contains("changes"),
        "{e}"
    );
}
