//! The laws of the circuit's elements: drop and flow inverse to each other, slopes that match
//! finite differences, Bernoulli's orifice, blocking through series and parallel.
use super::*;

fn act() -> [f64; MAX_ACTUATORS] {
    [1.0; MAX_ACTUATORS]
}

#[test]
fn drop_and_flow_are_inverse_for_every_law() {
    let map = crate::io::embedded_valve_map();
    let area = std::f64::consts::PI * 0.032f64.powi(2) / 4.0;
    let rho = 870.0;
    let pack = Restriction::Pack {
        flow_m3_s: vec![-4e-4, -1e-4, 0.0, 1e-4, 4e-4],
        drop_pa: vec![-6e6, -1e6, 0.0, 0.8e6, 4e6],
    };
    let orifice = Restriction::Orifice {
        area_m2: 3e-6,
        discharge_coefficient: 0.7,
        laminar_pa_s_m3: 1e8,
    };
    let cases = [
        orifice.clone(),
        pack.clone(),
        // a seal is inverted only with a restriction in series (its drop saturates)
        Restriction::Series(vec![
            Restriction::Seal {
                breakaway_pa: 5e4,
                smoothing_m3_s: 1e-6,
            },
            orifice.clone(),
        ]),
        Restriction::shim_pack(2e-6, 1.5e6, 5e9),
        Restriction::Series(vec![orifice.clone(), pack.clone()]),
        Restriction::Parallel(vec![
            Restriction::Series(vec![orifice.clone(), pack.clone()]),
            Restriction::Solenoid {
                control: 1,
                pull_in_a: 0.5,
                switching_time_s: 0.02,
                normally_open: true,
                area_m2: 2e-5,
                discharge_coefficient: 0.6,
            },
        ]),
        Restriction::Proportional {
            control: 1,
            valve: crate::valve::ValveParams::default(),
        },
    ];
    for (n, r) in cases.iter().enumerate() {
        r.validate("case").unwrap();
        let mut a = Vec::new();
        let e = build(r, "case", rho, area, std::slice::from_ref(&map), &mut a).unwrap();
        let mut act = act();
        if let Some(Actuator::Proportional { .. }) = a.first() {
            act[0] = 0.6;
        }
        for &q in &[-3e-4, -2e-5, -1e-7, 0.0, 3e-8, 1e-5, 2.5e-4] {
            let (dp, s) = e.drop(q, &act);
            let (back, ds) = e.flow(dp, &act);
            assert!(
                (back - q).abs() <= 1e-9 * q.abs() + 1e-14,
                "case {n}: q {q} -> dp {dp} -> q {back}"
            );
            // slopes reciprocal, and equal to a finite difference
            if q != 0.0 {
                assert!((s * ds - 1.0).abs() < 1e-6, "case {n} at {q}: {s} {ds}");
                let h = 1e-6 * q.abs();
                let fd = (e.drop(q + h, &act).0 - e.drop(q - h, &act).0) / (2.0 * h);
                assert!(
                    (fd - s).abs() <= 1e-4 * s.abs() + 1e-3,
                    "case {n} at {q}: {fd} {s}"
                );
            }
        }
    }
}

#[test]
fn the_orifice_law_is_bernoulli() {
    // Q = C_d a sqrt(2 dp / rho)
    let (cd, a, rho, dp) = (0.62, 2e-6, 870.0, 3e6);
    let (q, _) = orifice_flow(orifice_k(rho, cd, a), 0.0, dp);
    assert!((q - cd * a * (2.0 * dp / rho).sqrt()).abs() < 1e-15);
}

