//! `hydrostrut fmu`: packages an FMI 2.0 co-simulation FMU of the strut: the model description
//! (generated from the library's variable and parameter tables), the shared library built from
//! `crates/hydrostrut-fmu`, and the configuration with its data files as resources.

use crate::config_file;
use crate::output::OutputFile;
use anyhow::{bail, Context, Result};
use clap::Args;
use hydrostrut::config::EMBEDDED;
use hydrostrut_fmu::model_description::{iso8601, model_description_at, MODEL_IDENTIFIER};
use std::io::Write;
use std::path::{Path, PathBuf};

/// `hydrostrut fmu`.
#[derive(Args, Debug)]
pub struct FmuArgs {
    /// The FMU to write (.fmu).
    #[arg(long)]
    output: PathBuf,
    /// Configuration TOML (default: the full layout, `hydrostrut config --layout full`).
    #[arg(long)]
    config: Option<PathBuf>,
    /// The FMU's shared library (default: `libhydrostrut_fmu.so` beside this program, as
    /// `cargo build --release -p hydrostrut-fmu` puts it; or $HYDROSTRUT_FMU_LIBRARY).
    #[arg(long)]
    library: Option<PathBuf>,
}

fn library(explicit: Option<&Path>) -> Result<PathBuf> {
    if let Some(p) = explicit {
        return Ok(p.to_path_buf());
    }
    if let Some(p) = std::env::var_os("HYDROSTRUT_FMU_LIBRARY") {
        return Ok(PathBuf::from(p));
    }
    let exe = std::env::current_exe().context("locating this program")?;
    let dir = exe.parent().context("locating this program's folder")?;
    // tests run from target/<profile>/deps
    for d in [dir.to_path_buf(), dir.join(".."), dir.to_path_buf()] {
        let p = d.join(format!("lib{MODEL_IDENTIFIER}.so"));
        if p.exists() {
            return Ok(p);
        }
    }
    bail!("the FMU library lib{MODEL_IDENTIFIER}.so is not beside {}: build it with `cargo build --release -p hydrostrut-fmu`, or give --library", exe.display())
}

/// The library without its debug information (`strip --strip-debug` on a copy; the build keeps
/// debug information for profiling): about 1 MB instead of 15. Where `strip` is missing, the
/// library as built.
fn stripped(lib: &Path) -> Result<Vec<u8>> {
    let copy =
        std::env::temp_dir().join(format!(".tmp-{}-{MODEL_IDENTIFIER}.so", std::process::id()));
    std::fs::copy(lib, &copy).with_context(|| format!("{}: cannot read", lib.display()))?;
    let ok = std::process::Command::new("strip")
        .arg("--strip-debug")
        .arg(&copy)
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if !ok {
        eprintln!("note: `strip` is not available: the FMU carries the library with its debug information");
    }
    let bytes = std::fs::read(&copy);
    let _ = std::fs::remove_file(&copy);
    bytes.with_context(|| format!("{}: cannot read", copy.display()))
}

pub fn run(a: FmuArgs) -> Result<()> {
    if a.output.extension().and_then(|e| e.to_str()) != Some("fmu") {
        bail!(
            "--output {}: the file name must end in .fmu",
            a.output.display()
        );
    }
    let (mut cfg, dir) = match &a.config {
        Some(_) => config_file::load(a.config.as_deref())?,
        None => (
            hydrostrut::config::StrutConfig::full_layout(),
            PathBuf::from("."),
        ),
    };
    // the configuration must build here, or the FMU would fail at initialisation
    cfg.build(&dir)
        .with_context(|| "the configuration does not make a strut")?;
    let lib = library(a.library.as_deref())?;
    let lib_bytes = stripped(&lib)?;
    // the data files travel as resources (the embedded defaults too), named after their field
    let mut resources: Vec<(String, Vec<u8>)> = Vec::new();
    let mut take = |field: &mut String, name: &str, embedded: &str| -> Result<()> {
        let bytes = if field == EMBEDDED {
            embedded.as_bytes().to_vec()
        } else {
            let path = dir.join(&*field);
            std::fs::read(&path).with_context(|| format!("{}: cannot read", path.display()))?
        };
        resources.push((name.to_string(), bytes));
        *field = name.to_string();
        Ok(())
    };
    take(
        &mut cfg.valve_1.map_file,
        "valve_1_map.csv",
        hydrostrut::io::data::VALVE_MAP_CSV,
    )?;
    if let Some(v) = cfg.valve_2.as_mut() {
        take(
            &mut v.map_file,
            "valve_2_map.csv",
            hydrostrut::io::data::VALVE_MAP_CSV,
        )?;
    }
    take(
        &mut cfg.friction.table_file,
        "friction.csv",
        hydrostrut::io::data::FRICTION_CSV,
    )?;
    let config_text = hydrostrut::io::render_config(&cfg)?;
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let description = model_description_at(&cfg, &config_text, Some(&iso8601(now)));

    let mut file = OutputFile::create(&a.output)?;
    {
        let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        zip.start_file("modelDescription.xml", opts)?;
        zip.write_all(description.as_bytes())?;
        zip.start_file(format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), opts)?;
        zip.write_all(&lib_bytes)?;
        zip.start_file("resources/config.toml", opts)?;
        zip.write_all(config_text.as_bytes())?;
        for (name, bytes) in &resources {
            zip.start_file(format!("resources/{name}"), opts)?;
            zip.write_all(bytes)?;
        }
        let cursor = zip.finish()?;
        file.writer().write_all(cursor.get_ref())?;
    }
    file.commit()?;
    eprintln!(
        "wrote {} ({} layout, FMI 2.0 co-simulation, linux64)",
        a.output.display(),
        cfg.layout_name()
    );
    Ok(())
}
