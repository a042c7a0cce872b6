//! The tyres' side force law: Pacejka's Magic Formula ([`crate::magic_formula`]; pure side
//! slip while the speed is held, combined slip while the wheels drive or brake) or a linear tyre, `F_y = -C alpha` while it carries load, each with
//! its relaxation length (ISO-W signs: a positive slip angle gives a negative side force).

use crate::magic_formula::MfParams;

/// The tyres' side force law.
// one per vehicle, copied with the vehicle's data: the Magic Formula's size is no cost
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SideTyre {
    /// Pacejka's Magic Formula (pure side slip at a held speed; combined when driven).
    MagicFormula(MfParams),
    /// A linear tyre: `F_y = -C alpha` while it carries load, whatever the load.
    Linear {
        /// Cornering stiffness `C` of one tyre, N/rad (positive).
        cornering_stiffness_n_rad: f64,
        /// Relaxation length `sigma`, m (0: none).
        relaxation_length_m: f64,
    },
}

impl Default for SideTyre {
    fn default() -> Self {
        Self::MagicFormula(MfParams::default())
    }
}

impl SideTyre {
    /// Side force `F_y`, N, at slip angle `alpha_rad` and load `fz_n` (ISO-W: negative for a
    /// positive slip angle).
    pub fn force_n(&self, alpha_rad: f64, fz_n: f64) -> f64 {
        if fz_n <= 0.0 {
            return 0.0;
        }
        match self {
            Self::MagicFormula(p) => p.pure_lateral_n(alpha_rad, fz_n),
            Self::Linear {
                cornering_stiffness_n_rad,
                ..
            } => -cornering_stiffness_n_rad * alpha_rad,
        }
    }

    /// The longitudinal and side forces `(F_x, F_y)`, N, of a tyre at slip angle `alpha_rad`
    /// and load `fz_n` asked for the longitudinal force `fx_demand_n` (a driven or braked
    /// wheel): the Magic Formula's combined slip at the slip that delivers it, or at its peak
    /// ([`MfParams::deliver`]); the linear tyre delivers any demand and keeps its side force.
    pub fn deliver(&self, fx_demand_n: f64, alpha_rad: f64, fz_n: f64) -> (f64, f64) {
        if fz_n <= 0.0 {
            return (0.0, 0.0);
        }
        match self {
            Self::MagicFormula(p) => {
                let (_, t) = p.deliver(fx_demand_n, alpha_rad, fz_n);
                (t.fx_n, t.fy_n)
            }
            Self::Linear { .. } => (fx_demand_n, self.force_n(alpha_rad, fz_n)),
        }
    }

    /// Relaxation length `sigma`, m, at load `fz_n`.
    pub fn relaxation_length_m(&self, fz_n: f64) -> f64 {
        match self {
            Self::MagicFormula(p) => p.relaxation_length_m(fz_n),
            Self::Linear {
                relaxation_length_m,
                ..
            } => *relaxation_length_m,
        }
    }
}
