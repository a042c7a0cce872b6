//! Reading configuration files, and printing the default as commented TOML from the library's
//! parameter table.

use anyhow::{Context, Result};
use hydrostrut::config::{StrutConfig, PARAMETERS};
use std::path::{Path, PathBuf};

/// The configuration in `path` (or the default test layout) and the directory that relative
/// data-file paths are taken from.
pub fn load(path: Option<&Path>) -> Result<(StrutConfig, PathBuf)> {
    match path {
        None => Ok((StrutConfig::test_layout(), PathBuf::from("."))),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("{}: cannot read", p.display()))?;
            let cfg: StrutConfig = toml::from_str(&text)
                .map_err(|e| anyhow::anyhow!("{}: {}", p.display(), e.to_string().trim_end()))?;
            let dir = p
                .parent()
                .map(Path::to_path_buf)
                .filter(|d| !d.as_os_str().is_empty())
                .unwrap_or_else(|| PathBuf::from("."));
            Ok((cfg, dir))
        }
    }
}

/// The configuration as TOML with a comment on every parameter (unit, meaning, source).
pub fn render(cfg: &StrutConfig) -> Result<String> {
    let value = toml::Value::try_from(cfg).context("serialising the configuration")?;
    let table = value.as_table().context("configuration is a table")?;
    let mut out = String::new();
    out.push_str("# hydrostrut configuration. SI units; pressures absolute.\n");
    out.push_str("# Sign convention: compression (negative displacement) and the force resisting it are negative.\n");
    let mut section = "";
    for p in PARAMETERS {
        if !p.section.is_empty() && table.get(p.section).is_none() {
            continue; // a section of the other layout
        }
        if p.section != section {
            section = p.section;
            out.push_str(&format!("\n[{section}]\n"));
        }
        let v = if p.section.is_empty() {
            table.get(p.key)
        } else {
            table.get(p.section).and_then(|s| s.get(p.key))
        }
        .with_context(|| {
            format!(
                "parameter {}.{} missing from the configuration",
                p.section, p.key
            )
        })?;
        out.push_str(&format!(
            "# {} [{}]; default: {}\n{} = {}\n",
            p.description, p.unit, p.source, p.key, v
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rendered_default_reads_back_identically_and_documents_every_field() {
        for cfg in [StrutConfig::test_layout(), StrutConfig::full_layout()] {
            check_round_trip(cfg);
        }
    }

    fn check_round_trip(cfg: StrutConfig) {
        let text = render(&cfg).unwrap();
        let back: StrutConfig = toml::from_str(&text).unwrap();
        assert_eq!(back, cfg);
        // every serialised field has an entry in the parameter table
        let value = toml::Value::try_from(&cfg).unwrap();
        let mut fields = 0;
        for (k, v) in value.as_table().unwrap() {
            match v.as_table() {
                Some(t) => {
                    for key in t.keys() {
                        assert!(
                            PARAMETERS.iter().any(|p| p.section == k && p.key == key),
                            "{k}.{key} undocumented"
                        );
                        fields += 1;
                    }
                }
                None => {
                    assert!(
                        PARAMETERS
                            .iter()
                            .any(|p| p.section.is_empty() && p.key == k),
                        "{k} undocumented"
                    );
                    fields += 1;
                }
            }
        }
        let expected = PARAMETERS
            .iter()
            .filter(|p| p.section.is_empty() || value.get(p.section).is_some())
            .count();
        assert_eq!(fields, expected);
    }

    #[test]
    fn unknown_and_missing_fields_are_named() {
        let text = render(&StrutConfig::test_layout()).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("c.toml");
        std::fs::write(&p, text.replace("charge_volume_m3", "charge_volume_l")).unwrap();
        let e = load(Some(&p)).unwrap_err().to_string();
        assert!(e.contains("charge_volume_l"), "{e}");
        let removed: String = text
            .lines()
            .filter(|l| !l.starts_with("bulk_modulus_pa"))
            .map(|l| format!("{l}\n"))
            .collect();
        std::fs::write(&p, removed).unwrap();
        let e = load(Some(&p)).unwrap_err().to_string();
        assert!(e.contains("bulk_modulus_pa"), "{e}");
    }
}
