//! The non-dominated designs of a sweep's results: each design (with its controller) is judged
//! by its metrics averaged over the roads, speeds and seeds it ran on (a design with a failed
//! run is left out and counted); W_k-weighted RMS against the dynamic tyre load and against the
//! travel RMS, both minimised. A full-vehicle sweep's objectives are the driver's seat's W_k RMS
//! and the front left wheel's dynamic tyre load over its straight runs (manoeuvre `none`; every
//! run if it has none) against each other and against the front axle's largest lateral load
//! transfer ratio in its lane changes (`dlc`): ride against handling. Plots of every design
//! with the front drawn through the non-dominated ones, and a table of them.

use super::records::open;
use super::table::{csv_line, status_column, Header};
use crate::output::OutputFile;
use crate::plot::{line_plot, Series};
use anyhow::{bail, Result};
use clap::Args;
use hydrostrut_vehicle::sweep::pareto::front;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// `hydrostrut sweep pareto`.
#[derive(Args, Debug)]
pub struct ParetoArgs {
    /// A sweep's results CSV.
    #[arg(long)]
    results: PathBuf,
    /// Folder of the plots and the table (default: beside the results).
    #[arg(long)]
    out: Option<PathBuf>,
}

pub fn run(a: ParetoArgs) -> Result<()> {
    let out = a.out.clone().unwrap_or_else(|| {
        a.results
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default()
    });
    std::fs::create_dir_all(&out).ok();
    write(&a.results, &out)
}

/// The folder beside `results`.
pub fn dir_beside(results: &Path) -> PathBuf {
    results
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// The name the plots and tables of `results` start with.
pub fn stem(results: &Path) -> String {
    results
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "results".into())
}

/// A design's runs (with one controller): the sums of both objectives, the runs summed, and
/// whether every run succeeded. Its factors are read again for the designs on the front only,
/// so that memory grows with the designs by a few words each.
struct Group {
    x: f64,
    y: f64,
    runs_x: usize,
    runs_y: usize,
    all_ok: bool,
}

/// An objective: a column, averaged over a design's runs of one manoeuvre (or every run).
struct Objective {
    column: &'static str,
    manoeuvre: Option<&'static str>,
    short: &'static str,
    label: &'static str,
}

const fn objective(
    column: &'static str,
    manoeuvre: Option<&'static str>,
    short: &'static str,
    label: &'static str,
) -> Objective {
    Objective {
        column,
        manoeuvre,
        short,
        label,
    }
}

const QUARTER: [Objective; 3] = [
    objective(
        "weighted_rms_m_s2",
        None,
        "comfort",
        "W_k-weighted RMS body acceleration, m/s2 (mean over roads, speeds, seeds)",
    ),
    objective(
        "dynamic_tyre_load_ratio",
        None,
        "tyre",
        "dynamic tyre load RMS / static load",
    ),
    objective("travel_m.rms", None, "travel", "travel RMS, m"),
];

const FULL: [Objective; 3] = [
    objective(
        "driver.weighted_rms_m_s2",
        Some("none"),
        "comfort",
        "driver's seat W_k-weighted RMS, m/s2 (mean over the straight runs)",
    ),
    objective(
        "corners.0.dynamic_tyre_load_ratio",
        Some("none"),
        "tyre",
        "front left dynamic tyre load RMS / static load (straight runs)",
    ),
    objective(
        "handling.load_transfer_ratio_max.0",
        Some("dlc"),
        "load_transfer",
        "front axle's largest lateral load transfer ratio in the lane change",
    ),
];

fn write(results: &Path, dir: &Path) -> Result<()> {
    let header = open(results)?.header().clone();
    write_from(
        &header,
        || Ok(open(results)?.map(|r| r.map(|(_, rec)| rec))),
        &results.display().to_string(),
        &stem(results),
        dir,
    )
}

