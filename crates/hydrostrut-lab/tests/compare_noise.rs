//! `compare` on a recording whose displacement carries 10 um of transducer noise: the velocity
//! by central differences is 7 mm/s noisy and flips the friction near the reversals, the
//! Savitzky-Golay filter recovers the model's own force.

use hydrostrut::config::StrutConfig;
use hydrostrut::input::road::SplitMix64;
use hydrostrut::input::{signal, VelocityFilter};
use hydrostrut::simulate::simulate_collect;
use hydrostrut_lab::compare::{compare, VelocitySource};
use std::path::Path;

#[test]
fn a_filtered_velocity_recovers_the_force_of_a_noisy_displacement() {
    let strut = StrutConfig::test_layout().build(Path::new(".")).unwrap();
    // the model's own run is the "measurement": 1.5 Hz, 40 mm, 0.6 A, 1 kHz
    let s = signal::sine(0.04, 1.5, 2.0, 1e-3, 0.6, None).unwrap();
    let rows = simulate_collect(&strut, &s).unwrap();
    let mut rng = SplitMix64::new(11);
    let mut gauss = || (0..12).map(|_| rng.next_f64()).sum::<f64>() - 6.0; // unit variance
    let mut with_velocity =
        String::from("time_s,displacement_m,velocity_m_s,current_1_a,force_n\n");
    let mut noisy = String::from("time_s,displacement_m,current_1_a,force_n\n");
    for o in &rows {
        with_velocity.push_str(&format!(
            "{},{},{},{},{}\n",
            o.time_s, o.displacement_m, o.velocity_m_s, o.current_cmd_1_a, o.force_n
        ));
        noisy.push_str(&format!(
            "{},{},{},{}\n",
            o.time_s,
            o.displacement_m + 10e-6 * gauss(),
            o.current_cmd_1_a,
            o.force_n
        ));
    }
    let force_rms = |c: &hydrostrut_lab::compare::Comparison| {
        c.metrics.iter().find(|m| m.name == "force_n").unwrap().rms
    };
    // the recorded velocity: the model reproduces itself
    let exact = compare(&strut, &with_velocity, "exact.csv", None).unwrap();
    assert_eq!(exact.velocity, VelocitySource::Recorded);
    assert!(force_rms(&exact) < 1e-6, "{}", force_rms(&exact));
    // central differences of the noisy displacement: friction and damping flip
    let raw = compare(&strut, &noisy, "noisy.csv", None).unwrap();
    assert_eq!(raw.velocity, VelocitySource::CentralDifferences);
    // the filter: within a few newtons over a force range of some kN
    let f = VelocityFilter::new(51, 3).unwrap();
    let filtered = compare(&strut, &noisy, "noisy.csv", Some(f)).unwrap();
    assert_eq!(filtered.velocity, VelocitySource::Filtered(f));
    let (r, fl) = (force_rms(&raw), force_rms(&filtered));
    eprintln!("force RMS error: central differences {r:.1} N, Savitzky-Golay (51, 3) {fl:.1} N");
    assert!(r > 10.0, "{r}");
    assert!(fl < 5.0 && fl < r / 5.0, "{fl} vs {r}");
    // the filter applies also when the recording gives a velocity (which is then not used)
    let refit = compare(&strut, &with_velocity, "exact.csv", Some(f)).unwrap();
    assert_eq!(refit.velocity, VelocitySource::Filtered(f));
    // a window longer than the recording is an error that says so
    let e = compare(
        &strut,
        &noisy,
        "noisy.csv",
        Some(VelocityFilter::new(9999, 3).unwrap()),
    )
    .unwrap_err();
    assert!(e.to_string().contains("fewer than the window"), "{e}");
}
