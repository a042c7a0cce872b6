//! The `[circuit]` section of a configuration: the assumed data of the 4S4 and passive presets
//! (see [`super::preset`] for where each number comes from), declared once in the parameter
//! table so that files, `--set`, the printed configuration and the sensitivity study read them
//! with their units and bounds. The cylinder, the oil and the accumulators of a circuit are the
//! configuration's own `[strut]`, `[oil]` and `[accumulator_N]` sections.

use crate::params::Bound;

/// The `[circuit]` section.
pub const CIRCUIT: &str = "circuit";

crate::parameters! {
    /// The assumed data of the 4S4 and passive circuits.
    #[derive(Debug, Clone, Copy, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    pub struct CircuitSection, keys CircuitKeys {
        /// 4S4: the damper packs' force at the knee velocity, N.
        pack_knee_force_n: f64 = 2400.0, "N", Bound::Within(1.0, 1e6),
            "4s4: damper packs' force at the knee velocity (linear below, half as steep above); the packs act with the bypasses closed",
            "assumed: the 4S4CVD's 1.2 A rebound damping force on its stiff spring at 0.2 m/s (the seed, Figure 22: the 4S4's handling damping is comparable, more linear, far higher below 0.15 m/s)";
        /// 4S4: the damper packs' knee velocity, m/s.
        pack_knee_velocity_m_s: f64 = 0.2, "m/s", Bound::Within(1e-3, 10.0),
            "4s4: strut velocity at the damper packs' knee",
            "assumed";
        /// 4S4: the bypass solenoid's flow area, m2.
        bypass_area_m2: f64 = 200e-6, "m2", Bound::Within(1e-9, 1e-2),
            "4s4: flow area of each bypass solenoid valve fully open (an orifice in series with the valve's port, 4 times the area)",
            "assumed: large, so that the laminar part rules the bypass (see bypass_laminar_pa_s_m3)";
        /// 4S4: the bypass path's laminar resistance, Pa s/m3.
        bypass_laminar_pa_s_m3: f64 = 1.9e8, "Pa s/m3", Bound::Within(0.0, 1e14),
            "4s4: laminar resistance of the bypass path",
            "assumed: the stiff spring's low damping twice the 4S4CVD test unit's 0 A damping (the seed: its lower limit up to 50 % below the 4S4's) and, being linear, the soft spring's half of it: four times the 4S4CVD's soft 0 A damping (the seed: around four times less)";
        /// 4S4: a factor on the bypass path's drop (the sensitivity of an assumed characteristic).
        bypass_drop_scale: f64 = 1.0, "-", Bound::Within(1e-3, 1e3),
            "4s4: factor on the bypass path's drop at every flow (orifice area / sqrt(factor), laminar part x factor)",
            "1: the assumed bypass";
        /// 4S4: the solenoid valves' switching time, s.
        switching_time_s: f64 = 0.02, "s", Bound::Within(0.0, 10.0),
            "4s4: time a solenoid valve takes from open to closed (the opening moves linearly)",
            "assumed: a fast spool solenoid";
        /// 4S4: the solenoid valves' pull-in current, A.
        pull_in_a: f64 = 0.75, "A", Bound::Within(1e-3, 50.0),
            "4s4: command at and above which a solenoid valve is energised (commands run to twice this)",
            "assumed: half the 4S4CVD's blocking current, so its handling currents select the 4S4's handling state";
        /// 4S4: each floating piston's seal friction, N.
        floating_piston_friction_n: f64 = 30.0, "N", Bound::Within(1e-3, 1e5),
            "4s4: seal friction of each accumulator's floating piston (a 50 mm piston), as a pressure drop",
            "assumed";
        /// The cylinder's friction as a multiple of the 4S4CVD's measured curve.
        friction_scale: f64 = 1.5625, "-", Bound::Within(1e-3, 1e3),
            "the cylinder's friction as a multiple of the measured 4S4CVD curve ([friction] table)",
            "assumed: 4s4 50/32 (seal circumference), passive 0.5";
        /// Passive: the coil spring's rate, N/m.
        coil_rate_n_m: f64 = 40e3, "N/m", Bound::Within(0.0, 1e8),
            "passive: coil spring rate at the strut",
            "assumed: about the 4S4CVD's soft gas spring rate at the Defender corner's static load (n F^2 / (P_0 V_0) = 1.3 x 5.6 kN^2 / 986 J)";
        /// Passive: the coil's preload at zero displacement, N.
        coil_preload_n: f64 = 5000.0, "N", Bound::Within(0.0, 1e6),
            "passive: coil preload at zero strut displacement (levelling by charge pressure sets it to carry the load)",
            "assumed";
        /// Passive: the stock damper's force at its knee, N.
        damper_force_n: f64 = 290.0, "N", Bound::Within(1.0, 1e6),
            "passive: stock damper's force at the knee velocity (linear below, a third as steep above)",
            "assumed: twice the 4S4's ride damping, 0.1-0.5 m/s (Els 2006 as cited: the 4S4's damping 50 % less than the baseline for a comfort gain)";
        /// Passive: the stock damper's knee velocity, m/s.
        damper_knee_m_s: f64 = 0.25, "m/s", Bound::Within(1e-3, 10.0),
            "passive: strut velocity at the stock damper's knee",
            "assumed";
    }
}
