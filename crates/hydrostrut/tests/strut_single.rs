//! The single-accumulator strut: physical facts and clear errors.

use hydrostrut::accumulator::AccumulatorParams;
use hydrostrut::config::StrutConfig;
use hydrostrut::input::signal;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::{Strut, StrutInput, StrutModel};
use hydrostrut::StepError;
use proptest::prelude::*;
use std::path::Path;

fn strut_with(f: impl FnOnce(&mut StrutConfig)) -> Strut {
    let mut c = StrutConfig::test_layout();
    f(&mut c);
    c.build(Path::new(".")).unwrap()
}

#[test]
fn slow_triangle_follows_the_isothermal_spring() {
    // At 1 mm/s with a 3 s thermal time constant the gas lags ambient by the quasi-steady
    // T - T_s = -tau T (dP/dT)_v / c_v dv/dt (a couple of kelvin: the heat-transfer hysteresis the
    // paper's Figure 14 shows), and the spring force is within 1.5 % of the isothermal one.
    let strut = strut_with(|_| {});
    let series = signal::triangle(0.04, 0.001, 1.0, 0.01, 0.0, None).unwrap();
    let out = simulate_collect(&strut, &series).unwrap();
    let acc = strut.accumulator(0);
    let a = strut.area_m2();
    for o in &out {
        assert!((o.t_gas_1_k - 293.15).abs() < 3.0, "T = {}", o.t_gas_1_k);
        let p_iso = acc.gas().pressure(293.15, o.v_gas_1_m3 / acc.mass_kg());
        let spring_iso = -a * (p_iso - 101_325.0);
        assert!((o.spring_force_n - spring_iso).abs() < 0.015 * spring_iso.abs());
    }
    // quasi-steady lag at x = -0.03 m while compressing (t = 30 s, 10 time constants in)
    let o = out.iter().find(|o| (o.time_s - 30.0).abs() < 1e-6).unwrap();
    let v = o.v_gas_1_m3 / acc.mass_kg();
    let g = acc.gas().point(o.t_gas_1_k, v);
    let dv_dt = -a * 0.001 / acc.mass_kg(); // oil compressibility changes this by ~1 %
    let lag = -3.0 * o.t_gas_1_k * g.dp_dt_pa_k / g.cv_j_kg_k * dv_dt;
    assert!(
        ((o.t_gas_1_k - 293.15) / lag - 1.0).abs() < 0.05,
        "lag {} K vs {lag} K",
        o.t_gas_1_k - 293.15
    );
    // friction and heat transfer make the hysteresis: at the same displacement, compressing
    // gives more (negative) force than extending
    let mid_down = out.iter().find(|o| o.time_s > 10.0).unwrap(); // x = -0.01, compressing
    let mid_up = out.iter().find(|o| o.time_s > 70.0).unwrap(); // x = -0.01, extending
    assert!((mid_down.displacement_m - mid_up.displacement_m).abs() < 1e-4);
    let friction_part = mid_up.friction_n - mid_down.friction_n;
    assert!((friction_part - 2.0 * strut.friction().force(0.001)).abs() < 1e-9);
    assert!(
        (250.0..320.0).contains(&friction_part),
        "friction band {friction_part} N"
    );
    // the gas is warmer while compressing than while extending: the spring adds to the band
    let thermal_part = mid_up.spring_force_n - mid_down.spring_force_n;
    assert!(
        mid_down.t_gas_1_k > mid_up.t_gas_1_k && thermal_part > 20.0,
        "thermal part {thermal_part} N"
    );
}

#[test]
fn oil_compressibility_softens_the_spring() {
    let soft = strut_with(|_| {});
    let stiff = strut_with(|c| c.oil.bulk_modulus_pa = 1e15);
    let at = StrutInput {
        displacement_m: -0.04,
        ..StrutInput::default()
    };
    let (_, a) = soft.start(0.0, &at).unwrap();
    let (_, b) = stiff.start(0.0, &at).unwrap();
    // 190 ml at 1.5 GPa gives ~1 ml more gas volume at 9 MPa: a few percent less pressure
    assert!(a.p_gas_1_pa < b.p_gas_1_pa);
    let extra = a.v_gas_1_m3 - b.v_gas_1_m3;
    let expect = 190e-6 / 1.5e9 * (a.p_gas_1_pa - 101_325.0);
    assert!((extra / expect - 1.0).abs() < 0.05, "{extra} vs {expect}");
}

#[test]
fn valve_current_reaches_63_percent_after_one_time_constant() {
    let strut = strut_with(|_| {});
    let series = signal::current_step(0.06, 0.1, 0.0, 1.2, Some(0.2), 0.001).unwrap();
    let out = simulate_collect(&strut, &series).unwrap();
    let at = |t: f64| {
        out.iter()
            .find(|o| (o.time_s - t).abs() < 1e-9)
            .unwrap()
            .current_eff_1_a
    };
    assert_eq!(at(0.199), 0.0);
    let i = at(0.199 + 0.040);
    assert!((i / 1.2 - (1.0 - (-1.0f64).exp())).abs() < 1e-9, "{i}");
}

#[test]
fn bottoming_is_an_error_that_names_the_time() {
    let strut = strut_with(|c| {
        c.accumulator_1 = AccumulatorParams {
            charge_volume_m3: 0.05e-3,
            ..c.accumulator_1
        };
    });
    let series = signal::triangle(0.1, 0.1, 1.0, 0.001, 0.0, None).unwrap();
    let e = simulate_collect(&strut, &series).unwrap_err();
    match &e {
        StepError::Bottoming { time_s, .. } => assert!(*time_s > 0.5 && *time_s < 1.0, "{e}"),
        other => panic!("expected bottoming, got {other}"),
    }
    assert!(e.to_string().starts_with("t = "), "{e}");
}

