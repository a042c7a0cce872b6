//! The full two-accumulator strut (the paper's Section 5): flow-split equilibrium, oil volume
//! conservation, inter-accumulator flow, the four spring characteristics and the fail-safe.

use hydrostrut::config::StrutConfig;
use hydrostrut::input::{signal, InputSeries};
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::{SplitMethod, StepOutput, Strut, StrutInput, StrutModel};
use std::path::Path;

fn full(method: SplitMethod) -> Strut {
    let mut c = StrutConfig::full_layout();
    c.flow_split.method = method;
    c.build(Path::new(".")).unwrap()
}

/// Physical current of valve 2 (normally closed) for a damping current.
fn nc(damping_current: f64) -> f64 {
    1.5 - damping_current
}

/// The triangle of Section 5.2 (400 mm/s, damping current 0.9 A on both valves), then 1.5 s at
/// rest.
fn section_5_2_input() -> InputSeries {
    let s = signal::triangle(0.04, 0.4, 1.0, 0.001, 0.9, Some(nc(0.9))).unwrap();
    // stop at the bottom of the stroke, then hold
    signal::stop_and_hold(s, 0.25, 1.5, 0.001).unwrap()
}

fn check_conservation(out: &[StepOutput]) {
    let last = out.last().unwrap();
    let received = last.oil_received_1_m3 + last.oil_received_2_m3 + last.oil_stored_m3;
    let scale = out
        .iter()
        .map(|o| o.oil_displaced_m3.abs())
        .fold(0.0, f64::max);
    assert!(
        (received - last.oil_displaced_m3).abs() <= 1e-9 * scale,
        "displaced {} received {received}",
        last.oil_displaced_m3
    );
}

#[test]
fn accumulators_equalise_after_the_piston_stops() {
    for method in [SplitMethod::Brent, SplitMethod::Paper] {
        let strut = full(method);
        let out = simulate_collect(&strut, &section_5_2_input()).unwrap();
        let worst = out
            .iter()
            .map(|o| o.equilibrium_error_pa)
            .fold(0.0, f64::max);
        assert!(worst <= 0.1, "{method:?}: equilibrium error {worst} Pa");
        // while moving, the two accumulators differ (different volumes, flows and drops) ...
        let moving = out.iter().find(|o| (o.time_s - 0.2).abs() < 1e-9).unwrap();
        assert!(
            (moving.p_gas_1_pa - moving.p_gas_2_pa).abs() > 1e4,
            "{method:?}: {moving:?}"
        );
        // ... and after the stop, flow between them removes the difference (Figure 20)
        let stop = out.iter().find(|o| (o.time_s - 0.26).abs() < 1e-9).unwrap();
        let end = out.last().unwrap();
        assert!(
            stop.q_1_m3_s.abs() > 0.0 && (stop.q_1_m3_s + stop.q_2_m3_s).abs() < 1e-12,
            "{method:?}: inter-accumulator flow at rest"
        );
        assert!(
            (end.p_gas_1_pa - end.p_gas_2_pa).abs() < 50.0,
            "{method:?}: residual difference {} Pa",
            end.p_gas_1_pa - end.p_gas_2_pa
        );
        check_conservation(&out);
    }
}

#[test]
fn both_methods_keep_equilibrium_and_conserve_oil_on_a_sine() {
    let series = signal::sine(0.05, 1.5, 2.0, 0.001, 0.6, Some(nc(0.6))).unwrap();
    let mut forces = Vec::new();
    for method in [SplitMethod::Brent, SplitMethod::Paper] {
        let out = simulate_collect(&full(method), &series).unwrap();
        let worst = out
            .iter()
            .map(|o| o.equilibrium_error_pa)
            .fold(0.0, f64::max);
        assert!(worst <= 0.1, "{method:?}: equilibrium error {worst} Pa");
        check_conservation(&out);
        // the strut pressure is the same along both paths
        for o in &out {
            assert!((o.p_gas_1_pa + o.dp_valve_1_pa - o.p_strut_pa).abs() < 1e-6);
            assert!((o.p_gas_2_pa + o.dp_valve_2_pa - o.p_strut_pa).abs() <= 0.1 + 1e-6);
        }
        forces.push(out.iter().map(|o| o.force_n).collect::<Vec<_>>());
    }
    let diff = forces[0]
        .iter()
        .zip(&forces[1])
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(diff < 1e-3, "the methods differ by {diff} N");
}

