//! Configuration files: reading a TOML configuration and the data files it names, and writing
//! the commented TOML that `hydrostrut config` prints. The one loader behind the CLI, the
//! Python package and the FMU.

use super::data::{
    friction_from_csv, valve_map_from_csv, FRICTION_CSV, FRICTION_NAME, VALVE_MAP_CSV,
    VALVE_MAP_NAME,
};
use crate::config::{parameters, StrutConfig, StrutData, EMBEDDED};
use crate::error::{ConfigError, DataError};
use crate::strut::Strut;
use crate::valve::ValveParams;
use std::path::{Path, PathBuf};

/// The text of a data-file field: the embedded default, or the file relative to `base_dir`.
fn read_data(
    field: &str,
    base_dir: &Path,
    embedded: &str,
    embedded_name: &str,
) -> Result<(String, String), ConfigError> {
    if field == EMBEDDED {
        return Ok((embedded.to_string(), embedded_name.to_string()));
    }
    let path = base_dir.join(field);
    let name = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|e| DataError::Io {
        source_name: name.clone(),
        message: e.to_string(),
    })?;
    Ok((text, name))
}

fn valve_map(v: &ValveParams, base_dir: &Path) -> Result<crate::valve::ValveMap, ConfigError> {
    let (text, name) = read_data(&v.map_file, base_dir, VALVE_MAP_CSV, VALVE_MAP_NAME)?;
    valve_map_from_csv(&text, &name, crate::valve::MapOptions::of(v))
}

/// Reads the data files of `cfg` (relative paths from `base_dir`): a valve that uses the same
/// map file, transform and current range as valve 1 shares its map.
pub fn load_data(cfg: &StrutConfig, base_dir: &Path) -> Result<StrutData, ConfigError> {
    let mut valve_maps: Vec<crate::valve::ValveMap> = Vec::new();
    for v in cfg.valves() {
        let first = &cfg.valve_1;
        let same = !valve_maps.is_empty()
            && v.map_file == first.map_file
            && crate::valve::MapOptions::of(v) == crate::valve::MapOptions::of(first);
        let map = if same {
            valve_maps[0].clone()
        } else {
            valve_map(v, base_dir)?
        };
        valve_maps.push(map);
    }
    let (text, name) = read_data(
        &cfg.friction.table_file,
        base_dir,
        FRICTION_CSV,
        FRICTION_NAME,
    )?;
    Ok(StrutData {
        valve_maps,
        friction: friction_from_csv(&text, &name)?,
    })
}

impl StrutConfig {
    /// Builds the strut, reading data files relative to `base_dir`.
    pub fn build(&self, base_dir: &Path) -> Result<Strut, ConfigError> {
        self.build_with(&load_data(self, base_dir)?)
    }

    /// The strut parameters, with data files read relative to `base_dir`.
    pub fn strut_params_from(
        &self,
        base_dir: &Path,
    ) -> Result<crate::strut::StrutParams, ConfigError> {
        self.strut_params(&load_data(self, base_dir)?)
    }
}

/// Parses a configuration from TOML text; `source` names it in messages.
pub fn parse_config(text: &str, source: &str) -> Result<StrutConfig, ConfigError> {
    toml::from_str(text)
        .map_err(|e| ConfigError::Other(format!("{source}: {}", e.to_string().trim_end())))
}

/// The configuration in `path` (or the default test layout) and the folder that relative
/// data-file paths are taken from (the file's folder, or `.`).
pub fn load_config(path: Option<&Path>) -> Result<(StrutConfig, PathBuf), ConfigError> {
    match path {
        None => Ok((StrutConfig::test_layout(), PathBuf::from("."))),
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| DataError::Io {
                source_name: p.display().to_string(),
                message: e.to_string(),
            })?;
            let cfg = parse_config(&text, &p.display().to_string())?;
            let dir = p
                .parent()
                .map(Path::to_path_buf)
                .filter(|d| !d.as_os_str().is_empty())
                .unwrap_or_else(|| PathBuf::from("."));
            Ok((cfg, dir))
        }
    }
}

