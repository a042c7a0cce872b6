//! A reader of TNO `.tir` tyre property files (the MF-Tyre format Adams, MF-Tyre/MF-Swift
//! and most Magic Formula tools exchange): `[SECTION]` headers, `KEY = value` lines, `$`
//! and `!` comments. The coefficients [`MfParams`] knows are read (any section; a key given
//! twice is refused); the `[UNITS]` must be SI (meter, newton, radian(s), kg, second); the
//! file's `FITTYP` must be a Magic Formula 5.x or 6.x fit. What the model leaves out
//! (camber, turn slip, scaling factors other than 1, MF 6.x's extra load terms) is reported
//! when the file sets it, never silently dropped; everything else the format holds
//! (dimensions, moments, vertical data) is ignored.

use super::coefficients::MfParams;
use hydrostrut::params::Parameters;

/// A `.tir` file read.
#[derive(Debug, Clone, PartialEq)]
pub struct TirFile {
    /// The coefficients (the defaults for any the file does not give).
    pub params: MfParams,
    /// Coefficients the file gives, by their `.tir` names.
    pub given: Vec<String>,
    /// What the file sets that the model leaves out.
    pub warnings: Vec<String>,
}

/// Coefficients of effects the model leaves out, with the value that makes them vanish.
const LEFT_OUT: &[(&str, f64)] = &[
    ("PDY3", 0.0),
    ("PEY4", 0.0),
    ("PEY5", 0.0),
    ("PKY3", 0.0),
    ("PKY5", 0.0),
    ("PKY6", 0.0),
    ("PKY7", 0.0),
    ("PHY3", 0.0),
    ("PVY3", 0.0),
    ("PVY4", 0.0),
    ("PDX3", 0.0),
    ("RVY3", 0.0),
    ("PKY4", 2.0),
    ("PPX1", 0.0),
    ("PPX2", 0.0),
    ("PPX3", 0.0),
    ("PPX4", 0.0),
    ("PPY1", 0.0),
    ("PPY2", 0.0),
    ("PPY3", 0.0),
    ("PPY4", 0.0),
    ("PPY5", 0.0),
    ("LFZO", 1.0),
    ("LFZ0", 1.0),
    ("LCX", 1.0),
    ("LMUX", 1.0),
    ("LEX", 1.0),
    ("LKX", 1.0),
    ("LHX", 1.0),
    ("LVX", 1.0),
    ("LCY", 1.0),
    ("LMUY", 1.0),
    ("LEY", 1.0),
    ("LKY", 1.0),
    ("LHY", 1.0),
    ("LVY", 1.0),
    ("LXAL", 1.0),
    ("LYKA", 1.0),
    ("LVYKA", 1.0),
    ("LSGAL", 1.0),
];

/// Why a `.tir` file was refused: the file's label, the line and what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct TirError {
    /// The file's label (its path, or what the caller called it).
    pub source_name: String,
    /// Line, from 1 (0: the file as a whole).
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for TirError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.source_name, self.message)
        } else {
            write!(
                f,
                "{}, line {}: {}",
                self.source_name, self.line, self.message
            )
        }
    }
}

impl std::error::Error for TirError {}

fn number(v: &str) -> Option<f64> {
    let v = v.trim();
    // Fortran-style exponents (1.0D+03) occur in old files
    let v = v.replace(['D', 'd'], "E");
    v.parse::<f64>().ok()
}

fn unquote(v: &str) -> String {
    v.trim()
        .trim_matches('\'')
        .trim_matches('"')
        .trim()
        .to_ascii_lowercase()
}

/// Reads and parses the TNO property file at `path` (bytes that are not UTF-8, in a comment
/// say, read as replacement characters), the one reader of the command line and Python: the
/// coefficients and the file's bytes (a run's provenance hashes them).
#[cfg(feature = "io")]
pub fn read_tir(path: &std::path::Path) -> Result<(TirFile, Vec<u8>), String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    let text = String::from_utf8_lossy(&bytes);
    let tir = parse_tir(&text, &path.display().to_string()).map_err(|e| e.to_string())?;
    Ok((tir, bytes))
}

