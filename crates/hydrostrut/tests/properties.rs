//! Laws that must hold for every input and every parameter set, checked on random ones
//! (proptest): the flow split conserves oil and meets its equilibrium at every step; the
//! strut starts in pressure equilibrium at any displacement; an adiabatic strut driven along any
//! path and back returns to its start state (the gas spring stores, the valve dissipates
//! elsewhere, nothing drifts).

use hydrostrut::config::{StrutConfig, StrutData};
use hydrostrut::strut::{Strut, StrutInput, StrutModel};
use proptest::prelude::*;
use std::sync::OnceLock;

/// The embedded data tables, read once (building a valve map is the costly part).
fn data() -> &'static StrutData {
    static DATA: OnceLock<StrutData> = OnceLock::new();
    DATA.get_or_init(|| {
        hydrostrut::io::load_data(&StrutConfig::full_layout(), std::path::Path::new(".")).unwrap()
    })
}

fn full(p0: f64, v1: f64, v2: f64) -> Strut {
    let mut c = StrutConfig::full_layout();
    let (a1, a2) = (&mut c.accumulator_1, c.accumulator_2.as_mut().unwrap());
    a1.charge_pressure_pa = p0;
    a2.charge_pressure_pa = p0;
    a1.charge_volume_m3 = v1;
    a2.charge_volume_m3 = v2;
    c.build_with(data()).unwrap()
}

fn single(p0: f64, v0: f64, tau: f64) -> Strut {
    let mut c = StrutConfig::test_layout();
    c.accumulator_1.charge_pressure_pa = p0;
    c.accumulator_1.charge_volume_m3 = v0;
    c.accumulator_1.thermal_time_constant_s = tau;
    let mut d = data().clone();
    d.valve_maps.truncate(1);
    c.build_with(&d).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Over any sine and any pair of soft-to-medium damping currents, the oil displaced equals
    /// the oil the accumulators received plus the oil held compressed, and the two paths' strut
    /// pressures agree to 0.1 Pa at every step.
    #[test]
    fn the_flow_split_conserves_oil_and_meets_its_equilibrium(
        p0 in 3.0e6..5.0e6f64,
        v1 in 0.08e-3..0.2e-3f64,
        v2 in 0.08e-3..0.2e-3f64,
        amplitude in 0.005..0.025f64,
        frequency in 0.5..2.0f64,
        id1 in 0.0..0.6f64,
        id2 in 0.0..0.6f64,
    ) {
        let strut = full(p0, v1, v2);
        let w = std::f64::consts::TAU * frequency;
        let input = |t: f64| StrutInput {
            displacement_m: -amplitude * (w * t).sin(),
            velocity_m_s: -amplitude * w * (w * t).cos(),
            current_1_a: id1,
            current_2_a: 1.5 - id2, // valve 2 is normally closed
        };
        let (mut state, first) = strut.start(0.0, &input(0.0)).unwrap();
        let mut worst_error = first.equilibrium_error_pa;
        let mut scale: f64 = 1e-9;
        for k in 1..=600 {
            let o = strut.step(&mut state, 1e-3, &input(k as f64 * 1e-3)).unwrap();
            worst_error = worst_error.max(o.equilibrium_error_pa);
            scale = scale.max(o.oil_displaced_m3.abs());
            let held = o.oil_received_1_m3 + o.oil_received_2_m3 + o.oil_stored_m3;
            prop_assert!(
                (held - o.oil_displaced_m3).abs() <= 1e-9 * scale,
                "t = {} s: displaced {} held {held}", o.time_s, o.oil_displaced_m3
            );
        }
        prop_assert!(worst_error <= 0.1, "equilibrium error {worst_error} Pa");
    }

    /// At rest at any displacement, with both valves open, the strut pressure equals both
    /// accumulators' pressures and the force is the gas force on the piston.
    #[test]
    fn the_strut_starts_in_pressure_equilibrium(
        p0 in 3.0e6..5.0e6f64,
        v1 in 0.08e-3..0.2e-3f64,
        v2 in 0.08e-3..0.2e-3f64,
        x in -0.03..0.03f64,
    ) {
        let strut = full(p0, v1, v2);
        let (_, o) = strut
            .start(0.0, &StrutInput { displacement_m: x, current_2_a: 1.5, ..StrutInput::default() })
            .unwrap();
        prop_assert!((o.p_gas_1_pa - o.p_gas_2_pa).abs() <= 1e-6 * o.p_gas_1_pa, "{o:?}");
        prop_assert!((o.p_strut_pa - o.p_gas_1_pa).abs() <= 1e-6 * o.p_gas_1_pa, "{o:?}");
        let gas_force = -strut.area_m2() * (o.p_strut_pa - strut.atmospheric_pressure_pa());
        prop_assert!((o.force_n - gas_force - o.friction_n).abs() <= 1e-9 * gas_force.abs());
        let received = o.oil_received_1_m3 + o.oil_received_2_m3;
        prop_assert!((received - o.oil_displaced_m3).abs() <= 1e-12);
    }

    /// An adiabatic single strut driven along a random path and back to its start returns to
    /// its start temperature and pressure: the gas is compressed isentropically whatever the
    /// path, the speed or the damping current.
    #[test]
    fn a_closed_adiabatic_cycle_returns_to_its_start_state(
        p0 in 3.0e6..9.0e6f64,
        v0 in 0.1e-3..0.3e-3f64,
        moves in prop::collection::vec((-0.02..0.02f64, 0.05..0.4f64, 0.0..0.9f64), 1..6),
    ) {
        let strut = single(p0, v0, f64::INFINITY);
        let (mut state, start) = strut.start(0.0, &StrutInput::default()).unwrap();
        let dt = 1e-3;
        let mut x = 0.0;
        let mut t = 0.0;
        let mut last = start;
        // each move: to a target displacement at a speed and a current; then back to zero
        let targets = moves.iter().copied().chain(std::iter::once((0.0, 0.2, 0.3)));
        for (target, speed, current) in targets {
            let n = ((target - x) / (speed * dt)).abs().ceil().max(1.0) as usize;
            let v = (target - x) / (n as f64 * dt);
            for k in 1..=n {
                t += dt;
                let input = StrutInput {
                    displacement_m: x + (target - x) * k as f64 / n as f64,
                    velocity_m_s: v,
                    current_1_a: current,
                    current_2_a: 0.0,
                };
                last = strut.step(&mut state, dt, &input).unwrap();
            }
            x = target;
        }
        prop_assert!(
            (last.t_gas_1_k - start.t_gas_1_k).abs() <= 1e-7,
            "T {} -> {} K after {t} s", start.t_gas_1_k, last.t_gas_1_k
        );
        prop_assert!((last.p_gas_1_pa / start.p_gas_1_pa - 1.0).abs() <= 1e-9);
    }
}
