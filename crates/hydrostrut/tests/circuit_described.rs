//! A circuit described in TOML (`layout = "circuit"`): every preset written element by element
//! is the same strut (the 4s4 and passive presets bit for bit, the 4S4CVD's layouts to the
//! circuit model's agreement with their own); a hand-written three-accumulator strut runs and
//! writes its third branch's columns; hostile descriptions are refused by name; a seeded fuzz of
//! the description never panics and never gives a non-finite output.

use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut::io::{parse_config, render_config};
use hydrostrut::strut::{
    output_columns, StepOutput, Strut, StrutInput, StrutModel, OUTPUT_COLUMNS,
};
use std::path::Path;

fn drive(t: f64) -> StrutInput {
    let w = 2.0 * std::f64::consts::PI;
    StrutInput {
        displacement_m: -0.03 * (w * 1.5 * t).sin() - 0.004 * (w * 11.0 * t).sin(),
        velocity_m_s: -0.03 * w * 1.5 * (w * 1.5 * t).cos()
            - 0.004 * w * 11.0 * (w * 11.0 * t).cos(),
        current_1_a: if (t * 2.0) as usize % 2 == 0 {
            0.0
        } else {
            1.2
        },
        current_2_a: if (t * 3.0) as usize % 3 == 1 {
            1.5
        } else {
            0.0
        },
    }
}

/// Runs `steps` steps of [`drive`], its currents held within what the strut takes (a passive
/// circuit takes none).
fn run(s: &Strut, steps: usize) -> Result<Vec<StepOutput>, String> {
    Ok(run_values(s, steps)?.into_iter().map(|r| r.0).collect())
}

/// As [`run`], each step's outputs with the values of every column (a circuit's further
/// branches' from its state, as a writer of rows reads them).
fn run_values(s: &Strut, steps: usize) -> Result<Vec<(StepOutput, Vec<f64>)>, String> {
    let dt = 5e-4;
    let max = |k: usize| {
        if k < s.accumulators() || s.circuit().is_some() {
            s.max_current_a(k)
        } else {
            0.0
        }
    };
    let (m1, m2) = (max(0), max(1));
    let input = |t: f64| {
        let mut i = drive(t);
        i.current_1_a = i.current_1_a.min(m1);
        i.current_2_a = i.current_2_a.min(m2);
        i
    };
    let (mut st, o) = s.start(0.0, &input(0.0)).map_err(|e| e.to_string())?;
    let mut out = vec![(o, s.values(&st, &o).to_vec())];
    for k in 1..=steps {
        let o = s
            .step(&mut st, dt, &input(k as f64 * dt))
            .map_err(|e| e.to_string())?;
        out.push((o, s.values(&st, &o).to_vec()));
    }
    Ok(out)
}

/// The configuration through its printed text, as a user's file would be.
fn through_text(cfg: &StrutConfig) -> StrutConfig {
    let text = render_config(cfg).unwrap();
    parse_config(&text, "described.toml").unwrap()
}

#[test]
fn the_presets_written_as_circuits_are_the_same_struts() {
    for layout in [Layout::FourSFour, Layout::Passive] {
        let cfg = StrutConfig::default_for(layout);
        let described = through_text(&cfg.as_circuit().unwrap());
        assert_eq!(described.layout, Layout::Circuit);
        let (a, b) = (
            cfg.strut_params_from(Path::new(".")).unwrap(),
            described.strut_params_from(Path::new(".")).unwrap(),
        );
        let (mut ca, cb) = (a.circuit.unwrap(), b.circuit.unwrap());
        ca.name = cb.name.clone();
        assert_eq!(ca, cb, "{layout:?}: the described circuit is the preset's");
        let (x, y) = (
            run(&cfg.build(Path::new(".")).unwrap(), 3000).unwrap(),
            run(&described.build(Path::new(".")).unwrap(), 3000).unwrap(),
        );
        assert_eq!(x, y, "{layout:?}: outputs bit for bit");
    }
    // the 4S4CVD's layouts through the circuit model (its own models are specialised)
    for (layout, tol) in [(Layout::Single, 1e-6), (Layout::Full, 5e-3)] {
        let cfg = StrutConfig::default_for(layout);
        let described = through_text(&cfg.as_circuit().unwrap());
        let (x, y) = (
            run(&cfg.build(Path::new(".")).unwrap(), 3000).unwrap(),
            run(&described.build(Path::new(".")).unwrap(), 3000).unwrap(),
        );
        let worst = x
            .iter()
            .zip(&y)
            .map(|(a, b)| (a.force_n - b.force_n).abs())
            .fold(0.0, f64::max);
        println!("{layout:?} as a described circuit: largest force difference {worst:.2e} N");
        assert!(worst <= tol, "{layout:?}: {worst} N");
    }
}

