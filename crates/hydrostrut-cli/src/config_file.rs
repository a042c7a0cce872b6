//! The configuration of a command: the library's one loader ([`hydrostrut::io::load_config`])
//! with the file named in messages, and the strut built from it.

use anyhow::{Context, Result};
use hydrostrut::config::StrutConfig;
use hydrostrut::strut::Strut;
use std::path::{Path, PathBuf};

/// The configuration in `path` (or the default test layout) and the directory that relative
/// data-file paths are taken from.
pub fn load(path: Option<&Path>) -> Result<(StrutConfig, PathBuf)> {
    Ok(hydrostrut::io::load_config(path)?)
}

/// The configuration as TOML with a comment on every parameter (unit, meaning, source).
pub fn render(cfg: &StrutConfig) -> Result<String> {
    Ok(hydrostrut::io::render_config(cfg)?)
}

/// Builds the strut of `cfg` (data files relative to `dir`); `path` names the file in messages.
/// What is doubtful about its data ([`Strut::warnings`]) goes to standard error.
pub fn build(cfg: &StrutConfig, dir: &Path, path: Option<&Path>) -> Result<Strut> {
    let strut = cfg.build(dir).with_context(|| match path {
        Some(p) => format!("{}: invalid configuration", p.display()),
        None => "default configuration".into(),
    })?;
    for w in strut.warnings() {
        eprintln!("warning: {w}");
    }
    Ok(strut)
}

/// Refuses a circuit layout (`4s4`, `passive`, `circuit`) for `what`, a workflow written for the
/// 4S4CVD's valve layouts (its valves' currents, maps and flow paths).
pub fn require_valve_layout(cfg: &StrutConfig, what: &str) -> Result<()> {
    if cfg.layout.is_circuit() {
        anyhow::bail!(
            "{what} covers the 4S4CVD's valve layouts (single, full), not layout \"{}\": the 4S4's and the baseline's characteristics are written by `hydrostrut study successor`",
            cfg.layout_name()
        );
    }
    Ok(())
}

/// Loads and builds in one: the strut of the configuration in `path` (or the default).
pub fn load_strut(path: Option<&Path>) -> Result<(StrutConfig, PathBuf, Strut)> {
    let (cfg, dir) = load(path)?;
    let strut = build(&cfg, &dir, path)?;
    Ok((cfg, dir, strut))
}
