//! The strut as a circuit: the 4S4CVD's layouts described as circuits reproduce the specialised
//! models; a three-accumulator strut conserves its oil and balances its pressures; the
//! generalised flow split agrees with a brute-force solve on random circuits of 1-4 branches.

use hydrostrut::config::StrutConfig;
use hydrostrut::io::{embedded_friction, embedded_valve_map};
use hydrostrut::strut::circuit::{preset, CircuitBranch, CircuitParams, CircuitStrut, Restriction};
use hydrostrut::strut::{output_columns, StepOutput, StrutInput, StrutModel, OUTPUT_COLUMNS};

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
    println!(
        "{what}: largest force difference {:.3e} N at t = {} s",
        worst.0, worst.1
    );
    assert!(
        worst.0 <= tol_n,
        "{what}: force differs by {} N at t = {}",
        worst.0,
        worst.1
    );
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
    compare(
        &run(&single, false, 1e-3, 2000),
        &run(&c, false, 1e-3, 2000),
        "test layout",
        1e-3,
    );
    // the full layout: the split solved in the strut pressure against the dual model's
    // solve in the flow into accumulator 1 (each to its own tolerance)
    let dual = StrutConfig::full_layout().build(here).unwrap();
    let c = CircuitStrut::new(&preset::four_s_four_cvd(&friction), &map).unwrap();
    compare(
        &run(&dual, true, 1e-3, 2000),
        &run(&c, true, 1e-3, 2000),
        "full layout",
        1e-2,
    );
}

/// A third accumulator behind a damper pack beside the 4S4CVD's two valves.
fn three_accumulators() -> CircuitParams {
    let mut p = preset::four_s_four_cvd(&embedded_friction());
    p.name = "three".into();
    p.branches.push(CircuitBranch {
        name: "third".into(),
        path: Restriction::Series(vec![
            Restriction::Orifice {
                area_m2: 6e-6,
                discharge_coefficient: 0.7,
                laminar_pa_s_m3: 2e8,
            },
            preset::pack_from_force(
                8.04e-4,
                &[-1.0, -0.2, 0.0, 0.2, 1.0],
                &[-3000.0, -800.0, 0.0, 600.0, 2000.0],
            ),
        ]),
        accumulator: hydrostrut::accumulator::AccumulatorParams {
            charge_pressure_pa: 3.0e6,
            charge_volume_m3: 0.1e-3,
            ..Default::default()
        },
    });
    p
}