/// A hand-written strut of three branches: the 4S4CVD's two valves and a third accumulator
/// behind a solenoid that the hard current closes, a shim pack and a floating piston's seal.
fn three_branch_config() -> StrutConfig {
    // the rest of the sections from the printed full layout, so the test follows the table
    let mut cfg = StrutConfig::full_layout().as_circuit().unwrap();
    let mut a3 = cfg.accumulator_1;
    a3.charge_pressure_pa = 3.0e6;
    a3.charge_volume_m3 = 0.1e-3;
    cfg.accumulator_3 = Some(a3);
    let extra = r#"
[[branch]]
name = "third"
path = [
  { kind = "solenoid", control = 1, pull_in_a = 1.0, switching_time_s = 0.01, normally = "open", area_m2 = 2e-5, discharge_coefficient = 0.7 },
  { kind = "shim_pack", bleed_m2 = 3e-6, crack_pa = 8e5, resistance_pa_s_m3 = 4e9 },
  { kind = "seal", breakaway_pa = 2e4, smoothing_m3_s = 5e-6 },
]
"#;
    let text = render_config(&cfg).unwrap() + extra;
    parse_config(&text, "three.toml").unwrap()
}

#[test]
fn a_three_branch_strut_described_in_toml_runs_and_writes_its_third_branch() {
    let cfg = three_branch_config();
    assert_eq!(cfg.branch_count(), 3);
    let strut = cfg.build(Path::new(".")).unwrap();
    assert_eq!(strut.accumulators(), 3);
    let out = run_values(&strut, 4000).unwrap();
    let cols: Vec<&str> = output_columns(strut.accumulators())
        .iter()
        .map(|c| c.0)
        .collect();
    assert!(cols.contains(&"p_gas_3_pa") && cols.contains(&"oil_received_3_m3"));
    let at = |name: &str| OUTPUT_COLUMNS.iter().position(|c| c.0 == name).unwrap();
    let (mut moved, mut worst_oil, mut worst_power) = (0.0f64, 0.0f64, 0.0f64);
    for (o, v) in &out {
        moved = moved.max(v[at("oil_received_3_m3")].abs());
        let oil = v[at("oil_received_1_m3")]
            + v[at("oil_received_2_m3")]
            + v[at("oil_received_3_m3")]
            + o.oil_stored_m3
            - o.cavity_m3
            - o.oil_displaced_m3;
        worst_oil = worst_oil.max(oil.abs());
        // the damping force's power is every branch's dissipation, the third's too
        let power = o.valve_power_1_w + o.valve_power_2_w + v[at("valve_power_3_w")];
        let v2 = o.velocity_m_s * o.velocity_m_s;
        let f_d = power * o.velocity_m_s / (v2 + 1e-10);
        worst_power = worst_power.max((f_d - o.damping_force_n).abs());
        assert!(v.iter().all(|v| v.is_finite()));
        assert_eq!(v[at("p_gas_4_pa")], 0.0);
    }
    assert!(
        worst_power < 1e-6,
        "damping force from every branch's power: {worst_power} N"
    );
    println!("three branches from TOML: branch 3 took up to {moved:.3e} m3, oil balance {worst_oil:.2e} m3");
    assert!(moved > 1e-6, "the third accumulator took oil ({moved} m3)");
    assert!(worst_oil < 1e-15, "oil balance {worst_oil} m3");
    // it is written back as it was read
    assert_eq!(through_text(&cfg), cfg);
}

/// Builds `text`, expecting an error that contains every one of `want`.
fn refused(text: &str, want: &[&str]) {
    let e = match parse_config(text, "bad.toml") {
        Err(e) => e.to_string(),
        Ok(cfg) => match cfg.build(Path::new(".")) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("accepted: {want:?}"),
        },
    };
    for w in want {
        assert!(e.contains(w), "`{e}` should name `{w}`");
    }
}

