//! The restrictions a branch of a strut circuit is built from, as data.
//!
//! Every restriction relates its pressure drop `dp` (Pa, upstream minus downstream, upstream the
//! strut) to its flow `Q` (m3/s, positive towards the accumulator) by a law in which the flow
//! rises with the drop, so that chains of them, and the flow split over branches of them, are
//! monotone problems:
//!
//! ```text
//! orifice      dp = rho Q |Q| / (2 C_d^2 a^2) + R_l Q        (turbulent plus laminar part)
//! pack         dp = table(Q), piecewise linear through (0, 0), extrapolated by its end slopes
//! relief       Q  = sign(dp) max(|dp| - p_crack, 0) / R      (its own cracking pressure each way)
//! seal         dp = p_s tanh(Q / Q_s)                        (a floating piston's seal friction)
//! shut-off     blocks while its command is at or above its pull-in current
//! solenoid     an orifice of area y a, its opening y in [0, 1] moving at 1 / t_s towards
//!              0 (energised, closed) or 1; blocks at y = 0 (normally closed: the reverse)
//! proportional the strut's proportional valve (its map, response and blow-off, `valve`)
//! series       dp = sum_k dp_k(Q);     blocks if any element blocks
//! parallel     Q  = sum_k Q_k(dp);     blocks if every element blocks
//! ```
//!
//! A damper pack of the orifice-and-shim kind (a bleed orifice with a shim stack that lifts at a
//! cracking pressure) is a parallel pair of an orifice and a relief ([`Restriction::shim_pack`]).
//! Each controlled element names the command it follows (`control`, 1-based: the strut input's
//! `current_1_a`, `current_2_a`).

use crate::valve::ValveParams;

/// One restriction of a branch, or a series or parallel combination of restrictions.
#[derive(Debug, Clone, PartialEq)]
pub enum Restriction {
    /// A sharp-edged orifice with a laminar part.
    Orifice {
        /// Flow area `a`, m2.
        area_m2: f64,
        /// Discharge coefficient `C_d`.
        discharge_coefficient: f64,
        /// Laminar resistance `R_l`, Pa s/m3 (0: none).
        laminar_pa_s_m3: f64,
    },
    /// A damper pack's measured (or assumed) characteristic: drops against flows.
    Pack {
        /// Flows, m3/s, strictly increasing, including 0 (negative: out of the accumulator).
        flow_m3_s: Vec<f64>,
        /// Pressure drops at those flows, Pa, strictly increasing, 0 at zero flow.
        drop_pa: Vec<f64>,
    },
    /// A relief (blow-off, shim stack) valve: closed below its cracking pressure. Only in
    /// parallel with a restriction that passes flow at every drop.
    Relief {
        /// Cracking drop towards the accumulator, Pa (`inf`: never opens that way).
        crack_in_pa: f64,
        /// Cracking drop out of the accumulator, Pa (`inf`: never opens that way).
        crack_out_pa: f64,
        /// Resistance once open, Pa s/m3.
        resistance_pa_s_m3: f64,
    },
    /// A floating piston's seal friction as a pressure drop (not in parallel).
    Seal {
        /// Breakaway pressure `p_s`: the seal friction over the piston area, Pa.
        breakaway_pa: f64,
        /// Flow `Q_s` over which the friction builds up, m3/s.
        smoothing_m3_s: f64,
    },
    /// An ideal shut-off valve (normally open), switched instantly.
    ShutOff {
        /// The command it follows (1 or 2).
        control: usize,
        /// Current at and above which it is closed, A.
        pull_in_a: f64,
    },
    /// A two-state solenoid valve with its own switching time.
    Solenoid {
        /// The command it follows (1 or 2).
        control: usize,
        /// Current at and above which it is energised, A.
        pull_in_a: f64,
        /// Time to travel fully open to fully closed, s (0: instant).
        switching_time_s: f64,
        /// Whether it is open when not energised.
        normally_open: bool,
        /// Flow area fully open, m2.
        area_m2: f64,
        /// Discharge coefficient fully open.
        discharge_coefficient: f64,
    },
    /// The strut's proportional valve: its map (given when the circuit is built), response and
    /// blow-off.
    Proportional {
        /// The command it follows (1 or 2).
        control: usize,
        /// Its convention, response and blow-off.
        valve: ValveParams,
    },
    /// Elements one after the other.
    Series(Vec<Restriction>),
    /// Elements side by side.
    Parallel(Vec<Restriction>),
}

impl Restriction {
    /// A damper pack of the orifice-and-shim kind: a bleed orifice (area `bleed_m2`, `C_d`
    /// 0.7) in parallel with a shim stack that lifts at `crack_pa` both ways and then passes
    /// `1 / resistance` m3/s per Pa.
    pub fn shim_pack(bleed_m2: f64, crack_pa: f64, resistance_pa_s_m3: f64) -> Self {
        Restriction::Parallel(vec![
            Restriction::Orifice {
                area_m2: bleed_m2,
                discharge_coefficient: 0.7,
                laminar_pa_s_m3: 0.0,
            },
            Restriction::Relief {
                crack_in_pa: crack_pa,
                crack_out_pa: crack_pa,
                resistance_pa_s_m3,
            },
        ])
    }

    /// A pack whose characteristic is `scale` times this pack's drop at every flow (the
    /// sensitivity of a study to an assumed characteristic); other restrictions unchanged,
    /// combinations scaled throughout.
    pub fn scaled(&self, scale: f64) -> Self {
        match self {
            Restriction::Pack { flow_m3_s, drop_pa } => Restriction::Pack {
                flow_m3_s: flow_m3_s.clone(),
                drop_pa: drop_pa.iter().map(|d| d * scale).collect(),
            },
            Restriction::Series(v) => {
                Restriction::Series(v.iter().map(|r| r.scaled(scale)).collect())
            }
            Restriction::Parallel(v) => {
                Restriction::Parallel(v.iter().map(|r| r.scaled(scale)).collect())
            }
            other => other.clone(),
        }
    }

