//! The README stays true: every `hydrostrut` command of its shell blocks is run as written (in a
//! scratch folder holding a copy of `examples/`, the binary on PATH) and must exit 0, or is on
//! the list below with the reason it is not run here; a command added to the README without
//! either fails this test. Figures the README quotes are compared with what the commands print.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Commands not run here, by their start, and why.
const NOT_RUN: [(&str, &str); 10] = [
    ("hydrostrut fit ", "needs the user's bench recordings (bench/); the fits are tested on generated recordings in tests/fit.rs"),
    ("hydrostrut characterise response --measured bench/", "needs the user's recording; tested on a generated one in tests/characterise.rs"),
    ("hydrostrut compare --config fitted.toml", "needs the user's recording and fitted.toml; tested in tests/compare.rs"),
    ("hydrostrut config > my.toml", "writes the file the user edits for the fit workflow (the printed default is tested in tests/config_gas.rs)"),
    ("hydrostrut sweep --spec examples/accumulator_volume_study.toml", "1728 runs, about a minute on two cores: scripts/accumulator_study.sh; the same path is run here on a small spec"),
    ("hydrostrut sweep --spec study.toml --out \"shard_", "a Slurm job array's line (its variables); shards are tested in tests/sweep.rs"),
    ("hydrostrut sweep merge --out results.parquet shard_", "merges the job array's shards; tested in tests/sweep.rs"),
    ("hydrostrut fmu ", "packaged and driven by FMPy in crates/hydrostrut-fmu/tests"),
    ("hydrostrut sweep summary --results study/results.csv", "needs the study's results: run on them, and its table compared with the README's, in the_accumulator_study_table_is_what_the_sweep_gives"),
    ("hydrostrut study successor --out successor-study", "130 s on two cores: its --quick form runs in tests/study.rs, and the README's table is compared with the committed docs/successor/successor.md there"),
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The commands of the README's `sh` blocks that start with `hydrostrut`, continuation lines
/// joined, comments removed.
fn commands(readme: &str) -> Vec<String> {
    let mut out = Vec::new();
    let (mut in_sh, mut line) = (false, String::new());
    for l in readme.lines() {
        if l.starts_with("```") {
            in_sh = l.trim() == "```sh";
            continue;
        }
        if !in_sh {
            continue;
        }
        let l = match l.find(" #") {
            Some(k) if !l[..k].contains('"') => &l[..k],
            _ => l,
        };
        let l = l.trim();
        if let Some(head) = l.strip_suffix('\\') {
            line.push_str(head.trim());
            line.push(' ');
            continue;
        }
        line.push_str(l);
        let whole = std::mem::take(&mut line);
        // the same binary, however the README reaches it
        let whole = whole
            .replace("target/release/hydrostrut ", "hydrostrut ")
            .replace("cargo run --release -p hydrostrut-cli -- ", "hydrostrut ");
        if whole.starts_with("hydrostrut ") {
            out.push(whole.trim().to_string());
        }
    }
    out
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let target = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &target);
        } else {
            std::fs::copy(e.path(), target).unwrap();
        }
    }
}

#[test]
fn every_readme_command_runs_as_written_or_says_why_not() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let cmds = commands(&readme);
    assert!(cmds.len() >= 15, "{cmds:?}");
    assert!(
        cmds.iter().any(|c| c.starts_with("hydrostrut demo ")),
        "the main job: {cmds:?}"
    );
    let scratch = tempfile::tempdir().unwrap();
    copy_dir(&root().join("examples"), &scratch.path().join("examples"));
    let bin = Path::new(env!("CARGO_BIN_EXE_hydrostrut"))
        .parent()
        .unwrap()
        .to_path_buf();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let (mut ran, mut skipped) = (0, 0);
    for c in &cmds {
        if NOT_RUN.iter().any(|(start, _)| c.starts_with(start)) {
            skipped += 1;
            continue;
        }
        let o = Command::new("sh")
            .args(["-c", c])
            .env("PATH", &path)
            .current_dir(scratch.path())
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "README command `{c}` failed: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        ran += 1;
    }
    eprintln!("README: {ran} commands run, {skipped} not run (each with its reason)");
    // every entry of the list still names a command of the README
    for (start, why) in NOT_RUN {
        assert!(
            cmds.iter().any(|c| c.starts_with(start)),
            "`{start}` ({why}) is no longer in the README: drop it from the list"
        );
    }
}

