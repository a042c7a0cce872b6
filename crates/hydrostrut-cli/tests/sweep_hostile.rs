//! `hydrostrut sweep` against the values and files of a hostile tester (issue 18): a value wrong
//! for the whole sweep is refused before any run and leaves nothing behind; a value wrong for
//! one design point is that run's failed row; the output is checked before the first run; a
//! merged shard's every row is checked; a torn journal record is run again.

mod common;

use common::{stderr, stdout, Dir};

const BASE: &str =
    "metrics = [\"weighted_rms_m_s2\", \"dynamic_tyre_load_ratio\", \"travel_m.rms\"]\n\
[run]\nduration_s = 0.3\nroads = [\"iso:C\"]\nspeeds_kmh = [36.0]\nseeds = [1, 2]\n";

/// Nothing but the spec (and the vehicle file) is left in the folder.
fn nothing_written(d: &Dir, keep: &[&str]) {
    let left: Vec<String> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !keep.contains(&n.as_str()))
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

#[test]
fn a_value_wrong_for_every_run_is_refused_before_any_run() {
    let d = Dir::new();
    let factor =
        |body: &str| format!("{BASE}[[factor]]\nname = \"controller.low_current_a\"\n{body}\n");
    let many: String = (0..64)
        .map(|k| format!("[[factor]]\nname = \"f{k}\"\nvalues = [0.0, 1.0]\n"))
        .collect();
    let cases: Vec<(String, &str)> = vec![
        // before: exit 101, an abort, a sweep of no runs with exit 0
        (factor("range = [0.0, 1.0]\nsteps = 9223372036854775807"), "steps = 9223372036854775807"),
        (factor("range = [0.0, 1.0]\nsteps = 1000000000000"), "steps = 1000000000000"),
        (format!("{BASE}{many}"), "points"),
        (
            format!("{BASE}[design]\nkind = \"lhs\"\npoints = 1000000000\nseed = 1\n[[factor]]\nname = \"controller.low_current_a\"\nrange = [0.0, 1.0]\n"),
            "design.points = 1000000000",
        ),
        (BASE.replace("duration_s = 0.3", "duration_s = 0.0"), "run.duration_s = 0"),
        (BASE.replace("duration_s = 0.3", "duration_s = -1.0"), "run.duration_s = -1"),
        (BASE.replace("duration_s = 0.3", "duration_s = nan"), "run.duration_s = NaN"),
        (BASE.replace("duration_s = 0.3", "duration_s = 1e-300"), "run.duration_s = 1e-300"),
        (BASE.replace("duration_s = 0.3", "duration_s = 1e9"), "run.duration_s = 1000000000"),
        (BASE.replace("speeds_kmh = [36.0]", "speeds_kmh = [0.0]"), "0 km/h"),
        (BASE.replace("speeds_kmh = [36.0]", "speeds_kmh = [1001.0]"), "1001 km/h"),
        (format!("{BASE}events = [\"bump:10,1e308,0.5\"]\n").replace("seeds = [1, 2]\nevents", "seeds = [1, 2]\nevents"), "height_m"),
        (BASE.replace("seeds = [1, 2]", "seeds = [1, 2]\nevents = [\"bump:10,0.05,1e-300\"]"), "length_m"),
        (BASE.replace("seeds = [1, 2]", "seeds = [1, 2]\nevents = [\"hump:10,0.05,0.5\"]"), "hump"),
        (
            format!("vehicle = \"v.toml\"\n{BASE}"),
            "tyre.contact_length_m",
        ),
        (
            factor("range = [0.0, 0.3, 0.6]\nsteps = 2"),
            "a range is [low, high]",
        ),
    ];
    let vehicle = String::from_utf8(d.ok(&["vehicle", "config"]).stdout).unwrap();
    d.write(
        "v.toml",
        vehicle.replace("contact_length_m = 0.2", "contact_length_m = 1e-300"),
    );
    for (spec, needle) in &cases {
        // an events line after the [run] table's keys stays in [run]
        let spec = spec.replace("seeds = [1, 2]\n[[factor]]", "seeds = [1, 2]\n\n[[factor]]");
        d.write("s.toml", &spec);
        let o = d.run(&["sweep", "--spec", "s.toml", "--out", "r.csv"]);
        assert_eq!(o.status.code(), Some(1), "{needle}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{needle}: {}", stderr(&o));
        nothing_written(&d, &["s.toml", "v.toml"]);
    }
}

