//! The strut as a circuit: the 4S4CVD's layouts described as circuits reproduce the specialised
//! models; a three-accumulator strut conserves its oil and balances its pressures; the
//! generalised flow split agrees with a brute-force solve on random circuits of 1-4 branches.

use hydrostrut::config::StrutConfig;
use hydrostrut::io::{embedded_friction, embedded_valve_map};
use hydrostrut::strut::circuit::{preset, CircuitBranch, CircuitParams, CircuitStrut, Restriction};
use hydrostrut::strut::{StepOutput, StrutInput, StrutModel};

/// A drive that reaches both directions, a reversal and high speed: a 25 mm sine at 2 Hz with
/// a 5 mm, 9 Hz ripple, and the currents stepped.
fn drive(t: f64, full: bool) -> StrutInput {
    let w = 2.0 * std::f64::consts::PI;
    let x = -0.025 * (w * 2.0 * t).sin() - 0.005 * (w * 9.0 * t).sin();
    let v = -0.025 * w * 2.0 * (w * 2.0 * t).cos() - 0.005 * w * 9.0 * (w * 9.0 * t).cos();
    let (i1, i2) = match (t * 2.0) as usize % 4 {
        0 => (0.0, if full { 1.5 } else { 0.0 }),
        1 => (0.6, if full { 1.5 } else { 0.0 }),
        2 => (1.2, 0.0),
        _ => (0.3, if full { 0.9 } else { 0.0 }),
    };
    StrutInput {
        displacement_m: x,
        velocity_m_s: v,
        current_1_a: i1,
        current_2_a: i2,
    }
}

fn compare(reference: &[StepOutput], circuit: &[StepOutput], what: &str, tol_n: f64) {
    let mut worst = (0.0f64, 0.0);
    for (a, b) in reference.iter().zip(circuit) {
        let d = (a.force_n - b.force_n).abs();
        if d > worst.0 {
            worst = (d, a.time_s);
        }
        for (x, y, name) in [
            (a.p_gas_1_pa, b.p_gas_1_pa, "p_gas_1"),
            (a.p_gas_2_pa, b.p_gas_2_pa, "p_gas_2"),
            (a.p_strut_pa, b.p_strut_pa, "p_strut"),
        ] {
            assert!(
                (x - y).abs() <= 1.0 + 1e-7 * x.abs(),
                "{what}: {name} at t = {}: {x} vs {y}",
                a.time_s
            );
        }
    }
    println!("{what}: largest force difference {:.3e} N at t = {} s", worst.0, worst.1);
    assert!(worst.0 <= tol_n, "{what}: force differs by {} N at t = {}", worst.0, worst.1);
}

fn run<M: StrutModel>(m: &M, full: bool, dt: f64, steps: usize) -> Vec<StepOutput> {
    let (mut s, o) = m.start(0.0, &drive(0.0, full)).unwrap();
    let mut out = vec![o];
    for k in 1..=steps {
        out.push(m.step(&mut s, dt, &drive(k as f64 * dt, full)).unwrap());
    }
    out
}

#[test]
fn the_4s4cvd_layouts_as_circuits_are_the_specialised_models() {
    let map = embedded_valve_map();
    let friction = embedded_friction();
    let here = std::path::Path::new(".");
    // the test layout: one branch, no split; the same equations to rounding
    let single = StrutConfig::test_layout().build(here).unwrap();
    let c = CircuitStrut::new(&preset::four_s_four_cvd_test(&friction), &map).unwrap();
    compare(&run(&single, false, 1e-3, 2000), &run(&c, false, 1e-3, 2000), "test layout", 1e-3);
    // the full layout: the split solved in the strut pressure against the dual model's
    // solve in the flow into accumulator 1 (each to its own tolerance)
    let dual = StrutConfig::full_layout().build(here).unwrap();
    let c = CircuitStrut::new(&preset::four_s_four_cvd(&friction), &map).unwrap();
    compare(&run(&dual, true, 1e-3, 2000), &run(&c, true, 1e-3, 2000), "full layout", 1e-2);
}
