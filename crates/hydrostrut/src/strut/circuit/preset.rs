//! Circuit presets: the 4S4CVD's two layouts as circuits, its predecessor the 4S4, and a passive
//! coil-and-damper baseline. Every number that no public source gives is an assumption, marked
//! `assumed` with what shaped it; to use measured data, replace the pack tables (flows and drops
//! of a damper pack on a flow bench, or the damper's force-velocity curve converted with
//! [`pack_from_force`]) and the charges.
//!
//! ## The 4S4 (Els 2006; the seed, Section 1 and Figure 1)
//! Two accumulators with floating pistons; valve 3 isolates accumulator 2 (closed: only
//! accumulator 1 is compressed, the stiff spring); bypass solenoid valves 1 and 2 across the two
//! damper packs (open: low damping; closed: the oil goes through the packs, high damping);
//! 50 mm piston (stated).
//! - Charges: the seed (Section 5.3, Figure 21) finds the 4S4CVD's 0.27 l at 3.65 MPa to give
//!   the 4S4's soft spring and 0.145 l alone its hard spring. A gas spring's curve under one
//!   static load depends on `P_0 V_0` alone (ideal gas: `F(x) = F_s (V_s / (V_s - A x))^n`,
//!   `V_s / A = P_0 V_0 / F_s`, whatever the piston), so the 4S4's accumulator 1 holds
//!   `P_0 V_0 = 529 J` and both together 986 J. With the 0.5 l total of Uys et al. (2007, as
//!   cited) and one charge pressure: 1.971 MPa, 0.2685 l and 0.2315 l (assumed; Uys et al.'s
//!   "0.1 l and 0.5 l" cannot be both charge volumes at one charge and match Figure 21's
//!   statements, so the seed's own statements win).
//! - Damper packs and bypasses (assumed, shaped by the seed's statements, checked by the tests
//!   and `hydrostrut circuit characterise`): the bypass path (a solenoid orifice with a laminar
//!   part, in parallel with the pack) gives the stiff spring twice the 4S4CVD test unit's 0 A
//!   damping (its lower limit "up to 50 %" below the 4S4's); the packs are linear to 0.25 m/s,
//!   where they give the 4S4CVD's 1.2 A force on the stiff spring, and half as steep above (the
//!   4S4's "more linear increase").
//! - Friction: the 4S4CVD's measured curve times 1.56 (assumed: seal circumference 50/32).
//! - Floating pistons: a 100 N seal friction over a 50 mm piston (assumed), as a drop
//!   `p_s tanh(Q / Q_s)`; their mass (under 1 kg) would add `m / A_fp^2 dQ/dt`, about 0.1 % of
//!   the gas pressure at 10 g, and is left out.
//! - Valves switch in 20 ms (assumed, a fast spool solenoid); energised at 0.75 A, so that the
//!   4S4CVD's handling currents (1.2 A on command 1, 1.5 A on command 2) select the 4S4's
//!   handling state (bypasses closed, valve 3 closed) and 0 A its ride state.
//!
//! ## The passive baseline (the Defender's coil spring and stock damper)
//! A coil carries the static load; the stock damper is a monotube: its rod (the "cylinder",
//! 20 mm) displaces oil into a small gas charge (0.1 l at 2.5 MPa, a weak spring) through the
//! damper valving, a pack whose force-velocity curve is twice the 4S4's ride damping (Els 2006
//! as cited: the 4S4's damping "50 % less" than the baseline for a real comfort gain; assumed
//! shape). Coil rate: the 4S4CVD's soft spring rate at the static load (assumed: the 4S4 was
//! sized to ride like the vehicle's springs in its soft state).

use super::{CircuitBranch, CircuitParams, Coil, Restriction};
use crate::accumulator::AccumulatorParams;
use crate::friction::FrictionCurve;
use crate::strut::{CylinderParams, OilParams};
use crate::valve::{Normally, ValveParams};

/// The presets' names, as `hydrostrut config --topology` takes them.
pub const TOPOLOGIES: &[&str] = &["4s4cvd", "4s4cvd-test", "4s4", "passive"];

/// Mineral oil ISO VG 46 (Shell Tellus S2 V46) at 15 C, kg/m3 (data sheet: 872).
pub const OIL_DENSITY_KG_M3: f64 = 872.0;

/// The 4S4CVD's full layout (the seed, Section 5.3) as a circuit: valve 1 (normally open) in
/// front of 0.11 l, valve 2 (normally closed) in front of 0.16 l, both at 3.65 MPa.
pub fn four_s_four_cvd(friction: &FrictionCurve) -> CircuitParams {
    let acc = |v0: f64| AccumulatorParams {
        charge_pressure_pa: 3.65e6,
        charge_volume_m3: v0,
        ..AccumulatorParams::test_unit()
    };
    let valve = |control: usize, normally: Normally| Restriction::Proportional {
        control,
        valve: ValveParams {
            normally,
            ..ValveParams::default()
        },
    };
    CircuitParams {
        name: "4s4cvd".into(),
        cylinder: CylinderParams::default(),
        oil: OilParams::default(),
        oil_density_kg_m3: OIL_DENSITY_KG_M3,
        friction: friction.clone(),
        coil: None,
        branches: vec![
            CircuitBranch {
                name: "stiff".into(),
                path: valve(1, Normally::Open),
                accumulator: acc(0.11e-3),
            },
            CircuitBranch {
                name: "soft".into(),
                path: valve(2, Normally::Closed),
                accumulator: acc(0.16e-3),
            },
        ],
    }
}

