//! The two-track road: `K_1` against SciPy's (`scripts/reference/bessel.py`), and two generated
//! tracks whose spectra and coherence, estimated by Welch's method, are those asked for.

use hydrostrut_vehicle::road::coherence::{bessel_k1, isotropic};
use hydrostrut_vehicle::road::{Profile, RandomRoad};
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

#[test]
fn bessel_k1_matches_scipy() {
    let text = include_str!("data/bessel_k1_scipy.csv");
    let mut n = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let (x, k1, xk1) = (v[0], v[1], v[2]);
        let got = bessel_k1(x);
        assert!(
            (got / k1 - 1.0).abs() < 1e-6,
            "K1({x}) = {got:e}, SciPy {k1:e}"
        );
        assert!((x * got / xk1 - 1.0).abs() < 1e-6, "x K1 at {x}");
        n += 1;
    }
    assert!(n >= 60, "{n} points");
    // the coherence: 1 at long wavelengths, x K1(x) between
    assert_eq!(isotropic(0.0, 1.5), 1.0);
    let x = 2.0 * std::f64::consts::PI * 0.1 * 1.5;
    assert!((isotropic(0.1, 1.5) - x * bessel_k1(x)).abs() < 1e-15);
    assert_eq!(isotropic(1e3, 1.5), 0.0);
}

/// Welch's averaged auto and cross spectra of `a` and `b` (Hann window, half overlap): the
/// frequencies (cycles/m), `S_aa`, `S_bb` and `Re S_ab`.
fn spectra(a: &[f64], b: &[f64], dx: f64, seg: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let fft = FftPlanner::new().plan_fft_forward(seg);
    let w: Vec<f64> = (0..seg)
        .map(|k| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / seg as f64).cos())
        .collect();
    let (mut saa, mut sbb, mut sab) = (vec![0.0; seg / 2], vec![0.0; seg / 2], vec![0.0; seg / 2]);
    let mut start = 0;
    while start + seg <= a.len() {
        let mut fa: Vec<Complex<f64>> = (0..seg)
            .map(|k| Complex::new(a[start + k] * w[k], 0.0))
            .collect();
        let mut fb: Vec<Complex<f64>> = (0..seg)
            .map(|k| Complex::new(b[start + k] * w[k], 0.0))
            .collect();
        fft.process(&mut fa);
        fft.process(&mut fb);
        for k in 0..seg / 2 {
            saa[k] += fa[k].norm_sqr();
            sbb[k] += fb[k].norm_sqr();
            sab[k] += (fa[k] * fb[k].conj()).re;
        }
        start += seg / 2;
    }
    let f = (0..seg / 2).map(|k| k as f64 / (seg as f64 * dx)).collect();
    (f, saa, sbb, sab)
}

#[test]
fn two_tracks_have_the_class_spectrum_and_the_isotropic_coherence() {
    let (dx, length, track) = (0.05, 40_000.0, 1.486);
    let (l, r) = RandomRoad::iso_tracks('C', 2.0, length, dx, 2.83, 7, track).unwrap();
    // the left track is the single-track road of the same seed, value for value
    let single = RandomRoad::iso('C', 2.0, length, dx, 2.83, 7).unwrap();
    for s in [0.0, 17.3, 1234.5, 39_000.0] {
        assert_eq!(l.at(s), single.at(s));
    }
    let (a, b) = (&l.road().height_m, &r.road().height_m);
    let (f, saa, sbb, sab) = spectra(a, b, dx, 4096);
    // in bands: the right track's density equals the left's, the coherence the model's
    for (lo, hi) in [
        (0.02, 0.05),
        (0.05, 0.1),
        (0.1, 0.2),
        (0.2, 0.4),
        (0.4, 0.8),
    ] {
        let idx: Vec<usize> = (0..f.len()).filter(|&k| f[k] >= lo && f[k] < hi).collect();
        let sum = |s: &[f64]| idx.iter().map(|&k| s[k]).sum::<f64>();
        let (pa, pb, pab) = (sum(&saa), sum(&sbb), sum(&sab));
        let got = pab / (pa * pb).sqrt();
        let want = idx
            .iter()
            .map(|&k| isotropic(f[k], track) * saa[k])
            .sum::<f64>()
            / pa;
        println!(
            "{lo}-{hi} cycles/m: coherence {got:.3} (model {want:.3}), right/left power {:.3}",
            pb / pa
        );
        assert!((got - want).abs() < 0.05, "{lo}-{hi}: {got} against {want}");
        assert!((pb / pa - 1.0).abs() < 0.1, "{lo}-{hi}: {}", pb / pa);
    }
}
