//! The spectral density of a signal as it streams, in constant memory: Welch's method (Hann
//! window, segments overlapping by half, each segment's mean removed, one-sided density) on the
//! samples as they come, the same estimate as the core's batch
//! [`hydrostrut::input::road::welch`] (SciPy `welch` with `detrend="constant"`).

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// A streaming Welch estimate.
pub struct StreamingWelch {
    seg: usize,
    dt: f64,
    window: Vec<f64>,
    w2: f64,
    fft: Arc<dyn Fft<f64>>,
    ring: Vec<f64>,
    at: usize,
    seen: usize,
    acc: Vec<f64>,
    count: usize,
    buf: Vec<Complex<f64>>,
}

impl StreamingWelch {
    /// An estimate with segments of `segment` samples (at least 8) every `dt` seconds.
    pub fn new(segment: usize, dt: f64) -> Self {
        let seg = segment.max(8);
        let window: Vec<f64> = (0..seg)
            .map(|k| 0.5 - 0.5 * (std::f64::consts::TAU * k as f64 / seg as f64).cos())
            .collect();
        let w2 = window.iter().map(|w| w * w).sum();
        Self {
            seg,
            dt,
            window,
            w2,
            fft: FftPlanner::new().plan_fft_forward(seg),
            ring: vec![0.0; seg],
            at: 0,
            seen: 0,
            acc: vec![0.0; seg / 2 + 1],
            count: 0,
            buf: vec![Complex::new(0.0, 0.0); seg],
        }
    }

    /// Adds one sample.
    pub fn push(&mut self, x: f64) {
        self.ring[self.at] = x;
        self.at = (self.at + 1) % self.seg;
        self.seen += 1;
        if self.seen >= self.seg && (self.seen - self.seg) % (self.seg / 2) == 0 {
            self.segment();
        }
    }

    fn segment(&mut self) {
        let seg = self.seg;
        // the oldest sample sits at `at`
        let mean = self.ring.iter().sum::<f64>() / seg as f64;
        for k in 0..seg {
            let x = self.ring[(self.at + k) % seg];
            self.buf[k] = Complex::new((x - mean) * self.window[k], 0.0);
        }
        self.fft.process(&mut self.buf);
        for (k, a) in self.acc.iter_mut().enumerate() {
            let mut p = self.buf[k].norm_sqr() * self.dt / self.w2;
            if k != 0 && !(seg % 2 == 0 && k == seg / 2) {
                p *= 2.0;
            }
            *a += p;
        }
        self.count += 1;
    }

    /// `(f, G(f))` so far: frequencies in Hz, density in units^2 per Hz (empty before the first
    /// whole segment).
    pub fn spectrum(&self) -> (Vec<f64>, Vec<f64>) {
        if self.count == 0 {
            return (Vec::new(), Vec::new());
        }
        let f = (0..self.acc.len())
            .map(|k| k as f64 / (self.seg as f64 * self.dt))
            .collect();
        (f, self.acc.iter().map(|a| a / self.count as f64).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stream_gives_the_batch_estimate() {
        let x: Vec<f64> = (0..10_000)
            .map(|k| {
                let t = k as f64 * 1e-3;
                (7.0 * t).sin()
                    + 0.3 * (91.0 * t).cos()
                    + 0.01 * ((k * 7919 % 1000) as f64 - 500.0) / 500.0
            })
            .collect();
        let mut s = StreamingWelch::new(1024, 1e-3);
        x.iter().for_each(|&v| s.push(v));
        let (f, g) = s.spectrum();
        let (n, h) = hydrostrut::input::road::welch(&x, 1e-3, 1024);
        assert_eq!(f.len(), n.len());
        for k in 0..f.len() {
            assert!((f[k] - n[k]).abs() < 1e-12);
            assert!(
                (g[k] - h[k]).abs() <= 1e-12 * h.iter().cloned().fold(0.0, f64::max),
                "bin {k}"
            );
        }
    }
}
