//! Prints the damping force `-A dp(v, i)` of the default valve map on a grid of velocities and
//! currents: the damping characteristics of the test unit.
//!
//! Run: `cargo run --release -p hydrostrut --example valve_map_table`

fn main() {
    let map = hydrostrut::io::embedded_valve_map();
    let (nv, ni) = map.table_shape();
    println!(
        "{:?} map, table of {nv} x {ni} nodes; largest deviation from the interpolating surface over the measured range: {:.3e} of the local pressure drop",
        map.method(),
        map.table_deviation()
    );
    let area = std::f64::consts::PI * 0.016f64.powi(2);
    let currents = [0.0, 0.3, 0.6, 0.75, 0.9, 1.05, 1.2];
    print!("{:>10}", "v (m/s)");
    for i in currents {
        print!("{:>11}", format!("{i} A"));
    }
    println!("   (damping force, N)");
    for k in -12..=12 {
        let v = 0.05 * k as f64;
        print!("{v:>10.2}");
        for i in currents {
            // + 0.0: no `-0` at zero velocity
            print!("{:>11.0}", -area * map.pressure_drop(v, i) + 0.0);
        }
        println!();
    }
}
