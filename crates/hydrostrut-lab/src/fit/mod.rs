//! Parameterisation from test-bench recordings (the paper's Sections 3.3-3.4): the valve map
//! from constant-velocity triangular tests at several currents, the friction table from slow
//! tests, the valve's time constants from current steps (`response`) and the spring's
//! parameters (`spring`). Both find the constant-velocity segments of each recording and average over each
//! one's settled middle, one data point per segment.

mod response;
mod spring;

pub use response::{fit_response, ResponseFit, ResponseStep};
pub use spring::{fit_spring, fit_spring_with, Fitted, SpringFit, SpringParameter};

use hydrostrut::error::{ConfigError, DataError, StepError};
use hydrostrut::input::velocity_from_displacement;
use hydrostrut::table::Table;

/// Why a fit failed.
#[derive(Debug, thiserror::Error)]
pub enum FitError {
    /// A recording cannot be used.
    #[error(transparent)]
    Data(#[from] DataError),
    /// A trial configuration cannot make a strut.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A simulation of the model failed.
    #[error(transparent)]
    Step(#[from] StepError),
    /// The fit was asked for something it cannot do.
    #[error("{0}")]
    Refused(String),
}

/// The error for a column `column` missing from `t`.
pub(crate) fn missing(t: &Table, column: &str) -> DataError {
    DataError::MissingColumn {
        source_name: t.source.clone(),
        column: column.into(),
        present: t.file_columns.join(", "),
    }
}

/// Reads a recording: the `required` columns, those of `optional` present, and the current
/// commands under either name (the model's own output names them `current_cmd_1_a` and
/// `current_cmd_2_a`, inputs `current_1_a` and `current_2_a`), so that a model output serves as
/// a recording. The one recording reader of the fits and the comparison.
pub fn read_recording(
    text: &str,
    name: &str,
    required: &[&str],
    optional: &[&str],
) -> Result<Table, DataError> {
    let mut opt: Vec<&str> = optional.to_vec();
    for c in [
        "current_1_a",
        "current_cmd_1_a",
        "current_2_a",
        "current_cmd_2_a",
    ] {
        if !opt.contains(&c) && !required.contains(&c) {
            opt.push(c);
        }
    }
    let mut t = Table::read(text.as_bytes(), name, required, &opt)?;
    t.alias("current_cmd_1_a", "current_1_a");
    t.alias("current_cmd_2_a", "current_2_a");
    Ok(t)
}

/// How constant-velocity segments are found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentOptions {
    /// Largest relative deviation of the velocity from the segment's mean.
    pub velocity_tolerance: f64,
    /// Smallest speed of a segment, m/s.
    pub min_speed_m_s: f64,
    /// Shortest segment, s.
    pub min_duration_s: f64,
    /// Fraction of each segment left out at either end (transients).
    pub trim: f64,
}

impl Default for SegmentOptions {
    fn default() -> Self {
        Self {
            velocity_tolerance: 0.02,
            min_speed_m_s: 1e-4,
            min_duration_s: 0.05,
            trim: 0.2,
        }
    }
}

/// A constant-velocity segment with the means of the channels over its settled part.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Mean velocity, m/s.
    pub velocity_m_s: f64,
    /// Current of valve 1 (constant over the segment), A.
    pub current_a: f64,
    /// Mean of each requested channel over the settled part.
    pub means: Vec<f64>,
    /// Samples averaged.
    pub samples: usize,
}

