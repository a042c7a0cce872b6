//! Random road profiles after ISO 8608 by harmonic superposition, and the Welch estimate of a
//! profile's displacement spectral density that checks them.
//!
//! ```text
//! G_d(n) = G_d(n0) (n / n0)^-w,   n0 = 0.1 cycles/m, w = 2 (waviness)
//! z(x)   = sum_k sqrt(2 G_d(n_k) dn) cos(2 pi n_k x + phi_k),   phi_k uniform in [0, 2 pi)
//! ```
//!
//! with `n_k = k dn` on a uniform grid (`dn = 1 / (N dx)`, the profile's period), so the sum
//! is evaluated exactly by one FFT. Class values of `G_d(n0)` (geometric means, 1e-6 m3):
//! A 16, B 64, C 256, D 1024, E 4096, F 16384, G 65536, H 262144. `G_d` is the one-sided
//! spectral density in m2 per cycle/m (= m3); the angular one, in rad/m, is 2 pi times smaller:
//! mixing them overstates the roughness (NOTES.md).
//!
//! In time at speed `V`: `x = V t`, `f = V n`. The strut displacement is the profile with the
//! sign of the strut: a rising road compresses it, `displacement = -scale (z(V t) - z(0))`.

use super::InputSeries;
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

/// A road that cannot be generated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RoadError {
    /// A road parameter is out of range.
    #[error("road parameter {name} = {value} {reason}")]
    Invalid {
        /// Parameter name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is required.
        reason: String,
    },
}

/// Reference spatial frequency `n0`, cycles/m.
pub const N0: f64 = 0.1;

/// `G_d(n0)` of an ISO 8608 class (geometric mean), m3.
pub fn class_gd_n0(class: char) -> Option<f64> {
    let k = "ABCDEFGH".find(class.to_ascii_uppercase())?;
    Some(16e-6 * 4f64.powi(k as i32))
}

/// A road profile on a uniform grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Road {
    /// Grid spacing, m.
    pub dx_m: f64,
    /// Heights `z` at `x = k dx`, m.
    pub height_m: Vec<f64>,
    /// Slopes `dz/dx` there (exact derivative of the harmonic sum).
    pub slope: Vec<f64>,
}

/// A deterministic 64-bit generator (SplitMix64, Steele et al. 2014): the same seed gives the
/// same road on every platform and version.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// Seeded generator.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    /// Next value uniform in `[0, 1)`.
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

impl Road {
    /// A profile of at least `length_m` on a grid of `dx_m`, with `G_d(n0) = gd_n0` (m3) and
    /// waviness `w`, containing every harmonic from `1 / period` up to `n_max` (cycles/m; at
    /// most the grid's Nyquist frequency), phases from `seed`.
    pub fn generate(
        gd_n0: f64,
        waviness: f64,
        length_m: f64,
        dx_m: f64,
        n_max: f64,
        seed: u64,
    ) -> Result<Self, RoadError> {
        Ok(Self::generate_tracks(gd_n0, waviness, length_m, dx_m, n_max, seed, None)?.0)
    }