    /// Checks the restriction's data: every number in range, every table monotone, every
    /// relief in parallel with a path that always passes flow, no seal in parallel.
    /// `at` names the restriction in messages (`branch 2, element 1`).
    pub fn validate(&self, at: &str) -> Result<(), String> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("{at}: {name} = {v} must be finite and positive"))
            }
        };
        let control = |c: usize| {
            if c == 1 || c == 2 {
                Ok(())
            } else {
                Err(format!(
                    "{at}: control = {c} must be 1 or 2 (current_1_a, current_2_a)"
                ))
            }
        };
        match self {
            Restriction::Orifice {
                area_m2,
                discharge_coefficient,
                laminar_pa_s_m3,
            } => {
                positive("area_m2", *area_m2)?;
                positive("discharge_coefficient", *discharge_coefficient)?;
                if !(laminar_pa_s_m3.is_finite() && *laminar_pa_s_m3 >= 0.0) {
                    return Err(format!(
                        "{at}: laminar_pa_s_m3 = {laminar_pa_s_m3} must be finite and not negative"
                    ));
                }
                Ok(())
            }
            Restriction::Pack { flow_m3_s, drop_pa } => {
                if flow_m3_s.len() != drop_pa.len() || flow_m3_s.len() < 2 {
                    return Err(format!(
                        "{at}: a pack needs as many drops as flows, at least 2 ({} flows, {} drops)",
                        flow_m3_s.len(),
                        drop_pa.len()
                    ));
                }
                for k in 0..flow_m3_s.len() {
                    let (q, d) = (flow_m3_s[k], drop_pa[k]);
                    if !(q.is_finite() && d.is_finite()) {
                        return Err(format!(
                            "{at}: row {}: flow {q} m3/s, drop {d} Pa must be finite",
                            k + 1
                        ));
                    }
                    if k > 0 && !(q > flow_m3_s[k - 1] && d > drop_pa[k - 1]) {
                        return Err(format!(
                            "{at}: row {}: flow_m3_s and drop_pa must both rise strictly (flow {q} after {}, drop {d} after {})",
                            k + 1,
                            flow_m3_s[k - 1],
                            drop_pa[k - 1]
                        ));
                    }
                    if q == 0.0 && d != 0.0 {
                        return Err(format!(
                            "{at}: row {}: the drop at zero flow must be 0, not {d} Pa",
                            k + 1
                        ));
                    }
                }
                let through_zero = flow_m3_s[0] < 0.0
                    && flow_m3_s[flow_m3_s.len() - 1] > 0.0
                    && flow_m3_s.contains(&0.0);
                if !through_zero {
                    return Err(format!(
                        "{at}: a pack's flows must run from negative through 0 to positive"
                    ));
                }
                Ok(())
            }
            Restriction::Relief {
                crack_in_pa,
                crack_out_pa,
                resistance_pa_s_m3,
            } => {
                for (n, v) in [("crack_in_pa", crack_in_pa), ("crack_out_pa", crack_out_pa)] {
                    if v.is_nan() || *v < 0.0 {
                        return Err(format!("{at}: {n} = {v} must be 0 or more (inf: never)"));
                    }
                }
                positive("resistance_pa_s_m3", *resistance_pa_s_m3)
            }
            Restriction::Seal {
                breakaway_pa,
                smoothing_m3_s,
            } => {
                positive("breakaway_pa", *breakaway_pa)?;
                positive("smoothing_m3_s", *smoothing_m3_s)
            }
            Restriction::ShutOff {
                control: c,
                pull_in_a,
            } => {
                control(*c)?;
                positive("pull_in_a", *pull_in_a)
            }
            Restriction::Solenoid {
                control: c,
                pull_in_a,
                switching_time_s,
                area_m2,
                discharge_coefficient,
                ..
            } => {
                control(*c)?;
                positive("pull_in_a", *pull_in_a)?;
                positive("area_m2", *area_m2)?;
                positive("discharge_coefficient", *discharge_coefficient)?;
                if !(switching_time_s.is_finite() && *switching_time_s >= 0.0) {
                    return Err(format!(
                        "{at}: switching_time_s = {switching_time_s} must be finite and not negative"
                    ));
                }
                Ok(())
            }
            Restriction::Proportional { control: c, .. } => control(*c),
            Restriction::Series(v) | Restriction::Parallel(v) => {
                if v.is_empty() {
                    return Err(format!("{at}: an empty series or parallel group"));
                }
                let parallel = matches!(self, Restriction::Parallel(_));
                for (k, r) in v.iter().enumerate() {
                    let here = format!("{at}.{}", k + 1);
                    match r {
                        Restriction::Relief { .. } if !parallel => {
                            return Err(format!(
                                "{here}: a relief valve belongs in parallel with a path that passes flow below its cracking pressure"
                            ))
                        }
                        Restriction::Seal { .. } | Restriction::ShutOff { .. } if parallel => {
                            return Err(format!(
                                "{here}: a seal or a shut-off valve in parallel needs a restriction in series with it"
                            ))
                        }
                        _ => {}
                    }
                    r.validate(&here)?;
                }
                if parallel && v.iter().all(|r| matches!(r, Restriction::Relief { .. })) {
                    return Err(format!(
                        "{at}: relief valves alone in parallel pass no flow below cracking"
                    ));
                }
                Ok(())
            }
        }
    }
}
