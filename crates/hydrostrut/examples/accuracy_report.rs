//! Prints the accuracy of hydrostrut's nitrogen model against the committed CoolProp reference
//! data: the largest relative pressure and c_v deviations per temperature and density band.
//!
//! Run: `cargo run -p hydrostrut --example accuracy_report`

use hydrostrut::gas::Nitrogen;
use hydrostrut::table::Table;

fn main() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/nitrogen_coolprop.csv");
    let text = std::fs::read_to_string(path).expect("reference data");
    let cols = ["temperature_k", "density_kg_m3", "pressure_pa", "cv_j_kg_k", "cv0_j_kg_k"];
    let t = Table::read(text.as_bytes(), path, &cols, &[]).expect("table");
    let n = Nitrogen::default();
    let c = |name| t.column(name).unwrap();
    let (tk, rho, p, cv) = (c("temperature_k"), c("density_kg_m3"), c("pressure_pa"), c("cv_j_kg_k"));
    println!("BWR (Cooper & Goldfrank) against the reference equation (CoolProp), largest |relative deviation|:");
    println!("{:>8} {:>22} {:>14} {:>14}", "T (K)", "density band (kg/m3)", "pressure (%)", "c_v (%)");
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
            println!("{temp:>8.2} {:>22} {:>14.3} {:>14.3}", format!("{lo}-{hi}"), 100.0 * dp, 100.0 * dcv);
        }
    }
}