#[test]
fn blocking_follows_series_and_parallel() {
    let map = crate::io::embedded_valve_map();
    let shut = Restriction::ShutOff {
        control: 2,
        pull_in_a: 0.5,
    };
    let orifice = Restriction::Orifice {
        area_m2: 3e-6,
        discharge_coefficient: 0.7,
        laminar_pa_s_m3: 0.0,
    };
    let mut a = Vec::new();
    let s = build(
        &Restriction::Series(vec![shut.clone(), orifice.clone()]),
        "s",
        870.0,
        8e-4,
        std::slice::from_ref(&map),
        &mut a,
    )
    .unwrap();
    let p = build(
        &Restriction::Parallel(vec![shut, orifice]),
        "p",
        870.0,
        8e-4,
        std::slice::from_ref(&map),
        &mut a,
    )
    .unwrap();
    let closed = [a[0].settled(1.0), a[1].settled(1.0)];
    let open = [a[0].settled(0.0), a[1].settled(0.0)];
    assert!(s.blocked(&closed) && !s.blocked(&open));
    assert!(!p.blocked(&closed) && !p.blocked(&open));
}

/// A flow far below the elements' resolution (a strut at rest: 1e-20 m3/s after a step's
/// rounding) keeps its relative precision through a pack and its inverse. The 4S4's stiff
/// branch with its bypass shut (handling mode: the seal in series with the pack alone) is
/// linear there, `dp = (p_s / Q_s + dp_1 / Q_1) Q`. A pack read from its segment's far node gave
/// a third of that drop at 3.4e-20 m3/s, and the parallel inverse a slope that was not a number,
/// which stopped the full vehicle's first step (the successor study's 4S4 in handling mode).
#[test]
fn a_tiny_flow_keeps_its_precision_through_a_pack() {
    let map = crate::io::embedded_valve_map();
    let cyl = crate::strut::CylinderParams::default();
    let section = crate::strut::circuit::params::CircuitSection::default();
    let branches = crate::strut::circuit::preset::four_s_four_branches(
        &cyl,
        [crate::accumulator::AccumulatorParams::default(); 2],
        &section,
    );
    let area = std::f64::consts::PI * cyl.piston_diameter_m.powi(2) / 4.0;
    let stiff = &branches[0].path;
    let Restriction::Series(parts) = stiff else {
        panic!("the stiff branch is a series: {stiff:?}")
    };
    let (
        Restriction::Seal {
            breakaway_pa,
            smoothing_m3_s,
        },
        Restriction::Parallel(bypassed),
    ) = (&parts[0], &parts[1])
    else {
        panic!("a seal, then the bypassed pack: {parts:?}")
    };
    let Restriction::Pack { flow_m3_s, drop_pa } = &bypassed[0] else {
        panic!("the pack first: {bypassed:?}")
    };
    let k = flow_m3_s.iter().position(|&q| q > 0.0).unwrap();
    let slope = breakaway_pa / smoothing_m3_s + drop_pa[k] / flow_m3_s[k];
    let mut a = Vec::new();
    let e = build(
        stiff,
        "stiff",
        870.0,
        area,
        std::slice::from_ref(&map),
        &mut a,
    )
    .unwrap();
    // every actuator at 0: the bypass's solenoid shut
    let shut = [0.0; MAX_ACTUATORS];
    for &q in &[
        3.3679347742174577e-20,
        -3.3679347742174577e-20,
        1e-25,
        -7e-18,
        2e-15,
    ] {
        let (dp, s) = e.drop(q, &shut);
        assert!(
            (dp - slope * q).abs() <= 1e-9 * (slope * q).abs(),
            "drop at {q:e}: {dp:e}, linear {:e}",
            slope * q
        );
        assert!(
            (s - slope).abs() <= 1e-9 * slope,
            "slope at {q:e}: {s:e}, {slope:e}"
        );
        // the series' inverse stops at a drop residual of 1e-6 Pa
        let (back, _) = e.flow(dp, &shut);
        assert!(
            (back - q).abs() <= 1e-9 * q.abs() + 1e-6 / slope,
            "flow back at {q:e}: {back:e}"
        );
        // the bypass alone (the pack's inverse through the parallel): a finite slope
        let (dpp, sp) = Element::Parallel(match &e {
            Element::Series(v) => match &v[1] {
                Element::Parallel(p) => p.clone(),
                other => panic!("{other:?}"),
            },
            other => panic!("{other:?}"),
        })
        .drop(q, &shut);
        let pack = drop_pa[k] / flow_m3_s[k];
        assert!(
            (dpp - pack * q).abs() <= 1e-9 * (pack * q).abs() && (sp - pack).abs() <= 1e-9 * pack,
            "bypass at {q:e}: {dpp:e} {sp:e}"
        );
    }
}

