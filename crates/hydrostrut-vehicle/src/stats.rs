//! Mean, RMS and extremes of a signal, accumulated in constant memory:
//!
//! ```text
//! mean = sum x / n,   rms = sqrt(sum x^2 / n),   min, max
//! ```

use serde::Serialize;

/// Mean, RMS and extremes of a signal.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stats {
    /// Mean.
    pub mean: f64,
    /// Root mean square.
    pub rms: f64,
    /// Least value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

/// Running count, sum, sum of squares and extremes of a signal.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Moments {
    n: usize,
    sum: f64,
    sum2: f64,
    min: f64,
    max: f64,
}

impl Default for Moments {
    fn default() -> Self {
        Self {
            n: 0,
            sum: 0.0,
            sum2: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }
}

impl Moments {
    pub(crate) fn push(&mut self, x: f64) {
        self.n += 1;
        self.sum += x;
        self.sum2 += x * x;
        self.min = self.min.min(x);
        self.max = self.max.max(x);
    }
    pub(crate) fn stats(&self) -> Stats {
        let n = self.n.max(1) as f64;
        Stats {
            mean: self.sum / n,
            rms: (self.sum2 / n).sqrt(),
            min: self.min,
            max: self.max,
        }
    }
}