#[test]
fn the_readmes_quoted_figures_are_what_the_commands_print() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let d = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| hydrostrut(d.path(), args);
    // the version
    let v = run(&["--version"]);
    assert_eq!(
        v.trim(),
        format!("hydrostrut {}", env!("CARGO_PKG_VERSION"))
    );
    assert!(readme.contains(&format!("# {}, the crates' version", v.trim())));
    // the spring rates: "measures 9.6, 17.5 and 27.6 N/mm for the first three ... and 8 N/um"
    let quoted = "`hydrostrut characterise spring --layout full` measures ";
    let at = readme.find(quoted).expect("the spring rates' sentence") + quoted.len();
    let words: Vec<f64> = readme[at..at + 40]
        .split([',', ' '])
        .filter_map(|w| w.parse().ok())
        .take(3)
        .collect();
    let out = run(&["characterise", "spring", "--layout", "full", "--out", "s"]);
    let printed: Vec<f64> = out
        .lines()
        .filter(|l| l.contains("N/mm at -10..-20 mm"))
        .filter_map(|l| {
            l.split_whitespace()
                .zip(l.split_whitespace().skip(1))
                .find(|(_, u)| *u == "N/mm")
                .and_then(|(x, _)| x.parse().ok())
        })
        .collect();
    assert_eq!(words.len(), 3, "{words:?}");
    assert_eq!(printed.len(), 3, "{out}");
    for (q, p) in words.iter().zip(&printed) {
        assert!(
            (q - p).abs() <= 0.05,
            "README {q} N/mm, printed {p} N/mm:\n{out}"
        );
    }
    assert!(out.contains("8.09 N/um") && readme.contains("and 8 N/um for the blocked strut"));
}

/// The rows of the README's table whose header line starts with `head`, as cells.
fn table(readme: &str, head: &str) -> Vec<Vec<String>> {
    let at = readme
        .find(head)
        .unwrap_or_else(|| panic!("no table `{head}`"));
    readme[at..]
        .lines()
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect()
}

/// The first number of a cell and the half unit of its last digit (what the cell claims).
fn quoted(cell: &str) -> (f64, f64) {
    let w = cell
        .split([' ', ';', '('])
        .find(|w| w.parse::<f64>().is_ok())
        .unwrap_or_else(|| panic!("no number in `{cell}`"));
    let decimals = w.split('.').nth(1).map_or(0, |d| d.len()) as i32;
    (w.parse().unwrap(), 0.5 * 10f64.powi(-decimals) + 1e-12)
}

