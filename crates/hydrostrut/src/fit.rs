//! Parameterisation from test-bench recordings (the paper's Sections 3.3-3.4): the valve map
//! from constant-velocity triangular tests at several currents, and the friction table from slow
//! tests. Both find the constant-velocity segments of each recording and average over each
//! one's settled middle, one data point per segment.

use crate::error::DataError;
use crate::input::velocity_from_displacement;
use crate::table::Table;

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
fn velocity(t: &Table) -> Vec<f64> {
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
fn read_recording(
    text: &str,
    name: &str,
    required: &[&str],
    optional: &[&str],
    need_current: bool,
) -> Result<Table, DataError> {
    let mut req = vec!["time_s"];
    req.extend_from_slice(required);
    let mut opt = vec![
        "current_1_a",
        "current_cmd_1_a",
        "displacement_m",
        "velocity_m_s",
    ];
    opt.extend_from_slice(optional);
    let mut t = Table::read(text.as_bytes(), name, &req, &opt)?;
    t.alias("current_cmd_1_a", "current_1_a");
    let missing = |column: &str, t: &Table| DataError::MissingColumn {
        source_name: name.to_string(),
        column: column.into(),
        present: t.names.join(", "),
    };
    if need_current && t.column("current_1_a").is_none() {
        return Err(missing("current_1_a", &t));
    }
    t.require_increasing("time_s")?;
    if t.column("velocity_m_s").is_none() && t.column("displacement_m").is_none() {
        return Err(missing("displacement_m", &t));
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
        let t = read_recording(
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
                    present: t.names.join(", "),
                })
            }
        };
        let v = velocity(&t);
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
        let t = read_recording(text, name, &["force_n", "p_strut_pa"], &[], false)?;
        let f: Vec<f64> = t
            .column("force_n")
            .unwrap_or(&[])
            .iter()
            .zip(t.column("p_strut_pa").unwrap_or(&[]))
            .map(|(f, p)| f + area_m2 * (p - p_atm))
            .collect();
        let v = velocity(&t);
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

/// A parameter of the spring fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpringParameter {
    /// `accumulator_1.charge_volume_m3`.
    ChargeVolume,
    /// `oil.volume_m3`.
    OilVolume,
    /// `oil.bulk_modulus_pa`.
    BulkModulus,
    /// `accumulator_1.thermal_time_constant_s`.
    ThermalTimeConstant,
}

impl SpringParameter {
    /// The configuration field name.
    pub fn field(self) -> &'static str {
        match self {
            Self::ChargeVolume => "charge_volume_m3",
            Self::OilVolume => "volume_m3",
            Self::BulkModulus => "bulk_modulus_pa",
            Self::ThermalTimeConstant => "thermal_time_constant_s",
        }
    }

    fn get(self, c: &crate::config::StrutConfig) -> f64 {
        match self {
            Self::ChargeVolume => c.accumulator_1.charge_volume_m3,
            Self::OilVolume => c.oil.volume_m3,
            Self::BulkModulus => c.oil.bulk_modulus_pa,
            Self::ThermalTimeConstant => c.accumulator_1.thermal_time_constant_s,
        }
    }

    fn set(self, c: &mut crate::config::StrutConfig, v: f64) {
        match self {
            Self::ChargeVolume => c.accumulator_1.charge_volume_m3 = v,
            Self::OilVolume => c.oil.volume_m3 = v,
            Self::BulkModulus => c.oil.bulk_modulus_pa = v,
            Self::ThermalTimeConstant => c.accumulator_1.thermal_time_constant_s = v,
        }
    }
}

/// A fitted spring parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fitted {
    /// Which.
    pub parameter: SpringParameter,
    /// Value, in the field's unit.
    pub value: f64,
    /// Standard uncertainty (one sigma, from the covariance of the fit), in the field's unit.
    pub sigma: f64,
}

/// Result of [`fit_spring`].
#[derive(Debug, Clone, PartialEq)]
pub struct SpringFit {
    /// Fitted parameters.
    pub parameters: Vec<Fitted>,
    /// RMS of the remaining force error, N.
    pub rms_n: f64,
    /// The fitted configuration.
    pub config: crate::config::StrutConfig,
    /// Levenberg-Marquardt iterations.
    pub iterations: usize,
}

