//! The spring fit recovers the charge volume, the oil volume and the thermal time constant of a
//! slow spring test that the model generated with other values (and force noise), within its
//! stated uncertainty and within 1 % (charge volume), 10 % (oil volume), 15 % (time constant).

use hydrostrut::config::StrutConfig;
use hydrostrut::input::road::SplitMix64;
use hydrostrut::input::signal;
use hydrostrut::simulate::simulate_collect;
use hydrostrut_lab::fit::{fit_spring, fit_spring_with, read_recording, SpringParameter};
use std::path::Path;

#[test]
fn spring_parameters_are_recovered() {
    let mut truth = StrutConfig::test_layout();
    truth.accumulator_1.charge_volume_m3 = 0.15e-3;
    truth.oil.volume_m3 = 0.25e-3;
    truth.accumulator_1.thermal_time_constant_s = 5.0;
    let strut = truth.build(Path::new(".")).unwrap();
    // a 5 mm/s triangle over +-40 mm: slow, with heat-transfer hysteresis
    let s = signal::triangle(0.04, 0.005, 1.0, 2e-3, 0.0, None).unwrap();
    let rows = simulate_collect(&strut, &s).unwrap();
    let mut rng = SplitMix64::new(3);
    let mut rec = String::from("time_s,displacement_m,velocity_m_s,current_1_a,force_n\n");
    for o in &rows {
        let n = ((0..4).map(|_| rng.next_f64()).sum::<f64>() - 2.0) * 3f64.sqrt();
        rec.push_str(&format!(
            "{},{},{},{},{}\n",
            o.time_s,
            o.displacement_m,
            o.velocity_m_s,
            o.current_cmd_1_a,
            o.force_n + 5.0 * n
        ));
    }
    let start = StrutConfig::test_layout(); // 0.16 l, 0.19 l, 3 s
    let params = [
        SpringParameter::ChargeVolume,
        SpringParameter::OilVolume,
        SpringParameter::ThermalTimeConstant,
    ];
    let data = hydrostrut::io::load_data(&start, Path::new(".")).unwrap();
    let rec = read_recording(
        &rec,
        "rec.csv",
        &["time_s", "displacement_m", "force_n"],
        &["velocity_m_s"],
    )
    .unwrap();
    let mut reports = Vec::new();
    let fit = fit_spring_with(&start, &data, &rec, &params, |k, rms| {
        reports.push((k, rms))
    })
    .unwrap();
    // progress: one report per iteration, ending on the fit's own RMS error
    assert_eq!(reports.len(), fit.iterations);
    assert!((reports.last().unwrap().1 / fit.rms_n - 1.0).abs() < 1e-9);
    assert!(reports.windows(2).all(|w| w[1].1 <= w[0].1), "{reports:?}");
    let expect = [(0.15e-3, 0.01), (0.25e-3, 0.10), (5.0, 0.15)];
    for (f, (v, tol)) in fit.parameters.iter().zip(expect) {
        assert!(
            (f.value / v - 1.0).abs() < tol,
            "{:?}: {} vs {v}",
            f.parameter,
            f.value
        );
        assert!(
            (f.value - v).abs() < 5.0 * f.sigma + 1e-3 * v,
            "{:?}: {} +- {} vs {v}",
            f.parameter,
            f.value,
            f.sigma
        );
    }
    eprintln!(
        "{:?} rms {} N, {} iterations",
        fit.parameters, fit.rms_n, fit.iterations
    );
    assert!(fit.rms_n < 6.0, "remaining error {} N", fit.rms_n);
    assert!(fit_spring(
        &start,
        &data,
        &rec,
        &[SpringParameter::OilVolume, SpringParameter::BulkModulus]
    )
    .is_err());
}

#[test]
fn a_fit_that_diverges_is_an_error_with_the_reason() {
    // a recording no parameter set can explain: the force scaled by 50
    let truth = StrutConfig::test_layout();
    let strut = truth.build(Path::new(".")).unwrap();
    let s = signal::triangle(0.04, 0.005, 1.0, 2e-3, 0.0, None).unwrap();
    let rows = simulate_collect(&strut, &s).unwrap();
    let mut rec = String::from("time_s,displacement_m,velocity_m_s,current_1_a,force_n\n");
    for o in &rows {
        rec.push_str(&format!(
            "{},{},{},{},{}\n",
            o.time_s,
            o.displacement_m,
            o.velocity_m_s,
            o.current_cmd_1_a,
            50.0 * o.force_n
        ));
    }
    let rec = read_recording(
        &rec,
        "x50.csv",
        &["time_s", "displacement_m", "force_n"],
        &["velocity_m_s"],
    )
    .unwrap();
    let data = hydrostrut::io::load_data(&truth, Path::new(".")).unwrap();
    // the trial parameters run the gas out of volume: an error, not a fitted configuration
    let e = fit_spring(&truth, &data, &rec, &SpringParameter::DEFAULT).unwrap_err();
    eprintln!("x50: {e}");
    // a recording without motion cannot tell the thermal time constant
    let still: String =
        std::iter::once("time_s,displacement_m,velocity_m_s,current_1_a,force_n".to_string())
            .chain((0..500).map(|k| format!("{},0,0,0,{}", k as f64 * 0.01, rows[0].force_n)))
            .collect::<Vec<_>>()
            .join("\n");
    let still = read_recording(
        &still,
        "still.csv",
        &["time_s", "displacement_m", "force_n"],
        &[],
    )
    .unwrap();
    let e = fit_spring(
        &truth,
        &data,
        &still,
        &[SpringParameter::ThermalTimeConstant],
    )
    .unwrap_err();
    let msg = e.to_string();
    eprintln!("still: {msg}");
    assert!(
        msg.contains("diverged") && msg.contains("thermal_time_constant_s"),
        "{msg}"
    );
}