/// The 4S4CVD test unit (the seed, Section 2): one valve in front of 0.16 l at 7 MPa.
pub fn four_s_four_cvd_test(friction: &FrictionCurve) -> CircuitParams {
    CircuitParams {
        name: "4s4cvd-test".into(),
        cylinder: CylinderParams::default(),
        oil: OilParams::default(),
        oil_density_kg_m3: OIL_DENSITY_KG_M3,
        friction: friction.clone(),
        coil: None,
        branches: vec![CircuitBranch {
            name: "only".into(),
            path: Restriction::Proportional {
                control: 1,
                valve: ValveParams::default(),
            },
            accumulator: AccumulatorParams::test_unit(),
        }],
    }
}

/// A damper pack from a damper's force-velocity curve at piston area `area_m2`: `Q = A v`,
/// `dp = F / A` (compression: `v < 0`, `F < 0`, flow out of the strut... into the
/// accumulator, so the signs turn: `Q = -A v`, `dp = -F / A`). `v` must rise and include 0.
pub fn pack_from_force(area_m2: f64, v_m_s: &[f64], force_n: &[f64]) -> Restriction {
    let mut rows: Vec<(f64, f64)> = v_m_s
        .iter()
        .zip(force_n)
        .map(|(v, f)| (-area_m2 * v, -f / area_m2))
        .collect();
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    Restriction::Pack {
        flow_m3_s: rows.iter().map(|r| r.0).collect(),
        drop_pa: rows.iter().map(|r| r.1).collect(),
    }
}

/// The 4S4's pack: linear to `v_knee` with force `f_knee` there, half as steep above, to 1.5 m/s
/// (compression negative); the same both ways (assumed).
fn four_s_four_pack(area_m2: f64, f_knee_n: f64, v_knee: f64) -> Restriction {
    let c = f_knee_n / v_knee;
    let v = [-1.5, -v_knee, 0.0, v_knee, 1.5];
    let f = |v: f64| {
        let a = v.abs();
        let m = if a <= v_knee {
            c * a
        } else {
            f_knee_n + 0.5 * c * (a - v_knee)
        };
        m.copysign(v)
    };
    let force: Vec<f64> = v.iter().map(|&v| f(v)).collect();
    pack_from_force(area_m2, &v, &force)
}

/// Numbers of the 4S4 preset that are assumed (see the module docs), for a study to move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FourSFourData {
    /// The packs' force at the knee velocity, N (the 4S4CVD's 1.2 A force on its stiff spring
    /// at 0.25 m/s).
    pub pack_knee_force_n: f64,
    /// The knee velocity, m/s.
    pub pack_knee_m_s: f64,
    /// The bypass orifice's area, m2.
    pub bypass_area_m2: f64,
    /// The bypass path's laminar resistance, Pa s/m3.
    pub bypass_laminar_pa_s_m3: f64,
}

impl Default for FourSFourData {
    fn default() -> Self {
        Self {
            pack_knee_force_n: FOUR_S_FOUR_KNEE_FORCE_N,
            pack_knee_m_s: 0.25,
            bypass_area_m2: FOUR_S_FOUR_BYPASS_M2,
            bypass_laminar_pa_s_m3: FOUR_S_FOUR_BYPASS_LAMINAR,
        }
    }
}

/// Assumed: the 4S4CVD's 1.2 A damping force on its stiff spring at 0.25 m/s, N (measured by
/// `hydrostrut circuit characterise`).
const FOUR_S_FOUR_KNEE_FORCE_N: f64 = 1500.0;
/// Assumed: the bypass orifice, m2 (twice the 4S4CVD's 0 A damping at 0.3 m/s).
const FOUR_S_FOUR_BYPASS_M2: f64 = 40e-6;
/// Assumed: the bypass path's laminar part, Pa s/m3.
const FOUR_S_FOUR_BYPASS_LAMINAR: f64 = 1e8;

/// The 4S4 (see the module docs) with the default assumed data.
pub fn four_s_four(friction: &FrictionCurve) -> CircuitParams {
    four_s_four_with(friction, &FourSFourData::default())
}

