//! Tests of the instance state machine, without the C boundary.
use super::*;
use hydrostrut::strut::StrutModel;

fn vr(i: &Instance, name: &str) -> u32 {
    i.variables.iter().find(|v| v.name == name).unwrap().vr
}

#[test]
fn the_state_machine_runs_and_refuses_calls_out_of_order() {
    let mut i = Instance::new(StrutConfig::full_layout(), PathBuf::from("."));
    assert!(i.do_step(0.0, 1e-3).is_err());
    assert!(i.exit_initialization().is_err());
    i.setup_experiment(0.0).unwrap();
    i.set_real(vr(&i, "accumulator_2.charge_pressure_pa"), 4e6)
        .unwrap();
    i.enter_initialization().unwrap();
    i.exit_initialization().unwrap();
    assert_eq!(i.phase(), Phase::Stepping);
    // the parameter reached the model: accumulator 2 at rest at its charge
    let p2 = i.get_real(vr(&i, "p_gas_2_pa")).unwrap();
    assert!((p2 / 4e6 - 1.0).abs() < 0.02, "{p2}");
    assert!(i
        .set_real(vr(&i, "accumulator_2.charge_pressure_pa"), 5e6)
        .is_err());
    assert!(i.set_real(vr(&i, "force_n"), 1.0).is_err());
    i.set_real(vr(&i, "displacement_m"), -1e-4).unwrap();
    i.set_real(vr(&i, "velocity_m_s"), -0.1).unwrap();
    let saved = i.save();
    i.do_step(0.0, 1e-3).unwrap();
    let f1 = i.get_real(vr(&i, "force_n")).unwrap();
    assert!(i.do_step(0.0, 1e-3).is_err(), "time mismatch is refused");
    i.restore(&saved).unwrap();
    i.do_step(0.0, 1e-3).unwrap();
    assert_eq!(i.get_real(vr(&i, "force_n")).unwrap(), f1);
    i.reset();
    assert_eq!(i.phase(), Phase::Instantiated);
}

#[test]
fn a_step_error_fails_the_instance() {
    let mut i = Instance::new(StrutConfig::test_layout(), PathBuf::from("."));
    i.enter_initialization().unwrap();
    i.exit_initialization().unwrap();
    i.set_real(vr(&i, "current_1_a"), 9.0).unwrap();
    assert!(i.do_step(0.0, 1e-3).unwrap_err().contains("current"));
    assert_eq!(i.phase(), Phase::Failed);
    assert!(i.set_real(vr(&i, "current_1_a"), 0.0).is_err());
}

#[test]
fn an_invalid_parameter_is_named_at_initialisation() {
    let mut i = Instance::new(StrutConfig::test_layout(), PathBuf::from("."));
    i.set_real(vr(&i, "oil.bulk_modulus_pa"), -1.0).unwrap();
    i.enter_initialization().unwrap();
    let e = i.exit_initialization().unwrap_err();
    assert!(e.contains("oil.bulk_modulus_pa"), "{e}");
}