#[test]
fn a_value_wrong_for_one_design_point_is_its_failed_row() {
    // before: a panic (division by zero), 16 GB allocated, a run that never ended, 896 GB asked
    let d = Dir::new();
    let spec = |name: &str, values: &str| {
        format!("{BASE}[[factor]]\nname = \"{name}\"\nvalues = [{values}]\n")
    };
    for (name, bad, needle) in [
        ("controller.delay_s", "1e308", "controller.delay_s"),
        ("controller.delay_s", "1e6", "controller.delay_s"),
        ("run.settle_s", "1e6", "run.settle_s"),
        ("tyre.contact_length_m", "1e-300", "tyre.contact_length_m"),
        ("tyre.contact_length_m", "1e-9", "tyre.contact_length_m"),
        ("controller.rate_hz", "1e-300", "controller.rate_hz"),
    ] {
        let good = d
            .ok(&["vehicle", "config"])
            .stdout
            .iter()
            .map(|&b| b as char)
            .collect::<String>();
        let key = name.split_once('.').unwrap().1;
        let default = good
            .lines()
            .find_map(|l| l.strip_prefix(&format!("{key} = ")))
            .unwrap()
            .to_string();
        d.write("s.toml", spec(name, &format!("{default}, {bad}")));
        let o = d.ok(&["sweep", "--spec", "s.toml", "--out", "r.csv", "--no-pareto"]);
        assert!(
            stdout(&o).contains("4 runs (2 failed)"),
            "{name} = {bad}: {}",
            stdout(&o)
        );
        let text = d.read("r.csv");
        let failed: Vec<&str> = text.lines().filter(|l| l.contains(",failed,")).collect();
        assert_eq!(failed.len(), 2, "{text}");
        assert!(
            failed.iter().all(|l| l.contains(needle)),
            "{name}: {failed:?}"
        );
        // the same value through `vehicle run --set` is an error naming it
        let o = d.run(&[
            "vehicle",
            "run",
            "--duration",
            "0.2",
            "--set",
            &format!("{name}={bad}"),
            "--out",
            "v",
        ]);
        assert_eq!(o.status.code(), Some(1), "{name}={bad}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{}", stderr(&o));
        assert!(
            !d.path().join("v").exists(),
            "an output folder left after an error"
        );
    }
}

#[test]
fn the_output_is_checked_before_the_first_run() {
    let d = Dir::new();
    d.write("s.toml", BASE);
    std::fs::create_dir(d.path().join("folder")).unwrap();
    std::os::unix::fs::symlink("missing/dir/r.csv", d.path().join("dangling.csv")).unwrap();
    for (out, needle) in [
        ("folder", "is a directory"),
        ("dangling.csv", "does not exist"),
        ("/dev/full", "/dev/full"),
    ] {
        let o = d.run(&["sweep", "--spec", "s.toml", "--out", out]);
        assert_eq!(o.status.code(), Some(1), "{out}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{out}: {}", stderr(&o));
        assert!(
            !stderr(&o).contains("sweep ["),
            "{out}: runs started: {}",
            stderr(&o)
        );
    }
    assert!(!std::path::Path::new("/dev/full.journal").exists());
    // a missing folder is made, as the README's `--out study/results.csv` needs
    d.ok(&[
        "sweep",
        "--spec",
        "s.toml",
        "--out",
        "study/r.csv",
        "--no-pareto",
    ]);
    assert!(d.path().join("study/r.csv").exists());
    // standard output: the CSV alone (the summary on standard error); the same as a file
    d.ok(&["sweep", "--spec", "s.toml", "--out", "r.csv", "--no-pareto"]);
    let o = d.ok(&["sweep", "--spec", "s.toml", "--out", "-"]);
    assert_eq!(stdout(&o), d.read("r.csv"));
    assert!(stderr(&o).contains("2 runs (0 failed)"), "{}", stderr(&o));
    // --threads out of bounds names the option
    for t in ["20000", "1000000", "-1", "x"] {
        let o = d.run(&[
            "sweep",
            "--spec",
            "s.toml",
            "--out",
            "t.csv",
            "--threads",
            t,
        ]);
        assert_eq!(o.status.code(), Some(2), "{t}");
        assert!(stderr(&o).contains("--threads"), "{}", stderr(&o));
    }
}

