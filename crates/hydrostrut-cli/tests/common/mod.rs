//! The fixture of the CLI tests: a fresh folder to run `hydrostrut` in, with helpers that run a
//! command and check its outcome, so that each test states only what it is about.
#![allow(dead_code)]

use std::path::Path;
use std::process::{Command, Output};

/// A temporary working folder, removed at the end of the test.
pub struct Dir {
    tmp: tempfile::TempDir,
}

impl Dir {
    /// A new empty folder.
    pub fn new() -> Self {
        Self {
            tmp: tempfile::tempdir().unwrap(),
        }
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        self.tmp.path()
    }

    /// Runs `hydrostrut args` in the folder.
    pub fn run(&self, args: &[&str]) -> Output {
        Command::new(env!("CARGO_BIN_EXE_hydrostrut"))
            .args(args)
            .current_dir(self.path())
            .output()
            .expect("runs")
    }

    /// Runs `hydrostrut args` and requires success (showing its messages otherwise).
    pub fn ok(&self, args: &[&str]) -> Output {
        let o = self.run(args);
        assert!(o.status.success(), "hydrostrut {args:?}: {}", stderr(&o));
        o
    }

    /// Writes the plain input of many tests into `in.csv`: a 20 mm, 1 Hz sine at 0 A.
    #[allow(dead_code)] // not every test file uses it
    pub fn sine_input(&self) {
        self.ok(&[
            "input",
            "sine",
            "--amplitude",
            "0.02",
            "--frequency",
            "1",
            "--output",
            "in.csv",
        ]);
    }

    /// Writes `text` into the file `name` of the folder.
    pub fn write(&self, name: &str, text: impl AsRef<[u8]>) {
        std::fs::write(self.path().join(name), text).unwrap()
    }

    /// The text of the file `name` of the folder.
    pub fn read(&self, name: &str) -> String {
        std::fs::read_to_string(self.path().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
    }
}

/// The standard error of a run.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// The standard output of a run.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).to_string()
}

/// A results line as a sweep's journal writes it: the record, a comma, the FNV-1a hash (64
/// bits) of the record's bytes as 16 hex digits, a line end.
pub fn journal_line(record: &str) -> String {
    let h = record.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    format!("{record},{h:016x}\n")
}

/// The files of the folder `dir` with their bytes, by name.
pub fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut f: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    f.sort();
    f
}
