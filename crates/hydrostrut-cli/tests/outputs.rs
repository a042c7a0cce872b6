//! Outputs never clobber what they write into: a link is written through to its target, a FIFO
//! or device directly, `-` is standard output; a failed or interrupted run leaves no temporary
//! file, and a plot into a missing folder fails before the CSV is written.

mod common;

use common::{files, stderr, stdout, Dir};
use std::os::unix::fs::FileTypeExt;
use std::process::{Command, Stdio};

fn leftovers(d: &Dir) -> Vec<String> {
    std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .filter(|n| n.starts_with(".tmp-"))
        .collect()
}

/// Runs `hydrostrut args` in `d` as `... | head -1` does: the first line of its standard
/// output read, the pipe closed, and how it ended.
fn first_line_then_close(d: &Dir, args: &[&str]) -> (String, std::process::Output) {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_hydrostrut"))
        .args(args)
        .current_dir(d.path())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    std::io::BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    (first, child.wait_with_output().unwrap())
}

fn triangle(d: &Dir) {
    d.ok(&[
        "input",
        "triangle",
        "--amplitude",
        "0.01",
        "--velocity",
        "0.1",
        "--output",
        "in.csv",
    ]);
}

#[test]
fn a_symbolic_link_is_written_through_to_its_target() {
    let d = Dir::new();
    triangle(&d);
    std::fs::create_dir(d.path().join("results")).unwrap();
    d.write("results/out.csv", "old");
    std::os::unix::fs::symlink("results/out.csv", d.path().join("link.csv")).unwrap();
    d.ok(&["simulate", "--input", "in.csv", "--output", "link.csv"]);
    let link = std::fs::symlink_metadata(d.path().join("link.csv")).unwrap();
    assert!(link.file_type().is_symlink(), "the link was replaced");
    assert!(d.read("results/out.csv").starts_with("time_s,"));
    assert!(leftovers(&d).is_empty());
}

#[test]
fn a_fifo_reader_gets_the_table() {
    let d = Dir::new();
    triangle(&d);
    let fifo = d.path().join("pipe.csv");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let reader = std::thread::spawn({
        let fifo = fifo.clone();
        move || std::fs::read_to_string(fifo).unwrap()
    });
    d.ok(&["simulate", "--input", "in.csv", "--output", "pipe.csv"]);
    let text = reader.join().unwrap();
    assert!(text.starts_with("time_s,") && text.lines().count() > 100);
    assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
}

