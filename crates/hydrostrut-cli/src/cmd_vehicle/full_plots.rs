//! The full vehicle's plots: roll and pitch, lateral acceleration and yaw rate, each corner's
//! travel, strut and tyre force against time, the ride's spectral densities at the seats, and
//! the lane change seen from above.

use super::run::RunArgs;
use crate::plot::{line_plot, line_plot_log_x, Series};
use anyhow::Result;
use hydrostrut_vehicle::full::config::FullConfig;
use hydrostrut_vehicle::full::history::column_names;
use hydrostrut_vehicle::full::CORNERS;
use hydrostrut_vehicle::psd::StreamingWelch;
use std::path::Path;

/// The index of the history column `name` (the plots ask only for columns the table has).
fn column(names: &[String], name: &str) -> usize {
    names
        .iter()
        .position(|n| n == name)
        .expect("a history column")
}

pub(super) fn plots(a: &RunArgs, dir: &Path, kept: &[Vec<f64>]) -> Result<()> {
    let names = column_names();
    let col = |name: &str| column(&names, name);
    let ext = &a.plots;
    let title = format!("{} at {} km/h", a.road, a.speed_kmh);
    let t = col("time_s");
    let curve = |label: &'static str, name: &str, scale: f64| Series {
        label,
        points: kept.iter().map(|r| (r[t], scale * r[col(name)])).collect(),
        wide: false,
    };
    let deg = 180.0 / std::f64::consts::PI;
    line_plot(
        &dir.join(format!("roll_pitch.{ext}")),
        &format!("body roll and pitch, {title}"),
        "time, s",
        "deg",
        &[
            curve("roll", "body_roll_rad", deg),
            curve("pitch", "body_pitch_rad", deg),
        ],
    )?;
    let labels = ["front left", "front right", "rear left", "rear right"];
    let per_corner = |file: &str, what: &str, unit: &str, suffix: &str, scale: f64| {
        let series: Vec<Series> = CORNERS
            .iter()
            .zip(labels)
            .map(|(c, l)| curve(l, &format!("{c}_{suffix}"), scale))
            .collect();
        line_plot(
            &dir.join(format!("{file}.{ext}")),
            &format!("{what}, {title}"),
            "time, s",
            unit,
            &series,
        )
    };
    per_corner("travel", "strut travel", "mm", "travel_m", 1e3)?;
    per_corner("strut_force", "strut force", "kN", "strut_force_n", 1e-3)?;
    per_corner("tyre_force", "tyre force", "kN", "tyre_force_n", 1e-3)?;
    line_plot(
        &dir.join(format!("lateral.{ext}")),
        &format!(
            "lateral acceleration and yaw rate, {title}, {}",
            a.manoeuvre
        ),
        "time, s",
        "m/s2, deg/s",
        &[
            curve(
                "lateral acceleration, m/s2",
                "lateral_acceleration_m_s2",
                1.0,
            ),
            curve("yaw rate, deg/s", "yaw_rate_rad_s", deg),
        ],
    )?;
    Ok(())
}

/// The ride's spectral densities: the W_k-weighted vertical acceleration at the driver's and
/// the rear passenger's seat (Welch, Hann, 4 s segments), `seat_psd`.
pub(super) fn seat_psd_plot(a: &RunArgs, dir: &Path, welch: &[StreamingWelch; 2]) -> Result<()> {
    let series: Vec<Series> = welch
        .iter()
        .zip(["driver's seat", "rear passenger's seat"])
        .filter_map(|(w, label)| {
            let (f, g) = w.spectrum();
            (!f.is_empty()).then(|| Series {
                label,
                points: f
                    .iter()
                    .zip(&g)
                    .filter(|(f, _)| **f >= 0.2 && **f <= 80.0)
                    .map(|(f, g)| (*f, *g))
                    .collect(),
                wide: false,
            })
        })
        .collect();
    if series.is_empty() {
        return Ok(());
    }
    line_plot_log_x(
        &dir.join(format!("seat_psd.{}", a.plots)),
        &format!(
            "W_k-weighted vertical acceleration at the seats, {} at {} km/h",
            a.road, a.speed_kmh
        ),
        "frequency, Hz (logarithmic)",
        "PSD, (m/s2)2/Hz",
        &series,
    )
}

/// The lane change seen from above: the cones, the path the driver was given, the path of
/// the centre of gravity, and the body's outline every half second.
pub(super) fn plan_plot(
    a: &RunArgs,
    dir: &Path,
    kept: &[Vec<f64>],
    lc: &hydrostrut_vehicle::full::manoeuvre::LaneChange,
    v: &FullConfig,
) -> Result<()> {
    use hydrostrut_vehicle::full::manoeuvre::lane_change::outline;
    let names = column_names();
    let col = |name: &str| column(&names, name);
    let (t, x, y, psi) = (col("time_s"), col("x_m"), col("y_m"), col("heading_rad"));
    let mut cones = Vec::new();
    for c in lc.cones() {
        cones.push(c);
        cones.push((f64::NAN, f64::NAN));
    }
    let end = lc.length_m() + 10.0;
    let path: Vec<(f64, f64)> = (0..=(end * 4.0) as usize)
        .map(|i| {
            let xi = i as f64 * 0.25;
            (xi, lc.path_y_m(xi))
        })
        .collect();
    let track: Vec<(f64, f64)> = kept.iter().map(|r| (r[x], r[y])).collect();
    let b = &v.body;
    let ahead = b.cg_to_front_axle_m + b.front_overhang_m - 0.5 * b.length_m;
    let mut bodies = Vec::new();
    let mut next = 0.0;
    for r in kept {
        if r[t] + 1e-9 >= next && r[x] <= end {
            let q = outline(r[x], r[y], r[psi], b.length_m, b.width_m, ahead);
            bodies.extend(q);
            bodies.push(q[0]);
            bodies.push((f64::NAN, f64::NAN));
            next = r[t] + 0.5;
        }
    }
    line_plot(
        &dir.join(format!("plan.{}", a.plots)),
        &format!(
            "ISO 3888-1 double lane change at {} km/h, seen from above",
            a.speed_kmh
        ),
        "x, m",
        "y, m",
        &[
            Series {
                label: "cones",
                points: cones,
                wide: false,
            },
            Series {
                label: "path given",
                points: path,
                wide: true,
            },
            Series {
                label: "centre of gravity",
                points: track,
                wide: false,
            },
            Series {
                label: "body every 0.5 s",
                points: bodies,
                wide: false,
            },
        ],
    )
}
