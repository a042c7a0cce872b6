//! Prints hydrostrut's measured accuracy against the committed reference data (CoolProp for
//! nitrogen, SciPy for the interpolants): the figures quoted in the README.
//!
//! Run: `cargo run --release -p hydrostrut --example accuracy_report`

use hydrostrut::accumulator::{Accumulator, AccumulatorParams, GasMassModel};
use hydrostrut::gas::Nitrogen;
use hydrostrut::interp::{Pchip, ThinPlateSpline};
use hydrostrut::table::Table;

fn reference(name: &str, cols: &[&str]) -> Table {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("reference data");
    Table::read(text.as_bytes(), &path, cols, &[]).expect("table")
}

fn gas() {
    let cols = [
        "temperature_k",
        "density_kg_m3",
        "pressure_pa",
        "cv_j_kg_k",
        "cv0_j_kg_k",
    ];
    let t = reference("nitrogen_coolprop.csv", &cols);
    let n = Nitrogen::default();
    let c = |name| t.column(name).unwrap();
    let (tk, rho, p, cv) = (
        c("temperature_k"),
        c("density_kg_m3"),
        c("pressure_pa"),
        c("cv_j_kg_k"),
    );
    println!("1. Nitrogen, BWR (Cooper & Goldfrank) against the reference equation (CoolProp):");
    println!("   largest |relative deviation| per temperature and density band");
    println!(
        "   {:>8} {:>14} {:>14} {:>10}",
        "T (K)", "rho (kg/m3)", "pressure (%)", "c_v (%)"
    );
    let mut temps: Vec<f64> = tk.to_vec();
    temps.dedup();
    for &temp in &temps {
        for (lo, hi) in [(0.0, 180.0), (180.0, 250.0)] {
            let (mut dp, mut dcv) = (0.0f64, 0.0f64);
            for k in 0..t.len() {
                if tk[k] == temp && rho[k] > lo && rho[k] <= hi {
                    let g = n.point(tk[k], 1.0 / rho[k]);
                    dp = dp.max((g.pressure_pa / p[k] - 1.0).abs());
                    dcv = dcv.max((g.cv_j_kg_k / cv[k] - 1.0).abs());
                }
            }
            println!(
                "   {temp:>8.2} {:>14} {:>14.3} {:>10.3}",
                format!("{lo}-{hi}"),
                100.0 * dp,
                100.0 * dcv
            );
        }
    }
}

fn isentrope() {
    let r = reference(
        "nitrogen_isentropes_coolprop.csv",
        &["start_pressure_pa", "temperature_k", "pressure_pa"],
    );
    println!(
        "\n2. Adiabatic compression at 1 m/s, 1 ms steps, 32 mm piston, 0.16 l: gas temperature"
    );
    println!("   against the reference isentrope at the same pressure");
    for (p0, p_max) in [(7.0e6, 35e6), (3.65e6, 25e6), (3.65e6, 35e6)] {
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
        let area = std::f64::consts::PI * 0.016 * 0.016;
        let mut s = acc.equilibrium(0.16e-3, 0.0, 0.0).unwrap();
        let (mut worst, mut t_end, mut k) = (0.0f64, 0.0, 0);
        while s.pressure_pa < p_max {
            k += 1;
            s = acc
                .advance(&s, 1e-3, 0.16e-3 - area * 1e-3 * k as f64, 0.0, 0.0)
                .unwrap();
            if s.pressure_pa <= p_max {
                let j = pp
                    .partition_point(|&v| v <= s.pressure_pa)
                    .clamp(1, pp.len() - 1);
                let f = (s.pressure_pa - pp[j - 1]) / (pp[j] - pp[j - 1]);
                let t_ref = tp[j - 1] + f * (tp[j] - tp[j - 1]);
                worst = worst.max((s.temperature_k - t_ref).abs());
                t_end = s.temperature_k;
            }
        }
        println!("   from {:>5.2} MPa to {:>4.0} MPa ({:>4} steps, up to {t_end:.0} K): largest deviation {worst:.3} K", p0 / 1e6, p_max / 1e6, k);
    }
}

fn interpolation() {
    println!("\n3. Interpolants against SciPy on the same data");
    let valve = Table::read(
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
    let asinh: Vec<f64> = dp.iter().map(|d| (d / 1e5).asinh()).collect();
    let sc = reference("tps_scattered_data.csv", &["x", "y", "z"]);
    let sp: Vec<[f64; 2]> = sc
        .column("x")
        .unwrap()
        .iter()
        .zip(sc.column("y").unwrap())
        .map(|(&a, &b)| [a, b])
        .collect();
    let splines = [
        ThinPlateSpline::fit(&vp, dp).unwrap(),
        ThinPlateSpline::fit(&vp, &asinh).unwrap(),
        ThinPlateSpline::fit(&sp, sc.column("z").unwrap()).unwrap(),
    ];
    let names = [
        "valve map, pressure drop",
        "valve map, asinh(dp / 0.1 MPa)",
        "scattered test function",
    ];
    let r = reference("tps_scipy.csv", &["set", "x", "y", "value"]);
    let mut worst = [0.0f64; 3];
    for k in 0..r.len() {
        let s = r.column("set").unwrap()[k] as usize;
        let v = r.column("value").unwrap()[k];
        let got = splines[s].eval(r.column("x").unwrap()[k], r.column("y").unwrap()[k]);
        worst[s] = worst[s].max((got - v).abs() / v.abs().max(1e-300));
    }
    for (n, w) in names.iter().zip(worst) {
        println!(
            "   thin-plate spline ({n}): largest relative deviation from RBFInterpolator {w:.2e}"
        );
    }
    let fr = Table::read(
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
    let r = reference("pchip_scipy.csv", &["set", "x", "value"]);
    let mut worst = [0.0f64; 2];
    for k in 0..r.len() {
        let s = r.column("set").unwrap()[k] as usize;
        worst[s] = worst[s]
            .max((sets[s].eval(r.column("x").unwrap()[k]) - r.column("value").unwrap()[k]).abs());
    }
    println!("   PCHIP (default friction table): largest absolute deviation from PchipInterpolator {:.2e} N", worst[0]);
    println!(
        "   PCHIP (non-monotone test set):  largest absolute deviation {:.2e}",
        worst[1]
    );
}

fn valve_table() {
    let m = hydrostrut::io::embedded_valve_map();
    let (nv, ni) = m.table_shape();
    println!("\n4. Tabulated valve map ({nv} x {ni} bicubic Hermite nodes) against its thin-plate spline:");
    println!("   largest deviation over the measured range {:.2e} of the local pressure drop (target 1e-3)", m.table_deviation());
}

fn main() {
    gas();
    isentrope();
    interpolation();
    valve_table();
}
