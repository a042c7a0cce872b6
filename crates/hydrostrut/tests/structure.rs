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

/// The Python stubs' types of the configuration dict, generated from the parameter table.
fn config_stubs() -> String {
    use hydrostrut::config::{sections, LAYOUT};
    use hydrostrut::params::{Kind, ParamSpec};
    fn py_type(spec: &ParamSpec) -> String {
        match spec.kind {
            Kind::Real => "float".into(),
            Kind::Integer => "int".into(),
            Kind::Text => "str".into(),
            Kind::Table => "list[float]".into(),
            Kind::Choice(names) => {
                let quoted: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
                format!("Literal[{}]", quoted.join(", "))
            }
        }
    }
    fn class_name(section: &str) -> String {
        let mut out = String::new();
        for part in section.split('_') {
            let mut c = part.chars();
            if let Some(f) = c.next() {
                out.extend(f.to_uppercase());
                out.push_str(c.as_str());
            }
        }
        out + "Section"
    }
    let doc = |spec: &ParamSpec| {
        format!("{} [{}]; default: {}", spec.meaning, spec.unit, spec.source).replace('"', "'")
    };
    let mut s = String::from(
        "\"\"\"Types of the configuration dict, generated from hydrostrut's parameter table.\n\n\
         Regenerate: HYDROSTRUT_BLESS=1 cargo test -p hydrostrut --test structure\n\"\"\"\n\n\
         from typing import Literal, TypedDict, Union\n",
    );
    let mut fields = vec![format!(
        "    {}: {}\n    \"\"\"{}\"\"\"\n",
        LAYOUT.key,
        py_type(&LAYOUT),
        doc(&LAYOUT)
    )];
    for (section, specs) in sections().into_iter().skip(1) {
        let name = class_name(section);
        s.push_str(&format!(
            "\nclass {name}(TypedDict):\n    \"\"\"[{section}]\"\"\"\n\n"
        ));
        for spec in specs {
            s.push_str(&format!(
                "    {}: {}\n    \"\"\"{}\"\"\"\n",
                spec.key,
                py_type(spec),
                doc(spec)
            ));
        }
        fields.push(format!("    {section}: {name}\n"));
    }
    // a described circuit's elements, one class per kind, and its branches
    let mut kinds = Vec::new();
    for (kind, what, specs) in hydrostrut::strut::circuit::describe::ELEMENT_KINDS {
        let name = class_name(kind).replace("Section", "Element");
        s.push_str(&format!(
            "\nclass {name}(TypedDict):\n    \"\"\"kind = '{kind}': {}\"\"\"\n\n    kind: Literal[\"{kind}\"]\n",
            what.replace('"', "'")
        ));
        for spec in *specs {
            let ty = if spec.key == "elements" {
                "list[\"Element\"]".to_string()
            } else {
                py_type(spec)
            };
            s.push_str(&format!(
                "    {}: {ty}\n    \"\"\"{} [{}]\"\"\"\n",
                spec.key,
                spec.meaning.replace('"', "'"),
                spec.unit
            ));
        }
        kinds.push(name);
    }
    s.push_str(&format!("\nElement = Union[{}]\n", kinds.join(", ")));
    s.push_str("\nclass Branch(TypedDict):\n    \"\"\"[[branch]]: a described circuit's branch, ending in [accumulator_i]\"\"\"\n\n    name: str\n    path: list[Element]\n");
    fields.push("    branch: list[Branch]\n".to_string());
    s.push_str("\nclass StrutConfigDict(TypedDict, total=False):\n    \"\"\"A strut configuration, as default_config() returns it.\"\"\"\n\n");
    for f in fields {
        s.push_str(&f);
    }
    s
}

#[test]
fn the_python_stubs_list_every_parameter_of_the_table() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../hydrostrut-py/python/hydrostrut/_config_types.pyi");
    let want = config_stubs();
    if std::env::var_os("HYDROSTRUT_BLESS").is_some() {
        std::fs::write(&path, &want).unwrap();
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "{} is not what the parameter table gives: regenerate it with HYDROSTRUT_BLESS=1 cargo test -p hydrostrut --test structure",
        path.display()
    );
}
