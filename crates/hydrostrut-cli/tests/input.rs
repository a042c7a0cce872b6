//! `hydrostrut input`: roads reproducible from their seed and scaled.

mod common;

use common::{stderr, Dir};

#[test]
fn road_input_is_reproducible_and_scaled() {
    let d = Dir::new();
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
        d.ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    }
    let read = |f: &str| std::fs::read_to_string(d.path().join(f)).unwrap();
    assert_eq!(read("a.csv"), read("b.csv"));
    assert_ne!(read("a.csv"), read("c.csv"));
    let text = read("a.csv");
    assert!(text.starts_with("time_s,displacement_m,velocity_m_s,current_1_a\n0,0,"));
    // 50 m at 20 km/h: 9 s at 1 ms
    assert_eq!(text.lines().count(), 1 + 9001);
    let o = d.run(&[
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
    ]);
    assert!(!o.status.success() && stderr(&o).contains("A to H"));
}

#[test]
fn road_parameters_out_of_range_are_clear_errors_not_panics_or_nan() {
    let d = Dir::new();
    let base = ["input", "road", "--class", "D", "--output", "r.csv"];
    for (extra, what) in [
        (vec!["--length", "1e20", "--speed-kmh", "20"], "length"),
        (vec!["--length", "1e300", "--speed-kmh", "20"], "length"),
        (
            vec!["--length", "100", "--speed-kmh", "20", "--dt", "1e-300"],
            "length",
        ),
        (
            vec!["--length", "100", "--speed-kmh", "20", "--scale", "nan"],
            "scale",
        ),
        (
            vec!["--length", "100", "--speed-kmh", "20", "--scale", "inf"],
            "scale",
        ),
        (vec!["--length", "100", "--speed-kmh", "1e300"], "speed"),
        (
            vec!["--length", "100", "--speed-kmh", "20", "--n-max", "1e-300"],
            "n_max",
        ),
        (
            vec!["--length", "100", "--speed-kmh", "20", "--n-max", "1e6"],
            "Nyquist",
        ),
    ] {
        let mut args: Vec<&str> = base.to_vec();
        args.extend(extra.iter());
        let o = d.run(&args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
        assert!(e.contains(what) && !e.contains("panicked"), "{args:?}: {e}");
        assert!(!d.path().join("r.csv").exists(), "{args:?} wrote a file");
    }
    // the default stops at the ISO 8608 classification range, 2.83 cycles/m
    let o = d.run(&["input", "road", "--help"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("2.83"));
}