/// Force change from x = 0 to x = -0.02 m in a slow isothermal compression with currents
/// `(i1, i2)`: the spring rate of one characteristic, N/m.
fn spring_rate(i1: f64, i2: f64) -> f64 {
    let mut c = StrutConfig::full_layout();
    c.accumulator_1.thermal_time_constant_s = 0.0;
    c.accumulator_2.as_mut().unwrap().thermal_time_constant_s = 0.0;
    let strut = c.build(Path::new(".")).unwrap();
    let at = |x: f64| StrutInput {
        displacement_m: x,
        velocity_m_s: 0.0,
        current_1_a: i1,
        current_2_a: i2,
    };
    let (mut s, f0) = strut.start(0.0, &at(0.0)).unwrap();
    let mut f = f0;
    for k in 1..=200 {
        f = strut.step(&mut s, 0.01, &at(-0.0001 * k as f64)).unwrap();
    }
    (f.force_n - f0.force_n) / -0.02
}

#[test]
fn four_spring_characteristics_in_the_expected_order() {
    let both = spring_rate(0.0, nc(0.0));
    let acc2 = spring_rate(1.5, nc(0.0));
    let acc1 = spring_rate(0.0, nc(1.5));
    let blocked = spring_rate(1.5, nc(1.5));
    // forces grow in compression: negative force per negative displacement is a positive rate
    assert!(
        both > 0.0 && both < acc2 && acc2 < acc1 && acc1 < blocked,
        "{both} {acc2} {acc1} {blocked}"
    );
    // isothermal ideal-gas estimate of the soft rate: A^2 P0 / V, V = 0.27 l at 3.65 MPa
    let a = std::f64::consts::PI * 0.016f64.powi(2);
    let estimate = a * a * 3.65e6 / 0.27e-3;
    assert!(
        (both / estimate - 1.0).abs() < 0.15,
        "soft rate {both} vs {estimate}"
    );
    // both blocked: only the strut-side oil, A^2 beta / V_oil = 8 MN/m
    let oil = a * a * 1.5e9 / 0.12e-3;
    assert!(
        (blocked / oil - 1.0).abs() < 0.01,
        "blocked rate {blocked} vs {oil}"
    );
}

#[test]
fn fail_safe_with_all_currents_zero_is_the_stiffer_single_accumulator_spring() {
    let failed = spring_rate(0.0, 0.0);
    let acc1 = spring_rate(0.0, nc(1.5));
    let soft = spring_rate(0.0, nc(0.0));
    assert!((failed / acc1 - 1.0).abs() < 1e-9, "{failed} vs {acc1}");
    assert!(failed > spring_rate(1.5, nc(0.0)) && failed > soft);
}

#[test]
fn a_blocked_valve_passes_no_flow() {
    let strut = full(SplitMethod::Brent);
    let series = signal::sine(0.03, 1.0, 1.0, 0.001, 0.3, Some(0.0)).unwrap();
    let out = simulate_collect(&strut, &series).unwrap();
    for o in &out {
        assert_eq!(o.q_2_m3_s, 0.0);
        assert_eq!(o.oil_received_2_m3, 0.0);
    }
    check_conservation(&out);
}