    /// Two parallel tracks of the road [`Road::generate`] makes: the left one is that road (the
    /// same `seed`), the right one has the same spectral density and, at each spatial
    /// frequency `n` (cycles/m), the coherence `gamma(n)` (the real cross-spectral density over
    /// the auto spectral density) given by `coherence`:
    ///
    /// ```text
    /// Z_R(n_k) = A_k (gamma(n_k) e^{i phi_k} + sqrt(1 - gamma(n_k)^2) e^{i psi_k})
    /// ```
    ///
    /// with `psi_k` independent phases (so `E[Z_L Z_R*] = gamma A_k^2`, `E|Z_R|^2 = A_k^2`).
    /// Without `coherence` only the left track is made (the right is empty).
    pub fn generate_tracks(
        gd_n0: f64,
        waviness: f64,
        length_m: f64,
        dx_m: f64,
        n_max: f64,
        seed: u64,
        coherence: Option<&dyn Fn(f64) -> f64>,
    ) -> Result<(Self, Self), RoadError> {
        for (name, v) in [
            ("gd_n0", gd_n0),
            ("length", length_m),
            ("dx", dx_m),
            ("n_max", n_max),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(RoadError::Invalid {
                    name,
                    value: v,
                    reason: "must be finite and positive".into(),
                });
            }
        }
        if !(waviness.is_finite() && waviness > 0.0 && waviness < 5.0) {
            return Err(RoadError::Invalid {
                name: "waviness",
                value: waviness,
                reason: "must be between 0 and 5".into(),
            });
        }
        // the sample count as a float first: a huge length or a tiny spacing must not overflow
        let intervals = (length_m / dx_m).ceil();
        if !(intervals.is_finite() && intervals < 5e7) {
            return Err(RoadError::Invalid {
                name: "length",
                value: length_m,
                reason: format!(
                    "at {dx_m} m spacing (speed x time step) gives {intervals:e} samples, at most 5e7: shorten the road or lengthen the step"
                ),
            });
        }
        let samples = intervals as usize + 1;
        let n = samples.next_power_of_two().max(16);
        let dn = 1.0 / (n as f64 * dx_m);
        if n_max < dn {
            return Err(RoadError::Invalid {
                name: "n_max",
                value: n_max,
                reason: format!(
                    "cycles/m is below the lowest harmonic of the generated road ({dn:.4e} cycles/m): the road would be flat"
                ),
            });
        }
        let nyquist = 0.5 / dx_m;
        if n_max > nyquist * (1.0 + 1e-12) {
            return Err(RoadError::Invalid {
                name: "n_max",
                value: n_max,
                reason: format!(
                    "cycles/m is above the sampling's Nyquist frequency {nyquist:.4} cycles/m (1 / (2 speed dt)): lower it or shorten the step"
                ),
            });
        }
        let k_max = ((n_max / dn).floor() as usize).min(n / 2 - 1);
        let mut rng = SplitMix64::new(seed);
        let mut other = SplitMix64::new(seed ^ 0x5851_f42d_4c95_7f2d);
        let right = coherence.is_some();
        let mut spec = vec![Complex::new(0.0, 0.0); n];
        let mut spec_r = vec![Complex::new(0.0, 0.0); if right { n } else { 0 }];
        let tau = 2.0 * std::f64::consts::PI;
        for k in 1..=k_max {
            let nk = k as f64 * dn;
            let amp = (2.0 * gd_n0 * (nk / N0).powf(-waviness) * dn).sqrt();
            let phi = tau * rng.next_f64();
            // amp cos(2 pi n x + phi) = Re(amp e^{i phi} e^{2 pi i n x})
            spec[k] = Complex::from_polar(amp, phi);
            if let Some(g) = coherence {
                let g = g(nk).clamp(-1.0, 1.0);
                let psi = tau * other.next_f64();
                spec_r[k] = spec[k] * g + Complex::from_polar(amp * (1.0 - g * g).sqrt(), psi);
            }
        }
        let ifft = inverse_fft(n);
        let track = |spec: &mut [Complex<f64>]| -> Self {
            if spec.is_empty() {
                return Self {
                    dx_m,
                    height_m: Vec::new(),
                    slope: Vec::new(),
                };
            }
            // derivative: amp 2 pi n (-sin) = Re(i 2 pi n amp e^{i phi} e^{...})
            let mut dspec: Vec<Complex<f64>> = spec
                .iter()
                .enumerate()
                .map(|(k, c)| c * Complex::new(0.0, tau * (k as f64 * dn)))
                .collect();
            ifft.process(spec);
            ifft.process(&mut dspec);
            Self {
                dx_m,
                height_m: spec.iter().take(samples).map(|c| c.re).collect(),
                slope: dspec.iter().take(samples).map(|c| c.re).collect(),
            }
        };
        let left = track(&mut spec);
        let right = track(&mut spec_r);
        Ok((left, right))
    }

    /// The profile driven at `speed_m_s`, sampled every `dt` (the road grid is `speed dt`), as
    /// strut inputs: `displacement = -scale (z - z(0))`, velocity its exact derivative. The
    /// speed must be positive and at most 1000 km/h, `scale` finite and positive, and every
    /// input finite.
    pub fn to_series(
        &self,
        speed_m_s: f64,
        dt: f64,
        scale: f64,
        current_1: f64,
        current_2: Option<f64>,
    ) -> Result<InputSeries, RoadError> {
        let bad = |name, value: f64, reason: &str| {
            Err(RoadError::Invalid {
                name,
                value,
                reason: reason.into(),
            })
        };
        if !(speed_m_s.is_finite() && speed_m_s > 0.0 && speed_m_s <= 1000.0 / 3.6) {
            return bad(
                "speed",
                speed_m_s,
                "m/s must be positive and at most 1000 km/h",
            );
        }
        if !(dt.is_finite() && dt > 0.0) {
            return bad("dt", dt, "s must be finite and positive");
        }
        if !(scale.is_finite() && scale > 0.0) {
            return bad("scale", scale, "must be finite and positive");
        }
        let n = self.height_m.len();
        let z0 = self.height_m[0];
        let series = InputSeries {
            time_s: (0..n).map(|k| super::signal::grid_time(k, dt)).collect(),
            displacement_m: self
                .height_m
                .iter()
                .map(|z| -scale * (z - z0) + 0.0)
                .collect(),
            velocity_m_s: self.slope.iter().map(|s| -scale * s * speed_m_s).collect(),
            current_1_a: vec![current_1; n],
            current_2_a: vec![current_2.unwrap_or(0.0); n],
            velocity_given: true,
            current_2_given: current_2.is_some(),
        };
        if let Some(k) = series
            .displacement_m
            .iter()
            .zip(&series.velocity_m_s)
            .position(|(x, v)| !(x.is_finite() && v.is_finite()))
        {
            return bad(
                "speed",
                speed_m_s,
                &format!("m/s gives a non-finite displacement or velocity at sample {k}"),
            );
        }
        Ok(series)
    }
}

