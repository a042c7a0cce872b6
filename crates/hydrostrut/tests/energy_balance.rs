//! The first law over a run, for both layouts: the work done on the strut equals what the
//! valves and friction dissipate, the heat the gas gives off and the change of the stored
//! energy (gas internal energy, elastic oil energy and the atmosphere's share `p_atm V_gas`,
//! since pressures are absolute and the rod force uses the gauge pressure):
//!
//! `sum F v dt = sum (P_valves + P_friction + Q_loss) dt + d(U_1 + U_2 + p_atm (V_1 + V_2) + E_oil)`

use hydrostrut::config::StrutConfig;
use hydrostrut::input::{road::Road, signal, InputSeries};
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::StepOutput;
use std::path::Path;

/// Work in, dissipation, heat, stored-energy change, and the work done (sum |F v| dt), J;
/// integrals by the trapezoidal rule over the steps.
fn balance(out: &[StepOutput], p_atm: f64) -> (f64, f64, f64, f64, f64) {
    let stored = |o: &StepOutput| {
        o.gas_internal_energy_1_j
            + o.gas_internal_energy_2_j
            + p_atm * (o.v_gas_1_m3 + o.v_gas_2_m3)
            + o.oil_energy_j
    };
    let (mut w, mut d, mut q, mut abs) = (0.0, 0.0, 0.0, 0.0);
    for p in out.windows(2) {
        let (a, b) = (&p[0], &p[1]);
        let dt = b.time_s - a.time_s;
        let trap = |f: fn(&StepOutput) -> f64| 0.5 * (f(a) + f(b)) * dt;
        w += trap(|o| o.force_n * o.velocity_m_s);
        abs += trap(|o| (o.force_n * o.velocity_m_s).abs());
        d += trap(|o| o.valve_power_1_w + o.valve_power_2_w + o.friction_power_w);
        q += trap(|o| o.heat_loss_1_w + o.heat_loss_2_w);
    }
    let ds = stored(out.last().unwrap()) - stored(&out[0]);
    (w, d, q, ds, abs)
}

fn check(name: &str, cfg: &StrutConfig, s: &InputSeries) {
    let strut = cfg.build(Path::new(".")).unwrap();
    let out = simulate_collect(&strut, s).unwrap();
    let (w, d, q, ds, abs) = balance(&out, strut.atmospheric_pressure_pa());
    let gap = w - d - q - ds;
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
