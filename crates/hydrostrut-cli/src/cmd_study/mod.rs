//! `hydrostrut study successor`: the seed's open question, whether the 4S4CVD is a suitable
//! successor to the 4S4, answered on the full vehicle for ride and handling beside a passive
//! baseline.
//!
//! The study writes, into its folder, each system's strut configuration (`struts/`), each
//! setting's vehicle configuration (`vehicles/`: the controller and its spring state) and one
//! sweep specification per system, setting and task (`specs/`: ride on ISO 8608 class C and D
//! at 10-50 km/h driving straight; handling through the ISO 3888-1 lane change at 60 and
//! 70 km/h on a flat road; the sensitivity of each assumed damper characteristic at +-30 %),
//! runs every spec through the sweep engine (`hydrostrut sweep --spec` reruns any of them, on
//! a cluster by shards), and writes the characteristics (`characteristics.md`, `spring.png`,
//! `damping.png`), every run (`results.csv`), the table (`successor.md`) and the ride against
//! handling plot (`ride_vs_handling.png`).

mod characteristics;
mod report;

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut_vehicle::full::config::FullConfig;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// `hydrostrut study`.
#[derive(Subcommand, Debug)]
pub enum StudyCommand {
    /// Is the 4S4CVD a suitable successor to the 4S4? Ride and handling of the 4S4CVD, the
    /// 4S4 and a passive baseline on the full vehicle: characteristics, table, plot.
    Successor(SuccessorArgs),
}

/// `hydrostrut study successor`.
#[derive(Args, Debug)]
pub struct SuccessorArgs {
    /// Output folder (its `specs/` rerun with `hydrostrut sweep --spec`).
    #[arg(long, default_value = "successor-study")]
    out: PathBuf,
    /// A short study (class C at 30 km/h for 3 s, the lane change at 70 km/h, no sensitivity):
    /// a check that it runs, not an answer.
    #[arg(long)]
    quick: bool,
    /// Threads (0: every core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
}

/// A system's setting: name, controller law, its spring state and damping currents.
pub struct Setting {
    /// Short name (file names).
    pub key: &'static str,
    /// Name in the table.
    pub name: &'static str,
    /// The law.
    pub controller: &'static str,
    /// `controller.spring_state`.
    pub spring_state: &'static str,
    /// `controller.low_current_a`, A.
    pub low_current_a: f64,
}

/// A system: its layout and its settings.
pub struct System {
    /// Short name (file names).
    pub key: &'static str,
    /// Name in the table.
    pub name: &'static str,
    /// Layout.
    pub layout: Layout,
    /// Settings.
    pub settings: &'static [Setting],
    /// Its assumed damper characteristics: `(circuit parameter, what it is)`, each moved by
    /// +-30 % in the sensitivity.
    pub assumed: &'static [(&'static str, &'static str)],
}

const RIDE: Setting = Setting {
    key: "ride",
    name: "passive, ride setting",
    controller: "passive",
    spring_state: "both",
    low_current_a: 0.0,
};
const HANDLING: Setting = Setting {
    key: "handling",
    name: "passive, handling setting",
    controller: "passive",
    spring_state: "accumulator1",
    low_current_a: 1.2,
};
const SWITCH: Setting = Setting {
    key: "switch",
    name: "ride/handling switch",
    controller: "switch",
    spring_state: "both",
    low_current_a: 0.0,
};

/// The three systems.
pub const SYSTEMS: &[System] = &[
    System {
        key: "passive",
        name: "passive baseline",
        layout: Layout::Passive,
        settings: &[Setting {
            key: "passive",
            name: "coil and stock damper",
            ..RIDE
        }],
        assumed: &[("circuit.damper_force_n", "stock damper")],
    },
    System {
        key: "4s4",
        name: "4S4",
        layout: Layout::FourSFour,
        settings: &[RIDE, HANDLING, SWITCH],
        assumed: &[
            ("circuit.pack_knee_force_n", "4S4 damper packs"),
            ("circuit.bypass_drop_scale", "4S4 bypass"),
        ],
    },
    System {
        key: "4s4cvd",
        name: "4S4CVD",
        layout: Layout::Full,
        settings: &[
            RIDE,
            HANDLING,
            SWITCH,
            Setting {
                key: "modal_skyhook",
                name: "continuous modal skyhook",
                controller: "modal_skyhook",
                spring_state: "both",
                low_current_a: 0.0,
            },
        ],
        assumed: &[],
    },
];

/// The metrics the ride specs keep.
pub const RIDE_METRICS: &[&str] = &[
    "driver.weighted_rms_m_s2",
    "driver_seat.vector_sum_m_s2",
    "corners.0.dynamic_tyre_load_ratio",
    "corners.2.dynamic_tyre_load_ratio",
];

/// The metrics the handling specs keep.
pub const HANDLING_METRICS: &[&str] = &[
    "roll_rad.max",
    "roll_rad.min",
    "roll_rate_rad_s.max",
    "roll_rate_rad_s.min",
    "handling.load_transfer_ratio_max.0",
    "handling.load_transfer_ratio_max.1",
    "manoeuvre.lane_change.cones_hit",
];

