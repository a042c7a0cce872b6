//! Thin-plate spline and PCHIP against SciPy (`scripts/reference/interpolation.py`).

mod common;
use hydrostrut::interp::{Pchip, ThinPlateSpline};

#[test]
fn thin_plate_spline_matches_scipy_rbf_interpolator() {
    let valve = hydrostrut::table::Table::read(
        hydrostrut::io::data::VALVE_MAP_CSV.as_bytes(),
        "valve",
        &["velocity_m_s", "current_a", "pressure_drop_pa"],
        &[],
    )
    .unwrap();
    let vp: Vec<[f64; 2]> = valve
        .column("velocity_m_s")
        .unwrap()
        .iter()
        .zip(valve.column("current_a").unwrap())
        .map(|(&a, &b)| [a, b])
        .collect();
    let dp = valve.column("pressure_drop_pa").unwrap();
    let sc = common::reference("tps_scattered_data.csv", &["x", "y", "z"]);
    let sp: Vec<[f64; 2]> = sc
        .column("x")
        .unwrap()
        .iter()
        .zip(sc.column("y").unwrap())
        .map(|(&a, &b)| [a, b])
        .collect();
    let asinh: Vec<f64> = dp.iter().map(|d| (d / 1e5).asinh()).collect();
    let splines = [
        ThinPlateSpline::fit(&vp, dp).unwrap(),
        ThinPlateSpline::fit(&vp, &asinh).unwrap(),
        ThinPlateSpline::fit(&sp, sc.column("z").unwrap()).unwrap(),
    ];
    let scales = [
        dp.iter().fold(0.0f64, |m, v| m.max(v.abs())),
        asinh.iter().fold(0.0f64, |m, v| m.max(v.abs())),
        1.0,
    ];
    let r = common::reference("tps_scipy.csv", &["set", "x", "y", "value"]);
    let (set, x, y, val) = (
        r.column("set").unwrap(),
        r.column("x").unwrap(),
        r.column("y").unwrap(),
        r.column("value").unwrap(),
    );
    let mut worst = [0.0f64; 3];
    for k in 0..r.len() {
        let s = set[k] as usize;
        let got = splines[s].eval(x[k], y[k]);
        // relative to the value, with a floor of 1e-6 of the data range where it crosses zero
        let err = (got - val[k]).abs() / (val[k].abs() + 1e-6 * scales[s]);
        worst[s] = worst[s].max(err);
    }
    eprintln!("worst relative deviation from SciPy per set: {worst:?}");
    for (s, w) in worst.iter().enumerate() {
        assert!(*w < 1e-6, "set {s}: worst relative deviation {w:e}");
    }
}

#[test]
fn pchip_matches_scipy_pchip_interpolator() {
    let fr = hydrostrut::table::Table::read(
        hydrostrut::io::data::FRICTION_CSV.as_bytes(),
        "f",
        &["velocity_m_s", "friction_n"],
        &[],
    )
    .unwrap();
    let sets = [
        Pchip::new(
            fr.column("velocity_m_s").unwrap(),
            fr.column("friction_n").unwrap(),
        )
        .unwrap(),
        Pchip::new(
            &[0.0, 0.5, 1.1, 2.0, 2.2, 3.5, 4.0],
            &[1.0, 3.0, 2.0, 2.0, 5.0, -1.0, 0.5],
        )
        .unwrap(),
    ];
    let r = common::reference("pchip_scipy.csv", &["set", "x", "value"]);
    let (set, x, val) = (
        r.column("set").unwrap(),
        r.column("x").unwrap(),
        r.column("value").unwrap(),
    );
    for k in 0..r.len() {
        let got = sets[set[k] as usize].eval(x[k]);
        assert!(
            (got - val[k]).abs() <= 1e-12 * val[k].abs().max(1.0),
            "set {} at {}: {got} vs {}",
            set[k],
            x[k],
            val[k]
        );
    }
}