#[test]
fn a_three_accumulator_strut_conserves_oil_balances_pressures_and_energy() {
    let map = embedded_valve_map();
    let c = CircuitStrut::new(&three_accumulators(), &map).unwrap();
    let dt = 1e-4;
    let (mut s, o) = c.start(0.0, &drive(0.0, true)).unwrap();
    let (mut worst_oil, mut worst_p, mut checked) = (0.0f64, 0.0f64, 0);
    let (mut worst_oil_cols, mut worst_power) = (0.0f64, 0.0f64);
    let (mut work, mut lost, mut scale) = (0.0, 0.0, 0.0);
    let e0 = c.stored_energy_j(&s);
    let names: Vec<&str> = output_columns(3).iter().map(|c| c.0).collect();
    for want in [
        "p_gas_3_pa",
        "q_3_m3_s",
        "valve_power_3_w",
        "oil_received_3_m3",
    ] {
        assert!(
            names.contains(&want),
            "{want} among a three-branch strut's columns"
        );
    }
    assert!(!names.contains(&"p_gas_4_pa") && !names.contains(&"current_cmd_3_a"));
    let mut last = (o, c.losses_w(&s));
    for k in 1..=20000 {
        let o = c.step(&mut s, dt, &drive(k as f64 * dt, true)).unwrap();
        let held: f64 = s.branches[..3].iter().map(|b| b.oil_received_m3).sum();
        let oil = held + s.oil_stored_m3() - s.cavity_m3() - s.oil_displaced_m3();
        worst_oil = worst_oil.max(oil.abs());
        // the same balances from the output columns alone, as a CSV or FMU user reads them
        let v = c.values(&s, &o);
        let at = |name: &str| OUTPUT_COLUMNS.iter().position(|c| c.0 == name).unwrap();
        let oil_cols = v[at("oil_received_1_m3")]
            + v[at("oil_received_2_m3")]
            + v[at("oil_received_3_m3")]
            + v[at("oil_stored_m3")]
            - v[at("cavity_m3")]
            - v[at("oil_displaced_m3")];
        worst_oil_cols = worst_oil_cols.max(oil_cols.abs());
        let power_cols =
            v[at("valve_power_1_w")] + v[at("valve_power_2_w")] + v[at("valve_power_3_w")];
        worst_power = worst_power.max((power_cols - c.losses_w(&s).0).abs());
        let g3 = &s.branches[2].gas;
        assert_eq!(
            (
                v[at("p_gas_3_pa")],
                v[at("t_gas_3_k")],
                v[at("q_3_m3_s")],
                v[at("oil_received_3_m3")]
            ),
            (
                g3.pressure_pa,
                g3.temperature_k,
                s.branches[2].flow_m3_s,
                s.branches[2].oil_received_m3
            ),
            "branch 3's columns are its state at {k}"
        );
        assert_eq!(
            (v[at("p_gas_4_pa")], v[at("q_4_m3_s")]),
            (0.0, 0.0),
            "no fourth branch"
        );
        if s.cavity_m3() == 0.0 && s.oil_stored_m3() == 0.0 {
            for b in 0..3 {
                if c.is_open(&s, b) {
                    let st = &s.branches[b];
                    let r = st.gas.pressure_pa + st.drop_pa - s.p_strut_pa();
                    worst_p = worst_p.max(r.abs());
                    checked += 1;
                }
            }
        }
        // first law, trapezoidal in time: rod work in = stored + dissipated + heat
        let losses = c.losses_w(&s);
        let (o0, l0) = last;
        let p_in = |o: &StepOutput| o.force_n * o.velocity_m_s;
        work += 0.5 * dt * (p_in(&o0) + p_in(&o));
        lost += 0.5
            * dt
            * (l0.0 + l0.1 + o0.friction_power_w + losses.0 + losses.1 + o.friction_power_w)
            + dt * o.release_power_w;
        scale += dt * p_in(&o).abs();
        last = (o, losses);
    }
    let gap = (c.stored_energy_j(&s) - e0 + lost - work) / scale;
    println!(
        "three accumulators: oil {worst_oil:.2e} m3, pressure balance {worst_p:.3e} Pa over {checked} branch steps, first-law gap {gap:.2e}"
    );
    println!(
        "  from the output columns: oil {worst_oil_cols:.2e} m3, valve power against the state's {worst_power:.2e} W"
    );
    assert!(worst_oil <= 1e-12 * 3.7e-4, "oil balance {worst_oil} m3");
    assert!(
        worst_oil_cols <= 1e-12 * 3.7e-4,
        "oil balance from the columns {worst_oil_cols} m3"
    );
    assert!(worst_power <= 1e-9, "valve power columns {worst_power} W");
    assert!(worst_p <= 0.1, "pressure balance {worst_p} Pa");
    assert!(
        checked > 40000,
        "the three branches were open together ({checked})"
    );
    assert!(gap.abs() < 2e-3, "first law gap {gap}");
}

// ---- the generalised flow split against a brute-force solve ----

/// A seeded generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
    fn log_range(&mut self, a: f64, b: f64) -> f64 {
        (a.ln() + (b.ln() - a.ln()) * self.next()).exp()
    }
}

const RHO: f64 = 872.0;