#[test]
fn a_device_is_written_directly_not_replaced() {
    let d = Dir::new();
    triangle(&d);
    // /dev/full refuses every write: the error is reported and the device stays a device
    let o = d.run(&["simulate", "--input", "in.csv", "--output", "/dev/full"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("/dev/full"), "{}", stderr(&o));
    let m = std::fs::metadata("/dev/full").unwrap();
    assert!(m.file_type().is_char_device());
    // /dev/null takes it
    d.ok(&["simulate", "--input", "in.csv", "--output", "/dev/null"]);
    assert!(std::fs::metadata("/dev/null")
        .unwrap()
        .file_type()
        .is_char_device());
}

#[test]
fn a_dash_is_standard_output() {
    let d = Dir::new();
    triangle(&d);
    let o = d.ok(&["simulate", "--input", "in.csv", "--output", "-"]);
    let text = stdout(&o);
    assert!(text.starts_with("time_s,") && text.lines().count() > 100);
    assert!(leftovers(&d).is_empty() && !d.path().join("-").exists());
}

#[test]
fn a_failed_rename_leaves_no_temporary_file() {
    let d = Dir::new();
    triangle(&d);
    std::fs::create_dir(d.path().join("out.csv")).unwrap();
    let o = d.run(&["simulate", "--input", "in.csv", "--output", "out.csv"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("out.csv"), "{}", stderr(&o));
    assert!(leftovers(&d).is_empty(), "{:?}", leftovers(&d));
}

#[test]
fn a_plot_into_a_missing_folder_fails_before_the_csv_is_written() {
    let d = Dir::new();
    triangle(&d);
    let o = d.run(&[
        "simulate",
        "--input",
        "in.csv",
        "--output",
        "out.csv",
        "--plot",
        "no/such/f.png",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no/such"), "{}", stderr(&o));
    assert!(!d.path().join("out.csv").exists());
}

#[test]
fn an_interrupted_run_leaves_no_temporary_file() {
    let d = Dir::new();
    // a long run: 200 s of a slow sine at 0.1 ms steps (2e6 rows)
    d.ok(&[
        "input",
        "sine",
        "--amplitude",
        "0.01",
        "--frequency",
        "0.5",
        "--cycles",
        "100",
        "--dt",
        "0.0001",
        "--output",
        "long.csv",
    ]);
    for signal in ["INT", "TERM", "HUP"] {
        let child = Command::new(env!("CARGO_BIN_EXE_hydrostrut"))
            .args(["simulate", "--input", "long.csv", "--output", "out.csv"])
            .current_dir(d.path())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // wait until the temporary output exists, then interrupt
        let start = std::time::Instant::now();
        while leftovers(&d).is_empty() && start.elapsed().as_secs() < 30 {
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        assert!(!leftovers(&d).is_empty(), "the run never started writing");
        let status = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let out = child.wait_with_output().unwrap();
        assert!(
            !out.status.success(),
            "SIG{signal}: the run was not interrupted"
        );
        assert!(leftovers(&d).is_empty(), "SIG{signal}: {:?}", leftovers(&d));
        assert!(!d.path().join("out.csv").exists());
    }
}

#[test]
fn a_reader_that_stops_early_ends_the_run_quietly() {
    let d = Dir::new();
    d.ok(&[
        "input",
        "sine",
        "--amplitude",
        "0.02",
        "--frequency",
        "1",
        "--cycles",
        "20",
        "--output",
        "in.csv",
    ]);
    // `hydrostrut simulate --output - | head -1`: the reader goes after one line
    let (first, out) =
        first_line_then_close(&d, &["simulate", "--input", "in.csv", "--output", "-"]);
    assert!(first.starts_with("time_s,"), "{first}");
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && !e.contains("error"),
        "{:?}: {e}",
        out.status
    );
}

#[test]
fn a_closed_standard_output_does_not_stop_a_run_writing_its_files() {
    // `hydrostrut vehicle run ... | head -1`: before, the second message panicked ("failed
    // printing to stdout: Broken pipe") and the outputs were never moved into place
    let d = Dir::new();
    let (first, out) = first_line_then_close(
        &d,
        &[
            "vehicle",
            "run",
            "--duration",
            "1",
            "--plots",
            "none",
            "--set",
            "controller.kind=skyhook",
            "--out",
            "run",
        ],
    );
    assert!(first.starts_with("controller skyhook: c_sky"), "{first}");
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && !e.contains("panicked"),
        "{:?}: {e}",
        out.status
    );
    let names: Vec<String> = files(&d.path().join("run"))
        .into_iter()
        .map(|f| f.0)
        .collect();
    assert_eq!(names, ["history.csv", "metrics.json"]);
}

#[test]
fn an_interrupted_vehicle_run_leaves_the_previous_runs_outputs_whole() {
    // before: a signal after history.csv was moved into place left it beside the previous
    // run's metrics.json; an interrupted run into a new folder left the folder behind
    let d = Dir::new();
    d.ok(&["vehicle", "run", "--duration", "1", "--out", "v"]);
    let before = files(&d.path().join("v"));
    for (out, signal) in [("v", "INT"), ("fresh", "TERM")] {
        let child = Command::new(env!("CARGO_BIN_EXE_hydrostrut"))
            .args(["vehicle", "run", "--duration", "3000", "--out", out])
            .current_dir(d.path())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // until the staged history is being written
        let start = std::time::Instant::now();
        let staged = || {
            std::fs::read_dir(d.path().join(out)).is_ok_and(|mut r| {
                r.any(|e| {
                    e.unwrap()
                        .file_name()
                        .to_string_lossy()
                        .starts_with(".tmp-")
                })
            })
        };
        while !staged() && start.elapsed().as_secs() < 30 {
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        std::thread::sleep(std::time::Duration::from_millis(300));
        let status = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let o = child.wait_with_output().unwrap();
        assert!(
            !o.status.success(),
            "SIG{signal}: the run was not interrupted"
        );
    }
    let after = files(&d.path().join("v"));
    assert!(
        after == before,
        "the previous run's outputs changed or gained a temporary"
    );
    assert!(
        !d.path().join("fresh").exists(),
        "the interrupted run's new folder is left"
    );
}

#[test]
fn temporaries_of_a_killed_process_are_cleaned_by_the_next_run() {
    let d = Dir::new();
    d.sine_input();
    // what a SIGKILL leaves: a temporary of a process that no longer runs
    let dead = {
        let mut c = Command::new("true").spawn().unwrap();
        let id = c.id();
        c.wait().unwrap();
        id
    };
    d.write(&format!(".tmp-{dead}-out.csv"), "half a file");
    d.ok(&["simulate", "--input", "in.csv", "--output", "out.csv"]);
    assert!(leftovers(&d).is_empty(), "{:?}", leftovers(&d));
}
