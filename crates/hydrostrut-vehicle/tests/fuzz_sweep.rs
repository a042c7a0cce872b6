//! A seeded fuzz test of the sweep's parsers and runner (issue 18): thousands of mutated sweep
//! specs and vehicle files, loaded as the command line and Python load them. Each must be
//! refused with a message, or give a sweep whose size is within its bounds and whose runs
//! (the short ones are run) give a row: finite metrics when it succeeded, a reason when not.
//! Never a panic; nothing is sized by an unchecked value (a hostile size would abort the test).

use hydrostrut::input::road::SplitMix64;
use hydrostrut_vehicle::sweep::load::load;
use hydrostrut_vehicle::sweep::runner::MAX_RUNS;
use std::panic::{catch_unwind, AssertUnwindSafe};

const SPEC: &str = r#"vehicle = "v.toml"
metrics = ["weighted_rms_m_s2", "dynamic_tyre_load_ratio", "travel_m.rms"]
[run]
duration_s = 0.05
roads = ["iso:C", "flat"]
speeds_kmh = [36.0]
seeds = [1, 2]
controllers = ["passive", "skyhook"]
events = ["bump:0.2,0.05,0.5"]
[design]
kind = "grid"
points = 3
seed = 7
[[factor]]
name = "accumulators.total_volume_m3"
values = [0.27e-3, 0.4e-3]
[[factor]]
name = "controller.delay_s"
range = [0.0, 0.01]
steps = 2
[[factor]]
name = "tyre.contact_length_m"
values = [0.0, 0.2]
"#;

/// Values a hostile tester types.
const HOSTILE: [&str; 24] = [
    "0",
    "-1",
    "1e-300",
    "1e-9",
    "1e308",
    "-1e308",
    "nan",
    "inf",
    "-inf",
    "9223372036854775807",
    "18446744073709551615",
    "1000000000000",
    "1e12",
    "0.5",
    "3",
    "\"x\"",
    "[]",
    "[1e308, 1e308]",
    "[0, 0.3, 0.6]",
    "\"lhs\"",
    "\"iso:Q\"",
    "[\"bump:10,1e308,0.5\"]",
    "true",
    "1e6",
];

fn pick<'a>(rng: &mut SplitMix64, items: &[&'a str]) -> &'a str {
    items[((rng.next_f64() * items.len() as f64) as usize).min(items.len() - 1)]
}

/// `text` with one to three mutations: a value replaced by a hostile one, a line dropped or
/// repeated, a byte changed, a cut.
fn mutate(text: &str, rng: &mut SplitMix64) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for _ in 0..1 + (rng.next_f64() * 3.0) as usize {
        let k = ((rng.next_f64() * lines.len() as f64) as usize).min(lines.len() - 1);
        match (rng.next_f64() * 5.0) as usize {
            0 | 1 => {
                if let Some((key, _)) = lines[k].split_once(" = ") {
                    lines[k] = format!("{key} = {}", pick(rng, &HOSTILE));
                }
            }
            2 => {
                lines.remove(k);
                if lines.is_empty() {
                    lines.push(String::new());
                }
            }
            3 => {
                let l = lines[k].clone();
                lines.insert(k, l);
            }
            _ => {
                let mut b = lines[k].clone().into_bytes();
                if !b.is_empty() {
                    let j = ((rng.next_f64() * b.len() as f64) as usize).min(b.len() - 1);
                    b[j] = b"0123456789.-e,[]\"=x "[(rng.next_f64() * 20.0) as usize % 20];
                }
                lines[k] = String::from_utf8_lossy(&b).into_owned();
            }
        }
    }
    lines.join("\n") + "\n"
}

#[test]
fn mutated_specs_and_vehicle_files_are_refused_or_run_never_panic() {
    let dir = std::env::temp_dir().join(format!("hydrostrut-fuzz-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let vehicle = hydrostrut_vehicle::config::render(&Default::default()).unwrap();
    let mut rng = SplitMix64::new(20261217);
    let (mut cases, mut refused, mut ran, mut failed_rows, mut panics) = (0, 0, 0, 0, Vec::new());
    for case in 0..2500 {
        // mostly the spec; every third case the vehicle file instead
        let (spec, v) = if case % 3 == 2 {
            (SPEC.to_string(), mutate(&vehicle, &mut rng))
        } else {
            (mutate(SPEC, &mut rng), vehicle.clone())
        };
        std::fs::write(dir.join("s.toml"), &spec).unwrap();
        std::fs::write(dir.join("v.toml"), &v).unwrap();
        cases += 1;
        let pick_run = rng.next_f64();
        let outcome = catch_unwind(AssertUnwindSafe(|| match load(&dir.join("s.toml")) {
            Err(e) => {
                assert!(!e.trim().is_empty(), "an empty message");
                (true, 0, 0)
            }
            Ok((sweep, _)) => {
                assert!(
                    (1..=MAX_RUNS).contains(&sweep.len()),
                    "{} runs",
                    sweep.len()
                );
                if sweep.steps_per_run() > 200 {
                    return (false, 0, 0); // a long run: its size was checked, not run here
                }
                let i = ((pick_run * sweep.len() as f64) as usize).min(sweep.len() - 1);
                let row = sweep.try_run(i).unwrap();
                assert!(sweep.try_run(sweep.len()).is_err());
                match &row.error {
                    None => {
                        for (name, m) in sweep.metric_names().iter().zip(&row.metrics) {
                            assert!(m.is_finite(), "run {i}: {name} = {m} in an ok row");
                        }
                        (false, 1, 0)
                    }
                    Some(e) => {
                        assert!(!e.trim().is_empty());
                        (false, 1, 1)
                    }
                }
            }
        }));
        match outcome {
            Ok((r, n, f)) => {
                refused += usize::from(r);
                ran += n;
                failed_rows += f;
            }
            Err(_) => panics.push(case),
        }
        if panics.len() == 1 && panics[0] == case {
            eprintln!("case {case} panicked:\n--- spec\n{spec}\n--- vehicle\n{v}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
    eprintln!(
        "fuzz: {cases} cases, {refused} refused with a message, {ran} runs ({failed_rows} failed rows), {} panics",
        panics.len()
    );
    assert!(panics.is_empty(), "panics in cases {panics:?}");
    // the mutations reach every outcome
    assert!(
        refused > 1500 && ran > 300 && failed_rows >= 1,
        "{refused} {ran} {failed_rows}"
    );
}
