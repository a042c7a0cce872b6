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
    check_within(name, cfg, s, 1e-4);
}

/// The balance of `s` on `cfg`, its gap within `limit` of the work done; the relative gap.
fn check_within(name: &str, cfg: &StrutConfig, s: &InputSeries, limit: f64) -> f64 {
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
    assert!(gap.abs() <= limit * abs, "{name}: gap {gap} J of {abs} J");
    gap / abs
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

#[test]
fn the_first_law_closes_through_lock_ups_and_releases() {
    // the valve blocks and opens every 0.25 s on a 30 mm sine: the column shut in while
    // compressed holds energy (in oil_energy_j; the driven locked strut reaches 100 MPa), and
    // the opening valve throttles its excess away in one step (release_power_w). Before, that
    // excess was in no term: a gap of 0.56 of the work done. What is left is the quadrature at
    // the kinks of locking and releasing: it falls with the step.
    for (name, cfg, two) in [
        ("single lock-ups", StrutConfig::test_layout(), false),
        ("full lock-ups", StrutConfig::full_layout(), true),
    ] {
        let mut gaps = Vec::new();
        for dt in [1e-3, 0.5e-3] {
            let mut s =
                signal::sine(0.03, 1.3, 3.0, dt, 0.3, if two { Some(1.2) } else { None }).unwrap();
            for k in 0..s.len() {
                if (s.time_s[k] / 0.25) as usize % 2 == 1 {
                    // valve 1 blocks at 1.5 A; valve 2 (normally closed) blocks at 0 A
                    s.current_1_a[k] = 1.5;
                    s.current_2_a[k] = 0.0;
                }
            }
            gaps.push(check_within(&format!("{name}, dt {dt}"), &cfg, &s, 2.5e-3));
        }
        assert!(gaps[1].abs() < gaps[0].abs(), "{name}: {gaps:?}");
    }
}