/// Fits `parameters` of `config` to a slow spring test (`time_s`, `displacement_m`,
/// `current_1_a` or `current_cmd_1_a`, `force_n`) by Levenberg-Marquardt least squares on the
/// force residual, with parameters scaled by their starting values and the Jacobian by central
/// differences. The uncertainty is `sigma = sqrt(diag((J'J)^-1) s^2)`, `s^2` the residual
/// variance. `V_oil` and `beta` enter the model only as `V_oil / beta`, so fitting both at once
/// is refused: fit one with the other fixed.
pub fn fit_spring(
    config: &crate::config::StrutConfig,
    base_dir: &std::path::Path,
    recording: &str,
    source: &str,
    parameters: &[SpringParameter],
) -> Result<SpringFit, String> {
    use crate::input::InputSeries;
    use crate::simulate::simulate_collect;
    use nalgebra::{DMatrix, DVector};
    if parameters.contains(&SpringParameter::OilVolume)
        && parameters.contains(&SpringParameter::BulkModulus)
    {
        return Err("oil.volume_m3 and oil.bulk_modulus_pa enter the model only as their ratio: fit one of them, not both".into());
    }
    if parameters.is_empty() {
        return Err("no parameter to fit".into());
    }
    let mut t = Table::read(
        recording.as_bytes(),
        source,
        &["time_s", "displacement_m", "force_n"],
        &["current_1_a", "current_cmd_1_a", "velocity_m_s"],
    )
    .map_err(|e| e.to_string())?;
    t.alias("current_cmd_1_a", "current_1_a");
    if t.column("current_1_a").is_none() {
        t.names.push("current_1_a".into());
        t.columns.push(vec![0.0; t.len()]);
    }
    let series = InputSeries::from_table(&t).map_err(|e| e.to_string())?;
    let measured = t.column("force_n").unwrap_or(&[]).to_vec();
    let x0: Vec<f64> = parameters.iter().map(|p| p.get(config)).collect();
    for (p, v) in parameters.iter().zip(&x0) {
        if !(v.is_finite() && *v > 0.0) {
            return Err(format!(
                "the starting value of {} ({v}) must be finite and positive",
                p.field()
            ));
        }
    }
    // scaled parameters: x = x0 * exp(u), so they stay positive
    let model = |u: &[f64]| -> Result<Vec<f64>, String> {
        let mut c = config.clone();
        for ((p, x), ui) in parameters.iter().zip(&x0).zip(u) {
            p.set(&mut c, x * ui.exp());
        }
        let strut = c.build(base_dir).map_err(|e| e.to_string())?;
        let rows = simulate_collect(&strut, &series).map_err(|e| e.to_string())?;
        Ok(rows
            .iter()
            .zip(&measured)
            .map(|(o, m)| o.force_n - m)
            .collect())
    };
    let np = parameters.len();
    let mut u = vec![0.0; np];
    let mut r = model(&u)?;
    let cost = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>();
    let mut c0 = cost(&r);
    let mut lambda = 1e-3;
    let mut iterations = 0;
    let mut jac = DMatrix::<f64>::zeros(r.len(), np);
    for it in 0..60 {
        iterations = it + 1;
        let h = 1e-4;
        for j in 0..np {
            let mut up = u.clone();
            up[j] += h;
            let mut um = u.clone();
            um[j] -= h;
            let (rp, rm) = (model(&up)?, model(&um)?);
            for k in 0..r.len() {
                jac[(k, j)] = (rp[k] - rm[k]) / (2.0 * h);
            }
        }
        let jt = jac.transpose();
        let jtj = &jt * &jac;
        let g = &jt * DVector::from_column_slice(&r);
        let mut improved = false;
        for _ in 0..20 {
            let mut a = jtj.clone();
            for j in 0..np {
                a[(j, j)] *= 1.0 + lambda;
                a[(j, j)] += 1e-30;
            }
            let Some(step) = a.lu().solve(&(-&g)) else {
                lambda *= 10.0;
                continue;
            };
            let trial: Vec<f64> = u.iter().zip(step.iter()).map(|(a, b)| a + b).collect();
            match model(&trial) {
                Ok(rt) if cost(&rt) < c0 => {
                    let rel = (c0 - cost(&rt)) / c0.max(1e-300);
                    u = trial;
                    r = rt;
                    c0 = cost(&r);
                    lambda = (lambda * 0.3).max(1e-12);
                    improved = true;
                    if rel < 1e-10 || step.amax() < 1e-9 {
                        improved = false;
                    }
                    break;
                }
                _ => lambda *= 10.0,
            }
        }
        if !improved {
            break;
        }
    }
    let dof = (r.len() as f64 - np as f64).max(1.0);
    let s2 = c0 / dof;
    let cov = (jac.transpose() * &jac)
        .try_inverse()
        .unwrap_or_else(|| DMatrix::from_element(np, np, f64::INFINITY));
    let mut fitted = config.clone();
    let mut out = Vec::new();
    for (j, p) in parameters.iter().enumerate() {
        let value = x0[j] * u[j].exp();
        p.set(&mut fitted, value);
        // d value / d u = value
        let sigma = value * (cov[(j, j)] * s2).sqrt();
        out.push(Fitted {
            parameter: *p,
            value,
            sigma,
        });
    }
    Ok(SpringFit {
        parameters: out,
        rms_n: (c0 / r.len() as f64).sqrt(),
        config: fitted,
        iterations,
    })
}
