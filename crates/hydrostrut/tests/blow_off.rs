//! The blow-off valve in the strut: it caps the drop of a hard valve at high velocity, leaves
//! the drop below its cracking pressure untouched, and both layouts keep their oil and their
//! flow-split equilibrium.

use hydrostrut::config::StrutConfig;
use hydrostrut::strut::{StrutInput, StrutModel};

fn run(cfg: &StrutConfig, amplitude: f64, f: f64) -> Vec<hydrostrut::strut::StepOutput> {
    let strut = cfg.build(std::path::Path::new(".")).unwrap();
    let w = std::f64::consts::TAU * f;
    let dt = 1e-4;
    let i2 = if strut.accumulators() == 2 {
        strut.valve(1).physical_current(0.9)
    } else {
        0.0
    };
    let input = |t: f64| StrutInput {
        displacement_m: -amplitude * (w * t).sin(),
        velocity_m_s: -amplitude * w * (w * t).cos(),
        current_1_a: 0.9,
        current_2_a: i2,
    };
    let (mut s, o) = strut.start(0.0, &input(0.0)).unwrap();
    let mut out = vec![o];
    for k in 1..=((1.0 / f) / dt) as usize {
        out.push(strut.step(&mut s, dt, &input(k as f64 * dt)).unwrap());
    }
    out
}

#[test]
fn the_blow_off_valve_caps_the_drop_of_a_hard_valve() {
    let (pc, g) = (1e6, 1e-9);
    for base in [StrutConfig::test_layout(), StrutConfig::full_layout()] {
        let mut with = base.clone();
        with.valve_1.blow_off_pressure_pa = pc;
        with.valve_1.blow_off_gain_m3_s_pa = g;
        if let Some(v) = with.valve_2.as_mut() {
            v.blow_off_pressure_pa = pc;
            v.blow_off_gain_m3_s_pa = g;
        }
        // at 0.9 A far above the cracking pressure without the valve: 30 mm at 2 Hz (0.38 m/s)
        // for one valve, at 4 Hz when two share the flow
        let f = if base.valve_2.is_some() { 4.0 } else { 2.0 };
        let (a, b) = (run(&base, 0.03, f), run(&with, 0.03, f));
        let area = with.build(std::path::Path::new(".")).unwrap().area_m2();
        let peak = |o: &[hydrostrut::strut::StepOutput]| {
            o.iter().map(|x| x.dp_valve_1_pa.abs()).fold(0.0, f64::max)
        };
        let (pa, pb) = (peak(&a), peak(&b));
        println!(
            "{:?}: peak drop {pa:.0} Pa without, {pb:.0} Pa with the blow-off valve",
            base.layout
        );
        assert!(
            pa > 2.0 * pc,
            "the valve alone exceeds the cracking pressure well: {pa}"
        );
        for o in &b {
            let q_total = area * o.velocity_m_s.abs();
            assert!(
                o.dp_valve_1_pa.abs() <= pc + q_total / g + 1.0,
                "{} Pa at {} m/s",
                o.dp_valve_1_pa,
                o.velocity_m_s
            );
        }
        assert!(pb < 0.6 * pa);
        // below the cracking pressure the drop is the valve's own
        for (x, y) in a.iter().zip(&b) {
            if x.dp_valve_1_pa.abs() < 0.9 * pc
                && x.dp_valve_2_pa.abs() < 0.9 * pc
                && x.time_s < 0.02
            {
                assert_eq!(x.dp_valve_1_pa, y.dp_valve_1_pa);
            }
        }
        // the oil still goes where it must, the split stays in equilibrium
        let last = b.last().unwrap();
        let received = last.oil_received_1_m3 + last.oil_received_2_m3 + last.oil_stored_m3;
        assert!(
            (received - last.oil_displaced_m3).abs() < 1e-12 + 1e-9 * last.oil_displaced_m3.abs()
        );
        assert!(
            b.iter().all(|o| o.equilibrium_error_pa < 1.0),
            "split equilibrium"
        );
    }
}