/// Reads the text of a `.tir` file; `source_name` labels the messages.
pub fn parse_tir(text: &str, source_name: &str) -> Result<TirFile, TirError> {
    let err = |line: usize, message: String| TirError {
        source_name: source_name.to_string(),
        line,
        message,
    };
    let mut params = MfParams::default();
    let mut given: Vec<String> = Vec::new();
    let mut warnings = Vec::new();
    let mut section = String::new();
    let mut fittyp = None;
    for (n, raw) in text.lines().enumerate() {
        let line_no = n + 1;
        let line = raw.split(['$', '!']).next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        if let Some(rest) = line.strip_prefix('[') {
            let name = rest
                .strip_suffix(']')
                .ok_or_else(|| err(line_no, format!("a section header without `]`: {line:?}")))?;
            section = name.trim().to_ascii_uppercase();
            continue;
        }
        let Some((key, value)) = line.split_once('=') else {
            // continuation lines of tables ({...} blocks) carry no `=`: not ours
            continue;
        };
        let key = key.trim().to_ascii_uppercase();
        if section == "UNITS" {
            let unit = unquote(value);
            let ok = match key.as_str() {
                "LENGTH" => unit == "meter" || unit == "metre" || unit == "m",
                "FORCE" => unit == "newton" || unit == "n",
                "ANGLE" => unit == "radian" || unit == "radians" || unit == "rad",
                "MASS" => unit == "kg" || unit == "kilogram",
                "TIME" => unit == "second" || unit == "s" || unit == "sec",
                _ => true,
            };
            if !ok {
                return Err(err(
                    line_no,
                    format!("UNITS {key} = {unit:?}: only SI units are read (meter, newton, radian, kg, second)"),
                ));
            }
            continue;
        }
        if key == "FITTYP" {
            let v = number(value).ok_or_else(|| {
                err(
                    line_no,
                    format!("FITTYP = {:?} is not a number", value.trim()),
                )
            })?;
            if !matches!(v as i64, 5 | 6 | 21 | 51 | 52 | 60 | 61 | 62) || v.fract() != 0.0 {
                return Err(err(
                    line_no,
                    format!("FITTYP = {v}: not a Magic Formula 5.x or 6.x fit"),
                ));
            }
            fittyp = Some(v);
            continue;
        }
        let lower = key.to_ascii_lowercase();
        if let Some(k) = MfParams::SPECS.iter().position(|s| s.key == lower) {
            let v = number(value).ok_or_else(|| {
                err(
                    line_no,
                    format!("{key} = {:?} is not a number", value.trim()),
                )
            })?;
            if !v.is_finite() {
                return Err(err(line_no, format!("{key} = {v} is not finite")));
            }
            if given.contains(&key) {
                return Err(err(line_no, format!("{key} is given twice")));
            }
            given.push(key.clone());
            let spec = &MfParams::SPECS[k];
            params
                .set_f64(spec.key, v)
                .map_err(|e| err(line_no, e.to_string()))?;
            continue;
        }
        if let Some((_, neutral)) = LEFT_OUT.iter().find(|(k, _)| *k == key) {
            if let Some(v) = number(value) {
                if v != *neutral {
                    warnings.push(format!(
                        "{source_name}, line {line_no}: {key} = {v} is left out (the model has no camber, turn slip or scaling; taken as {neutral})"
                    ));
                }
            }
        }
    }
    if fittyp.is_none() && given.is_empty() {
        return Err(err(
            0,
            "no FITTYP and no Magic Formula coefficient: not a .tir file".into(),
        ));
    }
    params.validate("tir").map_err(|e| err(0, e.to_string()))?;
    Ok(TirFile {
        params,
        given,
        warnings,
    })
}