/// The configuration as TOML with a comment on every parameter (unit, meaning, source), in the
/// order of the parameter table.
pub fn render_config(cfg: &StrutConfig) -> Result<String, ConfigError> {
    let value = toml::Value::try_from(cfg)
        .map_err(|e| ConfigError::Other(format!("serialising the configuration: {e}")))?;
    let table = value
        .as_table()
        .ok_or_else(|| ConfigError::Other("the configuration is not a table".into()))?;
    let mut out = String::new();
    out.push_str("# hydrostrut configuration. SI units; pressures absolute.\n");
    out.push_str("# Sign convention: compression (negative displacement) and the force resisting it are negative.\n");
    let mut section = "";
    for p in parameters() {
        let (key, spec) = (p.spec.key, p.spec);
        if !p.section.is_empty() && table.get(p.section).is_none() {
            continue; // a section of the other layout
        }
        if p.section != section {
            section = p.section;
            out.push_str(&format!("\n[{section}]\n"));
        }
        let v = if p.section.is_empty() {
            table.get(key)
        } else {
            table.get(p.section).and_then(|s| s.get(key))
        }
        .ok_or_else(|| {
            ConfigError::Other(format!(
                "parameter {} missing from the configuration",
                crate::params::qualified(p.section, key)
            ))
        })?;
        out.push_str(&format!(
            "# {} [{}]; default: {}\n{key} = {v}\n",
            spec.meaning, spec.unit, spec.source
        ));
    }
    if let Some(branches) = table.get("branch").and_then(|b| b.as_array()) {
        render_branches(&mut out, branches)?;
    }
    Ok(out)
}

/// The `[[branch]]` tables of a described circuit, after a comment listing every element kind
/// and its fields from the parameter table.
fn render_branches(out: &mut String, branches: &[toml::Value]) -> Result<(), ConfigError> {
    use crate::strut::circuit::describe::ELEMENT_KINDS;
    out.push_str(
        "\n# The circuit's branches: branch i ends in [accumulator_i]; its path lists the\n\
         # restrictions from the strut to the accumulator, in series, each an inline table\n\
         # with its kind. The kinds and their fields:\n",
    );
    for (kind, what, specs) in ELEMENT_KINDS {
        out.push_str(&format!("#   {kind}: {what}\n"));
        for s in *specs {
            // a number's bound; a choice or a group says what it takes in its meaning
            let bound = match s.bound {
                crate::params::Bound::Any => String::new(),
                b => format!("; {}", b.describe(s.unit)),
            };
            out.push_str(&format!(
                "#     {} [{}]: {}{bound}\n",
                s.key, s.unit, s.meaning
            ));
        }
    }
    for b in branches {
        let name = b
            .get("name")
            .ok_or_else(|| ConfigError::Other("a [[branch]] table without a name".into()))?;
        out.push_str(&format!("\n[[branch]]\nname = {name}\npath = [\n"));
        for e in b
            .get("path")
            .and_then(|p| p.as_array())
            .into_iter()
            .flatten()
        {
            render_element(out, e, 1)?;
        }
        out.push_str("]\n");
    }
    Ok(())
}

