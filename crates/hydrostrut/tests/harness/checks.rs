//! The checks of the harness, by group.

use super::{interp, reference, Check};
use hydrostrut::accumulator::{Accumulator, AccumulatorParams, GasMassModel};
use hydrostrut::gas::Nitrogen;
use hydrostrut::interp::{Pchip, ThinPlateSpline};
use hydrostrut::table::Table;

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// Nitrogen (BWR, Cooper & Goldfrank) against the reference equation (CoolProp), per
/// temperature and density band: pressure within 0.6 %; `c_v` within 1.5 % up to 180 kg/m3 and
/// 2.5 % up to 250 kg/m3 over 273-350 K (3.5 % outside that range, reached only in fast
/// compressions); the ideal-gas `c_v0` (Younglove's correlation) within 0.15 %.
pub fn nitrogen() -> Vec<Check> {
    let cols = [
        "temperature_k",
        "density_kg_m3",
        "pressure_pa",
        "cv_j_kg_k",
        "cv0_j_kg_k",
    ];
    let t = reference("nitrogen_coolprop.csv", &cols);
    let c = |name| t.column(name).unwrap();
    let (tk, rho, p, cv, cv0) = (
        c("temperature_k"),
        c("density_kg_m3"),
        c("pressure_pa"),
        c("cv_j_kg_k"),
        c("cv0_j_kg_k"),
    );
    let n = Nitrogen::default();
    let mut temps: Vec<f64> = tk.to_vec();
    temps.dedup();
    let mut out = Vec::new();
    for &temp in &temps {
        let core = (273.0..=350.0).contains(&temp);
        for (lo, hi, cv_limit) in [(0.0, 180.0, 0.015), (180.0, 250.0, 0.025)] {
            let cv_limit = if core { cv_limit } else { 0.035 };
            let (mut dp, mut dcv, mut dcv0) = (0.0f64, 0.0f64, 0.0f64);
            for k in 0..t.len() {
                if tk[k] == temp && rho[k] > lo && rho[k] <= hi {
                    let g = n.point(tk[k], 1.0 / rho[k]);
                    dp = dp.max(rel(g.pressure_pa, p[k]));
                    dcv = dcv.max(rel(g.cv_j_kg_k, cv[k]));
                    dcv0 = dcv0.max(rel(g.cv0_j_kg_k, cv0[k]));
                }
            }
            let band = format!("{temp:.2} K, {lo}-{hi} kg/m3");
            out.push(Check {
                name: format!("nitrogen pressure against CoolProp, {band}"),
                measured: dp,
                limit: 0.006,
                unit: "-",
            });
            out.push(Check {
                name: format!("nitrogen c_v against CoolProp, {band}"),
                measured: dcv,
                limit: cv_limit,
                unit: "-",
            });
            out.push(Check {
                name: format!("nitrogen c_v0 against CoolProp, {band}"),
                measured: dcv0,
                limit: 1.5e-3,
                unit: "-",
            });
        }
    }
    out
}

/// Adiabatic compression at 1 m/s with 1 ms steps (32 mm piston, 0.16 l): the gas temperature
/// against the reference isentrope at the same pressure, within 1.5 K from 7 MPa to 35 MPa and
/// from 3.65 MPa to 25 MPa; from 3.65 MPa to 35 MPa (565 K, beyond the BWR constants' range)
/// within 2.5 K.
pub fn isentropes() -> Vec<Check> {
    let r = reference(
        "nitrogen_isentropes_coolprop.csv",
        &["start_pressure_pa", "temperature_k", "pressure_pa"],
    );
    let area = std::f64::consts::PI * 0.016 * 0.016;
    let mut out = Vec::new();
    for (p0, p_max, limit) in [(7.0e6, 35e6, 1.5), (3.65e6, 25e6, 1.5), (3.65e6, 35e6, 2.5)] {
        let (mut tp, mut pp) = (Vec::new(), Vec::new());
        for k in 0..r.len() {
            if r.column("start_pressure_pa").unwrap()[k] == p0 {
                tp.push(r.column("temperature_k").unwrap()[k]);
                pp.push(r.column("pressure_pa").unwrap()[k]);
            }
        }
        let acc = Accumulator::new(AccumulatorParams {
            charge_pressure_pa: p0,
            charge_volume_m3: 0.16e-3,
            thermal_time_constant_s: f64::INFINITY,
            ambient_temperature_k: 293.15,
            gas_mass_model: GasMassModel::RealGas,
        })
        .unwrap();
        let mut s = acc.equilibrium(0.16e-3, 0.0, 0.0).unwrap();
        let (mut worst, mut t_end, mut k) = (0.0f64, 0.0, 0);
        while s.pressure_pa < p_max {
            k += 1;
            s = acc
                .advance(&s, 1e-3, 0.16e-3 - area * 1e-3 * k as f64, 0.0, 0.0)
                .unwrap();
            if s.pressure_pa <= p_max {
                worst = worst.max((s.temperature_k - interp(&pp, &tp, s.pressure_pa)).abs());
                t_end = s.temperature_k;
            }
        }
        out.push(Check {
            name: format!(
                "isentrope from {:.2} MPa to {:.0} MPa ({k} steps, up to {t_end:.0} K)",
                p0 / 1e6,
                p_max / 1e6
            ),
            measured: worst,
            limit,
            unit: "K",
        });
    }
    out
}