/// Drives an instance in a standard master's order (inputs at t_k, then doStep(t_k, h)) on a
/// 1 Hz, 40 mm sine at 0.6 A, optionally sending the exact input derivatives, and returns
/// the largest force deviation from the strut stepped with the exact inputs at t_k + h,
/// relative to the force range.
fn standard_order_deviation(config: StrutConfig, with_derivatives: bool) -> f64 {
    let w = std::f64::consts::TAU;
    let a = 0.04;
    let at = |t: f64| (-a * (w * t).sin(), -a * w * (w * t).cos());
    let (i1, i2) = (0.6, 1.5 - 0.6);
    let mut inst = Instance::new(config.clone(), PathBuf::from("."));
    let names = [
        "displacement_m",
        "velocity_m_s",
        "current_1_a",
        "current_2_a",
    ];
    // a single-layout FMU has no valve 2 input
    let vrs: Vec<Option<u32>> = names
        .iter()
        .map(|n| inst.variables.iter().find(|v| v.name == *n).map(|v| v.vr))
        .collect();
    let force = vr(&inst, "force_n");
    let set = |inst: &mut Instance, t: f64| {
        let (x, v) = at(t);
        for (r, value) in vrs.iter().zip([x, v, i1, i2]) {
            if let Some(r) = r {
                inst.set_real(*r, value).unwrap();
            }
        }
        if with_derivatives {
            let acc = a * w * w * (w * t).sin();
            let jerk = a * w * w * w * (w * t).cos();
            let (x_vr, v_vr) = (vrs[0].unwrap(), vrs[1].unwrap());
            inst.set_input_derivative(x_vr, 1, v).unwrap();
            inst.set_input_derivative(x_vr, 2, acc).unwrap();
            inst.set_input_derivative(v_vr, 1, acc).unwrap();
            inst.set_input_derivative(v_vr, 2, jerk).unwrap();
        }
    };
    inst.setup_experiment(0.0).unwrap();
    inst.enter_initialization().unwrap();
    set(&mut inst, 0.0);
    let initial = inst.get_real(force).unwrap();
    inst.exit_initialization().unwrap();
    assert_eq!(
        inst.get_real(force).unwrap(),
        initial,
        "initialisation output"
    );
    let strut = config.build(std::path::Path::new(".")).unwrap();
    let exact = |t: f64| {
        let (x, v) = at(t);
        StrutInput {
            displacement_m: x,
            velocity_m_s: v,
            current_1_a: i1,
            current_2_a: i2,
        }
    };
    let (mut state, _) = strut.start(0.0, &exact(0.0)).unwrap();
    let h = 1e-3;
    let (mut worst, mut lo, mut hi) = (0.0f64, f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..1000 {
        let t = k as f64 * h;
        set(&mut inst, t);
        inst.do_step(t, h).unwrap();
        let want = strut.step(&mut state, h, &exact(t + h)).unwrap().force_n;
        let got = inst.get_real(force).unwrap();
        worst = worst.max((got - want).abs());
        lo = lo.min(want);
        hi = hi.max(want);
    }
    worst / (hi - lo)
}

#[test]
fn a_standard_master_gets_the_force_at_the_end_of_the_step() {
    for config in [StrutConfig::test_layout(), StrutConfig::full_layout()] {
        let extrapolated = standard_order_deviation(config.clone(), false);
        assert!(extrapolated < 1e-4, "extrapolated inputs: {extrapolated:e}");
        let carried = standard_order_deviation(config.clone(), true);
        assert!(carried < 1e-5, "the master's derivatives: {carried:e}");
        eprintln!(
            "{:?}: force deviation / range {extrapolated:.1e} extrapolated, {carried:.1e} with the master's derivatives",
            config.layout
        );
    }
}

#[test]
fn outputs_are_defined_from_initialisation_on() {
    let mut i = Instance::new(StrutConfig::test_layout(), PathBuf::from("."));
    let force = vr(&i, "force_n");
    assert!(
        i.get_real(force).is_err(),
        "no outputs before initialisation"
    );
    i.enter_initialization().unwrap();
    let at_rest = i.get_real(force).unwrap();
    assert!(at_rest < -5000.0, "{at_rest}");
    // the equilibrium follows the inputs set in initialisation mode
    i.set_real(vr(&i, "displacement_m"), -0.02).unwrap();
    assert!(i.get_real(force).unwrap() < at_rest);
    assert!(i.set_input_derivative(force, 1, 0.0).is_err());
    assert!(i
        .set_input_derivative(vr(&i, "velocity_m_s"), 3, 0.0)
        .is_err());
}

#[test]
fn whole_number_parameters_are_integer_variables() {
    let mut i = Instance::new(StrutConfig::full_layout(), PathBuf::from("."));
    let n = vr(&i, "flow_split.paper_max_evaluations");
    assert_eq!(i.get_integer(n).unwrap(), 500);
    assert!(i.get_real(n).unwrap_err().contains("fmi2GetInteger"));
    assert!(i.set_real(n, 7.0).unwrap_err().contains("fmi2SetInteger"));
    assert!(i
        .get_integer(vr(&i, "force_n"))
        .unwrap_err()
        .contains("Real"));
    i.set_integer(n, 7).unwrap();
    assert_eq!(i.get_integer(n).unwrap(), 7);
    // the table's bound applies: no evaluations at all is refused, naming the parameter
    i.set_integer(n, 0).unwrap();
    i.enter_initialization().unwrap();
    let e = i.exit_initialization().unwrap_err();
    assert!(e.contains("flow_split.paper_max_evaluations"), "{e}");
}

#[test]
fn a_bad_input_is_named_and_a_failed_instance_asks_for_a_reset() {
    let mut i = Instance::new(StrutConfig::full_layout(), PathBuf::from("."));
    i.setup_experiment(0.0).unwrap();
    i.enter_initialization().unwrap();
    i.exit_initialization().unwrap();
    // a NaN velocity is the velocity's fault, not the displacement's it is carried into
    i.set_real(vr(&i, "velocity_m_s"), f64::NAN).unwrap();
    let e = i.do_step(0.0, 1e-3).unwrap_err();
    assert!(e.contains("`velocity_m_s`") && e.contains("NaN"), "{e}");
    // a step the model refuses fails the instance; then it says what to do
    i.set_real(vr(&i, "velocity_m_s"), 0.0).unwrap();
    i.set_real(vr(&i, "current_1_a"), 7.0).unwrap();
    assert!(i.do_step(0.0, 1e-3).is_err());
    assert_eq!(i.phase(), Phase::Failed);
    let e = i.do_step(0.0, 1e-3).unwrap_err();
    assert!(e.contains("has failed") && e.contains("fmi2Reset"), "{e}");
}

#[test]
fn every_value_of_a_set_call_is_checked_before_any_is_set() {
    let i = Instance::new(StrutConfig::full_layout(), PathBuf::from("."));
    let (x, f) = (vr(&i, "displacement_m"), vr(&i, "force_n"));
    // the first value could be set, the second cannot: check_set refuses the call whole
    assert!(i.check_set(x, false).is_ok());
    assert!(i.check_set(f, false).is_err());
    assert!(i
        .check_set(vr(&i, "flow_split.paper_max_evaluations"), false)
        .is_err());
    assert!(i
        .check_set(vr(&i, "flow_split.paper_max_evaluations"), true)
        .is_ok());
    assert!(i.check_set(99_999, false).is_err());
}