#[test]
fn a_fifo_output_gets_the_table_and_does_not_block() {
    let d = Dir::new();
    d.write("s.toml", BASE);
    d.ok(&["sweep", "--spec", "s.toml", "--out", "r.csv", "--no-pareto"]);
    let fifo = d.path().join("pipe.csv");
    assert!(std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let reader = std::thread::spawn({
        let fifo = fifo.clone();
        move || std::fs::read_to_string(fifo).unwrap()
    });
    // with the Pareto step (which used to read the FIFO back and block forever)
    let o = d.ok(&["sweep", "--spec", "s.toml", "--out", "pipe.csv"]);
    assert!(stderr(&o).contains("no Pareto plots"), "{}", stderr(&o));
    assert_eq!(reader.join().unwrap(), d.read("r.csv"));
}

#[test]
fn merge_checks_every_row_and_sizes_nothing_by_a_header() {
    let d = Dir::new();
    d.write("s.toml", BASE);
    d.ok(&["sweep", "--spec", "s.toml", "--out", "r.csv", "--no-pareto"]);
    let good = d.read("r.csv");
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    let header = lines[0].clone();
    // a header claiming 1e11 runs: refused, not allocated for
    lines[0] = header.replace(": 2 runs,", ": 100000000000 runs,");
    d.write("big.csv", lines.join("\n") + "\n");
    // a row of run 999 in a 2-run shard
    lines[0] = header.clone();
    let row999 = lines[3].replacen("1,", "999,", 1);
    d.write("r999.csv", format!("{}\n{row999}\n", lines.join("\n")));
    // a number that does not parse
    let bad_number = good.replace(",36,", ",3x6,");
    d.write("nan.csv", &bad_number);
    for (file, needle) in [
        ("big.csv", "100000000000 runs"),
        ("r999.csv", "run 999"),
        ("nan.csv", "3x6"),
    ] {
        for out in ["m.csv", "m.parquet"] {
            let o = d.run(&["sweep", "merge", "--out", out, file]);
            assert_eq!(o.status.code(), Some(1), "{file}: {}", stderr(&o));
            assert!(stderr(&o).contains(needle), "{file}: {}", stderr(&o));
            assert!(!d.path().join(out).exists());
        }
    }
    // Parquet and back: failed runs' values are nulls, read back as the CSV's empty cells
    d.ok(&["sweep", "merge", "--out", "m.parquet", "r.csv"]);
    d.ok(&["sweep", "merge", "--out", "back.csv", "m.parquet"]);
    assert_eq!(d.read("back.csv"), good);
}

#[test]
fn a_results_file_cut_inside_its_header_is_refused_as_cut_short() {
    // before: a header cut mid-line was read as a shorter header, and `summary` printed an
    // empty table with exit 0
    let d = Dir::new();
    d.write("s.toml", BASE);
    d.ok(&["sweep", "--spec", "s.toml", "--out", "r.csv", "--no-pareto"]);
    let good = d.read("r.csv");
    let first = good.find('\n').unwrap();
    let second = first + 1 + good[first + 1..].find('\n').unwrap();
    for (cut, line) in [(first / 2, 1), (first, 1), (first + 1, 2), (second - 3, 2)] {
        d.write("torn.csv", &good[..cut]);
        for args in [
            vec!["sweep", "summary", "--results", "torn.csv", "--by", "seed"],
            vec!["sweep", "merge", "--out", "m.csv", "torn.csv"],
        ] {
            let o = d.run(&args);
            assert_eq!(o.status.code(), Some(1), "cut at {cut}: {}", stderr(&o));
            let e = stderr(&o);
            assert!(
                e.contains("torn.csv")
                    && e.contains(&format!("header line {line}"))
                    && e.contains("cut short"),
                "cut at {cut}: {e}"
            );
            assert!(!d.path().join("m.csv").exists());
        }
    }
    // the whole file still reads
    let o = d.ok(&["sweep", "summary", "--results", "r.csv", "--by", "seed"]);
    assert_eq!(stdout(&o).lines().count(), 4, "{}", stdout(&o));
}
