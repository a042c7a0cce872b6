//! `hydrostrut sweep`: the same results whatever the thread count, sharded and merged, or
//! interrupted and resumed; failed runs recorded with their reason; Pareto outputs.

mod common;

use common::{journal_line, stderr, stdout, Dir};

const SPEC: &str = r#"
metrics = ["weighted_rms_m_s2", "dynamic_tyre_load_ratio", "travel_m.rms", "time_off_ground_s"]
[run]
duration_s = 1.5
roads = ["iso:C", "iso:D"]
speeds_kmh = [36.0]
seeds = [1, 2]
controllers = ["passive", "skyhook"]
[design]
kind = "grid"
[[factor]]
name = "accumulators.total_volume_m3"
values = [0.05e-3, 0.27e-3, 0.4e-3]
[[factor]]
name = "accumulators.split_1"
range = [0.3, 0.5]
steps = 2
"#;

fn body(text: &str) -> Vec<&str> {
    text.lines().collect()
}

#[test]
fn threads_shards_and_a_resume_give_the_same_results_bitwise() {
    let d = Dir::new();
    d.write("s.toml", SPEC);
    d.ok(&[
        "sweep",
        "--spec",
        "s.toml",
        "--out",
        "one.csv",
        "--threads",
        "1",
        "--no-pareto",
    ]);
    d.ok(&[
        "sweep",
        "--spec",
        "s.toml",
        "--out",
        "two.csv",
        "--threads",
        "2",
        "--no-pareto",
    ]);
    let one = d.read("one.csv");
    assert_eq!(one, d.read("two.csv"), "one thread and two");
    assert_eq!(
        body(&one).len(),
        2 + 48,
        "a comment, a header and 3 x 2 designs x 8 runs"
    );
    for k in 0..3 {
        d.ok(&[
            "sweep",
            "--spec",
            "s.toml",
            "--out",
            &format!("s{k}.csv"),
            "--shard",
            &format!("{k}/3"),
        ]);
    }
    // a shard short is refused; all of them merge into the whole sweep, byte for byte
    let o = d.run(&["sweep", "merge", "--out", "m.csv", "s0.csv", "s2.csv"]);
    assert!(
        !o.status.success() && stderr(&o).contains("in no shard"),
        "{}",
        stderr(&o)
    );
    d.ok(&[
        "sweep", "merge", "--out", "m.csv", "s2.csv", "s0.csv", "s1.csv",
    ]);
    assert_eq!(d.read("m.csv"), one, "merged shards");
    // an interrupted sweep: its journal holds some runs and a line cut off; the rerun does
    // only the rest and gives the same file
    let lines = body(&one);
    let mut journal: String = lines[..2].iter().map(|l| format!("{l}\n")).collect();
    for l in lines[2..].iter().step_by(3) {
        journal.push_str(&journal_line(l));
    }
    journal.push_str("17,2,0.00027");
    d.write("r.csv.journal", journal);
    let o = d.ok(&["sweep", "--spec", "s.toml", "--out", "r.csv", "--no-pareto"]);
    assert!(
        stderr(&o).contains("16 runs done, 32 to go"),
        "{}",
        stderr(&o)
    );
    assert_eq!(d.read("r.csv"), one, "resumed");
    assert!(
        !d.path().join("r.csv.journal").exists(),
        "the journal is gone once the results are whole"
    );
    // the journal of another sweep is not taken for this one's
    d.write(
        "x.csv.journal",
        "# hydrostrut sweep 0000000000000001: 48 runs, shard 0/1\nrun\n",
    );
    let o = d.run(&["sweep", "--spec", "s.toml", "--out", "x.csv"]);
    assert!(
        !o.status.success() && stderr(&o).contains("another sweep"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn failed_runs_are_rows_with_their_reason_and_the_front_is_written() {
    let d = Dir::new();
    d.write("s.toml", SPEC);
    let o = d.ok(&["sweep", "--spec", "s.toml", "--out", "res.csv"]);
    assert!(stdout(&o).contains("48 runs (16 failed)"), "{}", stdout(&o));
    let text = d.read("res.csv");
    let mut rows = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let header = rows.headers().unwrap().clone();
    let col = |n: &str| header.iter().position(|c| c == n).unwrap();
    for r in rows.records() {
        let r = r.unwrap();
        let total: f64 = r[col("accumulators.total_volume_m3")].parse().unwrap();
        if total < 0.1e-3 {
            // 50 ml of gas cannot take the 64 ml the strut displaces at ride height
            assert_eq!(&r[col("status")], "failed");
            assert!(
                r[col("error")].contains("gas volume"),
                "{}",
                &r[col("error")]
            );
            assert_eq!(&r[col("weighted_rms_m_s2")], "", "no value: an empty cell");
        } else {
            assert_eq!(&r[col("status")], "ok");
            assert!(r[col("weighted_rms_m_s2")].parse::<f64>().unwrap() > 0.1);
        }
    }
    let front = d.read("res_pareto_tyre.csv");
    assert!(front.lines().count() >= 2, "{front}");
    assert!(d.path().join("res_pareto_travel.png").exists());
}

#[test]
fn a_bad_spec_is_named() {
    let d = Dir::new();
    for (from, to, needle) in [
        (
            "accumulators.split_1",
            "accumulator_9.charge_volume_m3",
            "accumulator_9.charge_volume_m3",
        ),
        ("\"travel_m.rms\"", "\"comfort\"", "metric comfort"),
        (
            "\"skyhook\"",
            "\"magic\"",
            "controller `magic`: expected one of",
        ),
        ("iso:D", "iso:Q", "A to H"),
    ] {
        d.write("bad.toml", SPEC.replace(from, to));
        let o = d.run(&["sweep", "--spec", "bad.toml", "--out", "b.csv"]);
        assert!(
            !o.status.success() && stderr(&o).contains(needle),
            "{to}: {}",
            stderr(&o)
        );
    }
}

#[test]
fn a_spec_that_would_lose_or_repeat_a_factor_is_refused() {
    // before: a third value of a range was dropped silently, and a factor named twice gave
    // duplicate columns; both ran with exit 0
    let d = Dir::new();
    d.write(
        "three.toml",
        SPEC.replace("range = [0.3, 0.5]", "range = [0.3, 0.5, 0.7]"),
    );
    let o = d.run(&["sweep", "--spec", "three.toml", "--out", "t.csv"]);
    assert!(!o.status.success(), "exit 0 with a three-value range");
    assert!(
        stderr(&o).contains("a range is [low, high]"),
        "{}",
        stderr(&o)
    );
    assert!(!d.path().join("t.csv").exists() && !d.path().join("t.csv.journal").exists());
    d.write(
        "twice.toml",
        format!("{SPEC}[[factor]]\nname = \"accumulators.split_1\"\nvalues = [0.4]\n"),
    );
    let o = d.run(&["sweep", "--spec", "twice.toml", "--out", "w.csv"]);
    assert!(!o.status.success(), "exit 0 with a factor named twice");
    assert!(stderr(&o).contains("named twice"), "{}", stderr(&o));
}

#[test]
fn pareto_of_a_table_without_a_status_column_is_an_error_not_a_panic() {
    // before: a panic at pareto.rs:106 (exit 101)
    let d = Dir::new();
    d.write(
        "r.csv",
        "# hydrostrut sweep d8dfbc2b0c388ec2: 2 runs, shard 0/1\n\
         run,design,weighted_rms_m_s2,dynamic_tyre_load_ratio\n0,0,1.0,0.2\n1,1,0.9,0.3\n",
    );
    let o = d.run(&["sweep", "pareto", "--results", "r.csv"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("status"), "{}", stderr(&o));
}

#[test]
fn an_edited_data_file_is_another_sweep() {
    // a strut whose friction comes from a file; the journal of the sweep before the file was
    // edited (its runs read the old table) is refused, and shards before and after do not merge
    let d = Dir::new();
    let friction = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../hydrostrut/data/friction_synthetic.csv"
    );
    let table = std::fs::read_to_string(friction).unwrap();
    d.write("friction.csv", &table);
    let strut = String::from_utf8(d.ok(&["config"]).stdout)
        .unwrap()
        .replace("table_file = \"embedded\"", "table_file = \"friction.csv\"");
    d.write("strut.toml", strut);
    let spec = "strut = \"strut.toml\"\nmetrics = [\"weighted_rms_m_s2\"]\n[run]\nduration_s = 0.2\nroads = [\"iso:C\"]\nspeeds_kmh = [36.0]\nseeds = [1, 2]\n";
    d.write("s.toml", spec);
    d.ok(&[
        "sweep", "--spec", "s.toml", "--out", "a.csv", "--shard", "0/2",
    ]);
    // an interrupted sweep's journal: the header alone
    let header: String = d
        .read("a.csv")
        .lines()
        .take(2)
        .map(|l| format!("{l}\n"))
        .collect();
    let header = header.replace("shard 0/2", "shard 0/1");
    d.write("r.csv.journal", &header);
    // the table edited: one friction value changed in its last digit
    let data_line = table.lines().position(|l| !l.starts_with('#')).unwrap() + 1;
    let mut lines: Vec<String> = table.lines().map(String::from).collect();
    lines[data_line].push('1');
    d.write("friction.csv", lines.join("\n") + "\n");
    let o = d.run(&["sweep", "--spec", "s.toml", "--out", "r.csv"]);
    assert!(
        !o.status.success() && stderr(&o).contains("another sweep"),
        "{}",
        stderr(&o)
    );
    d.ok(&[
        "sweep", "--spec", "s.toml", "--out", "b.csv", "--shard", "1/2",
    ]);
    let o = d.run(&["sweep", "merge", "--out", "m.csv", "a.csv", "b.csv"]);
    assert!(
        !o.status.success() && stderr(&o).contains("another sweep"),
        "{}",
        stderr(&o)
    );
    assert!(!d.path().join("m.csv").exists());
}

#[test]
fn a_recorded_profile_is_a_road_of_a_sweep_and_part_of_its_identity() {
    let d = Dir::new();
    let sample = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/roads/class_c_with_bump.csv"
    );
    let profile = std::fs::read_to_string(sample).unwrap();
    d.write("road.csv", &profile);
    d.write(
        "s.toml",
        "metrics = [\"weighted_rms_m_s2\"]\n[run]\nduration_s = 2.0\nroads = [\"profile:road.csv\", \"iso:C\"]\nspeeds_kmh = [36.0]\n",
    );
    d.ok(&["sweep", "--spec", "s.toml", "--out", "a.csv", "--no-pareto"]);
    let a = d.read("a.csv");
    let rows: Vec<&str> = a.lines().skip(2).collect();
    assert_eq!(rows.len(), 2);
    assert!(
        rows[0].contains(",profile:road.csv,") && rows[0].contains(",ok,"),
        "{a}"
    );
    // the same profile through vehicle run gives the same comfort figure
    d.ok(&[
        "vehicle",
        "run",
        "--road",
        "profile:road.csv",
        "--speed-kmh",
        "36",
        "--duration",
        "2",
        "--plots",
        "none",
        "--out",
        "v",
    ]);
    let m: serde_json::Value = serde_json::from_str(&d.read("v/metrics.json")).unwrap();
    let w = m["metrics"]["weighted_rms_m_s2"].as_f64().unwrap();
    let cell: f64 = rows[0].rsplit(',').next().unwrap().parse().unwrap();
    assert_eq!(cell, w, "sweep and vehicle run on the same profile");
    // an edited profile is another sweep; a missing one is named before any run
    let header = a.lines().next().unwrap().to_string();
    d.write("road.csv", profile.replacen("0.0,", "0.0,1", 1));
    d.ok(&["sweep", "--spec", "s.toml", "--out", "b.csv", "--no-pareto"]);
    assert_ne!(d.read("b.csv").lines().next().unwrap(), header);
    std::fs::remove_file(d.path().join("road.csv")).unwrap();
    let o = d.run(&["sweep", "--spec", "s.toml", "--out", "c.csv"]);
    assert!(
        !o.status.success() && stderr(&o).contains("road.csv"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_example_study_sweeps_ride_and_handling_on_the_full_vehicle() {
    let d = Dir::new();
    let spec = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/ride_and_handling_study.toml"),
    )
    .unwrap()
    .replace("duration_s = 10.0", "duration_s = 6.0");
    d.write("s.toml", &spec);
    d.ok(&[
        "sweep",
        "--spec",
        "s.toml",
        "--out",
        "r.csv",
        "--threads",
        "2",
    ]);
    let text = d.read("r.csv");
    let rows: Vec<&str> = body(&text)
        .into_iter()
        .filter(|l| !l.starts_with('#'))
        .collect();
    let head: Vec<&str> = rows[0].split(',').collect();
    let col = |c: &str| head.iter().position(|h| *h == c).unwrap();
    // 3 currents x 2 manoeuvres x 3 controllers
    assert_eq!(rows.len(), 1 + 18);
    let (m, cones, ctl) = (
        col("manoeuvre"),
        col("manoeuvre.lane_change.cones_hit"),
        col("controller"),
    );
    assert!(col("seed") + 1 == m && m + 1 == ctl);
    for r in &rows[1..] {
        let f: Vec<&str> = r.split(',').collect();
        assert_eq!(f[col("status")], "ok", "{r}");
        // a straight run has no cones: an empty cell, not a zero
        assert_eq!(f[cones].is_empty(), f[m] == "none", "{r}");
    }
    // the ride-against-handling front: straight runs' comfort against the lane change's load
    // transfer, one point per design and controller
    let front = d.read("r_pareto_load_transfer.csv");
    let fh: Vec<&str> = front.lines().next().unwrap().split(',').collect();
    assert_eq!(
        fh[fh.len() - 3..],
        [
            "mean_driver.weighted_rms_m_s2",
            "mean_handling.load_transfer_ratio_max.0",
            "runs"
        ]
    );
    assert!(front.lines().count() >= 2);
    assert!(d.path().join("r_pareto_load_transfer.png").exists());
    // the summary by manoeuvre: the straight runs are runs, not failures, and their means
    // leave out the lane change's cones
    let o = d.ok(&[
        "sweep",
        "summary",
        "--results",
        "r.csv",
        "--by",
        "manoeuvre",
    ]);
    let table = common::stdout(&o);
    let none = table
        .lines()
        .find(|l| l.starts_with("| none |"))
        .unwrap_or_else(|| panic!("{table}"));
    let cells: Vec<&str> = none.split('|').map(str::trim).collect();
    assert_eq!((cells[2], cells[3]), ("9", "0"), "{none}");
    assert_eq!(cells[cells.len() - 3], "", "{none}");
}
