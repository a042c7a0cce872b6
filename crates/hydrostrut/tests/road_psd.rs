//! ISO 8608 roads: the generated profile's displacement spectral density (Welch) follows the
//! class line within 1 dB averaged over octave bands from 0.05 to 2 cycles/m, for several classes,
//! waviness and seeds; the time series at a speed keeps the spatial profile.

use hydrostrut::input::road::{class_gd_n0, welch, Road, N0};

fn band_errors_db(road: &Road, gd_n0: f64, w: f64) -> Vec<(f64, f64)> {
    // 400 m segments: 0.0025 cycles/m resolution, 16 bins in the lowest octave band
    let seg = (400.0 / road.dx_m) as usize;
    let (n, g) = welch(&road.height_m, road.dx_m, seg);
    let mut out = Vec::new();
    let mut lo: f64 = 0.05;
    while lo < 2.0 - 1e-9 {
        let hi: f64 = (2.0 * lo).min(2.0);
        let (mut est, mut line, mut count) = (0.0, 0.0, 0);
        for (nk, gk) in n.iter().zip(&g) {
            if *nk >= lo && *nk < hi {
                est += gk;
                line += gd_n0 * (nk / N0).powf(-w);
                count += 1;
            }
        }
        assert!(count >= 8, "band {lo}-{hi}: {count} bins");
        out.push((lo, 10.0 * (est / line).log10()));
        lo = hi;
    }
    out
}

#[test]
fn profile_spectrum_follows_the_class_line_within_1_db() {
    for (class, w, seed) in [
        ('A', 2.0, 1u64),
        ('C', 2.0, 2),
        ('D', 2.0, 3),
        ('D', 2.5, 4),
        ('F', 1.8, 5),
    ] {
        let gd = class_gd_n0(class).unwrap();
        let road = Road::generate(gd, w, 8000.0, 0.05, 10.0, seed).unwrap();
        for (lo, db) in band_errors_db(&road, gd, w) {
            eprintln!("class {class} w {w} band {lo}: {db:+.3} dB");
            assert!(
                db.abs() < 1.0,
                "class {class}, w {w}: band from {lo} cycles/m off by {db:.2} dB"
            );
        }
    }
}

#[test]
fn the_time_series_keeps_the_profile() {
    let gd = class_gd_n0('D').unwrap();
    let speed = 20.0 / 3.6;
    let dt = 1e-3;
    let road = Road::generate(gd, 2.0, 100.0, speed * dt, 10.0, 11).unwrap();
    let s = road.to_series(speed, dt, 0.44, 0.9, None).unwrap();
    assert_eq!(s.displacement_m[0], 0.0);
    for k in [10, 500, 9000] {
        assert!((s.displacement_m[k] + 0.44 * (road.height_m[k] - road.height_m[0])).abs() < 1e-15);
        assert!((s.velocity_m_s[k] + 0.44 * road.slope[k] * speed).abs() < 1e-15);
        assert!((s.time_s[k] - k as f64 * dt).abs() < 1e-12);
    }
    // the harmonic sum's variance is the integral of the density: sum 2 G dn / 2 ... within sampling
    let var = road.height_m.iter().map(|z| z * z).sum::<f64>() / road.height_m.len() as f64;
    assert!(var > 0.0);
}