/// One element as an inline table (`kind` first, then its fields in table order), a group's
/// elements one per line below it.
fn render_element(out: &mut String, e: &toml::Value, depth: usize) -> Result<(), ConfigError> {
    use crate::strut::circuit::describe::ELEMENT_KINDS;
    let indent = "  ".repeat(depth);
    let kind = e.get("kind").and_then(|k| k.as_str()).unwrap_or("");
    let (_, _, specs) = ELEMENT_KINDS
        .iter()
        .find(|(k, _, _)| *k == kind)
        .ok_or_else(|| ConfigError::Other(format!("an element of unknown kind `{kind}`")))?;
    if let Some(inner) = e.get("elements").and_then(|v| v.as_array()) {
        out.push_str(&format!("{indent}{{ kind = \"{kind}\", elements = [\n"));
        for i in inner {
            render_element(out, i, depth + 1)?;
        }
        out.push_str(&format!("{indent}] }},\n"));
        return Ok(());
    }
    let mut fields = vec![format!("kind = \"{kind}\"")];
    for s in *specs {
        let v = e.get(s.key).ok_or_else(|| {
            ConfigError::Other(format!("element {kind} without its field {}", s.key))
        })?;
        fields.push(format!("{} = {v}", s.key));
    }
    out.push_str(&format!("{indent}{{ {} }},\n", fields.join(", ")));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_configuration_builds() {
        let s = StrutConfig::test_layout().build(Path::new(".")).unwrap();
        assert!((s.area_m2() - 8.0425e-4).abs() < 1e-7);
    }

    #[test]
    fn missing_data_file_is_named() {
        let mut c = StrutConfig::test_layout();
        c.valve_1.map_file = "no/such/map.csv".into();
        let e = c.build(Path::new("/tmp")).unwrap_err();
        assert!(e.to_string().contains("/tmp/no/such/map.csv"), "{e}");
    }

    #[test]
    fn rendered_default_reads_back_identically_and_documents_every_field() {
        use crate::config::Layout;
        for cfg in [
            Layout::Single,
            Layout::Full,
            Layout::FourSFour,
            Layout::Passive,
            Layout::Circuit,
        ]
        .map(StrutConfig::default_for)
        .into_iter()
        .chain([StrutConfig::full_layout().as_circuit().unwrap()])
        {
            // every layout builds from its printed configuration
            let text = render_config(&cfg).unwrap();
            let back = parse_config(&text, "rendered").unwrap();
            back.build(Path::new(".")).unwrap();
            assert_eq!(parse_config(&text, "rendered").unwrap(), cfg);
            // every serialised field has an entry in the parameter table, and no entry is
            // missing from the serialised configuration
            let value = toml::Value::try_from(&cfg).unwrap();
            let mut fields = 0;
            for (k, v) in value.as_table().unwrap() {
                if k == "branch" {
                    for b in v.as_array().unwrap() {
                        for e in b["path"].as_array().unwrap() {
                            documented_element(e);
                        }
                    }
                    continue;
                }
                let keys: Vec<(&str, &str)> = match v.as_table() {
                    Some(t) => t.keys().map(|key| (k.as_str(), key.as_str())).collect(),
                    None => vec![("", k.as_str())],
                };
                for (section, key) in keys {
                    assert!(
                        parameters().any(|p| p.section == section && p.spec.key == key),
                        "{section}.{key} undocumented"
                    );
                    fields += 1;
                }
            }
            let expected = parameters()
                .filter(|p| p.section.is_empty() || value.get(p.section).is_some())
                .count();
            assert_eq!(fields, expected);
        }
    }

    /// Every field of element `e` (and of its group's elements) is in its kind's table.
    fn documented_element(e: &toml::Value) {
        use crate::strut::circuit::describe::ELEMENT_KINDS;
        let kind = e["kind"].as_str().unwrap();
        let (_, _, specs) = ELEMENT_KINDS.iter().find(|k| k.0 == kind).unwrap();
        for (key, v) in e.as_table().unwrap() {
            assert!(
                key == "kind" || specs.iter().any(|s| s.key == key),
                "{kind}.{key} undocumented"
            );
            if key == "elements" {
                v.as_array().unwrap().iter().for_each(documented_element);
            }
        }
        assert_eq!(
            e.as_table().unwrap().len(),
            specs.len() + 1,
            "{kind}: every field written"
        );
    }

    #[test]
    fn unknown_and_missing_fields_are_named() {
        let text = render_config(&StrutConfig::test_layout()).unwrap();
        let e = parse_config(
            &text.replace("charge_volume_m3", "charge_volume_l"),
            "c.toml",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("charge_volume_l") && e.starts_with("c.toml"),
            "{e}"
        );
        let removed: String = text
            .lines()
            .filter(|l| !l.starts_with("bulk_modulus_pa"))
            .map(|l| format!("{l}\n"))
            .collect();
        let e = parse_config(&removed, "c.toml").unwrap_err().to_string();
        assert!(e.contains("bulk_modulus_pa"), "{e}");
    }
}