/// The inverse FFT of length `n`, the last plan kept per thread: a sweep generates a road of
/// the same length for every run, and planning (the twiddle factors, a `sin_cos` each) costs as
/// much as the transforms. The plan is the one a new planner makes, so the road is the same;
/// one plan is kept, so the memory does not grow with the lengths asked for.
fn inverse_fft(n: usize) -> std::sync::Arc<dyn rustfft::Fft<f64>> {
    type Plan = Option<(usize, std::sync::Arc<dyn rustfft::Fft<f64>>)>;
    thread_local! {
        static LAST: std::cell::RefCell<Plan> = const { std::cell::RefCell::new(None) };
    }
    LAST.with(|last| {
        let mut last = last.borrow_mut();
        match &*last {
            Some((m, plan)) if *m == n => plan.clone(),
            _ => {
                let plan = FftPlanner::new().plan_fft_inverse(n);
                *last = Some((n, plan.clone()));
                plan
            }
        }
    })
}

/// One-sided spectral density of `z` sampled every `dx` by Welch's method (Hann window,
/// segments of `segment` samples overlapping by half, linear trend kept): `(n, G(n))` in
/// cycles per unit of `dx` and units of `z`^2 per cycle per unit (SciPy `welch` with
/// `detrend=False`, `scaling="density"`).
pub fn welch(z: &[f64], dx: f64, segment: usize) -> (Vec<f64>, Vec<f64>) {
    let seg = segment.min(z.len()).max(8);
    let step = seg / 2;
    let window: Vec<f64> = (0..seg)
        .map(|k| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / seg as f64).cos())
        .collect();
    let w2: f64 = window.iter().map(|w| w * w).sum();
    let mut planner = FftPlanner::new();
    let fft = planner.plan_fft_forward(seg);
    let bins = seg / 2 + 1;
    let mut acc = vec![0.0; bins];
    let mut count = 0usize;
    let mut buf = vec![Complex::new(0.0, 0.0); seg];
    let mut start = 0;
    while start + seg <= z.len() {
        let mean = z[start..start + seg].iter().sum::<f64>() / seg as f64;
        for k in 0..seg {
            buf[k] = Complex::new((z[start + k] - mean) * window[k], 0.0);
        }
        fft.process(&mut buf);
        for (k, a) in acc.iter_mut().enumerate() {
            let mut p = buf[k].norm_sqr() * dx / w2;
            if k != 0 && !(seg % 2 == 0 && k == seg / 2) {
                p *= 2.0;
            }
            *a += p;
        }
        count += 1;
        start += step;
    }
    let n: Vec<f64> = (0..bins).map(|k| k as f64 / (seg as f64 * dx)).collect();
    (n, acc.iter().map(|a| a / count.max(1) as f64).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn class_values() {
        assert_eq!(class_gd_n0('A'), Some(16e-6));
        assert_eq!(class_gd_n0('d'), Some(1024e-6));
        assert!((class_gd_n0('H').unwrap() - 262144e-6).abs() < 1e-15);
        assert_eq!(class_gd_n0('X'), None);
    }

    #[test]
    fn same_seed_same_road_and_slope_is_the_derivative() {
        // harmonics up to 1 cycle/m on a 5 cm grid: central differences resolve them to 2 %
        let a = Road::generate(256e-6, 2.0, 200.0, 0.05, 1.0, 7).unwrap();
        let b = Road::generate(256e-6, 2.0, 200.0, 0.05, 1.0, 7).unwrap();
        let c = Road::generate(256e-6, 2.0, 200.0, 0.05, 1.0, 8).unwrap();
        assert_eq!(a, b);
        assert_ne!(a.height_m, c.height_m);
        // central differences of the height against the exact slope (2nd order in dx)
        let mut worst: f64 = 0.0;
        let scale = a.slope.iter().fold(0.0f64, |m, s| m.max(s.abs()));
        for k in 1..a.height_m.len() - 1 {
            let fd = (a.height_m[k + 1] - a.height_m[k - 1]) / (2.0 * a.dx_m);
            worst = worst.max((fd - a.slope[k]).abs());
        }
        assert!(worst < 0.02 * scale, "{worst} vs {scale}");
    }

    #[test]
    fn a_kept_plan_serves_only_its_own_length() {
        // roads of two lengths made alternately on one thread (the kept plan of the other
        // length each time) equal the ones a fresh thread makes; a plan of half the length
        // applied to a longer buffer would transform it in pieces
        let make = |len: f64| Road::generate(256e-6, 2.0, len, 0.05, 1.0, 7).unwrap();
        let fresh = |len: f64| std::thread::spawn(move || make(len)).join().unwrap();
        let (long, short) = (fresh(200.0), fresh(100.0));
        assert_ne!(long.height_m.len(), short.height_m.len());
        for _ in 0..2 {
            assert_eq!(make(200.0), long);
            assert_eq!(make(100.0), short);
        }
    }

    #[test]
    fn welch_of_white_noise_is_flat_at_its_variance() {
        let mut r = SplitMix64::new(1);
        let z: Vec<f64> = (0..1 << 16).map(|_| r.next_f64() - 0.5).collect();
        let (n, g) = welch(&z, 0.01, 1024);
        // variance 1/12 spread over 0..50 cycles/unit: density 1/12/50
        let mean: f64 = g[10..500].iter().sum::<f64>() / 490.0;
        assert!((mean / (1.0 / 12.0 / 50.0) - 1.0).abs() < 0.03, "{mean}");
        assert!((n[512] - 50.0).abs() < 1e-9);
    }
}
