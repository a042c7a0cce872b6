//! The quarter car at the hardest characterised current: near lock-up the valve's slope
//! `A^2 dp/dQ` reaches 3e5-1.3e6 N s/m, far beyond what an explicit coupling holds at 1 ms on
//! the 81 kg reduced mass (about 1.6e5 N s/m). With the valve's force inside the implicit
//! solve the default 1 ms step agrees with a 0.25 ms run. Before, the force alternated from
//! step to step (-22, -6, -41 kN), W_k was 1.4 % off with an energy gap of -4.3e-3 (soft
//! spring), and accumulator 1 alone stopped at 0.29 s with a numerical "cavitation".

mod common;

use hydrostrut_vehicle::config::VehicleConfig;
use hydrostrut_vehicle::control::SpringState;
use hydrostrut_vehicle::run::{run, RunOptions, Summary};

/// A passive run at 1.2 A on class D, with the largest step-to-step reversal of the strut
/// force's change seen (N): `min(|dF_k|, |dF_k+1|)` where the two changes have opposite signs.
fn drive(spring: SpringState, speed_m_s: f64, dt: f64) -> (Summary, f64) {
    let mut vehicle = VehicleConfig::default();
    vehicle.controller.spring_state = spring;
    vehicle.controller.low_current_a = 1.2;
    vehicle.controller.high_current_a = 1.2;
    let duration = 20.0;
    let car = common::car(&vehicle, dt);
    let road = common::iso_road('D', speed_m_s, duration, 3);
    let opt = RunOptions {
        duration_s: duration,
        settle_s: vehicle.run.settle_s,
        metrics_from_s: 0.0,
    };
    let mut forces = Vec::new();
    let s = run(
        &car,
        |t| road.at(t),
        vehicle.controller,
        None,
        opt,
        |r| {
            forces.push(r.out.element.force_n);
            true
        },
    )
    .unwrap_or_else(|e| panic!("{spring:?} at {dt} s: {e}"));
    // a chatter: the force's change reverses sign every step with a large amplitude
    let mut chatter: f64 = 0.0;
    for w in forces.windows(3) {
        let (a, b) = (w[1] - w[0], w[2] - w[1]);
        if a * b < 0.0 {
            chatter = chatter.max(a.abs().min(b.abs()));
        }
    }
    (s, chatter)
}

fn check(spring: SpringState, speed_kmh: f64) {
    let v = speed_kmh / 3.6;
    let (coarse, chatter) = drive(spring, v, 1e-3);
    let (fine, chatter_fine) = drive(spring, v, 2.5e-4);
    let (a, b) = (coarse.metrics, fine.metrics);
    let wk = (a.weighted_rms_m_s2 - b.weighted_rms_m_s2).abs() / b.weighted_rms_m_s2;
    let diss = (a.strut_dissipated_j - b.strut_dissipated_j).abs() / b.strut_dissipated_j;
    let gap = coarse.energy.relative_gap();
    println!(
        "{spring:?} 1.2 A class D {speed_kmh} km/h: W_k {:.4} / {:.4} m/s2 ({wk:.2e}), strut \
         dissipation {:.1} / {:.1} J ({diss:.2e}), energy gap {gap:.2e}, step-to-step \
         reversal {chatter:.0} N at 1 ms, {chatter_fine:.0} N at 0.25 ms",
        a.weighted_rms_m_s2, b.weighted_rms_m_s2, a.strut_dissipated_j, b.strut_dissipated_j
    );
    assert!(wk < 0.01, "W_k RMS {wk:e} off the 0.25 ms run");
    assert!(
        diss < 0.02,
        "strut dissipation {diss:e} off the 0.25 ms run"
    );
    assert!(gap.abs() < 1e-3, "energy gap {gap:e}");
    // the force may reverse its change at a velocity reversal, but not by kilonewtons
    assert!(chatter < 1500.0, "the strut force chatters by {chatter} N");
}

#[test]
fn soft_spring_at_1_2_a_on_class_d_at_72_kmh_agrees_with_a_quarter_of_the_step() {
    check(SpringState::Both, 72.0);
}

#[test]
fn accumulator_1_alone_at_1_2_a_on_class_d_at_50_kmh_runs_and_agrees() {
    check(SpringState::Accumulator1, 50.0);
}

#[test]
fn blow_off_on_both_valves_runs_through_on_class_d_under_skyhook_on_off() {
    // before: "flow split ... did not converge in 80 iterations" at 18.48 s (3 MPa) and
    // 36.35 s (2 MPa): the explicit valve force made the strut's velocity and displacement
    // disagree from step to step
    use hydrostrut_vehicle::control::ControllerKind;
    for p in [2e6, 3e6] {
        let mut vehicle = VehicleConfig::default();
        vehicle.controller.kind = ControllerKind::SkyhookOnOff;
        let car = common::car_with(&vehicle, 1e-3, |c| {
            c.valve_1.blow_off_pressure_pa = p;
            if let Some(v) = c.valve_2.as_mut() {
                v.blow_off_pressure_pa = p;
            }
        });
        let duration = 40.0;
        let road = common::iso_road('D', 50.0 / 3.6, duration, 1);
        let opt = RunOptions {
            duration_s: duration,
            settle_s: vehicle.run.settle_s,
            metrics_from_s: 0.0,
        };
        let s = run(
            &car,
            |t| road.at(t),
            vehicle.controller,
            None,
            opt,
            |_| true,
        )
        .unwrap_or_else(|e| panic!("blow-off at {p} Pa: {e}"));
        println!(
            "blow-off {p} Pa: W_k {:.3} m/s2, gap {:.2e}",
            s.metrics.weighted_rms_m_s2,
            s.energy.relative_gap()
        );
        assert!(s.energy.relative_gap().abs() < 1e-3);
    }
}