/// What a spec runs: ride, handling, or either with one assumed characteristic moved.
#[derive(Debug, Clone, PartialEq)]
pub struct Task {
    /// `ride` or `handling`.
    pub kind: &'static str,
    /// The factor moved and its two values (the sensitivity), if any.
    pub factor: Option<(&'static str, [f64; 2])>,
}

/// The text of one sweep spec.
fn spec_text(system: &System, setting: &Setting, task: &Task, quick: bool) -> Result<String> {
    let mut s = format!(
        "# hydrostrut study successor: {} ({}), {}\nmodel = \"full\"\nvehicle = \"../vehicles/{}_{}.toml\"\nstrut = \"../struts/{}.toml\"\nmetrics = [{}]\n\n[run]\n",
        system.name,
        setting.name,
        task.kind,
        system.key,
        setting.key,
        system.key,
        if task.kind == "ride" { RIDE_METRICS } else { HANDLING_METRICS }
            .iter()
            .map(|m| format!("\"{m}\""))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let sensitivity = task.factor.is_some();
    let (duration, roads, speeds, manoeuvre) = match (task.kind, quick || sensitivity) {
        ("ride", false) => (
            12.0,
            "\"iso:C\", \"iso:D\"",
            "10.0, 20.0, 30.0, 40.0, 50.0",
            "none",
        ),
        ("ride", true) => (if quick { 3.0 } else { 12.0 }, "\"iso:C\"", "30.0", "none"),
        (_, false) => (10.0, "\"flat\"", "60.0, 70.0", "dlc"),
        (_, true) => (10.0, "\"flat\"", "70.0", "dlc"),
    };
    writeln!(
        s,
        "duration_s = {duration}\nroads = [{roads}]\nspeeds_kmh = [{speeds}]\nseeds = [1]\nmanoeuvres = [\"{manoeuvre}\"]\ncontrollers = [\"{}\"]\n\n[design]\nkind = \"grid\"",
        setting.controller
    )?;
    if let Some((name, values)) = task.factor {
        writeln!(
            s,
            "\n[[factor]]\nname = \"{name}\"\nvalues = [{:e}, {:e}]",
            values[0], values[1]
        )?;
    }
    Ok(s)
}

/// The default value of strut parameter `name` (`section.key`) of `layout`.
fn default_value(layout: Layout, name: &str) -> Result<f64> {
    let (section, key) = name.split_once('.').context("a section.key name")?;
    StrutConfig::default_for(layout)
        .get_f64(section, key)
        .with_context(|| format!("{name}: no such parameter of {layout:?}"))
}

/// Writes the struts, vehicles and specs into `out`; returns each spec with what it runs.
fn write_inputs(out: &Path, quick: bool) -> Result<Vec<(PathBuf, usize, usize, Task)>> {
    for d in ["struts", "vehicles", "specs"] {
        std::fs::create_dir_all(out.join(d))?;
    }
    let mut specs = Vec::new();
    for (i, system) in SYSTEMS.iter().enumerate() {
        let strut = StrutConfig::default_for(system.layout);
        std::fs::write(
            out.join("struts").join(format!("{}.toml", system.key)),
            crate::config_file::render(&strut)?,
        )?;
        for (j, setting) in system.settings.iter().enumerate() {
            let mut v = FullConfig::default();
            v.set("controller.spring_state", setting.spring_state)?;
            v.set(
                "controller.low_current_a",
                &setting.low_current_a.to_string(),
            )?;
            std::fs::write(
                out.join("vehicles")
                    .join(format!("{}_{}.toml", system.key, setting.key)),
                hydrostrut_vehicle::full::config::render(&v)?,
            )?;
            let mut tasks = vec![
                Task {
                    kind: "ride",
                    factor: None,
                },
                Task {
                    kind: "handling",
                    factor: None,
                },
            ];
            // the sensitivity of every setting of a system with assumed characteristics
            if !quick {
                for &(name, _) in system.assumed {
                    let x = default_value(system.layout, name)?;
                    for kind in ["ride", "handling"] {
                        tasks.push(Task {
                            kind,
                            factor: Some((name, [0.7 * x, 1.3 * x])),
                        });
                    }
                }
            }
            for task in tasks {
                let name = match task.factor {
                    None => format!("{}_{}_{}.toml", system.key, setting.key, task.kind),
                    Some((f, _)) => format!(
                        "{}_{}_{}_{}.toml",
                        system.key,
                        setting.key,
                        task.kind,
                        f.trim_start_matches("circuit.")
                    ),
                };
                let path = out.join("specs").join(name);
                std::fs::write(&path, spec_text(system, setting, &task, quick)?)?;
                specs.push((path, i, j, task));
            }
        }
    }
    Ok(specs)
}

/// `hydrostrut study successor`.
pub fn run(c: StudyCommand) -> Result<()> {
    let StudyCommand::Successor(a) = c;
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("{}: cannot create", a.out.display()))?;
    say!("characteristics of the 4S4CVD, the 4S4 and the baseline at the front corner's load");
    let ch = characteristics::characteristics()?;
    let md = characteristics::write(&a.out, &ch)?;
    let specs = write_inputs(&a.out, a.quick)?;
    let mut results = Vec::new();
    for (path, i, j, task) in &specs {
        let (sweep, _) = hydrostrut_vehicle::sweep::load::load(path).map_err(anyhow::Error::msg)?;
        say!("{}: {} runs", path.display(), sweep.len());
        let mut rows = Vec::new();
        hydrostrut_vehicle::sweep::execute(
            &sweep,
            (0, 1),
            |_| false,
            a.threads,
            |r| {
                rows.push(r);
                true
            },
        )
        .map_err(anyhow::Error::msg)?;
        rows.sort_by_key(|r| r.run);
        if let Some(e) = rows.iter().find_map(|r| r.error.as_ref()) {
            anyhow::bail!("{}: a run failed: {e}", path.display());
        }
        results.push(report::SpecResult {
            system: *i,
            setting: *j,
            task: task.clone(),
            metrics: sweep.metric_names().to_vec(),
            rows,
        });
    }
    let table = report::write(&a.out, &results)?;
    std::fs::write(
        a.out.join("successor.md"),
        format!("# Is the 4S4CVD a suitable successor to the 4S4?\n\n## Characteristics\n\n{md}\n{table}"),
    )?;
    say!("wrote {}", a.out.display());
    Ok(())
}