/// Every preset branch at rest (flows of 1e-25 to 1e-15 m3/s, each actuator shut and open):
/// a finite, positive slope, and a drop proportional to the flow by it (each law is linear
/// there: a pack, a seal, an orifice's laminar part), to the 1e-20 m3/s to which a parallel's
/// inverse matches its flows.
#[test]
fn every_preset_branch_is_linear_and_finite_at_rest() {
    let map = crate::io::embedded_valve_map();
    let cyl = crate::strut::CylinderParams::default();
    let area = std::f64::consts::PI * cyl.piston_diameter_m.powi(2) / 4.0;
    let acc = crate::accumulator::AccumulatorParams::default();
    let mut branches = crate::strut::circuit::preset::four_s_four_branches(
        &cyl,
        [acc; 2],
        &crate::strut::circuit::params::CircuitSection::default(),
    );
    branches.push(crate::strut::circuit::preset::passive_branch(
        &cyl,
        acc,
        &crate::strut::circuit::preset::passive_section(),
    ));
    for b in &branches {
        let mut a = Vec::new();
        let e = build(
            &b.path,
            &b.name,
            870.0,
            area,
            std::slice::from_ref(&map),
            &mut a,
        )
        .unwrap();
        for y in [0.0, 1.0] {
            let act = [y; MAX_ACTUATORS];
            if e.blocked(&act) {
                continue;
            }
            for &q in &[1e-25, -3.4e-20, 7e-18, -2e-15] {
                let (dp, s) = e.drop(q, &act);
                assert!(
                    dp.is_finite() && s.is_finite() && s > 0.0,
                    "{} at {y}: {q:e} -> {dp:e}, slope {s:e}",
                    b.name
                );
                // a parallel's inverse matches its flows to 1e-20 m3/s
                assert!(
                    (dp - s * q).abs() <= 1e-6 * (s * q).abs() + s * 1e-20,
                    "{} at {y}: {q:e} -> {dp:e}, linear {:e}",
                    b.name,
                    s * q
                );
            }
        }
    }
}

#[test]
fn a_parallel_inverse_at_an_unresolvable_zero_drop_ends_within_its_tolerance() {
    // flows that jump across zero drop by more than the 1e-20 m3/s residual (a flow below the
    // elements' resolution): the root is the jump, found to the inverse's absolute 1e-12 Pa
    // well within its evaluation limit (with a relative tolerance alone it bisects toward zero
    // until the limit, 200 evaluations)
    let jump = |dp: f64| (if dp > 0.0 { 1e-18 } else { -1e-18 }, 0.0);
    let r = increasing_root(jump, 0.7, DROP_SCALE, PARALLEL_INVERSE)
        .expect("the jump is a root within the tolerance");
    assert!(r.x.abs() <= 1e-12, "root {} Pa", r.x);
    assert!(r.evaluations < 80, "{} evaluations", r.evaluations);
    // the same for a series' inverse, the flow at which a drop jumps across zero
    let jump = |q: f64| (if q > 0.0 { 1e-3 } else { -1e-3 }, 0.0);
    let r = increasing_root(jump, 3e-6, FLOW_SCALE, SERIES_INVERSE).expect("a root");
    assert!(r.x.abs() <= 1e-24, "root {} m3/s", r.x);
    assert!(r.evaluations < 80, "{} evaluations", r.evaluations);
}
