//! The ISO 2631-1 `W_k` weighting against the standard's table (values from
//! `../shared/paper/NOTES.md`, the standard's Table 3 divided by 1000), for the analogue
//! weighting and the digital filter at 1 kHz and 500 Hz, and a filtered sine.

use hydrostrut_vehicle::weighting::{wk_gain, WkFilter};

const TABLE: [(f64, f64); 11] = [
    (0.5, 0.418),
    (1.0, 0.482),
    (2.0, 0.531),
    (4.0, 0.967),
    (5.0, 1.039),
    (6.3, 1.054),
    (8.0, 1.036),
    (10.0, 0.988),
    (16.0, 0.768),
    (31.5, 0.405),
    (80.0, 0.132),
];

#[test]
fn the_weighting_matches_the_standards_table() {
    for (f, v) in TABLE {
        let a = wk_gain(f);
        assert!((a / v - 1.0).abs() < 0.02, "analogue {f} Hz: {a} vs {v}");
        // at 500 Hz the 100 Hz band limit is too near the Nyquist frequency for 80 Hz (5 %)
        for dt in [1e-3, 2e-3].into_iter().filter(|dt| f < 0.1 / dt) {
            let d = WkFilter::new(dt).gain(f);
            assert!(
                (d / v - 1.0).abs() < 0.02,
                "digital dt {dt} s, {f} Hz: {d} vs {v}"
            );
        }
    }
}

#[test]
fn a_filtered_sine_has_the_weighted_amplitude() {
    for (f, v) in [(1.0, 0.482), (5.0, 1.039), (16.0, 0.768)] {
        let dt = 1e-3;
        let mut w = WkFilter::new(dt);
        let n = (20.0 / dt) as usize;
        let y: Vec<f64> = (0..n)
            .map(|k| w.step((std::f64::consts::TAU * f * k as f64 * dt).sin()))
            .collect();
        // the last 10 s, after the 0.4 Hz high pass has settled: RMS of a sine = amplitude / sqrt 2
        let tail = &y[n / 2..];
        let rms = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt();
        let amplitude = rms * std::f64::consts::SQRT_2;
        assert!(
            (amplitude / v - 1.0).abs() < 0.02,
            "{f} Hz: {amplitude} vs {v}"
        );
    }
}
