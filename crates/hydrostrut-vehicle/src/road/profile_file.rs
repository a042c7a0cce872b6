//! A recorded road profile from a CSV file (`distance_m,elevation_m`, `#` comment lines), the
//! road `profile:FILE` of the command line, the sweep specs and Python (feature `io`).

use super::spec::Base;
use std::path::Path;

/// The prefix of a recorded road in a road's words: `profile:FILE.csv`.
pub const PREFIX: &str = "profile:";

/// The profile in the CSV at `path` as a road base, and the file's bytes (for a run's identity).
pub fn read(path: &Path) -> Result<(Base, Vec<u8>), String> {
    let name = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| format!("{name}: cannot read: {e}"))?;
    let t = hydrostrut::table::Table::read(
        bytes.as_slice(),
        &name,
        &["distance_m", "elevation_m"],
        &[],
    )
    .map_err(|e| e.to_string())?;
    let col = |c: &str| t.column(c).unwrap_or_default().to_vec();
    Ok((
        Base::Recorded(col("distance_m"), col("elevation_m"), name),
        bytes,
    ))
}

/// The road of `words`: `profile:FILE` read (relative to `dir`), anything else parsed by
/// [`Base::parse`]; with the profile file's bytes when there is one.
pub fn base(words: &str, dir: &Path) -> Result<(Base, Option<Vec<u8>>), String> {
    match words.strip_prefix(PREFIX) {
        Some(file) => {
            let (b, bytes) = read(&dir.join(file))?;
            Ok((b, Some(bytes)))
        }
        None => Ok((Base::parse(words).map_err(|e| e.to_string())?, None)),
    }
}