fn random_orifice(g: &mut Rng) -> Restriction {
    Restriction::Orifice {
        area_m2: g.log_range(2e-6, 3e-5),
        discharge_coefficient: g.range(0.6, 0.8),
        laminar_pa_s_m3: if g.next() < 0.5 {
            0.0
        } else {
            g.log_range(1e7, 1e9)
        },
    }
}

fn random_pack(g: &mut Rng) -> Restriction {
    let q = [
        -6e-4,
        -g.range(0.5e-4, 2e-4),
        0.0,
        g.range(0.5e-4, 2e-4),
        6e-4,
    ];
    let c_out = g.log_range(5e9, 5e10);
    let c_in = g.log_range(5e9, 5e10);
    let d = [
        q[0] * c_out * 0.5 + q[1] * c_out * 0.5,
        q[1] * c_out,
        0.0,
        q[3] * c_in,
        q[3] * c_in + (q[4] - q[3]) * c_in * 0.4,
    ];
    Restriction::Pack {
        flow_m3_s: q.to_vec(),
        drop_pa: d.to_vec(),
    }
}

/// An element with a closed-form law, or a parallel group of such (one level).
fn random_path(g: &mut Rng) -> Restriction {
    match (g.next() * 6.0) as usize {
        0 => random_orifice(g),
        1 => random_pack(g),
        2 => Restriction::Series(vec![random_orifice(g), random_pack(g)]),
        3 => Restriction::Parallel(vec![random_pack(g), random_orifice(g)]),
        4 => Restriction::shim_pack(
            g.log_range(2e-6, 1e-5),
            g.range(0.5e6, 3e6),
            g.log_range(1e9, 1e10),
        ),
        _ => Restriction::Series(vec![
            Restriction::Seal {
                breakaway_pa: g.range(1e4, 1e5),
                smoothing_m3_s: 1e-6,
            },
            Restriction::Parallel(vec![random_orifice(g), random_pack(g)]),
        ]),
    }
}