/// Runs `hydrostrut args` in `dir`, requires success, and gives its standard output.
fn hydrostrut(dir: &Path, args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_hydrostrut"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

/// Runs `hydrostrut` with `args` in `dir`; its metrics.json in `out`.
fn metrics(dir: &Path, args: &str, out: &str) -> serde_json::Value {
    let mut all: Vec<&str> = args.split_whitespace().collect();
    all.extend(["--plots", "none", "--out", out]);
    hydrostrut(dir, &all);
    serde_json::from_str(&std::fs::read_to_string(dir.join(out).join("metrics.json")).unwrap())
        .unwrap()
}

/// Each row of `rows` whose label is a key of `keys` against column `col` of `m`.
fn check_rows(rows: &[Vec<String>], keys: &[(&str, &str)], col: usize, m: &serde_json::Value) {
    for (label, key) in keys {
        let row = rows
            .iter()
            .find(|r| r[0].starts_with(label))
            .unwrap_or_else(|| panic!("no row `{label}`"));
        let (q, tol) = quoted(&row[col]);
        // a key starting with `/` is a JSON pointer into the whole file
        let v = if key.starts_with('/') {
            m.pointer(key)
        } else {
            m["metrics"].get(key)
        }
        .and_then(|v| v.as_f64())
        .unwrap_or_else(|| panic!("no number at {key}"));
        assert!(
            (q - v).abs() <= tol,
            "README `{label}` column {col}: {q}, the run gives {v}"
        );
    }
}

#[test]
fn the_full_vehicle_tables_are_what_the_runs_give() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let d = tempfile::tempdir().unwrap();
    // the modes, as `vehicle modes` prints them
    let out = hydrostrut(d.path(), &["vehicle", "modes"]);
    let rows = table(&readme, "| mode | frequency | damping ratio |");
    assert_eq!(rows.len(), 7);
    for r in &rows {
        let line = out
            .lines()
            .find(|l| l.starts_with(&format!("{} ", r[0])))
            .unwrap_or_else(|| panic!("no mode `{}` in {out}", r[0]));
        assert!(
            line.contains(&format!(" {} ", r[1])) && line.trim_end().ends_with(&r[2]),
            "README {r:?}, printed `{line}`"
        );
    }
    assert!(out.contains("33.5 / 1539") && readme.contains("33.5 kN/m\nand 1539 N s/m"));
    let rows = table(&readme, "| full vehicle, class C, 50 km/h, 30 s |");
    let keys = [
        ("driver's seat W_k", "/metrics/driver/weighted_rms_m_s2"),
        (
            "rear passenger's seat W_k",
            "/metrics/passenger/weighted_rms_m_s2",
        ),
        (
            "driver's seat vibration dose",
            "/metrics/driver/vdv_m_s1_75",
        ),
        ("body roll RMS", "/metrics/roll_rad/rms"),
        ("body roll rate RMS", "/metrics/roll_rate_rad_s/rms"),
        (
            "front left dynamic tyre load",
            "/metrics/corners/0/dynamic_tyre_load_ratio",
        ),
        (
            "rear left strut travel RMS",
            "/metrics/corners/2/travel_m/rms",
        ),
        (
            "front left strut's dissipation",
            "/metrics/strut_dissipated_j/0",
        ),
    ];
    let base = "vehicle run --model full --road iso:C:1 --speed-kmh 50 --duration 30";
    let soft = metrics(d.path(), base, "soft");
    let stiff = metrics(
        d.path(),
        &format!(
            "{base} --set controller.spring_state=accumulator1 --set controller.low_current_a=1.2"
        ),
        "stiff",
    );
    let sky = metrics(d.path(), &format!("{base} --controller skyhook"), "sky");
    let modal = metrics(
        d.path(),
        &format!("{base} --controller modal_skyhook"),
        "modal",
    );
    check_rows(&rows, &keys, 1, &soft);
    check_rows(&rows, &keys, 2, &stiff);
    check_rows(&rows, &keys, 3, &sky);
    check_rows(&rows, &keys, 4, &modal);
    // the text's percentages
    let at = |m: &serde_json::Value, p: &str| m.pointer(p).unwrap().as_f64().unwrap();
    let less = |p: &str| (100.0 * (1.0 - at(&stiff, p) / at(&soft, p))).round();
    assert!(readme.contains(&format!(
        "takes {} % off the roll",
        less("/metrics/roll_rad/rms")
    )));
    assert!(readme.contains(&format!(
        "{} % off the front wheels' dynamic",
        less("/metrics/corners/0/dynamic_tyre_load_ratio")
    )));
    let rate = "/metrics/roll_rate_rad_s/rms";
    assert!(readme.contains(&format!(
        "takes another {} % off the roll rate",
        (100.0 * (1.0 - at(&modal, rate) / at(&sky, rate))).round()
    )));
    let gains = |p: &str| at(&modal, &format!("/metrics/modal_gains/{p}")) / 1e3;
    assert!(readme.contains(&format!(
        "{:.1} kN m s/rad in pitch, {:.1} kN m s/rad in roll",
        gains("pitch_n_m_s_rad"),
        gains("roll_n_m_s_rad")
    )));
}