/// The constant-velocity, constant-current segments of a recording, with the means of
/// `channels` over each one's settled middle.
pub fn segments(
    t: &[f64],
    v: &[f64],
    i: &[f64],
    channels: &[&[f64]],
    o: &SegmentOptions,
) -> Vec<Segment> {
    let n = t.len();
    let mut out = Vec::new();
    let mut start = 0;
    while start < n {
        // grow the run while the velocity stays within the tolerance of the run's mean
        let mut end = start + 1;
        let mut sum = v[start];
        while end < n && i[end] == i[start] {
            let mean = sum / (end - start) as f64;
            if (v[end] - mean).abs() > o.velocity_tolerance * mean.abs().max(o.min_speed_m_s) {
                break;
            }
            sum += v[end];
            end += 1;
        }
        let mean = sum / (end - start) as f64;
        if end - start >= 3
            && t[end - 1] - t[start] >= o.min_duration_s
            && mean.abs() >= o.min_speed_m_s
        {
            let cut = ((end - start) as f64 * o.trim) as usize;
            let (a, b) = (start + cut, end - cut);
            if b > a {
                let m = |c: &[f64]| c[a..b].iter().sum::<f64>() / (b - a) as f64;
                out.push(Segment {
                    velocity_m_s: m(v),
                    current_a: i[start],
                    means: channels.iter().map(|c| m(c)).collect(),
                    samples: b - a,
                });
            }
        }
        start = end;
    }
    out
}

/// The velocity of a recording: its `velocity_m_s` column, or central differences of the
/// displacement.
/// Velocity (m/s) of a recording: its `velocity_m_s` column, or the derivative of its
/// displacement.
pub fn recording_velocity(t: &Table) -> Vec<f64> {
    match t.column("velocity_m_s") {
        Some(v) => v.to_vec(),
        None => velocity_from_displacement(
            t.column("time_s").unwrap_or(&[]),
            t.column("displacement_m").unwrap_or(&[]),
        ),
    }
}

/// Reads a recording for a fit: `time_s` increasing, `displacement_m` or `velocity_m_s`, the
/// current as `current_1_a` or `current_cmd_1_a` (required if `need_current`), plus `required`
/// and `optional` columns.
fn read_fit_recording(
    text: &str,
    name: &str,
    required: &[&str],
    optional: &[&str],
    need_current: bool,
) -> Result<Table, DataError> {
    let mut req = vec!["time_s"];
    req.extend_from_slice(required);
    let mut opt = vec!["displacement_m", "velocity_m_s"];
    opt.extend_from_slice(optional);
    let t = read_recording(text, name, &req, &opt)?;
    if need_current && t.column("current_1_a").is_none() {
        return Err(missing(&t, "current_1_a"));
    }
    t.require_increasing("time_s")?;
    if t.column("velocity_m_s").is_none() && t.column("displacement_m").is_none() {
        return Err(missing(&t, "displacement_m"));
    }
    Ok(t)
}

/// Valve-map points `(velocity, current, pressure drop)` from recordings with `time_s`,
/// `displacement_m` (or `velocity_m_s`), `current_1_a` and either `dp_valve_1_pa` or both
/// `p_strut_pa` and `p_gas_1_pa`. Points whose current does not stay constant are skipped.
pub fn valve_points(
    recordings: &[(String, String)],
    o: &SegmentOptions,
) -> Result<Vec<[f64; 3]>, DataError> {
    let mut pts = Vec::new();
    for (name, text) in recordings {
        let t = read_fit_recording(
            text,
            name,
            &[],
            &["dp_valve_1_pa", "p_strut_pa", "p_gas_1_pa"],
            true,
        )?;
        let dp: Vec<f64> = match (
            t.column("dp_valve_1_pa"),
            t.column("p_strut_pa"),
            t.column("p_gas_1_pa"),
        ) {
            (Some(d), _, _) => d.to_vec(),
            (None, Some(a), Some(b)) => a.iter().zip(b).map(|(a, b)| a - b).collect(),
            _ => {
                return Err(DataError::MissingColumn {
                    source_name: name.clone(),
                    column: "dp_valve_1_pa (or p_strut_pa and p_gas_1_pa)".into(),
                    present: t.file_columns.join(", "),
                })
            }
        };
        let v = recording_velocity(&t);
        for s in segments(
            t.column("time_s").unwrap_or(&[]),
            &v,
            t.column("current_1_a").unwrap_or(&[]),
            &[&dp],
            o,
        ) {
            pts.push([s.velocity_m_s, s.current_a, s.means[0]]);
        }
    }
    Ok(pts)
}

