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
//!   the 4S4's soft spring and 0.145 l alone its hard spring. On the vehicle both struts rest
//!   at one ride height under one load, charged to carry it; a gas spring's rate there is
//!   `n F A / V_s` with `V_s` the static gas volume, so the springs match where `V_s / A` does:
//!   the 4S4CVD at ride height (80 mm in) holds 0.206 l of gas, 0.256 m of its piston area, so
//!   the 4S4 needs 0.503 l static and 0.660 l charged in all, 0.354 l of it in accumulator 1
//!   (the 0.145 l share of 0.27 l) and 0.306 l in accumulator 2, one charge pressure (1.971 MPa
//!   before levelling) (assumed: Uys et al.'s "0.1 l and 0.5 l", as the seed cites them, are
//!   optimum volumes of another geometry and cannot be both charge volumes here and match
//!   Figure 21's statements, so the seed's own statements win).
//! - Damper packs and bypasses (assumed, shaped by the seed's statements and checked by the
//!   tests and `hydrostrut study successor`'s `characteristics.md`): the bypass path (a
//!   solenoid orifice in series with a laminar passage, in parallel with the pack) is laminar,
//!   so that the stiff spring's low damping is twice the 4S4CVD test unit's 0 A damping (its
//!   lower limit "up to 50 %" below the 4S4's) and the soft spring's, which halves it, four
//!   times the 4S4CVD's soft 0 A damping (the seed: "around four times less"; the two
//!   statements hold together only for a near-linear bypass against the 4S4CVD's near-quadratic
//!   valve); the packs are linear to 0.2 m/s, where they give the 4S4CVD's 1.2 A rebound force
//!   on the stiff spring, and half as steep above (the 4S4's "more linear increase").
//! - Friction: the 4S4CVD's measured curve times 1.56 (assumed: seal circumference 50/32).
//! - Floating pistons: a 30 N seal friction over a 50 mm piston (assumed), as a drop
//!   `p_s tanh(Q / Q_s)`; their mass (under 1 kg) would add `m / A_fp^2 dQ/dt`, about 0.1 % of
//!   the gas pressure at 10 g, and is left out.
//! - Valves switch in 20 ms (assumed, a fast spool solenoid); energised at 0.75 A, so that the
//!   4S4CVD's handling currents (1.2 A on command 1, 1.5 A on command 2) select the 4S4's
//!   handling state (bypasses closed, valve 3 closed) and 0 A its ride state.
//!
//! ## The passive baseline (the Defender's coil spring and stock damper)
//! A coil carries the static load; the stock damper is its valving (a pack whose force-velocity
//! curve is twice the 4S4's ride damping: Els 2006 as cited, the 4S4's damping "50 % less" than
//! the baseline for a real comfort gain; digressive, assumed shape) between the damper's piston
//! (the "cylinder", 46 mm, assumed) and a large, soft gas volume (2 l at 1.2 MPa, assumed: it
//! keeps the oil above cavitation as a damper's gas charge does, and adds under 3 kN/m to the
//! coil). Coil rate 40 kN/m: the 4S4CVD's soft spring rate at the static load (assumed: the
//! 4S4 was sized to ride like the vehicle's springs in its soft state); levelling sets its
//! preload.

use super::params::CircuitSection;
use super::{CircuitBranch, CircuitParams, Coil, Restriction};
use crate::accumulator::AccumulatorParams;
use crate::error::ConfigError;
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

/// A damper pack from a damper's force-velocity curve at piston area `area_m2` (the sign
/// convention's: compression `v < 0` with `F < 0`): compression sends the flow `Q = -A v`
/// towards the accumulator against the drop `dp = -F / A`. `v` must rise and include 0.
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
    let top = (1.5f64).max(2.0 * v_knee);
    let v = [-top, -v_knee, 0.0, v_knee, top];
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

/// The 4S4's cylinder, oil and accumulators (see the module docs).
pub fn four_s_four_parts() -> (CylinderParams, OilParams, [AccumulatorParams; 2]) {
    let acc = |v0: f64| AccumulatorParams {
        charge_pressure_pa: 1.971e6,
        charge_volume_m3: v0,
        ..AccumulatorParams::test_unit()
    };
    (
        CylinderParams {
            piston_diameter_m: 0.050,
            ..CylinderParams::default()
        },
        OilParams {
            volume_m3: 0.6e-3,
            strut_side_volume_m3: 0.3e-3,
            ..OilParams::default()
        },
        [acc(0.354e-3), acc(0.306e-3)],
    )
}

/// The 4S4 with the default assumed data (see the module docs).
pub fn four_s_four(friction: &FrictionCurve) -> CircuitParams {
    let (cylinder, oil, acc) = four_s_four_parts();
    four_s_four_with(cylinder, oil, acc, friction, &CircuitSection::default())
        .expect("the defaults are valid")
}

/// The 4S4 on `cylinder`, `oil` and accumulators `acc` (stiff, soft), its cylinder friction
/// the measured curve `friction` scaled, with the assumed data `d`.
pub fn four_s_four_with(
    cylinder: CylinderParams,
    oil: OilParams,
    acc: [AccumulatorParams; 2],
    friction: &FrictionCurve,
    d: &CircuitSection,
) -> Result<CircuitParams, ConfigError> {
    Ok(CircuitParams {
        name: "4s4".into(),
        cylinder,
        oil,
        oil_density_kg_m3: OIL_DENSITY_KG_M3,
        friction: friction.scaled(d.friction_scale)?,
        coil: None,
        branches: four_s_four_branches(&cylinder, acc, d),
    })
}

