//! The layout rules of the workspace, checked on its own sources so that they cannot drift:
//!
//! - every source file under `crates/*/src` holds one concept: fewer than 500 lines;
//! - every parameter of the one parameter table is spelled as a string literal in at most one
//!   source file (the others name it through the table's `KEYS`);
//! - the physics core touches no file system, environment or terminal outside its `io/`.

use hydrostrut::config::parameters;
use std::path::{Path, PathBuf};

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Every `.rs` file under `crates/*/src`, with its text.
fn workspace_sources() -> Vec<(PathBuf, String)> {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let mut files = Vec::new();
    for entry in std::fs::read_dir(crates).unwrap() {
        let src = entry.unwrap().path().join("src");
        if src.is_dir() {
            sources(&src, &mut files);
        }
    }
    files.sort();
    assert!(files.len() > 50, "found only {} source files", files.len());
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (p, text)
        })
        .collect()
}

#[test]
fn every_source_file_is_under_500_lines() {
    for (path, text) in workspace_sources() {
        let lines = text.lines().count();
        assert!(lines < 500, "{}: {lines} lines", path.display());
    }
}

#[test]
fn each_parameter_name_is_spelled_in_one_source_file_at_most() {
    let files = workspace_sources();
    let mut keys: Vec<&str> = parameters().map(|p| p.spec.key).collect();
    keys.sort();
    keys.dedup();
    assert!(keys.len() > 20);
    for key in keys {
        let literal = format!("\"{key}\"");
        let spelled: Vec<String> = files
            .iter()
            .filter(|(_, text)| text.contains(&literal))
            .map(|(p, _)| p.display().to_string())
            .collect();
        assert!(spelled.len() <= 1, "{literal} is spelled in {spelled:?}");
    }
}

#[test]
fn the_core_reads_files_and_prints_only_in_io() {
    let core = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let io = core.join("io");
    let mut files = Vec::new();
    sources(&core, &mut files);
    for path in files.iter().filter(|p| !p.starts_with(&io)) {
        let text = std::fs::read_to_string(path).unwrap();
        for forbidden in [
            "std::fs",
            "std::env",
            "println!",
            "eprintln!",
            "print!(",
            "eprint!(",
        ] {
            assert!(
                !text.contains(forbidden),
                "{}: uses {forbidden} outside io/",
                path.display()
            );
        }
    }
}