#[test]
fn a_sealed_accumulator_rests_at_ambient_and_cools_at_constant_volume_when_warm() {
    // the full layout's accumulator 2 (normally closed, blocked at 0 A), 293.15 K ambient,
    // thermal time constant 3 s
    let strut = full(SplitMethod::Brent);
    let (dt, tau, ts): (f64, f64, f64) = (1e-3, 3.0, 293.15);
    // sealed from the start, at ambient: its state does not change while valve 1 works
    let series = signal::sine(0.03, 1.0, 2.0, dt, 0.3, Some(0.0)).unwrap();
    let out = simulate_collect(&strut, &series).unwrap();
    let first = &out[0];
    assert_eq!(first.t_gas_2_k, ts);
    for o in &out {
        assert_eq!(
            (o.p_gas_2_pa, o.t_gas_2_k, o.v_gas_2_m3, o.heat_loss_2_w),
            (first.p_gas_2_pa, ts, first.v_gas_2_m3, 0.0),
            "t = {} s",
            o.time_s
        );
    }
    // compressed with valve 2 open (damping current 0.3 A on both), then sealed with the
    // piston still: the gas cools at its (geometric) volume, T - T_s decaying as exp(-t / tau)
    // but for the oil's compliance (as the pressure falls the oil expands into the gas: a
    // compression of 1e-4 of the volume, which warms it), and by the first law its internal
    // energy falls by the heat it loses less the work the oil does on it
    let input = |x: f64, v: f64, i2: f64| StrutInput {
        displacement_m: x,
        velocity_m_s: v,
        current_1_a: 0.3,
        current_2_a: i2,
    };
    let (mut state, _) = strut.start(0.0, &input(0.0, 0.0, nc(0.3))).unwrap();
    let speed = -0.2;
    for k in 1..=200 {
        let x = speed * k as f64 * dt;
        strut
            .step(&mut state, dt, &input(x, speed, nc(0.3)))
            .unwrap();
    }
    let x_end = speed * 0.2;
    let mut rows = Vec::new();
    for _ in 0..3000 {
        rows.push(strut.step(&mut state, dt, &input(x_end, 0.0, 0.0)).unwrap());
    }
    let (a, b) = (&rows[100], &rows[2100]);
    assert!(
        a.t_gas_2_k - ts > 1.0,
        "accumulator 2 warmed by {} K",
        a.t_gas_2_k - ts
    );
    let decay = (b.t_gas_2_k - ts) / (a.t_gas_2_k - ts);
    let expect = (-2.0 / tau).exp();
    assert!(
        (decay - expect).abs() <= 2e-3 * expect && decay > expect,
        "decay {decay} against exp(-t/tau) {expect}"
    );
    let squeeze = (a.v_gas_2_m3 - b.v_gas_2_m3) / a.v_gas_2_m3;
    assert!(
        squeeze > 0.0 && squeeze < 1e-3,
        "gas volume moved by {squeeze}"
    );
    let (mut heat, mut work) = (0.0, 0.0);
    for w in rows[100..=2100].windows(2) {
        heat += 0.5 * (w[0].heat_loss_2_w + w[1].heat_loss_2_w) * dt;
        work -= 0.5 * (w[0].p_gas_2_pa + w[1].p_gas_2_pa) * (w[1].v_gas_2_m3 - w[0].v_gas_2_m3);
    }
    let du = b.gas_internal_energy_2_j - a.gas_internal_energy_2_j;
    assert!(
        (du - (work - heat)).abs() <= 1e-4 * heat,
        "dU {du} J against work {work} J less heat {heat} J"
    );
    assert!(b.p_gas_2_pa < a.p_gas_2_pa && b.heat_loss_2_w > 0.0);
    // the valve's current response has blocked it well before the first row compared
    assert!(rows[100..].iter().all(|o| o.q_2_m3_s == 0.0));
}

/// The state at the end of a triangle (two cycles of 30 mm at 0.25 m/s, 0.6 A on valve 1 and a
/// damping current of 0.3 A on valve 2; reversals between samples for the coarse steps) at step
/// `dt`: gas pressure and temperature of accumulator 1, the force.
fn triangle_end(dt: f64) -> [f64; 3] {
    let strut = full(SplitMethod::Brent);
    // a grid offset so that the reversals (every 0.12 s) fall inside steps
    let s = signal::triangle(0.03, 0.25, 2.0, dt, 0.6, Some(nc(0.3))).unwrap();
    let t_end = 0.96; // on every grid below; the reversals (shifted by 0.37 ms) are not
    let mut series = s;
    // resample onto t = t0 + k dt with t0 = -0.37 ms offset by interpolating the exact triangle
    let shift = 0.37e-3;
    let tri = |t: f64| {
        let p = 4.0 * 0.03 / 0.25; // period 0.48 s
        let u = ((t + shift) / p).rem_euclid(1.0);
        let (x, v) = if u < 0.25 {
            (-0.03 * 4.0 * u, -0.25)
        } else if u < 0.75 {
            (-0.03 + 0.03 * 4.0 * (u - 0.25), 0.25)
        } else {
            (0.03 - 0.03 * 4.0 * (u - 0.75), -0.25)
        };
        (x - (-0.03 * 4.0 * (shift / p)), v)
    };
    let n = (t_end / dt).round() as usize;
    series.time_s = (0..=n).map(|k| k as f64 * dt).collect();
    let (x, v): (Vec<f64>, Vec<f64>) = series.time_s.iter().map(|t| tri(*t)).unzip();
    series.displacement_m = x;
    series.velocity_m_s = v;
    series.current_1_a = vec![0.6; n + 1];
    series.current_2_a = vec![nc(0.3); n + 1];
    let out = simulate_collect(&strut, &series).unwrap();
    let o = out.last().unwrap();
    [o.p_gas_1_pa, o.t_gas_1_k, o.force_n]
}