/// The Pareto plots and tables of the records `pass` gives (in run order, every time it is
/// called: two passes an objective) of a table with `header`, named `stem`, into `dir`.
pub fn write_from<I, F>(
    header: &Header,
    mut pass: F,
    source: &str,
    stem: &str,
    dir: &Path,
) -> Result<()>
where
    I: Iterator<Item = Result<Vec<String>>>,
    F: FnMut() -> Result<I>,
{
    let cols = &header.columns;
    let col = |name: &str| cols.iter().position(|c| c == name);
    let objectives = if col(FULL[0].column).is_some() {
        &FULL
    } else {
        &QUARTER
    };
    let comfort = &objectives[0];
    let Some(cx) = col(comfort.column) else {
        bail!(
            "{source}: no column {} (quarter car) or {} (full vehicle): keep it among the spec's metrics for a Pareto front",
            QUARTER[0].column,
            FULL[0].column
        );
    };
    // the columns a sweep writes, each required by name (a table of another shape is named,
    // not indexed out of range)
    let need = |name: &str| {
        col(name).ok_or_else(|| {
            anyhow::anyhow!(
                "{source}: no column `{name}`: not a results table of `hydrostrut sweep` (it has {})",
                cols.join(", ")
            )
        })
    };
    // which manoeuvres the table drove: an objective of one it did not drive is left out (the
    // straight runs' objectives then take every run)
    let manoeuvre = col("manoeuvre");
    let mut driven: Vec<String> = Vec::new();
    if let Some(m) = manoeuvre {
        for r in pass()? {
            let r = r?;
            if !driven.contains(&r[m]) {
                driven.push(r[m].clone());
            }
        }
    }
    let filter = |o: &Objective| -> Option<Option<&'static str>> {
        match (manoeuvre, o.manoeuvre) {
            (Some(_), Some(m)) if driven.iter().any(|d| d == m) => Some(Some(m)),
            (Some(_), Some("none")) => Some(None),
            (Some(_), Some(_)) => None,
            _ => Some(None),
        }
    };
    let takes = |f: Option<&str>, r: &[String]| match (f, manoeuvre) {
        (Some(m), Some(c)) => r[c] == m,
        _ => true,
    };
    let Some(xf) = filter(comfort) else {
        return Ok(());
    };
    let status = need("status")?;
    debug_assert_eq!(status, status_column(cols));
    let (design, controller, road) = (need("design")?, need("controller")?, need("road")?);
    let factors: Vec<usize> = (2..road).collect();
    for other in &objectives[1..] {
        let (name, short, label) = (other.column, other.short, other.label);
        let Some(cy) = col(name) else { continue };
        let Some(yf) = filter(other) else { continue };
        // mean of both objectives per design and controller over its runs
        let mut controllers: Vec<String> = Vec::new();
        // in the order the runs come (a design's runs follow each other): the group of a
        // record is among the last design's, else searched for
        let mut groups: Vec<((usize, usize), Group)> = Vec::new();
        let mut current = 0;
        for r in pass()? {
            let r = r?;
            let d: usize = r[design].parse().unwrap_or(usize::MAX);
            let c = match controllers.iter().position(|c| *c == r[controller]) {
                Some(c) => c,
                None => {
                    controllers.push(r[controller].clone());
                    controllers.len() - 1
                }
            };
            let at = match groups[current..].iter().position(|(k, _)| *k == (d, c)) {
                Some(j) => current + j,
                // a later design is new; only an earlier one (a table out of design order)
                // is searched for
                None => match groups
                    .last()
                    .is_some_and(|(k, _)| k.0 >= d)
                    .then(|| groups.iter().position(|(k, _)| *k == (d, c)))
                    .flatten()
                {
                    Some(j) => j,
                    None => {
                        if groups.last().is_some_and(|(k, _)| k.0 != d) {
                            current = groups.len();
                        }
                        groups.push((
                            (d, c),
                            Group {
                                x: 0.0,
                                y: 0.0,
                                runs_x: 0,
                                runs_y: 0,
                                all_ok: true,
                            },
                        ));
                        groups.len() - 1
                    }
                },
            };
            let e = &mut groups[at].1;
            if r[status] != "ok" {
                e.all_ok = false;
            }
            for (take, c, sum, n) in [
                (takes(xf, &r), cx, &mut e.x, &mut e.runs_x),
                (takes(yf, &r), cy, &mut e.y, &mut e.runs_y),
            ] {
                if take {
                    let v = r[c].parse::<f64>().unwrap_or(f64::NAN);
                    if v.is_finite() {
                        *sum += v;
                        *n += 1;
                    } else {
                        e.all_ok = false;
                    }
                }
            }
        }
        groups.sort_by_key(|(k, _)| *k);
        let keys: Vec<(usize, usize)> = groups.iter().map(|(k, _)| *k).collect();
        let pts: Vec<(f64, f64)> = groups
            .iter()
            .map(|(_, g)| {
                if g.all_ok && g.runs_x > 0 && g.runs_y > 0 {
                    (g.x / g.runs_x as f64, g.y / g.runs_y as f64)
                } else {
                    (f64::NAN, f64::NAN)
                }
            })
            .collect();
        let on = front(&pts);
        let excluded = pts.iter().filter(|p| p.0.is_nan()).count();
        let mut series = Vec::new();
        let mut by_controller: BTreeMap<String, Vec<(f64, f64)>> = BTreeMap::new();
        for (k, p) in keys.iter().zip(&pts) {
            if p.0.is_finite() {
                let v = by_controller.entry(controllers[k.1].clone()).or_default();
                v.push(*p);
                v.push((f64::NAN, f64::NAN)); // one dot each
            }
        }
        let labels: Vec<String> = by_controller
            .keys()
            .map(|c| format!("designs, {c}"))
            .collect();
        for ((_, v), l) in by_controller.into_iter().zip(&labels) {
            series.push(Series {
                label: l.as_str(),
                points: v,
                wide: false,
            });
        }
        let mut f: Vec<(f64, f64)> = pts
            .iter()
            .zip(&on)
            .filter(|(_, o)| **o)
            .map(|(p, _)| *p)
            .collect();
        f.sort_by(|a, b| a.0.total_cmp(&b.0));
        series.push(Series {
            label: "non-dominated",
            points: f,
            wide: true,
        });
        line_plot(
            &dir.join(format!("{stem}_pareto_{short}.png")),
            &format!(
                "Pareto front: comfort against {short}{}",
                if excluded > 0 {
                    format!(" ({excluded} designs with failed runs left out)")
                } else {
                    String::new()
                }
            ),
            comfort.label,
            label,
            &series,
        )?;
        // the table of the front
        let mut header: Vec<String> = vec!["design".into(), "controller".into()];
        header.extend(factors.iter().map(|&k| cols[k].clone()));
        header.extend([
            format!("mean_{}", comfort.column),
            format!("mean_{name}"),
            "runs".into(),
        ]);
        // the factors of the designs on the front, read again
        // the factors of the designs on the front, read again (one CSV fragment each)
        let mut on_front: BTreeMap<(usize, usize), Option<Box<[u8]>>> = keys
            .iter()
            .zip(&on)
            .filter(|(_, o)| **o)
            .map(|(k, _)| (*k, None))
            .collect();
        for r in pass()? {
            let r = r?;
            let d: usize = r[design].parse().unwrap_or(usize::MAX);
            let Some(c) = controllers.iter().position(|c| *c == r[controller]) else {
                continue;
            };
            if let Some(slot @ None) = on_front.get_mut(&(d, c)) {
                let cells: Vec<String> = factors.iter().map(|&k| r[k].clone()).collect();
                *slot = Some(csv_line(&cells)?.into_boxed_slice());
            }
        }
        // the front by its comfort, written row by row
        let mut order: Vec<usize> = (0..keys.len()).filter(|&i| on[i]).collect();
        order.sort_by(|&a, &b| pts[a].0.total_cmp(&pts[b].0));
        let path = dir.join(format!("{stem}_pareto_{short}.csv"));
        let mut f = OutputFile::create(&path)?;
        let w = f.writer();
        w.write_all(&csv_line(&header)?)?;
        for &i in &order {
            let k = keys[i];
            let mut head = csv_line(&[k.0.to_string(), controllers[k.1].clone()])?;
            head.pop();
            w.write_all(&head)?;
            if let Some(Some(cells)) = on_front.get(&k) {
                if !factors.is_empty() {
                    w.write_all(b",")?;
                    w.write_all(&cells[..cells.len() - 1])?;
                }
            }
            let (p, g) = (pts[i], &groups[i].1);
            writeln!(w, ",{},{},{}", p.0, p.1, g.runs_x.max(g.runs_y))?;
        }
        f.commit()?;
        say!(
            "{} non-dominated of {} designs (comfort against {short}): {}",
            order.len(),
            keys.len() - excluded,
            path.display()
        );
    }
    Ok(())
}