#[test]
fn hostile_descriptions_are_refused_by_name() {
    let good = render_config(&three_branch_config()).unwrap();
    assert!(good.contains("bleed_m2 = 0.000003"), "{good}");
    for (from, to, want) in [
        (
            "bleed_m2 = 0.000003",
            "bleed_m2 = -1.0",
            &[
                "branch]] 3 (third), element 2 (shim_pack)",
                "shim_pack.bleed_m2` = -1",
            ][..],
        ),
        (
            "bleed_m2 = 0.000003",
            "bleed_m2 = nan",
            &["shim_pack.bleed_m2` = NaN"],
        ),
        (
            "bleed_m2 = 0.000003",
            "bleed_m2 = 1e308",
            &["shim_pack.bleed_m2"],
        ),
        (
            "crack_pa = 800000.0",
            "crack_pa = inf",
            &["shim_pack.crack_pa` = inf"],
        ),
        (
            "pull_in_a = 1.0",
            "pull_in_a = 0.0",
            &["solenoid.pull_in_a` = 0"],
        ),
        (
            "control = 1, pull_in_a = 1.0",
            "control = 3, pull_in_a = 1.0",
            &["solenoid.control` = 3"],
        ),
        (
            "control = 1, pull_in_a = 1.0",
            "control = -1, pull_in_a = 1.0",
            &["control"],
        ),
        ("kind = \"seal\"", "kind = \"spring\"", &["spring"]),
        (
            "smoothing_m3_s = 0.000005",
            "smoothing_m3_s = 0.000005, mass_kg = 1.0",
            &["mass_kg"],
        ),
        ("name = \"third\"", "name = \"\"", &["[[branch]] 3: name"]),
        ("[accumulator_3]", "[accumulator_4]", &["[accumulator_3]"]),
    ] {
        assert!(good.contains(from), "{from}");
        refused(&good.replacen(from, to, 1), want);
    }
    // a relief in a branch's series path, a seal in parallel
    let seal = "{ kind = \"seal\", breakaway_pa = 20000.0, smoothing_m3_s = 0.000005 }";
    assert!(good.contains(seal), "{good}");
    refused(
        &good.replace(seal, "{ kind = \"relief\", crack_in_pa = 1e6, crack_out_pa = inf, resistance_pa_s_m3 = 1e9 }"),
        &["branch]] 3 (third), element 3 (relief)", "relief valve belongs in a parallel group"],
    );
    let seal_parallel = good.replace(
        "{ kind = \"shim_pack\", bleed_m2 = 0.000003, crack_pa = 800000.0, resistance_pa_s_m3 = 4000000000.0 }",
        "{ kind = \"parallel\", elements = [{ kind = \"seal\", breakaway_pa = 2e4, smoothing_m3_s = 5e-6 }, { kind = \"orifice\", area_m2 = 1e-5, discharge_coefficient = 0.7, laminar_pa_s_m3 = 0.0 }] }",
    );
    refused(
        &seal_parallel,
        &[
            "element 2 (parallel).1 (seal)",
            "seal or a shut-off valve in parallel",
        ],
    );
    // a proportional valve on a command without its [valve_N] section
    let single = render_config(&StrutConfig::test_layout().as_circuit().unwrap()).unwrap();
    refused(
        &single.replace(
            "kind = \"proportional\", control = 1",
            "kind = \"proportional\", control = 2",
        ),
        &["command 2 needs a [valve_2] section"],
    );
    // sizes bounded before anything is built
    let many: Vec<String> = (0..17)
        .map(|_| "{ kind = \"orifice\", area_m2 = 1e-5, discharge_coefficient = 0.7, laminar_pa_s_m3 = 0.0 }".to_string())
        .collect();
    refused(
        &single.replace(
            "{ kind = \"proportional\", control = 1 }",
            &format!("{{ kind = \"proportional\", control = 1 }}, {{ kind = \"series\", elements = [{}] }}", many.join(", ")),
        ),
        &["1 to 16 elements, not 17"],
    );
    let mut deep = "{ kind = \"orifice\", area_m2 = 1e-5, discharge_coefficient = 0.7, laminar_pa_s_m3 = 0.0 }".to_string();
    for _ in 0..8 {
        deep = format!("{{ kind = \"series\", elements = [{deep}] }}");
    }
    refused(
        &single.replace(
            "{ kind = \"proportional\", control = 1 }",
            &format!("{{ kind = \"proportional\", control = 1 }}, {deep}"),
        ),
        &["nest at most 6 deep"],
    );
    let rows: Vec<String> = (0..300)
        .map(|k| format!("{}.0", k as f64 - 150.0))
        .collect();
    refused(
        &single.replace(
            "{ kind = \"proportional\", control = 1 }",
            &format!("{{ kind = \"proportional\", control = 1 }}, {{ kind = \"damper\", velocity_m_s = [{0}], force_n = [{0}] }}", rows.join(", ")),
        ),
        &["damper.velocity_m_s holds 2 to 256 rows, not 300"],
    );
    // a [[branch]] on a valve layout
    let full = render_config(&StrutConfig::full_layout()).unwrap();
    refused(
        &(full + "\n[[branch]]\nname = \"x\"\npath = [{ kind = \"proportional\", control = 1 }]\n"),
        &["layout = \"full\" takes no [[branch]] section"],
    );
}

