//! A vehicle model's view of the strut: own the loop, call `step` every millisecond with the
//! relative displacement, velocity and valve current, and read the force back.
//!
//! Run: `cargo run --release -p hydrostrut --example step_loop`

use hydrostrut::config::StrutConfig;
use hydrostrut::strut::{StrutInput, StrutModel};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let strut = StrutConfig::test_layout().build(std::path::Path::new("."))?;
    let (mut state, first) = strut.start(0.0, &StrutInput::default())?;
    println!("static force at x = 0: {:.1} N", first.force_n);
    let dt = 1e-3;
    // a 1.5 Hz, 30 mm sine with a skyhook-like current that rises in compression
    for k in 1..=2000 {
        let t = k as f64 * dt;
        let w = std::f64::consts::TAU * 1.5;
        let x = -0.03 * (w * t).sin();
        let v = -0.03 * w * (w * t).cos();
        let current = if v < 0.0 { 0.9 } else { 0.3 };
        let out = strut.step(
            &mut state,
            dt,
            &StrutInput {
                displacement_m: x,
                velocity_m_s: v,
                current_1_a: current,
                current_2_a: 0.0,
            },
        )?;
        if k % 200 == 0 {
            println!("t = {t:.1} s  x = {x:+.4} m  v = {v:+.3} m/s  F = {:9.1} N  T_gas = {:.2} K  i_eff = {:.3} A", out.force_n, out.t_gas_1_k, out.current_eff_1_a);
        }
    }
    Ok(())
}