#[test]
fn a_hard_rebound_separates_the_column_at_the_cavitation_pressure() {
    // Rebound at 0.6 m/s with 1.2 A: the valve drop would exceed the gas pressure; the strut
    // pressure holds at p_c and a cavity opens instead of an error
    let strut = strut_with(|_| {});
    let series = signal::triangle(0.04, 0.6, 1.0, 0.001, 1.2, None).unwrap();
    let rows = simulate_collect(&strut, &series).unwrap();
    let cavity = rows.iter().map(|o| o.cavity_m3).fold(0.0, f64::max);
    assert!(cavity > 1e-7, "largest cavity {cavity} m3");
    assert!(rows.iter().all(|o| o.p_strut_pa >= 2.0e3));
    assert!(rows
        .iter()
        .filter(|o| o.cavity_m3 > 0.0)
        .all(|o| o.p_strut_pa == 2.0e3));
}

#[test]
fn current_outside_the_range_is_an_error() {
    let strut = strut_with(|_| {});
    let (mut s, _) = strut.start(0.0, &StrutInput::default()).unwrap();
    let e = strut
        .step(
            &mut s,
            0.001,
            &StrutInput {
                current_1_a: 1.6,
                ..StrutInput::default()
            },
        )
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "t = 0.001 s: valve 1 current 1.6 A is outside 0..=1.5 A"
    );
    let e = strut
        .step(&mut s, -0.001, &StrutInput::default())
        .unwrap_err();
    assert!(e.to_string().contains("dt"), "{e}");
}

fn shared() -> &'static Strut {
    static STRUT: std::sync::OnceLock<Strut> = std::sync::OnceLock::new();
    STRUT.get_or_init(|| strut_with(|_| {}))
}

proptest! {
    #[test]
    fn the_valve_and_friction_only_dissipate(v in -1.0f64..1.0, i in 0.0f64..1.5) {
        let strut = shared();
        let dp = strut.valve_map().pressure_drop(v, i);
        let f = strut.friction().force(v);
        // power into the strut, F v, is never negative for these parts
        prop_assert!(-strut.area_m2() * dp * v >= 0.0);
        prop_assert!(f * v >= 0.0);
    }

    #[test]
    fn damping_never_decreases_with_speed(v in -0.6f64..0.6, dv in 1e-4f64..0.1, i in 0.0f64..1.5) {
        let m = shared().valve_map();
        prop_assert!(m.pressure_drop(v + dv, i) <= m.pressure_drop(v, i) + 1e-6);
    }
}

#[test]
fn finite_inputs_never_give_non_finite_outputs_they_give_a_step_error() {
    use hydrostrut::error::StepError;
    use hydrostrut::strut::{StrutInput, StrutModel};
    for cfg in [
        hydrostrut::config::StrutConfig::test_layout(),
        hydrostrut::config::StrutConfig::full_layout(),
    ] {
        let strut = cfg.build(std::path::Path::new(".")).unwrap();
        let (mut state, _) = strut.start(0.0, &StrutInput::default()).unwrap();
        let before = state;
        let input = StrutInput {
            displacement_m: 0.0,
            velocity_m_s: -1e308,
            current_1_a: 0.0,
            current_2_a: 0.0,
        };
        match strut.step(&mut state, 1e-3, &input) {
            Err(StepError::NonFinite {
                time_s,
                quantity,
                value,
            }) => {
                assert_eq!(time_s, 1e-3);
                assert!(!value.is_finite(), "{quantity} {value}");
                let msg = strut
                    .step(&mut state, 1e-3, &input)
                    .unwrap_err()
                    .to_string();
                assert!(
                    msg.contains("t = 0.001 s") && msg.contains("not finite"),
                    "{msg}"
                );
            }
            other => panic!("{other:?}"),
        }
        // the state is as it was (up to its step caches): the next step is the same from both
        let mut fresh = before;
        let ok = StrutInput {
            velocity_m_s: -0.1,
            displacement_m: -1e-4,
            ..input
        };
        assert_eq!(
            strut.step(&mut state, 1e-3, &ok).unwrap(),
            strut.step(&mut fresh, 1e-3, &ok).unwrap()
        );
    }
}

#[test]
fn a_locked_valve_leaves_its_accumulator_at_rest_bit_for_bit() {
    // 1.5 A from the start: the damping current is above the blocking threshold (1.35 A), the
    // piston compresses the locked column, and the accumulator at the ambient temperature
    // neither takes oil nor exchanges heat: its state is the exact step's fixed point
    let strut = strut_with(|_| {});
    let series = signal::sine(0.002, 2.0, 0.5, 1e-3, 1.5, None).unwrap();
    let out = simulate_collect(&strut, &series).unwrap();
    let first = &out[0];
    let moved = out
        .iter()
        .map(|o| (o.p_strut_pa - first.p_strut_pa).abs())
        .fold(0.0, f64::max);
    assert!(
        moved > 1e5,
        "the locked column's pressure moved by {moved} Pa"
    );
    for o in &out {
        assert_eq!(
            (
                o.q_1_m3_s,
                o.p_gas_1_pa,
                o.t_gas_1_k,
                o.v_gas_1_m3,
                o.heat_loss_1_w
            ),
            (
                0.0,
                first.p_gas_1_pa,
                first.t_gas_1_k,
                first.v_gas_1_m3,
                0.0
            ),
            "t = {} s",
            o.time_s
        );
    }
}