/// A seeded generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn pick<'a>(&mut self, v: &[&'a str]) -> &'a str {
        v[(self.next() % v.len() as u64) as usize]
    }
}

#[test]
fn a_seeded_fuzz_of_described_circuits_never_panics_and_never_gives_a_non_finite_output() {
    let base = render_config(&three_branch_config()).unwrap();
    let numbers: Vec<(usize, usize)> = {
        // the spans of every number after `= ` or in an array, to replace
        let b = base.as_bytes();
        let mut spans = Vec::new();
        let mut k = 0;
        while k < b.len() {
            let starts =
                (b[k] == b'-' || b[k].is_ascii_digit()) && k > 0 && matches!(b[k - 1], b' ' | b'[');
            if starts && !base[..k].ends_with("# ") {
                let e = (k + 1..b.len())
                    .find(|&j| !(b[j].is_ascii_alphanumeric() || b[j] == b'.' || b[j] == b'-'))
                    .unwrap_or(b.len());
                spans.push((k, e));
                k = e;
            } else {
                k += 1;
            }
        }
        spans
    };
    assert!(numbers.len() > 60, "{} numbers to mutate", numbers.len());
    let hostile = [
        "0", "-0.0", "-1", "1e-300", "1e308", "-1e308", "inf", "-inf", "nan", "3", "1e-12", "0.1",
        "17", "2", "\"x\"", "[]", "[1.0]", "true",
    ];
    let kinds = [
        "orifice", "pack", "damper", "relief", "seal", "series", "parallel", "x",
    ];
    let mut rng = Rng(0x5eed_c12c_u64);
    let (mut built, mut refused, mut ran) = (0, 0, 0);
    for case in 0..300 {
        let mut text = base.clone();
        // replace up to three numbers (from the back, so earlier spans stay valid)
        let mut picks: Vec<usize> = (0..1 + rng.next() % 3)
            .map(|_| (rng.next() % numbers.len() as u64) as usize)
            .collect();
        picks.sort_unstable();
        picks.dedup();
        for &p in picks.iter().rev() {
            let (a, b) = numbers[p];
            text.replace_range(a..b, rng.pick(&hostile));
        }
        if case % 5 == 0 {
            let kind = rng.pick(&kinds);
            text = text.replacen("kind = \"seal\"", &format!("kind = \"{kind}\""), 1);
        }
        let cfg = match parse_config(&text, "fuzz.toml") {
            Ok(c) => c,
            Err(e) => {
                assert!(!e.to_string().is_empty());
                refused += 1;
                continue;
            }
        };
        let strut = match cfg.build(Path::new(".")) {
            Ok(s) => s,
            Err(e) => {
                assert!(!e.to_string().is_empty());
                refused += 1;
                continue;
            }
        };
        built += 1;
        // a built strut runs to the end or stops with an error; every output it gives is finite
        match run(&strut, 400) {
            Ok(out) => {
                ran += 1;
                for o in out {
                    assert!(
                        o.values().iter().all(|v| v.is_finite()),
                        "case {case}: a non-finite output"
                    );
                }
            }
            Err(e) => assert!(!e.is_empty()),
        }
    }
    println!("fuzz: {built} built ({ran} ran 0.2 s), {refused} refused, of 300");
    assert!(
        built > 20 && refused > 50,
        "the fuzz reaches both sides: {built} / {refused}"
    );
}
