//! A seeded fuzz test of the command line's sweep files and values (issue 18), run the way a
//! user runs them: the released binary on
//! - a journal torn at every byte of its last record (the rerun must give the reference file,
//!   byte for byte: a torn record is run again, never read as a row);
//! - mutated shard and results files for `sweep merge` and `sweep pareto` (exit 0 with a file
//!   that merges again unchanged, or exit 1 with a message and no output; never a panic, an
//!   abort or a signal);
//! - hostile `--set` values of every vehicle parameter on `vehicle run` (the same outcomes);
//!
//! Every process runs under a time limit (a hang fails the test).

mod common;

use common::{journal_line, stderr, Dir};
use hydrostrut::input::road::SplitMix64;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const SPEC: &str =
    "metrics = [\"weighted_rms_m_s2\", \"dynamic_tyre_load_ratio\", \"travel_m.rms\"]\n\
[run]\nduration_s = 0.05\nroads = [\"iso:C\"]\nspeeds_kmh = [36.0]\nseeds = [1, 2]\n\
[[factor]]\nname = \"accumulators.total_volume_m3\"\nvalues = [0.05e-3, 0.3e-3]\n";

/// Runs the binary in `d` with a time limit; the outcome must be exit 0 or 1.
fn run_limited(d: &Dir, args: &[&str], what: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_hydrostrut"))
        .args(args)
        .current_dir(d.path())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            panic!("{what}: hangs (hydrostrut {args:?})");
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let o = child.wait_with_output().unwrap();
    assert!(
        matches!(o.status.code(), Some(0) | Some(1)),
        "{what}: {:?} (a panic is 101, an abort or a signal no code): {}",
        o.status,
        stderr(&o)
    );
    if o.status.code() == Some(1) {
        assert!(
            stderr(&o).contains("error"),
            "{what}: exit 1 without a message"
        );
    }
    o
}

#[test]
fn a_journal_torn_at_any_byte_of_its_last_record_gives_the_whole_results() {
    let d = Dir::new();
    d.write("s.toml", SPEC);
    d.ok(&[
        "sweep",
        "--spec",
        "s.toml",
        "--out",
        "ref.csv",
        "--no-pareto",
    ]);
    let reference = d.read("ref.csv");
    let lines: Vec<&str> = reference.lines().collect();
    let mut whole = String::new();
    for l in &lines[..2] {
        whole.push_str(l);
        whole.push('\n');
    }
    for l in &lines[2..] {
        whole.push_str(&journal_line(l));
    }
    // the last record's bytes: from the end of the one before to the end of the file
    let last_start = whole[..whole.len() - 1].rfind('\n').unwrap() + 1;
    let mut cuts = 0;
    for cut in last_start..=whole.len() {
        d.write("r.csv.journal", &whole[..cut]);
        let o = run_limited(
            &d,
            &["sweep", "--spec", "s.toml", "--out", "r.csv", "--no-pareto"],
            &format!("cut at byte {cut}"),
        );
        assert_eq!(o.status.code(), Some(0), "cut at {cut}: {}", stderr(&o));
        assert_eq!(d.read("r.csv"), reference, "a journal cut at byte {cut}");
        cuts += 1;
    }
    // a kill at the journal's creation (before: the rerun refused the journal until it was
    // deleted by hand): a header cut short is this sweep's, and replaced
    let header_len = whole.find('\n').unwrap()
        + 1
        + whole[whole.find('\n').unwrap() + 1..].find('\n').unwrap()
        + 1;
    for cut in (0..header_len).step_by(9) {
        d.write("r.csv.journal", &whole[..cut]);
        let o = run_limited(
            &d,
            &["sweep", "--spec", "s.toml", "--out", "r.csv", "--no-pareto"],
            &format!("header cut at byte {cut}"),
        );
        assert_eq!(
            o.status.code(),
            Some(0),
            "header cut at {cut}: {}",
            stderr(&o)
        );
        assert_eq!(
            d.read("r.csv"),
            reference,
            "a journal header cut at byte {cut}"
        );
        cuts += 1;
    }
    // a second interruption after a torn one: the cut record is not glued to the next
    d.write("r.csv.journal", &whole[..last_start + 5]);
    d.ok(&["sweep", "--spec", "s.toml", "--out", "r.csv", "--no-pareto"]);
    assert_eq!(d.read("r.csv"), reference);
    eprintln!("fuzz: {cuts} journals cut at every byte of the last record and through the header, 0 wrong results");
    assert!(cuts > 100);
}