/// The 4S4's branches (stiff, soft) on `cylinder` and accumulators `acc`, with the assumed
/// data `d`.
pub fn four_s_four_branches(
    cylinder: &CylinderParams,
    acc: [AccumulatorParams; 2],
    d: &CircuitSection,
) -> Vec<CircuitBranch> {
    let area = std::f64::consts::PI * cylinder.piston_diameter_m.powi(2) / 4.0;
    // the floating piston is taken to be of the cylinder's diameter
    // the friction builds up over 5 mm/s of the floating piston (a seal's stiction, smoothed
    // for the implicit solve)
    let seal = Restriction::Seal {
        breakaway_pa: d.floating_piston_friction_n / area,
        smoothing_m3_s: 5e-3 * area,
    };
    // the bypass's drop scaled by s at every flow: its areas / sqrt(s), its laminar part x s
    let bypass_area = d.bypass_area_m2 / d.bypass_drop_scale.sqrt();
    let solenoid = |control: usize| Restriction::Solenoid {
        control,
        pull_in_a: d.pull_in_a,
        switching_time_s: d.switching_time_s,
        normally_open: true,
        area_m2: bypass_area,
        discharge_coefficient: 0.7,
    };
    let bypassed = || {
        Restriction::Parallel(vec![
            four_s_four_pack(area, d.pack_knee_force_n, d.pack_knee_velocity_m_s),
            Restriction::Series(vec![
                solenoid(1),
                Restriction::Orifice {
                    area_m2: 4.0 * bypass_area,
                    discharge_coefficient: 0.7,
                    laminar_pa_s_m3: d.bypass_laminar_pa_s_m3 * d.bypass_drop_scale,
                },
            ]),
        ])
    };
    vec![
        CircuitBranch {
            name: "stiff".into(),
            path: Restriction::Series(vec![seal.clone(), bypassed()]),
            accumulator: acc[0],
        },
        CircuitBranch {
            name: "soft".into(),
            path: Restriction::Series(vec![
                Restriction::ShutOff {
                    control: 2,
                    pull_in_a: d.pull_in_a,
                },
                seal,
                bypassed(),
            ]),
            accumulator: acc[1],
        },
    ]
}

/// The passive baseline's cylinder (the damper's piston), oil and gas volume (see the module
/// docs).
pub fn passive_parts() -> (CylinderParams, OilParams, AccumulatorParams) {
    (
        CylinderParams {
            piston_diameter_m: 0.046,
            ..CylinderParams::default()
        },
        OilParams {
            volume_m3: 0.4e-3,
            strut_side_volume_m3: 0.2e-3,
            ..OilParams::default()
        },
        AccumulatorParams {
            charge_pressure_pa: 1.2e6,
            charge_volume_m3: 2.0e-3,
            ..AccumulatorParams::test_unit()
        },
    )
}

/// The passive section defaults (a friction scale of 0.5).
pub fn passive_section() -> CircuitSection {
    CircuitSection {
        friction_scale: 0.5,
        ..CircuitSection::default()
    }
}

/// The passive baseline with the default assumed data (see the module docs).
pub fn passive(friction: &FrictionCurve) -> CircuitParams {
    let (cylinder, oil, acc) = passive_parts();
    passive_with(cylinder, oil, acc, friction, &passive_section()).expect("the defaults are valid")
}

/// The passive baseline on `cylinder` (the damper's rod), `oil` and gas charge `acc`, with the
/// assumed data `d`.
pub fn passive_with(
    cylinder: CylinderParams,
    oil: OilParams,
    acc: AccumulatorParams,
    friction: &FrictionCurve,
    d: &CircuitSection,
) -> Result<CircuitParams, ConfigError> {
    Ok(CircuitParams {
        name: "passive".into(),
        cylinder,
        oil,
        oil_density_kg_m3: OIL_DENSITY_KG_M3,
        friction: friction.scaled(d.friction_scale)?,
        coil: Some(Coil {
            rate_n_m: d.coil_rate_n_m,
            preload_n: d.coil_preload_n,
        }),
        branches: vec![passive_branch(&cylinder, acc, d)],
    })
}

/// The passive baseline's one branch (its damper valving in front of the gas charge `acc`)
/// on `cylinder`, with the assumed data `d`.
pub fn passive_branch(
    cylinder: &CylinderParams,
    acc: AccumulatorParams,
    d: &CircuitSection,
) -> CircuitBranch {
    let area = std::f64::consts::PI * cylinder.piston_diameter_m.powi(2) / 4.0;
    // a digressive stock damper: linear to the knee, a third as steep above (assumed shape)
    let (f_k, v_k) = (d.damper_force_n, d.damper_knee_m_s);
    let c = f_k / v_k;
    let top = (1.5f64).max(2.0 * v_k);
    let v = [-top, -v_k, 0.0, v_k, top];
    let f: Vec<f64> = v
        .iter()
        .map(|&v: &f64| {
            let a = v.abs();
            let m = if a <= v_k {
                c * a
            } else {
                f_k + c / 3.0 * (a - v_k)
            };
            m.copysign(v)
        })
        .collect();
    CircuitBranch {
        name: "damper".into(),
        path: pack_from_force(area, &v, &f),
        accumulator: acc,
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