/// Bisection of an increasing `f` for `f(x) = 0` in `[lo, hi]`, to 1e-16 of the bracket.
fn bisect(mut f: impl FnMut(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    assert!(f(lo) <= 0.0 && f(hi) >= 0.0, "not bracketed: {lo} {hi}");
    // to the last bits of the bracket's scale
    let tol = 1e-16 * (hi - lo);
    for _ in 0..2000 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi || hi - lo <= tol + 1e-15 * mid.abs() {
            break;
        }
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// As [`bisect`], the end of the bracket where `f` has no root in it (the far trial pressures
/// of the outer bisection).
fn saturating_bisect(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64) -> f64 {
    if f(lo) > 0.0 {
        lo
    } else if f(hi) < 0.0 {
        hi
    } else {
        bisect(f, lo, hi)
    }
}

/// The test's own laws: flow at a drop (closed forms and bisection), drop at a flow.
fn flow_of(r: &Restriction, dp: f64) -> f64 {
    match r {
        Restriction::Orifice {
            area_m2,
            discharge_coefficient,
            laminar_pa_s_m3,
        } => {
            // Q from rho Q|Q| / (2 Cd^2 a^2) + R Q = dp, by bisection
            let k = RHO / (2.0 * discharge_coefficient.powi(2) * area_m2.powi(2));
            bisect(|q| k * q * q.abs() + laminar_pa_s_m3 * q - dp, -1.0, 1.0)
        }
        Restriction::Relief {
            crack_in_pa,
            crack_out_pa,
            resistance_pa_s_m3,
        } => {
            if dp > *crack_in_pa {
                (dp - crack_in_pa) / resistance_pa_s_m3
            } else if dp < -crack_out_pa {
                (dp + crack_out_pa) / resistance_pa_s_m3
            } else {
                0.0
            }
        }
        Restriction::Parallel(v) => v.iter().map(|e| flow_of(e, dp)).sum(),
        other => bisect(|q| drop_of(other, q) - dp, -1.0, 1.0),
    }
}

fn drop_of(r: &Restriction, q: f64) -> f64 {
    match r {
        Restriction::Orifice {
            area_m2,
            discharge_coefficient,
            laminar_pa_s_m3,
        } => {
            RHO / (2.0 * discharge_coefficient.powi(2) * area_m2.powi(2)) * q * q.abs()
                + laminar_pa_s_m3 * q
        }
        Restriction::Pack { flow_m3_s, drop_pa } => {
            // linear interpolation, the end segments extended
            let n = flow_m3_s.len();
            let mut j = 1;
            while j < n - 1 && flow_m3_s[j] < q {
                j += 1;
            }
            let (q0, q1, d0, d1) = (flow_m3_s[j - 1], flow_m3_s[j], drop_pa[j - 1], drop_pa[j]);
            d0 + (d1 - d0) * (q - q0) / (q1 - q0)
        }
        Restriction::Seal {
            breakaway_pa,
            smoothing_m3_s,
        } => breakaway_pa * (q / smoothing_m3_s).tanh(),
        Restriction::Series(v) => v.iter().map(|e| drop_of(e, q)).sum(),
        Restriction::Parallel(_) => bisect(|dp| flow_of(r, dp) - q, -1e9, 1e9),
        other => panic!("not in the random circuits: {other:?}"),
    }
}

#[test]
fn the_flow_split_agrees_with_a_brute_force_solve_on_random_circuits() {
    let map = embedded_valve_map();
    let mut g = Rng(0x5eed_2026_1218);
    let mut worst = (0.0f64, 0.0f64);
    let mut checked = 0;
    for case in 0..80 {
        let n = 1 + case % 4;
        let mut p = preset::four_s_four_cvd(&embedded_friction());
        p.name = format!("random {case}");
        p.branches = (0..n)
            .map(|k| CircuitBranch {
                name: format!("b{k}"),
                path: random_path(&mut g),
                accumulator: hydrostrut::accumulator::AccumulatorParams {
                    charge_pressure_pa: g.range(2e6, 5e6),
                    charge_volume_m3: g.range(0.08e-3, 0.3e-3),
                    thermal_time_constant_s: g.log_range(0.3, 30.0),
                    ..Default::default()
                },
            })
            .collect();
        let c = CircuitStrut::new(&p, &map).unwrap();
        let a = c.area_m2();
        // a few steps of a random motion (trapezoidal in the velocity, so the end-flow weight
        // is 1/2), then one step solved both ways
        let dt = 1e-3;
        let (mut x, mut v) = (g.range(-0.02, 0.01), 0.0);
        let input = |x: f64, v: f64| StrutInput {
            displacement_m: x,
            velocity_m_s: v,
            current_1_a: 0.0,
            current_2_a: 0.0,
        };
        let (mut s, _) = c.start(0.0, &input(x, v)).unwrap();
        for _ in 0..5 {
            let v1 = g.range(-0.6, 0.6);
            x += 0.5 * dt * (v + v1);
            v = v1;
            c.step(&mut s, dt, &input(x, v)).unwrap();
        }
        let before = s;
        let v1 = g.range(-0.6, 0.6);
        let x1 = x + 0.5 * dt * (v + v1);
        c.step(&mut s, dt, &input(x1, v1)).unwrap();
        if s.cavity_m3() > 0.0 || s.p_strut_pa() <= p.oil.cavitation_pressure_pa {
            // a separated column: no split to check
            continue;
        }
        // brute force: bisection in the strut pressure of sum Q_i = Q3, each Q_i by bisection of
        // P_i(V_rec(Q_i)) + dp_i(Q_i) = p with the accumulator stepped through its public API
        let q3 = -a * v1;
        // the end-flow weight with which the branches' flows integrate to the volume
        let q_prev: f64 = before.branches[..n].iter().map(|b| b.flow_m3_s).sum();
        let dv = -a * (x1 - x) + before.oil_stored_m3() - before.cavity_m3();
        let w = ((dv / dt - q_prev) / (q3 - q_prev)).clamp(0.0, 1.0);
        if !(w > 0.0 && w < 1.0) {
            continue;
        }
        checked += 1;
        let v_oil = p.oil.volume_m3 / p.oil.bulk_modulus_pa;
        let total: f64 = p
            .branches
            .iter()
            .map(|b| b.accumulator.charge_volume_m3)
            .sum();
        let branch_flow = |k: usize, pr: f64| -> f64 {
            let b = &before.branches[k];
            let acc = c.accumulator(k);
            let v0 = p.branches[k].accumulator.charge_volume_m3;
            let kappa = v_oil * v0 / total;
            saturating_bisect(
                |q| {
                    let rec = b.oil_received_m3 + dt * (b.flow_m3_s + w * (q - b.flow_m3_s));
                    let gas = match acc.advance(&b.gas, dt, v0 - rec, kappa, 101_325.0) {
                        Ok(gs) => gs.pressure_pa,
                        Err(_) => 1e12,
                    };
                    gas + drop_of(&p.branches[k].path, q) - pr
                },
                -2e-3,
                2e-3,
            )
        };
        let p_brute = bisect(
            |pr| (0..n).map(|k| branch_flow(k, pr)).sum::<f64>() - q3,
            1e4,
            4e8,
        );
        let dp = (p_brute - s.p_strut_pa()).abs();
        worst.0 = worst.0.max(dp);
        for k in 0..n.saturating_sub(1) {
            let dq = (branch_flow(k, p_brute) - s.branches[k].flow_m3_s).abs();
            worst.1 = worst.1.max(dq / a);
            assert!(
                dq <= 1e-9 * a,
                "case {case} branch {k}: flow off by {dq} m3/s"
            );
        }
        assert!(
            dp <= 1.0 + 1e-8 * p_brute,
            "case {case} ({n} branches): strut pressure {} vs brute force {p_brute}",
            s.p_strut_pa()
        );
    }
    assert!(checked >= 64, "only {checked} of 80 cases checked");
    println!(
        "random circuits ({checked} checked): strut pressure within {:.3e} Pa, flows within {:.3e} m/s of piston velocity",
        worst.0, worst.1
    );
}

#[test]
fn the_4s4s_shut_soft_accumulator_stays_at_rest_bit_for_bit() {
    // handling mode: the bypasses shut (1.5 A) and the soft branch's shut-off closed (1.5 A);
    // the piston works the stiff branch, and the soft accumulator at the ambient temperature
    // is the exact step's fixed point, held as it is
    let c = CircuitStrut::new(
        &preset::four_s_four(&embedded_friction()),
        &embedded_valve_map(),
    )
    .unwrap();
    let dt = 1e-3;
    let input = |t: f64| {
        let w = 2.0 * std::f64::consts::PI * 1.5;
        StrutInput {
            displacement_m: -0.02 * (w * t).sin(),
            velocity_m_s: -0.02 * w * (w * t).cos(),
            current_1_a: 1.5,
            current_2_a: 1.5,
        }
    };
    let (mut state, first) = c.start(0.0, &input(0.0)).unwrap();
    let mut worked = 0.0f64;
    for k in 1..=1000 {
        let o = c.step(&mut state, dt, &input(k as f64 * dt)).unwrap();
        worked = worked.max((o.p_gas_1_pa - first.p_gas_1_pa).abs());
        assert_eq!(
            (
                o.q_2_m3_s,
                o.p_gas_2_pa,
                o.t_gas_2_k,
                o.v_gas_2_m3,
                o.heat_loss_2_w
            ),
            (
                0.0,
                first.p_gas_2_pa,
                first.t_gas_2_k,
                first.v_gas_2_m3,
                0.0
            ),
            "t = {} s",
            o.time_s
        );
    }
    assert!(
        worked > 1e5,
        "the stiff accumulator's pressure moved by {worked} Pa"
    );
}
