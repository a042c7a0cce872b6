//! Prints the spring and damping characteristics of the 4S4CVD, the 4S4 and the baseline.
use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut_lab::characterise::systems::*;
fn main() {
    let here = std::path::Path::new(".");
    let load = 5589.8;
    let build = |l| StrutConfig::default_for(l).build(here).unwrap();
    let cvd = build(Layout::Full);
    let test = build(Layout::Single);
    let s4 = build(Layout::FourSFour);
    let pas = build(Layout::Passive);
    let states: Vec<(&str, &hydrostrut::strut::Strut, [f64; 2])> = vec![
        ("cvd soft 0A", &cvd, [0.0, 1.5]),
        ("cvd soft 1.2A", &cvd, [1.2, 0.3]),
        ("cvd stiff 0A", &cvd, [0.0, 0.0]),
        ("cvd stiff 1.2A", &cvd, [1.2, 0.0]),
        ("test 0A", &test, [0.0, 0.0]),
        ("4s4 soft low", &s4, [0.0, 0.0]),
        ("4s4 soft high", &s4, [1.2, 0.0]),
        ("4s4 stiff low", &s4, [0.0, 1.5]),
        ("4s4 stiff high", &s4, [1.2, 1.5]),
        ("passive", &pas, [0.0, 0.0]),
    ];
    let vs = [-0.5, -0.3, -0.2, -0.1, -0.05, 0.05, 0.1, 0.2, 0.3, 0.5];
    for (name, s, c) in states {
        let x0 = static_position(s, c, load).unwrap();
        let k = rate_at(s, c, x0).unwrap();
        let p = damping_sine(s, c, x0, 0.05, 1.91, 1e-4).unwrap();
        let f: Vec<String> = vs
            .iter()
            .map(|&v| format!("{:7.0}", damping_at(&p, v).unwrap_or(f64::NAN)))
            .collect();
        println!(
            "{name:16} x0 {x0:7.4} k {:6.1} kN/m  F: {}",
            k / 1e3,
            f.join(" ")
        );
    }
}
