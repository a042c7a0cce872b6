//! The coherence between the left and right tracks of a road: for an isotropic surface (its
//! statistics the same in every direction; Robson, "Road surface description and vehicle
//! response", Int. J. of Vehicle Design 1 (1979) 25-35; Dodds & Robson, J. Sound Vib. 31 (1973)
//! 175-183) whose profile spectral density falls as `n^-2` (ISO 8608's waviness 2), the tracks
//! `B` apart have the real coherence
//!
//! ```text
//! gamma(n) = x K_1(x),   x = 2 pi n B
//! ```
//!
//! (the Fourier transform of the surface's correlation `R(sqrt(s^2 + B^2))` over that of
//! `R(s)`, for `R(r) = sigma^2 e^(-a r)` as `a -> 0`), with `K_1` the modified Bessel function
//! of the second kind: 1 at long wavelengths (both wheels rise together), falling to 0.5 at
//! `x = 1.5` (a wavelength of about 4 B) and to 0 as the wavelength shortens.
//!
//! `K_1` by the polynomial approximations of Abramowitz & Stegun, *Handbook of Mathematical
//! Functions*, 9.8.3, 9.8.7 and 9.8.8 (errors below 2.2e-7 relative), checked against SciPy's
//! `scipy.special.k1` (`scripts/reference/bessel.py`).

/// `I_1(x)` for `|x| <= 3.75` (A&S 9.8.3).
fn bessel_i1_small(x: f64) -> f64 {
    let t = (x / 3.75).powi(2);
    x * (0.5
        + t * (0.878_905_94
            + t * (0.514_988_69
                + t * (0.150_849_34 + t * (0.026_587_33 + t * (0.003_015_32 + t * 0.000_324_11))))))
}

/// The modified Bessel function of the second kind of order 1, `K_1(x)`, for `x > 0`.
pub fn bessel_k1(x: f64) -> f64 {
    if x <= 2.0 {
        // A&S 9.8.7: x K1(x) = x ln(x/2) I1(x) + 1 + sum c_k (x/2)^(2k)
        let t = (0.5 * x).powi(2);
        let poly = 1.0
            + t * (0.154_431_44
                + t * (-0.672_785_79
                    + t * (-0.181_568_97
                        + t * (-0.019_194_02 + t * (-0.001_104_04 + t * (-0.000_046_86))))));
        ((x * (0.5 * x).ln()) * bessel_i1_small(x) + poly) / x
    } else {
        // A&S 9.8.8: sqrt(x) e^x K1(x) = sum d_k (2/x)^k
        let t = 2.0 / x;
        let poly = 1.253_314_14
            + t * (0.234_986_19
                + t * (-0.036_556_20
                    + t * (0.015_042_68
                        + t * (-0.007_803_53 + t * (0.003_256_14 + t * (-0.000_682_45))))));
        poly * (-x).exp() / x.sqrt()
    }
}

/// The isotropic surface's coherence `gamma(n) = x K_1(x)`, `x = 2 pi n B`, between tracks
/// `track_m` (B) apart at the spatial frequency `n_cycles_m` (cycles/m); 1 at `n = 0`.
pub fn isotropic(n_cycles_m: f64, track_m: f64) -> f64 {
    let x = 2.0 * std::f64::consts::PI * n_cycles_m.abs() * track_m;
    if x < 1e-300 {
        1.0
    } else if x > 700.0 {
        0.0
    } else {
        (x * bessel_k1(x)).clamp(0.0, 1.0)
    }
}
