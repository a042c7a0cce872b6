//! Cavitation on the bench: a triangle at 1.2 A and 0.6 m/s, where the rebound's valve drop
//! would exceed the accumulator's pressure (before, the model stopped there with "the oil would
//! cavitate"). The column separates: the strut pressure holds at the cavitation pressure, the
//! force shows the plateau `-A (p_c - p_atm) + F_f(v)`, the cavity opens and closes again as
//! the rod returns, the oil is conserved with the cavity counted, and the first law closes.

use hydrostrut::config::StrutConfig;
use hydrostrut::input::signal;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::StepOutput;
use std::path::Path;

fn triangle(layout: &str, dt: f64) -> (hydrostrut::strut::Strut, Vec<StepOutput>) {
    let config = if layout == "test" {
        StrutConfig::test_layout()
    } else {
        StrutConfig::full_layout()
    };
    let strut = config.build(Path::new(".")).unwrap();
    let mut series = signal::triangle(0.04, 0.6, 2.0, dt, 1.2, None).unwrap();
    if layout == "full" {
        // both valves at 1.2 A: valve 2 is normally closed (damping current 1.5 - i)
        series.current_2_a.iter_mut().for_each(|c| *c = 0.3);
    }
    let rows = simulate_collect(&strut, &series).expect("the bench run goes through");
    (strut, rows)
}

#[test]
fn a_triangle_at_1_2_a_and_0_6_m_s_cavitates_in_rebound_and_shows_the_plateau() {
    for layout in ["test", "full"] {
        let (strut, rows) = triangle(layout, 1e-4);
        let a = strut.area_m2();
        let p_atm = strut.atmospheric_pressure_pa();
        let p_c = 2.0e3;
        let cavitating: Vec<&StepOutput> = rows.iter().filter(|o| o.cavity_m3 > 0.0).collect();
        let time = cavitating.len() as f64 * 1e-4;
        let largest = rows.iter().map(|o| o.cavity_m3).fold(0.0, f64::max);
        println!(
            "{layout} layout: cavitating {time:.3} s of {:.3} s, largest cavity {:.3} ml",
            rows.last().unwrap().time_s,
            largest * 1e6
        );
        assert!(time > 0.01, "{layout}: the rebound at 0.6 m/s cavitates");
        for o in &cavitating {
            // the plateau: the strut at p_c, the force what that pressure and friction give
            assert_eq!(o.p_strut_pa, p_c);
            let plateau = -a * (p_c - p_atm) + o.friction_n;
            assert!((o.force_n - plateau).abs() < 1e-9 * plateau.abs().max(1.0));
        }
        for w in rows.windows(2) {
            if w[1].cavity_m3 > w[0].cavity_m3 {
                let out = w[1].displacement_m > w[0].displacement_m;
                assert!(out, "a cavity grows only while the rod extends");
            }
        }
        for o in &rows {
            // oil: displaced = received + held - cavity
            let held = o.oil_received_1_m3 + o.oil_received_2_m3 + o.oil_stored_m3 - o.cavity_m3;
            assert!(
                (held - o.oil_displaced_m3).abs() < 1e-12,
                "{layout} t = {}: oil {held} against {}",
                o.time_s,
                o.oil_displaced_m3
            );
            assert!(o.p_strut_pa >= p_c && o.force_n.is_finite());
        }
        // the cavity closes again as the rod returns: whole at the end of each cycle
        assert_eq!(rows.last().unwrap().cavity_m3, 0.0);
        let b = hydrostrut_lab::energy::balance(&rows, p_atm);
        let gap = b.gap_j() / b.work_done_j;
        println!("{layout} layout: {b:?}, gap {gap:.2e} of the work done");
        assert!(gap.abs() < 1e-3, "{layout}: energy gap {gap:e}");
    }
}

#[test]
fn the_cavitating_triangle_converges_as_the_step_halves() {
    let (_, a) = triangle("test", 2e-4);
    let (_, b) = triangle("test", 1e-4);
    let peak = |r: &[StepOutput]| r.iter().map(|o| o.cavity_m3).fold(0.0, f64::max);
    let (pa, pb) = (peak(&a), peak(&b));
    println!("largest cavity {pa:e} at 0.2 ms, {pb:e} at 0.1 ms");
    assert!((pa - pb).abs() < 0.01 * pb, "{pa} against {pb}");
}
