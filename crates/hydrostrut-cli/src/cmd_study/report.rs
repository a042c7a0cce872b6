//! The successor study's results: every run (`results.csv`), the table of ride and handling by
//! system and setting, the sensitivity to each assumed damper characteristic, and the ride
//! against handling plot.

use super::{Task, SYSTEMS};
use crate::plot::{line_plot, Series};
use anyhow::Result;
use hydrostrut_vehicle::sweep::SweepRow;
use std::fmt::Write as _;
use std::path::Path;

/// The runs of one spec.
pub struct SpecResult {
    /// Index into [`SYSTEMS`].
    pub system: usize,
    /// Index into the system's settings.
    pub setting: usize,
    /// What it ran.
    pub task: Task,
    /// The metrics' names, in row order.
    pub metrics: Vec<String>,
    /// Its rows, in run order.
    pub rows: Vec<SweepRow>,
}

impl SpecResult {
    fn metric(&self, r: &SweepRow, name: &str) -> f64 {
        self.metrics
            .iter()
            .position(|m| m == name)
            .map_or(f64::NAN, |k| r.metrics[k])
    }

    /// The mean of `f` over the rows that `keep` selects.
    fn mean(&self, keep: impl Fn(&SweepRow) -> bool, f: impl Fn(&Self, &SweepRow) -> f64) -> f64 {
        let v: Vec<f64> = self
            .rows
            .iter()
            .filter(|r| keep(r))
            .map(|r| f(self, r))
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    }
}

fn wk(s: &SpecResult, r: &SweepRow) -> f64 {
    s.metric(r, "driver.weighted_rms_m_s2")
}
fn vector(s: &SpecResult, r: &SweepRow) -> f64 {
    s.metric(r, "driver_seat.vector_sum_m_s2")
}
fn tyre(s: &SpecResult, r: &SweepRow) -> f64 {
    s.metric(r, "corners.0.dynamic_tyre_load_ratio")
        .max(s.metric(r, "corners.2.dynamic_tyre_load_ratio"))
}
fn roll_deg(s: &SpecResult, r: &SweepRow) -> f64 {
    s.metric(r, "roll_rad.max")
        .abs()
        .max(s.metric(r, "roll_rad.min").abs())
        .to_degrees()
}
fn roll_rate_deg_s(s: &SpecResult, r: &SweepRow) -> f64 {
    s.metric(r, "roll_rate_rad_s.max")
        .abs()
        .max(s.metric(r, "roll_rate_rad_s.min").abs())
        .to_degrees()
}
fn transfer(s: &SpecResult, r: &SweepRow) -> f64 {
    s.metric(r, "handling.load_transfer_ratio_max.0")
}
fn cones(s: &SpecResult, r: &SweepRow) -> f64 {
    s.metric(r, "manoeuvre.lane_change.cones_hit")
}

fn name(s: &SpecResult) -> String {
    let sys = &SYSTEMS[s.system];
    format!("{}, {}", sys.name, sys.settings[s.setting].name)
}

