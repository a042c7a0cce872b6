//! The cylinder: piston, rod seal friction and the oil between the piston and the valves.
//!
//! ```text
//! F = -A (p_strut - p_atm) + F_f(v)                                  (Eqs. 1 and 13)
//! ```
//!
//! `A` is the piston area (rod force and displaced volume, as in the paper), `p_atm` the
//! atmospheric pressure outside the rod and at oil filling (0 recovers the paper's Eq. 1). With
//! every valve blocked only the oil between the piston and the valves is compressed:
//! `dp_strut = (beta / V_strut_side) dV_displaced`. The strut pressure never falls below the
//! cavitation pressure `p_c`: the column separates there (`cavity`). The force is split into
//! friction, a damping part whose power is the valves' dissipation and a conservative (spring)
//! part (`StepOutput::split_force`).

use super::{StepOutput, StrutInput, StrutParams};
use crate::error::{ConfigError, StepError};
use crate::friction::FrictionCurve;
use crate::params::Parameters;
use crate::params::{FLOW_SPLIT, OIL, STRUT};

/// The part of a strut that both layouts share.
#[derive(Debug, Clone)]
pub(crate) struct Cylinder {
    /// Piston area `A`, m2.
    pub area_m2: f64,
    /// Atmospheric pressure, Pa.
    pub p_atm: f64,
    /// Compliance of the strut-side oil, `V_strut_side / beta`, m3/Pa.
    pub kappa_strut_m3_pa: f64,
    /// Cavitation pressure `p_c`, Pa absolute (see `cavity`).
    pub p_cav_pa: f64,
    /// Friction.
    pub friction: FrictionCurve,
}

/// The state both layouts share: small `Copy` data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CylinderState {
    /// Simulated time, s.
    pub time_s: f64,
    /// Displacement at the end of the last step, m.
    pub displacement_m: f64,
    /// Oil volume displaced by the piston since the start, `-A (x - x_0)`, m3.
    pub oil_displaced_m3: f64,
    /// Oil volume held compressed in the strut while every valve blocks, m3.
    pub oil_stored_m3: f64,
    /// Strut pressure at the end of the last step, Pa.
    pub p_strut_pa: f64,
    /// Volume of the cavity where the column has separated, m3 (0 while it is whole).
    pub cavity_m3: f64,
}

impl Cylinder {
    /// Checks the strut-level parameters and builds the cylinder.
    pub fn new(p: &StrutParams) -> Result<Self, ConfigError> {
        p.cylinder.validate(STRUT)?;
        p.oil.validate(OIL)?;
        p.split.validate(FLOW_SPLIT)?;
        Ok(Self {
            area_m2: std::f64::consts::PI * p.cylinder.piston_diameter_m.powi(2) / 4.0,
            p_atm: p.cylinder.atmospheric_pressure_pa,
            kappa_strut_m3_pa: p.oil.strut_side_volume_m3 / p.oil.bulk_modulus_pa,
            p_cav_pa: p.oil.cavitation_pressure_pa,
            friction: p.friction.clone(),
        })
    }

    /// Displacement and velocity must be finite.
    #[inline]
    pub fn check_kinematics(time_s: f64, input: &StrutInput) -> Result<(), StepError> {
        for (name, value) in [
            ("displacement_m", input.displacement_m),
            ("velocity_m_s", input.velocity_m_s),
        ] {
            if !value.is_finite() {
                return Err(StepError::BadInput {
                    time_s,
                    name,
                    value,
                    reason: "must be finite",
                });
            }
        }
        Ok(())
    }

    /// The step size must be finite and positive (`time_s`: the time the step starts from).
    #[inline]
    pub fn check_step(time_s: f64, dt: f64) -> Result<(), StepError> {
        if dt.is_finite() && dt > 0.0 {
            Ok(())
        } else {
            Err(StepError::BadInput {
                time_s,
                name: "dt",
                value: dt,
                reason: "must be finite and positive",
            })
        }
    }

    /// The cylinder's part of a step's outputs: force, friction and the oil bookkeeping (the
    /// spring and damping parts follow once the valves' outputs are in).
    #[inline]
    pub fn output(&self, s: &CylinderState, input: &StrutInput) -> StepOutput {
        let v = input.velocity_m_s;
        let friction = self.friction.force(v);
        let force = -self.area_m2 * (s.p_strut_pa - self.p_atm) + friction;
        StepOutput {
            time_s: s.time_s,
            displacement_m: input.displacement_m,
            velocity_m_s: v,
            force_n: force,
            p_strut_pa: s.p_strut_pa,
            friction_n: friction,
            oil_displaced_m3: s.oil_displaced_m3,
            oil_stored_m3: s.oil_stored_m3,
            cavity_m3: s.cavity_m3,
            oil_energy_j: super::cavity::strut_side_energy(
                s.p_strut_pa,
                s.oil_stored_m3,
                s.cavity_m3,
                self.kappa_strut_m3_pa,
                self.p_atm,
                self.p_cav_pa,
            ),
            current_cmd_1_a: input.current_1_a,
            ..StepOutput::default()
        }
    }
}

impl CylinderState {
    /// The column with every valve blocked after a step that pushes `moved` m3 in, from the
    /// pressure `p_n`, the oil held `stored_n` and the cavity `cavity_n` before it
    /// ([`super::cavity::locked_column`]).
    #[inline]
    pub fn lock(
        &mut self,
        (p_n, stored_n, cavity_n): (f64, f64, f64),
        moved: f64,
        kappa: f64,
        p_cav_pa: f64,
    ) {
        let (p, held, cav) =
            super::cavity::locked_column(p_n, stored_n, cavity_n, moved, kappa, p_cav_pa);
        self.oil_stored_m3 = held;
        self.cavity_m3 = cav;
        self.p_strut_pa = p;
    }
}