#[test]
fn the_full_layout_is_second_order_in_the_step_across_velocity_corners() {
    let reference = triangle_end(1e-3 / 64.0);
    let err = |dt: f64| {
        let s = triangle_end(dt);
        [
            (s[0] - reference[0]).abs(),
            (s[1] - reference[1]).abs(),
            (s[2] - reference[2]).abs(),
        ]
    };
    let (e1, e2) = (err(1e-3), err(0.5e-3));
    eprintln!("dt 1 ms: {e1:?}; 0.5 ms: {e2:?}");
    for q in 0..3 {
        let order = (e1[q] / e2[q]).log2();
        assert!(
            order > 1.6,
            "quantity {q}: observed order {order} ({} -> {})",
            e1[q],
            e2[q]
        );
    }
    // and small at 1 ms (measured: 0.07 Pa, 1.5e-6 K, 7e-6 N; the plain trapezoid w = 1/2 gave
    // 5.1 Pa at 1 ms and 4.5 Pa at 0.5 ms, order 0.2)
    assert!(e1[0] < 1.0 && e1[1] < 1e-4 && e1[2] < 1e-3, "{e1:?}");
}

#[test]
fn the_damping_force_does_the_valves_dissipation_and_every_dissipation_is_positive() {
    // both layouts, a 1.5 Hz, 40 mm sine; full layout at 0.6 A on valve 1, damping 0.3 A on 2
    for (strut, i2) in [
        (full(SplitMethod::Brent), nc(0.3)),
        (
            StrutConfig::test_layout().build(Path::new(".")).unwrap(),
            0.0,
        ),
    ] {
        let two = strut.accumulators() == 2;
        let s = signal::sine(0.04, 1.5, 2.0, 1e-3, 0.6, two.then_some(i2)).unwrap();
        let out = simulate_collect(&strut, &s).unwrap();
        // the second cycle (periodic state), work by the rectangle rule on the periodic grid
        let dt = 1e-3;
        let cycle = &out[out.len() / 2..out.len() - 1];
        let damping_work: f64 = cycle
            .iter()
            .map(|o| o.damping_force_n * o.velocity_m_s * dt)
            .sum();
        let dissipated: f64 = cycle
            .iter()
            .map(|o| (o.valve_power_1_w + o.valve_power_2_w) * dt)
            .sum();
        let friction_work: f64 = cycle
            .iter()
            .map(|o| o.friction_n * o.velocity_m_s * dt)
            .sum();
        let friction_dissipated: f64 = cycle.iter().map(|o| o.friction_power_w * dt).sum();
        eprintln!("{} accumulators: damping work {damping_work:.4} J, valve dissipation {dissipated:.4} J", strut.accumulators());
        assert!(dissipated > 1.0, "{dissipated}");
        assert!(
            (damping_work / dissipated - 1.0).abs() < 1e-3,
            "{damping_work} vs {dissipated}"
        );
        assert!((friction_work - friction_dissipated).abs() < 1e-9 * friction_work.abs());
        for o in &out {
            assert!(
                o.valve_power_1_w >= 0.0 && o.valve_power_2_w >= 0.0 && o.friction_power_w >= 0.0,
                "{o:?}"
            );
            // the parts add up to the force
            let sum = o.spring_force_n + o.damping_force_n + o.friction_n;
            assert!((sum - o.force_n).abs() < 1e-9 * o.force_n.abs(), "{o:?}");
        }
        if !two {
            // the single layout's damping force is the paper's, -A dp_valve_1 (away from rest)
            let a = strut.area_m2();
            for o in out.iter().filter(|o| o.velocity_m_s.abs() > 1e-3) {
                let paper = -a * o.dp_valve_1_pa;
                assert!(
                    (o.damping_force_n - paper).abs() < 1e-3 * paper.abs() + 1e-9,
                    "{o:?}"
                );
            }
        }
    }
}

#[test]
fn a_failed_step_leaves_the_state_exactly_as_it_was() {
    // a compression in one step far beyond the gas volumes: an accumulator bottoms inside the
    // flow split, after the step has renewed its valve caches and prepared both accumulators
    // on the state it works in; the error puts back every field, the caches too
    let strut = full(SplitMethod::Brent);
    let rest = StrutInput {
        current_1_a: 0.6,
        current_2_a: nc(0.6),
        ..StrutInput::default()
    };
    let (mut state, _) = strut.start(0.0, &rest).unwrap();
    for k in 1..=20 {
        let x = -0.0005 * k as f64;
        strut
            .step(
                &mut state,
                1e-3,
                &StrutInput {
                    displacement_m: x,
                    velocity_m_s: -0.5,
                    current_1_a: 0.9,
                    ..rest
                },
            )
            .unwrap();
    }
    let before = state;
    let crush = StrutInput {
        displacement_m: -3.0,
        velocity_m_s: -3000.0,
        current_1_a: 0.3,
        ..rest
    };
    let err = strut.step(&mut state, 1e-3, &crush).unwrap_err();
    assert!(err.to_string().contains("t = 0.021 s"), "{err}");
    assert_eq!(state, before);
}
