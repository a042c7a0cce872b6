//! The accumulator's energy equation against thermodynamic facts: the reference isentrope
//! (CoolProp), the isothermal limit, a closed adiabatic cycle, and second-order convergence.

mod harness;
use hydrostrut::accumulator::{Accumulator, AccumulatorParams, GasMassModel, GasState};

const AREA: f64 = std::f64::consts::PI * 0.016 * 0.016;

fn accumulator(p0: f64, v0: f64, tau: f64) -> Accumulator {
    Accumulator::new(AccumulatorParams {
        charge_pressure_pa: p0,
        charge_volume_m3: v0,
        thermal_time_constant_s: tau,
        ambient_temperature_k: 293.15,
        gas_mass_model: GasMassModel::RealGas,
    })
    .unwrap()
}

/// Compresses at constant speed `speed` (m/s) with step `dt` until `p_end`, returning the states.
fn compress(acc: &Accumulator, v0: f64, speed: f64, dt: f64, p_end: f64) -> Vec<GasState> {
    let mut s = acc.equilibrium(v0, 0.0, 0.0).unwrap();
    let mut out = vec![s];
    let mut k = 0;
    while s.pressure_pa < p_end {
        k += 1;
        let x = -speed * dt * k as f64;
        s = acc.advance(&s, dt, v0 + AREA * x, 0.0, 0.0).unwrap();
        out.push(s);
    }
    out
}

/// The remaining deviation from the reference isentrope (`tests/accuracy.rs`) is the equation
/// of state's, not the integrator's: 100 times smaller steps give the same temperature at the
/// same volume.
#[test]
fn adiabatic_compression_does_not_depend_on_the_step() {
    for p0 in [7.0e6, 3.65e6] {
        let acc = accumulator(p0, 0.16e-3, f64::INFINITY);
        let states = compress(&acc, 0.16e-3, 1.0, 1e-3, 35e6);
        assert!(states.last().unwrap().pressure_pa >= 35e6);
        let fine = compress(&acc, 0.16e-3, 1.0, 1e-5, 35e6);
        for (k, s) in states
            .iter()
            .enumerate()
            .skip(1)
            .filter(|(k, _)| 100 * k < fine.len())
        {
            let f = fine[100 * k];
            assert!((s.temperature_k - f.temperature_k).abs() < 1e-6, "step {k}");
        }
    }
}

#[test]
fn notes_isentrope_check_points() {
    // NOTES.md: from 293.15 K, 3.65 MPa (42.188 kg/m3), twice the density: 397.09 K,
    // 10.328 MPa; 2.5 times: 439.64 K, 14.670 MPa (reference equation).
    let acc = accumulator(3.65e6, 1e-3, f64::INFINITY);
    let s0 = acc.equilibrium(1e-3, 0.0, 0.0).unwrap();
    assert!((1.0 / s0.specific_volume_m3_kg - 42.188).abs() < 0.2);
    let mut s = s0;
    let n = 200;
    for (factor, t_ref, p_ref) in [(2.0, 397.09, 10.328e6), (2.5, 439.64, 14.670e6)] {
        s = s0;
        for k in 1..=n {
            let vol = 1e-3 * (1.0 + (1.0 / factor - 1.0) * k as f64 / n as f64);
            s = acc.advance(&s, 1e-3, vol, 0.0, 0.0).unwrap();
        }
        assert!(
            (s.temperature_k - t_ref).abs() < 1.5,
            "T {} vs {t_ref}",
            s.temperature_k
        );
        assert!(
            (s.pressure_pa / p_ref - 1.0).abs() < 0.01,
            "P {} vs {p_ref}",
            s.pressure_pa
        );
    }
    let _ = s;
}

#[test]
fn tiny_time_constant_is_isothermal() {
    let acc = accumulator(7e6, 0.16e-3, 1e-9);
    let states = compress(&acc, 0.16e-3, 1.0, 1e-3, 20e6);
    let gas = acc.gas();
    for s in &states {
        assert!(
            (s.temperature_k - 293.15).abs() < 1e-9,
            "T = {}",
            s.temperature_k
        );
        let p = gas.pressure(293.15, s.specific_volume_m3_kg);
        assert!((s.pressure_pa - p).abs() < 1e-6 * p);
    }
}

#[test]
fn closed_adiabatic_cycle_returns_to_its_start_state() {
    let acc = accumulator(7e6, 0.16e-3, f64::INFINITY);
    let kappa = 190e-6 / 1.5e9;
    let start = acc.equilibrium(0.16e-3, kappa, 101325.0).unwrap();
    let mut s = start;
    let n = 1000;
    let mut t_max: f64 = 0.0;
    for k in 1..=n {
        let x = -0.06 * (std::f64::consts::TAU * k as f64 / n as f64).sin().abs();
        s = acc
            .advance(&s, 1e-3, 0.16e-3 + AREA * x, kappa, 101325.0)
            .unwrap();
        t_max = t_max.max(s.temperature_k);
    }
    assert!(t_max > 330.0, "the cycle heats the gas: {t_max}");
    assert!(
        (s.temperature_k - start.temperature_k).abs() < 1e-8,
        "{} vs {}",
        s.temperature_k,
        start.temperature_k
    );
    assert!((s.pressure_pa / start.pressure_pa - 1.0).abs() < 1e-11);
}

#[test]
fn heat_transfer_relaxes_to_ambient_with_the_time_constant() {
    // After a fast compression the gas cools at constant volume as exp(-t / tau).
    let tau = 2.0;
    let acc = accumulator(7e6, 0.16e-3, tau);
    let states = compress(&acc, 0.16e-3, 2.0, 1e-4, 15e6);
    let hot = *states.last().unwrap();
    let vol = acc.gas_volume_m3(&hot);
    let mut s = hot;
    for _ in 0..2000 {
        s = acc.advance(&s, 1e-3, vol, 0.0, 0.0).unwrap();
    }
    let expect = 293.15 + (hot.temperature_k - 293.15) * (-1.0f64).exp();
    assert!(
        (s.temperature_k - expect).abs() < 1e-9,
        "{} vs {expect}",
        s.temperature_k
    );
}

#[test]
fn integration_is_second_order_in_the_step() {
    // A compression with heat transfer, at three step sizes: errors fall by 4 when dt halves.
    let tau = 0.05;
    let run = |dt: f64| {
        let acc = accumulator(7e6, 0.16e-3, tau);
        let mut s = acc.equilibrium(0.16e-3, 0.0, 0.0).unwrap();
        let n = (0.1 / dt).round() as usize;
        for k in 1..=n {
            let t = k as f64 * dt;
            let x = -0.05 * (std::f64::consts::PI * t / 0.1).sin();
            s = acc.advance(&s, dt, 0.16e-3 + AREA * x, 0.0, 0.0).unwrap();
        }
        s.temperature_k
    };
    let reference = run(1e-5);
    let e1 = (run(2e-3) - reference).abs();
    let e2 = (run(1e-3) - reference).abs();
    let order = (e1 / e2).log2();
    assert!(
        order > 1.8 && order < 2.3,
        "observed order {order} ({e1} K, {e2} K)"
    );
}