#[test]
fn mutated_results_files_and_hostile_set_values_never_panic() {
    let d = Dir::new();
    d.write("s.toml", SPEC);
    d.ok(&[
        "sweep", "--spec", "s.toml", "--out", "a.csv", "--shard", "0/2",
    ]);
    d.ok(&[
        "sweep", "--spec", "s.toml", "--out", "b.csv", "--shard", "1/2",
    ]);
    d.ok(&["sweep", "merge", "--out", "whole.parquet", "a.csv", "b.csv"]);
    let (a, whole_pq) = (
        d.read("a.csv"),
        std::fs::read(d.path().join("whole.parquet")).unwrap(),
    );
    let mut rng = SplitMix64::new(18);
    let hostile = [
        "",
        "x",
        "-1",
        "999",
        "1e308",
        "NaN",
        "18446744073709551616",
        "100000000000",
        "0/0",
        "5/2",
        ",",
        "\"",
        "ok",
        "failed",
    ];
    let (mut merged, mut refused) = (0, 0);
    for case in 0..600 {
        // a CSV shard with a mutated cell, header field or line; or a Parquet file with bytes
        // changed
        let parquet = case % 5 == 4;
        let name = if parquet { "m.parquet" } else { "m.csv" };
        if parquet {
            let mut bytes = whole_pq.clone();
            for _ in 0..1 + (rng.next_f64() * 4.0) as usize {
                let k = (rng.next_f64() * bytes.len() as f64) as usize % bytes.len();
                bytes[k] = (rng.next_f64() * 256.0) as u8;
            }
            std::fs::write(d.path().join(name), bytes).unwrap();
        } else {
            let mut lines: Vec<String> = a.lines().map(String::from).collect();
            let k = (rng.next_f64() * lines.len() as f64) as usize % lines.len();
            let v = hostile[(rng.next_f64() * hostile.len() as f64) as usize % hostile.len()];
            match (rng.next_f64() * 4.0) as usize {
                0 => {
                    let mut cells: Vec<String> = lines[k].split(',').map(String::from).collect();
                    let j = (rng.next_f64() * cells.len() as f64) as usize % cells.len();
                    cells[j] = v.to_string();
                    lines[k] = cells.join(",");
                }
                1 => lines[k] = lines[k].replacen(char::is_numeric, v, 1),
                2 => {
                    lines.remove(k);
                }
                _ => {
                    let l = lines[k].clone();
                    lines.insert(k, l);
                }
            }
            d.write(name, lines.join("\n") + "\n");
        }
        let other = if parquet { "a.csv" } else { "b.csv" };
        let o = run_limited(
            &d,
            &["sweep", "merge", "--out", "out.csv", name, other],
            &format!("merge case {case}"),
        );
        if o.status.success() {
            merged += 1;
            // what was written is a whole results file: it merges again unchanged
            let first = d.read("out.csv");
            run_limited(
                &d,
                &["sweep", "merge", "--out", "again.csv", "out.csv"],
                "again",
            );
            assert_eq!(d.read("again.csv"), first, "merge case {case}");
            std::fs::remove_file(d.path().join("out.csv")).unwrap();
        } else {
            refused += 1;
            assert!(
                !d.path().join("out.csv").exists(),
                "merge case {case}: an output after an error"
            );
        }
        if case % 10 == 0 {
            run_limited(
                &d,
                &["sweep", "pareto", "--results", name, "--out", "front"],
                &format!("pareto case {case}"),
            );
        }
    }
    // hostile --set values of every vehicle parameter
    let config = String::from_utf8(d.ok(&["vehicle", "config"]).stdout).unwrap();
    let mut section = String::new();
    let mut keys = Vec::new();
    for l in config.lines() {
        if let Some(s) = l.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            section = s.to_string();
        } else if let Some((k, _)) = l.split_once(" = ") {
            keys.push(format!("{section}.{k}"));
        }
    }
    let values = [
        "0", "-1", "1e-300", "1e308", "nan", "inf", "1e6", "1e-9", "x", "",
    ];
    let mut sets = 0;
    for key in &keys {
        for v in values {
            let o = run_limited(
                &d,
                &[
                    "vehicle",
                    "run",
                    "--duration",
                    "0.05",
                    "--plots",
                    "none",
                    "--set",
                    &format!("{key}={v}"),
                    "--out",
                    "v",
                ],
                &format!("--set {key}={v}"),
            );
            if !o.status.success() {
                assert!(
                    !d.path().join("v").exists(),
                    "--set {key}={v}: an output folder after an error"
                );
            } else {
                std::fs::remove_dir_all(d.path().join("v")).unwrap();
            }
            sets += 1;
        }
    }
    eprintln!(
        "fuzz: 600 mutated shard and results files ({merged} merged, {refused} refused), {sets} --set values, 0 panics, 0 hangs"
    );
    assert!(merged > 20 && refused > 200, "{merged} {refused}");
}
