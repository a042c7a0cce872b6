//! Tyre enveloping by the moving average of the profile over the contact length `L`
//! (the "flat plank" of Captain et al. 1979, the simplest of the enveloping models):
//!
//! ```text
//! z_e(s) = (1/L) integral_{s - L/2}^{s + L/2} z(x) dx,   dz_e/ds = (z(s + L/2) - z(s - L/2)) / L
//! ```
//!
//! The average by 16-point Gauss-Legendre quadrature on each half of the contact; the slope is
//! exact. A step becomes a ramp over the contact length, so the road's rate stays finite.
//!
//! For a run, [`Tabulated::enveloped`] makes that average once on a grid of `h = L / 16` over the
//! distance driven, from one evaluation of the profile per grid point: the integral of the cubic
//! Hermite interpolant through the grid's heights and slopes is exact per interval,
//! `h (z_k + z_k+1) / 2 + h^2 (z'_k - z'_k+1) / 12`, so a running sum gives every window's
//! average and `(z_k+8 - z_k-8) / L` its slope; a step then costs one table lookup.

use super::{Profile, RoadError};

/// Gauss-Legendre nodes and weights on [-1, 1], 8 points.
const NODES: [f64; 8] = [
    -0.960_289_856_497_536_3,
    -0.796_666_477_413_626_7,
    -0.525_532_409_916_329,
    -0.183_434_642_495_649_8,
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
const WEIGHTS: [f64; 8] = [
    0.101_228_536_290_376_26,
    0.222_381_034_453_374_47,
    0.313_706_645_877_887_3,
    0.362_683_783_378_362,
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_47,
    0.101_228_536_290_376_26,
];

/// A profile seen by a tyre of contact length `L`.
pub struct Enveloped {
    inner: Box<dyn Profile>,
    length_m: f64,
}

impl Enveloped {
    /// `inner` averaged over `contact_length_m` (positive).
    pub fn new(inner: Box<dyn Profile>, contact_length_m: f64) -> Result<Self, RoadError> {
        super::positive("tyre contact_length_m", contact_length_m)?;
        Ok(Self {
            inner,
            length_m: contact_length_m,
        })
    }
}

impl Profile for Enveloped {
    fn at(&self, s_m: f64) -> (f64, f64) {
        let half = 0.5 * self.length_m;
        let mut z = 0.0;
        // two halves of 8 points each: 16-point composite Gauss-Legendre
        for centre in [s_m - 0.5 * half, s_m + 0.5 * half] {
            for (x, w) in NODES.iter().zip(WEIGHTS) {
                z += w * self.inner.at(centre + 0.5 * half * x).0;
            }
        }
        // each half has Jacobian half/2; the weights sum to 2 per half: mean = sum w z / 4
        let z = z / 4.0;
        let slope = (self.inner.at(s_m + half).0 - self.inner.at(s_m - half).0) / self.length_m;
        (z, slope)
    }

    fn length_m(&self) -> f64 {
        self.inner.length_m() - 0.5 * self.length_m
    }
}

/// A profile tabulated on a uniform grid (heights and slopes) and interpolated by cubic Hermite
/// polynomials; beyond the grid it holds the ends.
pub struct Tabulated {
    dx: f64,
    z: Vec<f64>,
    dz: Vec<f64>,
}

impl Tabulated {
    /// `profile` from 0 to `length_m` on a grid of at most `dx_m` (at most [`MAX_SAMPLES`]).
    pub fn new(profile: &dyn Profile, length_m: f64, dx_m: f64) -> Result<Self, RoadError> {
        let n = samples(length_m, dx_m, "the tabulated road")?;
        let dx = length_m / n as f64;
        let (z, dz) = (0..=n).map(|k| profile.at(k as f64 * dx)).unzip();
        Ok(Self { dx, z, dz })
    }

    /// `profile` averaged over `contact_length_m` (positive), from 0 to `length_m` (see the
    /// module docs).
    pub fn enveloped(
        profile: &dyn Profile,
        contact_length_m: f64,
        length_m: f64,
    ) -> Result<Self, RoadError> {
        const HALF: usize = 8;
        let h = contact_length_m / (2 * HALF) as f64;
        let n = samples(
            length_m,
            h,
            "the enveloped road (tyre contact_length_m / 16)",
        )?;
        // samples from -L/2 to length + L/2
        let (zs, ds): (Vec<f64>, Vec<f64>) = (0..=n + 2 * HALF)
            .map(|k| profile.at((k as f64 - HALF as f64) * h))
            .unzip();
        // running integral of the Hermite interpolant
        let mut c = vec![0.0; zs.len()];
        for k in 1..zs.len() {
            c[k] = c[k - 1] + h * 0.5 * (zs[k - 1] + zs[k]) + h * h / 12.0 * (ds[k - 1] - ds[k]);
        }
        let (z, dz) = (0..=n)
            .map(|k| {
                let (a, b) = (k, k + 2 * HALF);
                (
                    (c[b] - c[a]) / contact_length_m,
                    (zs[b] - zs[a]) / contact_length_m,
                )
            })
            .unzip();
        Ok(Self { dx: h, z, dz })
    }
}

/// The most samples a tabulated road holds (two arrays of them: 800 MB).
pub const MAX_SAMPLES: f64 = 5e7;

/// Intervals of `length_m` on a grid of `dx_m`, counted as a float before any allocation.
fn samples(length_m: f64, dx_m: f64, what: &str) -> Result<usize, RoadError> {
    let n = (length_m / dx_m).ceil();
    if n.is_finite() && n <= MAX_SAMPLES && dx_m > 0.0 {
        Ok((n as usize).max(1))
    } else {
        Err(RoadError::Invalid {
            name: format!("{what}: its length"),
            value: length_m,
            reason: format!(
                "m on a grid of {dx_m} m gives {n:e} samples, at most {MAX_SAMPLES:e}: shorten the run or lengthen the contact"
            ),
        })
    }
}

/// Height and slope at `s_m` of the cubic Hermite interpolant through heights `z` and slopes
/// `dz` on the grid `k dx` (held at the ends): the one interpolation of sampled profiles.
#[inline]
pub(crate) fn grid_at(dx: f64, z: &[f64], dz: &[f64], s_m: f64) -> (f64, f64) {
    let n = z.len();
    let u = (s_m / dx).clamp(0.0, (n - 1) as f64);
    let (k, x) = hydrostrut::interp::hermite::cell(u, n as i32 - 2);
    let b = hydrostrut::interp::hermite::basis(x);
    let height = b.h[0] * z[k] + b.h[1] * z[k + 1] + dx * (b.d[0] * dz[k] + b.d[1] * dz[k + 1]);
    let slope = (b.hp[0] * z[k] + b.hp[1] * z[k + 1]) / dx + b.dp[0] * dz[k] + b.dp[1] * dz[k + 1];
    (height, slope)
}

impl Profile for Tabulated {
    #[inline]
    fn at(&self, s_m: f64) -> (f64, f64) {
        grid_at(self.dx, &self.z, &self.dz, s_m)
    }

    fn length_m(&self) -> f64 {
        (self.z.len() - 1) as f64 * self.dx
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{Event, EventKind, Events};

    #[test]
    fn the_table_follows_the_enveloped_road() {
        let road = crate::road::RandomRoad::iso('C', 2.0, 60.0, 0.02, 2.83, 3).unwrap();
        let e = Enveloped::new(Box::new(road), 0.2).unwrap();
        let road = crate::road::RandomRoad::iso('C', 2.0, 60.0, 0.02, 2.83, 3).unwrap();
        let t = Tabulated::enveloped(&road, 0.2, 50.0).unwrap();
        let (mut worst_z, mut worst_d, mut scale_z, mut scale_d) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for k in 0..5000 {
            let s = 0.37 + k as f64 * 0.0099;
            let (a, b) = (e.at(s), t.at(s));
            worst_z = worst_z.max((a.0 - b.0).abs());
            worst_d = worst_d.max((a.1 - b.1).abs());
            scale_z = scale_z.max(a.0.abs());
            scale_d = scale_d.max(a.1.abs());
        }
        assert!(
            worst_z < 1e-4 * scale_z && worst_d < 1e-3 * scale_d,
            "{worst_z:e} of {scale_z:e}, {worst_d:e} of {scale_d:e}"
        );
    }

    #[test]
    fn a_step_becomes_a_ramp_over_the_contact_length() {
        let step = Events::new(vec![Event {
            kind: EventKind::Step,
            start_m: 1.0,
            height_m: 0.1,
            length_m: 1e-3,
        }])
        .unwrap();
        let e = Enveloped::new(Box::new(step), 0.2).unwrap();
        // the average of a (nearly) sharp step is a ramp from 0.9 to 1.1 m
        assert!(e.at(0.85).0.abs() < 1e-12);
        assert!((e.at(1.0005).0 - 0.05).abs() < 2e-3, "{}", e.at(1.0).0);
        assert!((e.at(1.2).0 - 0.1).abs() < 1e-12);
        assert!((e.at(1.05).1 - 0.5).abs() < 1e-9);
        // a smooth profile is averaged exactly by the quadrature: a sine of wavelength 1 m
        struct Sine;
        impl Profile for Sine {
            fn at(&self, s: f64) -> (f64, f64) {
                let w = std::f64::consts::TAU;
                ((w * s).sin(), w * (w * s).cos())
            }
            fn length_m(&self) -> f64 {
                f64::INFINITY
            }
        }
        let l = 0.3;
        let e = Enveloped::new(Box::new(Sine), l).unwrap();
        let w = std::f64::consts::TAU;
        let gain = (w * l / 2.0).sin() / (w * l / 2.0);
        for s in [0.1, 0.37, 0.9] {
            assert!((e.at(s).0 - gain * (w * s).sin()).abs() < 1e-12);
        }
    }
}
