//! The fits recover known parameters from recordings that the model itself generates (with
//! added noise): valve-map points within 1 % (+ 200 Pa) of the map that made them, friction within
//! 2 % (+ 2 N) of the table that made it.

use hydrostrut::config::StrutConfig;
use hydrostrut::input::road::SplitMix64;
use hydrostrut::input::signal;
use hydrostrut::simulate::simulate_collect;
use hydrostrut_lab::fit::{friction_points, valve_points, SegmentOptions};
use std::path::Path;

fn noise(r: &mut SplitMix64) -> f64 {
    // roughly normal: sum of 4 uniforms, unit variance
    ((0..4).map(|_| r.next_f64()).sum::<f64>() - 2.0) * 3f64.sqrt()
}

#[test]
fn valve_map_points_are_recovered() {
    let strut = StrutConfig::test_layout().build(Path::new(".")).unwrap();
    let mut rng = SplitMix64::new(42);
    let mut recordings = Vec::new();
    for i in [0.0, 0.3, 0.6, 0.9, 1.2] {
        for v in [0.05, 0.1, 0.2, 0.3, 0.4] {
            let s = signal::triangle(0.03, v, 1.0, 1e-3, i, None).unwrap();
            let rows = simulate_collect(&strut, &s).unwrap();
            if rows.iter().any(|o| o.cavity_m3 > 0.0) {
                // the rebound cavitates: the drop measured there is the column's, not the valve's
                continue;
            }
            let mut text = String::from("time_s,displacement_m,current_1_a,dp_valve_1_pa\n");
            for o in &rows {
                let dp =
                    o.dp_valve_1_pa * (1.0 + 0.005 * noise(&mut rng)) + 100.0 * noise(&mut rng);
                text.push_str(&format!(
                    "{},{},{},{}\n",
                    o.time_s, o.displacement_m, o.current_cmd_1_a, dp
                ));
            }
            recordings.push((format!("i{i}_v{v}.csv"), text));
        }
    }
    let pts = valve_points(&recordings, &SegmentOptions::default()).unwrap();
    assert!(
        pts.len() >= 3 * recordings.len() - 5,
        "{} points from {} recordings",
        pts.len(),
        recordings.len()
    );
    let map = strut.valve_map();
    for [v, i, dp] in pts {
        let truth = map.pressure_drop(v, i);
        assert!(
            (dp - truth).abs() <= 0.01 * truth.abs() + 200.0,
            "v {v} i {i}: {dp} vs {truth}"
        );
    }
}

#[test]
fn friction_is_recovered_from_slow_tests() {
    let strut = StrutConfig::test_layout().build(Path::new(".")).unwrap();
    let a = strut.area_m2();
    let mut rng = SplitMix64::new(7);
    let mut recordings = Vec::new();
    for v in [0.001, 0.002, 0.005, 0.01, 0.05] {
        let amp = (v * 20.0f64).min(0.03);
        let s = signal::triangle(amp, v, 1.0, 1e-3, 0.0, None).unwrap();
        let rows = simulate_collect(&strut, &s).unwrap();
        let mut text = String::from("time_s,displacement_m,force_n,p_strut_pa\n");
        for o in &rows {
            text.push_str(&format!(
                "{},{},{},{}\n",
                o.time_s,
                o.displacement_m,
                o.force_n + 3.0 * noise(&mut rng),
                o.p_strut_pa
            ));
        }
        recordings.push((format!("v{v}.csv"), text));
    }
    let pts = friction_points(&recordings, a, 101_325.0, &SegmentOptions::default()).unwrap();
    assert_eq!(pts.len(), 10, "{pts:?}"); // one per speed and direction
    for [v, f] in pts {
        let truth = strut.friction().force(v);
        assert!(
            (f - truth).abs() <= 0.02 * truth.abs() + 2.0,
            "v {v}: {f} vs {truth}"
        );
    }
}
