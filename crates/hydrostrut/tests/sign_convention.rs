//! The sign convention, written once in the README and protected here: compression (negative
//! displacement and velocity) and the force resisting it are negative; extension and the force
//! resisting it are positive (the paper's Section 3).

use hydrostrut::config::StrutConfig;
use hydrostrut::strut::{StrutInput, StrutModel};
use std::path::Path;

#[test]
fn compression_and_the_force_resisting_it_are_negative() {
    let strut = StrutConfig::test_layout().build(Path::new(".")).unwrap();
    let rest = StrutInput::default();
    let (_, at_rest) = strut.start(0.0, &rest).unwrap();
    // the gas spring pushes the rod out: a negative (compressive-resisting) force at rest
    assert!(at_rest.force_n < 0.0 && at_rest.spring_force_n < 0.0);

    // a compressed strut pushes harder
    let (_, compressed) = strut
        .start(
            0.0,
            &StrutInput {
                displacement_m: -0.03,
                ..rest
            },
        )
        .unwrap();
    assert!(compressed.force_n < at_rest.force_n);

    // compressing (v < 0): damping and friction add negative force, the valve drop is positive
    let (mut s, _) = strut
        .start(
            0.0,
            &StrutInput {
                current_1_a: 0.9,
                ..rest
            },
        )
        .unwrap();
    let c = strut
        .step(
            &mut s,
            1e-3,
            &StrutInput {
                displacement_m: -3e-4,
                velocity_m_s: -0.3,
                current_1_a: 0.9,
                current_2_a: 0.0,
            },
        )
        .unwrap();
    assert!(c.damping_force_n < 0.0 && c.friction_n < 0.0 && c.dp_valve_1_pa > 0.0);
    assert!(c.p_strut_pa > c.p_gas_1_pa);

    // extending (v > 0): damping and friction add positive force, the valve drop is negative
    let (mut s, _) = strut
        .start(
            0.0,
            &StrutInput {
                current_1_a: 0.9,
                ..rest
            },
        )
        .unwrap();
    let e = strut
        .step(
            &mut s,
            1e-3,
            &StrutInput {
                displacement_m: 3e-4,
                velocity_m_s: 0.3,
                current_1_a: 0.9,
                current_2_a: 0.0,
            },
        )
        .unwrap();
    assert!(e.damping_force_n > 0.0 && e.friction_n > 0.0 && e.dp_valve_1_pa < 0.0);
    assert!(e.force_n > c.force_n);
}