/// Friction points `(velocity, friction)` from slow recordings with `time_s`,
/// `displacement_m` (or `velocity_m_s`), `force_n` and `p_strut_pa`: the friction is the force
/// less the pressure force, `F_f = F + A (p_strut - p_atm)`.
pub fn friction_points(
    recordings: &[(String, String)],
    area_m2: f64,
    p_atm: f64,
    o: &SegmentOptions,
) -> Result<Vec<[f64; 2]>, DataError> {
    let mut pts = Vec::new();
    for (name, text) in recordings {
        let t = read_fit_recording(text, name, &["force_n", "p_strut_pa"], &[], false)?;
        let f: Vec<f64> = t
            .column("force_n")
            .unwrap_or(&[])
            .iter()
            .zip(t.column("p_strut_pa").unwrap_or(&[]))
            .map(|(f, p)| f + area_m2 * (p - p_atm))
            .collect();
        let v = recording_velocity(&t);
        let zeros = vec![0.0; v.len()];
        let i = t.column("current_1_a").unwrap_or(&zeros);
        for s in segments(t.column("time_s").unwrap_or(&[]), &v, i, &[&f], o) {
            pts.push([s.velocity_m_s, s.means[0]]);
        }
    }
    // one point per velocity: merge points closer than 0.1 % in velocity
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let mut merged: Vec<([f64; 2], usize)> = Vec::new();
    for p in pts {
        match merged.last_mut() {
            Some((q, c)) if (p[0] - q[0]).abs() <= 1e-3 * p[0].abs().max(1e-9) => {
                q[1] = (q[1] * *c as f64 + p[1]) / (*c + 1) as f64;
                *c += 1;
            }
            _ => merged.push((p, 1)),
        }
    }
    Ok(merged.into_iter().map(|(p, _)| p).collect())
}

/// The points of a valve map from the segment points of [`valve_points`]: a zero-drop point at
/// zero velocity for every current (no flow, no drop), sorted by current and velocity, repeated
/// `(velocity, current)` points merged. Returns the points and the currents found.
pub fn valve_map_points(mut pts: Vec<[f64; 3]>) -> (Vec<[f64; 3]>, Vec<f64>) {
    let mut currents: Vec<f64> = pts.iter().map(|p| p[1]).collect();
    currents.sort_by(|x, y| x.total_cmp(y));
    currents.dedup();
    for &i in &currents {
        pts.push([0.0, i, 0.0]);
    }
    pts.sort_by(|x, y| x[1].total_cmp(&y[1]).then(x[0].total_cmp(&y[0])));
    pts.dedup_by(|x, y| {
        if (x[0] - y[0]).abs() < 1e-9 && x[1] == y[1] {
            y[2] = 0.5 * (x[2] + y[2]);
            true
        } else {
            false
        }
    });
    (pts, currents)
}

/// The points of a friction table from those of [`friction_points`]: with a zero point at zero
/// velocity when none was measured.
pub fn friction_table_points(mut pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    if !pts.iter().any(|p| p[0] == 0.0) {
        pts.push([0.0, 0.0]);
        pts.sort_by(|x, y| x[0].total_cmp(&y[0]));
    }
    pts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_of_a_triangle() {
        let t: Vec<f64> = (0..=2000).map(|k| k as f64 * 1e-3).collect();
        let v: Vec<f64> = t
            .iter()
            .map(|&t| {
                if t < 0.5 {
                    -0.2
                } else if t < 1.5 {
                    0.2
                } else {
                    -0.2
                }
            })
            .collect();
        let i = vec![0.6; t.len()];
        let y: Vec<f64> = v.iter().map(|v| -1e6 * v).collect();
        let s = segments(&t, &v, &i, &[&y], &SegmentOptions::default());
        assert_eq!(s.len(), 3);
        assert!((s[1].velocity_m_s - 0.2).abs() < 1e-12 && (s[1].means[0] + 2e5).abs() < 1e-6);
    }
}