/// Writes `results.csv` and `ride_vs_handling.png` into `dir`; returns the Markdown tables.
pub fn write(dir: &Path, results: &[SpecResult]) -> Result<String> {
    // every run
    let mut csv = String::from("system,setting,task,factor,factor_value,road,speed_kmh");
    let metrics: Vec<&str> = super::RIDE_METRICS
        .iter()
        .chain(super::HANDLING_METRICS)
        .copied()
        .collect();
    for m in &metrics {
        write!(csv, ",{m}")?;
    }
    csv.push('\n');
    for s in results {
        let sys = &SYSTEMS[s.system];
        for r in &s.rows {
            let (f, x) = s.task.factor.map_or(("", f64::NAN), |(f, _)| {
                (f, r.factors.first().copied().unwrap_or(f64::NAN))
            });
            write!(
                csv,
                "{},{},{},{f},{x},{},{}",
                sys.key, sys.settings[s.setting].key, s.task.kind, r.road, r.speed_kmh
            )?;
            for m in &metrics {
                write!(csv, ",{}", s.metric(r, m))?;
            }
            csv.push('\n');
        }
    }
    std::fs::write(dir.join("results.csv"), csv)?;

    let main = |kind: &'static str| {
        results
            .iter()
            .filter(move |s| s.task.kind == kind && s.task.factor.is_none())
    };
    let mut md = String::from(
        "## Ride (driving straight) and handling (ISO 3888-1 lane change)\n\n\
         | system, setting | driver W_k RMS, class C, m/s2 | class D, m/s2 | driver seat vector sum, class C, m/s2 | dynamic tyre load ratio, class C | peak roll, 60 km/h, deg | 70 km/h, deg | peak roll rate, 70 km/h, deg/s | front load transfer ratio, 70 km/h | cones hit, 60 / 70 km/h |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    let mut points: Vec<(String, f64, f64)> = Vec::new();
    for ride in main("ride") {
        let Some(h) =
            main("handling").find(|h| h.system == ride.system && h.setting == ride.setting)
        else {
            continue;
        };
        let c = |r: &SweepRow| r.road == "iso:C";
        let d = |r: &SweepRow| r.road == "iso:D";
        let at = |v: f64| move |r: &SweepRow| (r.speed_kmh - v).abs() < 1e-9;
        let wk_c = ride.mean(c, wk);
        let roll70 = h.mean(at(70.0), roll_deg);
        writeln!(
            md,
            "| {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.2} | {:.2} | {:.1} | {:.3} | {:.0} / {:.0} |",
            name(ride),
            wk_c,
            ride.mean(d, wk),
            ride.mean(c, vector),
            ride.mean(c, tyre),
            h.mean(at(60.0), roll_deg),
            roll70,
            h.mean(at(70.0), roll_rate_deg_s),
            h.mean(at(70.0), transfer),
            h.mean(at(60.0), cones),
            h.mean(at(70.0), cones),
        )?;
        points.push((name(ride), wk_c, roll70));
    }
    md.push_str(
        "\nRide: means over 10-50 km/h (the quick study: 30 km/h); a missing speed reads NaN.\n",
    );

    let sens: Vec<&SpecResult> = results.iter().filter(|s| s.task.factor.is_some()).collect();
    if !sens.is_empty() {
        md.push_str(
            "\n## Sensitivity to the assumed damper characteristics (+-30 %)\n\n\
             | system, setting | characteristic | x 0.7 | x 1.0 | x 1.3 |\n|---|---|---|---|---|\n",
        );
        for s in &sens {
            let (f, _) = s.task.factor.unwrap();
            let sys = &SYSTEMS[s.system];
            let what = sys
                .assumed
                .iter()
                .find(|(n, _)| *n == f)
                .map_or(f, |(_, w)| w);
            let base = results.iter().find(|b| {
                b.system == s.system
                    && b.setting == s.setting
                    && b.task.kind == s.task.kind
                    && b.task.factor.is_none()
            });
            let (metric, unit, label): (fn(&SpecResult, &SweepRow) -> f64, &str, &str) =
                if s.task.kind == "ride" {
                    (wk, "m/s2", "driver W_k RMS, class C 30 km/h")
                } else {
                    (roll_deg, "deg", "peak roll, 70 km/h")
                };
            let pick = |b: &SpecResult| {
                b.mean(
                    |r| {
                        (r.speed_kmh - if s.task.kind == "ride" { 30.0 } else { 70.0 }).abs() < 1e-9
                            && r.road != "iso:D"
                    },
                    metric,
                )
            };
            let at = |k: usize| s.rows.get(k).map_or(f64::NAN, |r| metric(s, r));
            writeln!(
                md,
                "| {} | {what}: {label}, {unit} | {:.3} | {:.3} | {:.3} |",
                name(s),
                at(0),
                base.map_or(f64::NAN, pick),
                at(1)
            )?;
        }
    }
    let series: Vec<Series> = points
        .iter()
        .map(|(l, x, y)| Series {
            label: l,
            points: vec![(*x, *y)],
            wide: false,
        })
        .collect();
    line_plot(
        &dir.join("ride_vs_handling.png"),
        "ride against handling: one point per system and setting",
        "driver W_k RMS on class C, 10-50 km/h, m/s2 (lower: more comfortable)",
        "peak roll in the lane change at 70 km/h, deg (lower: better handling)",
        &series,
    )?;
    Ok(md)
}
