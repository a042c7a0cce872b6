//! `hydrostrut demo` and `hydrostrut bench`.

mod common;

use common::Dir;

#[test]
fn demo_writes_the_validation_scenarios() {
    let d = Dir::new();
    d.ok(&["demo", "--out", "demo"]);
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
fn bench_json_reports_every_scenario() {
    let d = Dir::new();
    let o = d.ok(&["bench", "--json"]);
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
    let v = &j["vehicle"];
    for key in [
        "quarter_car_ns_per_step",
        "run_loop_ns_per_step",
        "strut_alone_ns_per_step",
    ] {
        assert!(v[key].as_f64().unwrap() > 0.0, "{key}");
    }
    assert!(v["steps"].as_u64().unwrap() >= 1_000_000);
    // the figures name their build: the tests run a release build for the architecture's
    // baseline unless RUSTFLAGS asked for more
    let b = &j["build"];
    assert_eq!(b["arch"].as_str().unwrap(), std::env::consts::ARCH);
    assert_eq!(
        b["profile"].as_str().unwrap(),
        if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        }
    );
    let features = b["target_features"].as_array().unwrap();
    assert_eq!(
        features.iter().any(|f| f == "fma"),
        cfg!(target_feature = "fma"),
        "{features:?}"
    );
}