#[test]
fn the_handling_tables_are_what_the_runs_give() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let d = tempfile::tempdir().unwrap();
    let stiff = "--set controller.spring_state=accumulator1 --set controller.low_current_a=1.2";
    let dlc = "vehicle run --model full --road flat --manoeuvre dlc --speed-kmh 60 --duration 10";
    let runs = [
        metrics(d.path(), dlc, "soft"),
        metrics(d.path(), &format!("{dlc} {stiff}"), "stiff"),
        metrics(d.path(), &format!("{dlc} --controller switch"), "switch"),
        metrics(
            d.path(),
            &format!("{dlc} --controller modal_skyhook"),
            "modal",
        ),
    ];
    let at = |m: &serde_json::Value, p: &str| {
        m.pointer(p)
            .and_then(|v| v.as_f64())
            .unwrap_or_else(|| panic!("no number at {p}"))
    };
    let peak = |m: &serde_json::Value, p: &str| {
        at(m, &format!("{p}/max")).max(-at(m, &format!("{p}/min")))
    };
    let deg = 180.0 / std::f64::consts::PI;
    let rows = table(&readme, "| ISO 3888-1 lane change, 60 km/h |");
    type Measure<'a> = (&'a str, &'a dyn Fn(&serde_json::Value) -> f64);
    let measures: [Measure; 7] = [
        ("peak body roll", &|m| deg * peak(m, "/metrics/roll_rad")),
        ("peak roll rate", &|m| {
            deg * peak(m, "/metrics/roll_rate_rad_s")
        }),
        ("peak lateral acceleration", &|m| {
            peak(m, "/metrics/handling/lateral_acceleration_m_s2")
        }),
        ("front lateral load transfer", &|m| {
            at(m, "/metrics/handling/load_transfer_ratio_max/0")
        }),
        ("two-wheel lift", &|m| {
            at(m, "/metrics/handling/two_wheel_lift_s")
        }),
        ("cones hit", &|m| {
            at(m, "/metrics/manoeuvre/lane_change/cones_hit")
        }),
        ("path deviation", &|m| {
            at(m, "/metrics/manoeuvre/lane_change/path_deviation_max_m")
        }),
    ];
    for (label, f) in measures {
        let row = rows
            .iter()
            .find(|r| r[0].starts_with(label))
            .unwrap_or_else(|| panic!("no row `{label}`"));
        for (col, m) in runs.iter().enumerate() {
            let (q, tol) = quoted(&row[col + 1]);
            let v = f(m);
            assert!(
                (q - v).abs() <= tol,
                "README `{label}` column {}: {q}, the run gives {v}",
                col + 1
            );
        }
    }
    for m in &runs {
        assert!(at(m, "/energy/relative_gap").abs() < 1e-3);
    }
    let circle =
        "vehicle run --model full --road flat --manoeuvre circle --speed-kmh 50 --duration 25";
    let ramps = [
        metrics(d.path(), circle, "c_soft"),
        metrics(d.path(), &format!("{circle} {stiff}"), "c_stiff"),
    ];
    let rows = table(&readme, "| steady state, 50 km/h |");
    let gradients = [
        (
            "roll gradient",
            "/metrics/manoeuvre/circle/roll_gradient_deg_g",
        ),
        (
            "understeer gradient",
            "/metrics/manoeuvre/circle/understeer_gradient_deg_g",
        ),
    ];
    for (col, m) in ramps.iter().enumerate() {
        check_rows(&rows, &gradients, col + 1, m);
    }
    let two = at(&runs[0], "/metrics/handling/two_wheel_lift_s");
    assert!(readme.contains(&format!(
        "lifts both wheels of a side for {:.0} ms",
        1e3 * two
    )));
}