fn columns<'a>(t: &'a Table, names: &[&str]) -> Vec<&'a [f64]> {
    names.iter().map(|n| t.column(n).unwrap()).collect()
}

/// The thin-plate spline against SciPy's `RBFInterpolator(kernel="thin_plate_spline")` on the
/// valve map (raw and `asinh`-transformed) and a scattered test function: 1e-6 relative (with a
/// floor of 1e-6 of the data range where the value crosses zero). PCHIP against SciPy's
/// `PchipInterpolator` on the friction table and a non-monotone set: 1e-12 relative (floor 1).
pub fn interpolants() -> Vec<Check> {
    let valve = Table::read(
        hydrostrut::io::data::VALVE_MAP_CSV.as_bytes(),
        "valve",
        &hydrostrut::io::data::VALVE_MAP_COLUMNS,
        &[],
    )
    .unwrap();
    let v = columns(&valve, &hydrostrut::io::data::VALVE_MAP_COLUMNS);
    let vp: Vec<[f64; 2]> = v[0].iter().zip(v[1]).map(|(&a, &b)| [a, b]).collect();
    let dp = v[2];
    let asinh: Vec<f64> = dp.iter().map(|d| (d / 1e5).asinh()).collect();
    let sc = reference("tps_scattered_data.csv", &["x", "y", "z"]);
    let s = columns(&sc, &["x", "y", "z"]);
    let sp: Vec<[f64; 2]> = s[0].iter().zip(s[1]).map(|(&a, &b)| [a, b]).collect();
    let splines = [
        ThinPlateSpline::fit(&vp, dp).unwrap(),
        ThinPlateSpline::fit(&vp, &asinh).unwrap(),
        ThinPlateSpline::fit(&sp, s[2]).unwrap(),
    ];
    let scales = [
        dp.iter().fold(0.0f64, |m, v| m.max(v.abs())),
        asinh.iter().fold(0.0f64, |m, v| m.max(v.abs())),
        1.0,
    ];
    let names = [
        "valve map, pressure drop",
        "valve map, asinh(dp / 0.1 MPa)",
        "scattered test function",
    ];
    let r = reference("tps_scipy.csv", &["set", "x", "y", "value"]);
    let c = columns(&r, &["set", "x", "y", "value"]);
    let mut worst = [0.0f64; 3];
    for k in 0..r.len() {
        let set = c[0][k] as usize;
        let got = splines[set].eval(c[1][k], c[2][k]);
        let err = (got - c[3][k]).abs() / (c[3][k].abs() + 1e-6 * scales[set]);
        worst[set] = worst[set].max(err);
    }
    let mut out: Vec<Check> = names
        .iter()
        .zip(worst)
        .map(|(n, w)| Check {
            name: format!("thin-plate spline against RBFInterpolator, {n}"),
            measured: w,
            limit: 1e-6,
            unit: "-",
        })
        .collect();
    let fr = Table::read(
        hydrostrut::io::data::FRICTION_CSV.as_bytes(),
        "friction",
        &hydrostrut::io::data::FRICTION_COLUMNS,
        &[],
    )
    .unwrap();
    let f = columns(&fr, &hydrostrut::io::data::FRICTION_COLUMNS);
    let sets = [
        Pchip::new(f[0], f[1]).unwrap(),
        Pchip::new(
            &[0.0, 0.5, 1.1, 2.0, 2.2, 3.5, 4.0],
            &[1.0, 3.0, 2.0, 2.0, 5.0, -1.0, 0.5],
        )
        .unwrap(),
    ];
    let r = reference("pchip_scipy.csv", &["set", "x", "value"]);
    let c = columns(&r, &["set", "x", "value"]);
    let mut worst = [0.0f64; 2];
    for k in 0..r.len() {
        let set = c[0][k] as usize;
        let err = (sets[set].eval(c[1][k]) - c[2][k]).abs() / c[2][k].abs().max(1.0);
        worst[set] = worst[set].max(err);
    }
    for (n, w) in ["default friction table", "non-monotone test set"]
        .iter()
        .zip(worst)
    {
        out.push(Check {
            name: format!("PCHIP against PchipInterpolator, {n}"),
            measured: w,
            limit: 1e-12,
            unit: "-",
        });
    }
    out
}

/// The tabulated valve map against its thin-plate spline over the measured range: within
/// 0.1 % of the local pressure drop (measured when the map is built).
pub fn valve_table() -> Check {
    let m = hydrostrut::io::embedded_valve_map();
    let (nv, ni) = m.table_shape();
    Check {
        name: format!("tabulated valve map ({nv} x {ni} nodes) against its spline"),
        measured: m.table_deviation(),
        limit: 1e-3,
        unit: "-",
    }
}

/// Every check, in the report's order.
pub fn all() -> Vec<Check> {
    let mut out = nitrogen();
    out.extend(isentropes());
    out.extend(interpolants());
    out.push(valve_table());
    out
}