/// The 4S4 with assumed data `d`.
pub fn four_s_four_with(friction: &FrictionCurve, d: &FourSFourData) -> CircuitParams {
    let cylinder = CylinderParams {
        piston_diameter_m: 0.050,
        ..CylinderParams::default()
    };
    let area = std::f64::consts::PI * 0.05f64.powi(2) / 4.0;
    let acc = |v0: f64| AccumulatorParams {
        charge_pressure_pa: 1.971e6,
        charge_volume_m3: v0,
        ..AccumulatorParams::test_unit()
    };
    let seal = Restriction::Seal {
        breakaway_pa: 100.0 / area,
        smoothing_m3_s: 1e-6,
    };
    let solenoid = |control: usize, area_m2: f64| Restriction::Solenoid {
        control,
        pull_in_a: 0.75,
        switching_time_s: 0.02,
        normally_open: true,
        area_m2,
        discharge_coefficient: 0.7,
    };
    let bypassed = || {
        Restriction::Parallel(vec![
            four_s_four_pack(area, d.pack_knee_force_n, d.pack_knee_m_s),
            Restriction::Series(vec![
                solenoid(1, d.bypass_area_m2),
                Restriction::Orifice {
                    area_m2: 4.0 * d.bypass_area_m2,
                    discharge_coefficient: 0.7,
                    laminar_pa_s_m3: d.bypass_laminar_pa_s_m3,
                },
            ]),
        ])
    };
    CircuitParams {
        name: "4s4".into(),
        cylinder,
        oil: OilParams {
            volume_m3: 0.6e-3,
            strut_side_volume_m3: 0.3e-3,
            ..OilParams::default()
        },
        oil_density_kg_m3: OIL_DENSITY_KG_M3,
        friction: friction.scaled(50.0 / 32.0).expect("a positive factor"),
        coil: None,
        branches: vec![
            CircuitBranch {
                name: "stiff".into(),
                path: Restriction::Series(vec![seal.clone(), bypassed()]),
                accumulator: acc(0.2685e-3),
            },
            CircuitBranch {
                name: "soft".into(),
                path: Restriction::Series(vec![
                    Restriction::ShutOff {
                        control: 2,
                        pull_in_a: 0.75,
                    },
                    seal,
                    bypassed(),
                ]),
                accumulator: acc(0.2315e-3),
            },
        ],
    }
}

/// Numbers of the passive preset that are assumed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PassiveData {
    /// Coil rate, N/m.
    pub coil_rate_n_m: f64,
    /// Coil preload at zero displacement, N.
    pub coil_preload_n: f64,
    /// The damper's force at 0.25 m/s, N (twice the 4S4's ride damping there).
    pub damper_force_n: f64,
}

impl Default for PassiveData {
    fn default() -> Self {
        Self {
            coil_rate_n_m: 60e3,
            coil_preload_n: 5.0e3,
            damper_force_n: 800.0,
        }
    }
}

/// The passive baseline (see the module docs) with the default assumed data.
pub fn passive(friction: &FrictionCurve) -> CircuitParams {
    passive_with(friction, &PassiveData::default())
}

/// The passive baseline with assumed data `d`.
pub fn passive_with(friction: &FrictionCurve, d: &PassiveData) -> CircuitParams {
    let rod = 0.020;
    let area = std::f64::consts::PI * rod * rod / 4.0;
    // a digressive stock damper: linear to 0.25 m/s, a third as steep above (assumed shape)
    let c = d.damper_force_n / 0.25;
    let v = [-1.5, -0.25, 0.0, 0.25, 1.5];
    let f: Vec<f64> = v
        .iter()
        .map(|&v: &f64| {
            let a = v.abs();
            let m = if a <= 0.25 {
                c * a
            } else {
                d.damper_force_n + c / 3.0 * (a - 0.25)
            };
            m.copysign(v)
        })
        .collect();
    CircuitParams {
        name: "passive".into(),
        cylinder: CylinderParams {
            piston_diameter_m: rod,
            ..CylinderParams::default()
        },
        oil: OilParams {
            volume_m3: 0.3e-3,
            strut_side_volume_m3: 0.2e-3,
            ..OilParams::default()
        },
        oil_density_kg_m3: OIL_DENSITY_KG_M3,
        friction: friction.scaled(0.5).expect("a positive factor"),
        coil: Some(Coil {
            rate_n_m: d.coil_rate_n_m,
            preload_n: d.coil_preload_n,
        }),
        branches: vec![CircuitBranch {
            name: "damper".into(),
            path: pack_from_force(area, &v, &f),
            accumulator: AccumulatorParams {
                charge_pressure_pa: 2.5e6,
                charge_volume_m3: 0.1e-3,
                ..AccumulatorParams::test_unit()
            },
        }],
    }
}

/// The preset called `name` (one of [`TOPOLOGIES`]).
pub fn by_name(name: &str, friction: &FrictionCurve) -> Option<CircuitParams> {
    Some(match name {
        "4s4cvd" => four_s_four_cvd(friction),
        "4s4cvd-test" => four_s_four_cvd_test(friction),
        "4s4" => four_s_four(friction),
        "passive" => passive(friction),
        _ => return None,
    })
}