#[test]
fn the_vehicle_tables_are_what_the_runs_give() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let d = tempfile::tempdir().unwrap();
    copy_dir(&root().join("examples"), &d.path().join("examples"));
    // the worked example: class D at 40 km/h, passive and skyhook
    let rows = table(&readme, "| metric | passive, 0 A | skyhook |");
    let keys = [
        ("W_k-weighted RMS", "weighted_rms_m_s2"),
        ("vibration dose value", "vdv_m_s1_75"),
        ("dynamic tyre load", "dynamic_tyre_load_ratio"),
        ("time off the ground", "time_off_ground_s"),
        ("time on the rebound stop", "time_on_rebound_stop_s"),
    ];
    let base = "vehicle run --road iso:D:7 --speed-kmh 40 --duration 30";
    let passive = metrics(d.path(), base, "passive");
    let sky = metrics(d.path(), &format!("{base} --controller skyhook"), "skyhook");
    check_rows(&rows, &keys, 1, &passive);
    check_rows(&rows, &keys, 2, &sky);
    let hard = metrics(
        d.path(),
        &format!("{base} --controller skyhook --set controller.sky_n_s_m=4000"),
        "hard",
    );
    let w = hard["metrics"]["weighted_rms_m_s2"].as_f64().unwrap();
    assert!(readme.contains(&format!("gives {w:.3} m/s2 here")), "{w}");
    assert!(readme.contains(&format!(
        "c_sky {:.0} N s/m (0.100 of the body mode's critical",
        sky["run"]["controller_gains"]["sky_n_s_m"]
            .as_f64()
            .unwrap()
    )));

    // your own car on the recorded profile: skyhook with its default gain at least as good
    // as passive at 0 A in W_k (issue 19), and the table as quoted
    let rows = table(
        &readme,
        "| this car, recorded profile, 50 km/h, 60 s | passive, 0 A |",
    );
    let keys = [
        ("W_k-weighted RMS", "weighted_rms_m_s2"),
        ("vibration dose value", "vdv_m_s1_75"),
        ("dynamic tyre load", "dynamic_tyre_load_ratio"),
    ];
    let car = "vehicle run --road profile:examples/roads/class_c_with_bump.csv --speed-kmh 50 \
        --duration 60 --set corner.sprung_mass_kg=400 --set corner.unsprung_mass_kg=50 \
        --set tyre.stiffness_n_m=200e3";
    let passive = metrics(d.path(), car, "mine_passive");
    let sky = metrics(
        d.path(),
        &format!("{car} --controller skyhook"),
        "mine_skyhook",
    );
    let hard = metrics(
        d.path(),
        &format!("{car} --controller skyhook --set controller.sky_n_s_m=4000"),
        "mine_hard",
    );
    check_rows(&rows, &keys, 1, &passive);
    check_rows(&rows, &keys, 2, &sky);
    check_rows(&rows, &keys, 3, &hard);
    let wk = |m: &serde_json::Value| m["metrics"]["weighted_rms_m_s2"].as_f64().unwrap();
    assert!(wk(&sky) <= wk(&passive), "{} > {}", wk(&sky), wk(&passive));
    let c = sky["run"]["controller_gains"]["sky_n_s_m"]
        .as_f64()
        .unwrap();
    assert!(
        readme.contains(&format!("skyhook (default: c_sky {c:.0} N s/m)")),
        "{c}"
    );
}

#[test]
fn the_accumulator_study_table_is_what_the_sweep_gives() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let d = tempfile::tempdir().unwrap();
    copy_dir(&root().join("examples"), &d.path().join("examples"));
    let run = |args: &[&str]| hydrostrut(d.path(), args);
    run(&[
        "sweep",
        "--spec",
        "examples/accumulator_volume_study.toml",
        "--out",
        "study/results.csv",
        "--no-pareto",
    ]);
    let printed = run(&[
        "sweep",
        "summary",
        "--results",
        "study/results.csv",
        "--by",
        "accumulators.total_volume_m3,controller,controller.low_current_a",
        "--metrics",
        "weighted_rms_m_s2,dynamic_tyre_load_ratio,travel_m.rms,charge_pressure_1_pa",
    ]);
    let head = printed.lines().next().unwrap();
    let rows = table(&readme, head);
    let lines: Vec<&str> = printed.lines().skip(2).collect();
    assert_eq!(rows.len(), lines.len(), "{printed}");
    for (r, l) in rows.iter().zip(&lines) {
        assert_eq!(
            format!("| {} |", r.join(" | ")),
            *l,
            "README against the study"
        );
    }
}
