//! The first law over a run (`hydrostrut_lab::energy::balance`, which `hydrostrut demo`
//! prints), for both layouts: the work done on the strut equals what the
//! valves and friction dissipate, the heat the gas gives off and the change of the stored
//! energy (gas internal energy, elastic oil energy and the atmosphere's share `p_atm V_gas`,
//! since pressures are absolute and the rod force uses the gauge pressure):
//!
//! `sum F v dt = sum (P_valves + P_friction + Q_loss) dt + d(U_1 + U_2 + p_atm (V_1 + V_2) + E_oil)`

use hydrostrut::config::StrutConfig;
use hydrostrut::input::{road::Road, signal, InputSeries};
use hydrostrut::simulate::simulate_collect;
use hydrostrut_lab::energy::balance;
use std::path::Path;

fn check(name: &str, cfg: &StrutConfig, s: &InputSeries) {
    let strut = cfg.build(Path::new(".")).unwrap();
    let out = simulate_collect(&strut, s).unwrap();
    let b = balance(&out, strut.atmospheric_pressure_pa());
    let (w, d, q, ds, abs) = (
        b.work_j,
        b.dissipated_j,
        b.heat_j,
        b.stored_change_j,
        b.work_done_j,
    );
    let gap = b.gap_j();
    eprintln!(
        "{name}: work {w:.4} J = dissipated {d:.4} + heat {q:.4} + stored {ds:.4} (gap {gap:.3e} J, {:.2e} of the work done {abs:.3} J)",
        gap.abs() / abs
    );
    assert!(d > 0.0 && q.is_finite());
    assert!(gap.abs() <= 1e-4 * abs, "{name}: gap {gap} J of {abs} J");
}

#[test]
fn the_first_law_closes_over_a_sine_and_a_road_in_both_layouts() {
    let single = StrutConfig::test_layout();
    let full = StrutConfig::full_layout();
    check(
        "single sine",
        &single,
        &signal::sine(0.04, 1.5, 2.0, 1e-3, 0.6, None).unwrap(),
    );
    check(
        "full sine",
        &full,
        &signal::sine(0.04, 1.5, 2.0, 1e-3, 0.6, Some(0.9)).unwrap(),
    );
    let speed = 20.0 / 3.6;
    let road = Road::generate(
        hydrostrut::input::road::class_gd_n0('D').unwrap(),
        2.0,
        60.0,
        speed * 1e-3,
        2.83,
        5,
    )
    .unwrap();
    check(
        "single road",
        &single,
        &road.to_series(speed, 1e-3, 0.44, 0.3, None).unwrap(),
    );
    check(
        "full road",
        &full,
        &road.to_series(speed, 1e-3, 0.44, 0.3, Some(0.9)).unwrap(),
    );
}
