//! A circuit of the user's own topology, as configuration files describe it (`layout =
//! "circuit"`): a `[hydraulics]` section, one `[[branch]]` table per branch (its name and its
//! restrictions from the strut to the accumulator, in series), branch `i`'s accumulator the
//! configuration's `[accumulator_i]` section. Every element kind's fields are declared once in
//! the parameter table ([`ELEMENT_KINDS`]: key, unit, default, bounds, meaning), so files, the
//! printed configuration and the validation messages read them from there.
//!
//! ```toml
//! [[branch]]
//! name = "soft"
//! path = [
//!   { kind = "shut_off", control = 2, pull_in_a = 0.75 },
//!   { kind = "parallel", elements = [
//!     { kind = "damper", velocity_m_s = [-1.5, 0.0, 1.5], force_n = [-3000.0, 0.0, 3000.0] },
//!     { kind = "orifice", area_m2 = 2e-4, discharge_coefficient = 0.7, laminar_pa_s_m3 = 1.9e8 },
//!   ] },
//! ]
//! ```
//!
//! The laws are [`Restriction`]'s; a `proportional` element is the strut's proportional valve
//! whose map, response and blow-off are the configuration's `[valve_N]` section for its command
//! `N`. [`Element::restriction`] checks each element against the table and the law's own
//! conditions (a table that rises through zero, a relief only in parallel) and names it
//! (`branch 2 (soft), element 1.2 (orifice): orifice.area_m2 = ...`).

use super::Restriction;
use crate::error::ConfigError;
use crate::params::{Bound, ParamSpec, Parameters};
use crate::valve::{Normally, ValveParams};

/// The `[hydraulics]` section.
pub const HYDRAULICS: &str = "hydraulics";

/// The most elements in one series path or parallel group.
pub const MAX_GROUP: usize = 16;
/// The deepest nesting of groups.
pub const MAX_DEPTH: usize = 6;
/// The most rows of a pack or damper table.
pub const MAX_ROWS: usize = 256;

crate::parameters! {
    /// The `[hydraulics]` section of a described circuit.
    #[derive(Debug, Clone, Copy, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    pub struct HydraulicsSection, keys HydraulicsKeys {
        /// Oil density `rho` for the orifice laws, kg/m3.
        oil_density_kg_m3: f64 = super::preset::OIL_DENSITY_KG_M3, "kg/m3", Bound::Within(500.0, 1500.0),
            "oil density in the orifice laws",
            "Shell Tellus S2 V46 data sheet, 15 C";
        /// The cylinder's friction as a multiple of the `[friction]` table.
        friction_scale: f64 = 1.0, "-", Bound::Within(1e-3, 1e3),
            "the cylinder's friction as a multiple of the [friction] table",
            "1: the table as measured";
        /// A coil spring's rate beside the cylinder, N/m (0 with no preload: no coil).
        coil_rate_n_m: f64 = 0.0, "N/m", Bound::Within(0.0, 1e8),
            "rate of a coil spring beside the cylinder (0 and a zero preload: no coil)",
            "none";
        /// The coil's preload at zero displacement, N.
        coil_preload_n: f64 = 0.0, "N", Bound::Within(0.0, 1e6),
            "coil preload at zero strut displacement, positive compressed (levelling scales it)",
            "none";
    }
}

macro_rules! element_tables {
    ($( $(#[$doc:meta])* $name:ident, $keys:ident, $kind:literal, $what:literal {
        $( $(#[doc = $fdoc:literal])* $field:ident : $ty:ty = $default:expr, $unit:literal, $bound:expr, $meaning:literal; )*
    } )*) => {
        $(
            crate::parameters! {
                $(#[$doc])*
                #[derive(Debug, Clone, PartialEq)]
                #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
                #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
                pub struct $name, keys $keys {
                    $( $(#[doc = $fdoc])* $field: $ty = $default, $unit, $bound, $meaning, "given in the file"; )*
                }
            }
        )*

        /// Every element kind: its name in files, what it is, and its fields' table.
        pub const ELEMENT_KINDS: &[(&str, &str, &[ParamSpec])] = &[
            $( ($kind, $what, <$name as Parameters>::SPECS), )*
            ("series", "elements one after the other: dp = sum dp_k(Q)", &[GROUP_SPEC]),
            ("parallel", "elements side by side: Q = sum Q_k(dp)", &[GROUP_SPEC]),
        ];
    };
}

/// The `elements` field of a series or parallel group.
pub const GROUP_SPEC: ParamSpec = ParamSpec {
    key: "elements",
    unit: "-",
    kind: crate::params::Kind::Text,
    bound: Bound::Any,
    default: "[]",
    meaning: "the group's elements, 1 to 16, each an inline table with its kind",
    source: "given in the file",
};

element_tables! {
    /// A sharp-edged orifice with a laminar part.
    OrificeElement, OrificeKeys, "orifice", "a fixed orifice: dp = rho Q|Q| / (2 C_d^2 a^2) + R_l Q" {
        /// Flow area `a`, m2.
        area_m2: f64 = 1e-5, "m2", Bound::Within(1e-12, 1e-1), "flow area";
        /// Discharge coefficient `C_d`.
        discharge_coefficient: f64 = 0.7, "-", Bound::Within(0.05, 1.0), "discharge coefficient";
        /// Laminar resistance `R_l`, Pa s/m3.
        laminar_pa_s_m3: f64 = 0.0, "Pa s/m3", Bound::Within(0.0, 1e15), "laminar resistance (0: none)";
    }
    /// A damper pack's flow-bench characteristic.
    PackElement, PackKeys, "pack", "a damper pack's characteristic, piecewise linear through (0, 0)" {
        /// Flows, m3/s, rising through 0 (negative: out of the accumulator).
        flow_m3_s: Vec<f64> = vec![-1e-3, 0.0, 1e-3], "m3/s", Bound::Within(-1.0, 1.0), "flows, rising from negative through 0 (positive: into the accumulator)";
        /// Drops at those flows, Pa, rising, 0 at zero flow.
        drop_pa: Vec<f64> = vec![-1e6, 0.0, 1e6], "Pa", Bound::Within(-1e9, 1e9), "pressure drops at those flows, rising, 0 at zero flow";
    }
    /// A damper pack given as the damper's force-velocity curve at the strut's piston area.
    DamperElement, DamperKeys, "damper", "a damper pack from its force-velocity curve at the piston area (compression negative): Q = -A v, dp = -F / A" {
        /// Strut velocities, m/s, rising through 0.
        velocity_m_s: Vec<f64> = vec![-1.0, 0.0, 1.0], "m/s", Bound::Within(-100.0, 100.0), "strut velocities, rising from negative through 0";
        /// Damping forces at those velocities, N (the sign convention's).
        force_n: Vec<f64> = vec![-1000.0, 0.0, 1000.0], "N", Bound::Within(-1e7, 1e7), "damping forces at those velocities (negative in compression)";
    }
    /// A bleed orifice with a shim stack that lifts at a cracking pressure.
    ShimPackElement, ShimPackKeys, "shim_pack", "a bleed orifice (C_d 0.7) in parallel with a shim stack that lifts at the cracking drop both ways" {
        /// Bleed orifice area, m2.
        bleed_m2: f64 = 1e-6, "m2", Bound::Within(1e-12, 1e-1), "bleed orifice area";
        /// Cracking drop, Pa.
        crack_pa: f64 = 1e6, "Pa", Bound::Within(0.0, 1e9), "drop at which the shims lift";
        /// Resistance of the lifted shims, Pa s/m3.
        resistance_pa_s_m3: f64 = 1e9, "Pa s/m3", Bound::Within(1.0, 1e15), "resistance of the lifted shims";
    }
    /// A relief (blow-off) valve; only in parallel with a path that passes flow.
    ReliefElement, ReliefKeys, "relief", "a relief valve, closed below its cracking drop (only in parallel): Q = sign(dp) max(|dp| - p_crack, 0) / R" {
        /// Cracking drop towards the accumulator, Pa.
        crack_in_pa: f64 = 1e6, "Pa", Bound::OrNever(0.0, 1e9), "cracking drop towards the accumulator (inf: never opens that way)";
        /// Cracking drop out of the accumulator, Pa.
        crack_out_pa: f64 = 1e6, "Pa", Bound::OrNever(0.0, 1e9), "cracking drop out of the accumulator (inf: never opens that way)";
        /// Resistance once open, Pa s/m3.
        resistance_pa_s_m3: f64 = 1e9, "Pa s/m3", Bound::Within(1.0, 1e15), "resistance once open";
    }
    /// A floating piston's seal friction as a pressure drop; not in parallel.
    SealElement, SealKeys, "seal", "a floating piston's seal friction as a drop: dp = p_s tanh(Q / Q_s) (not in parallel)" {
        /// Breakaway pressure `p_s`, Pa.
        breakaway_pa: f64 = 1e4, "Pa", Bound::Within(1e-3, 1e8), "seal friction over the floating piston's area";
        /// Flow `Q_s` over which it builds up, m3/s.
        smoothing_m3_s: f64 = 1e-5, "m3/s", Bound::Within(1e-12, 1.0), "flow over which the friction builds up";
    }
    /// An ideal shut-off valve, normally open; not in parallel.
    ShutOffElement, ShutOffKeys, "shut_off", "an ideal shut-off valve, closed while its command is at or above pull-in (not in parallel)" {
        /// The command it follows (1: current_1_a, 2: current_2_a).
        control: usize = 1, "-", Bound::Within(1.0, 2.0), "the command it follows (1: current_1_a, 2: current_2_a)";
        /// Pull-in current, A.
        pull_in_a: f64 = 0.75, "A", Bound::Within(1e-3, 50.0), "command at and above which it is closed";
    }
    /// A two-state solenoid valve with its switching time.
    SolenoidElement, SolenoidKeys, "solenoid", "a two-state solenoid valve: an orifice of area y a, its opening y moving at 1 / t_s" {
        /// The command it follows.
        control: usize = 1, "-", Bound::Within(1.0, 2.0), "the command it follows (1: current_1_a, 2: current_2_a)";
        /// Pull-in current, A.
        pull_in_a: f64 = 0.75, "A", Bound::Within(1e-3, 50.0), "command at and above which it is energised";
        /// Switching time, s.
        switching_time_s: f64 = 0.02, "s", Bound::Within(0.0, 10.0), "time from fully open to fully closed (0: instant)";
        /// State when not energised.
        normally: Normally = Normally::Open, "-", Bound::Any, "\"open\" or \"closed\" when not energised";
        /// Flow area fully open, m2.
        area_m2: f64 = 1e-5, "m2", Bound::Within(1e-12, 1e-1), "flow area fully open";
        /// Discharge coefficient fully open.
        discharge_coefficient: f64 = 0.7, "-", Bound::Within(0.05, 1.0), "discharge coefficient fully open";
    }
    /// The strut's proportional valve; its map, response and blow-off are `[valve_N]`'s.
    ProportionalElement, ProportionalKeys, "proportional", "the proportional valve: map, response and blow-off of the [valve_N] section of its command N" {
        /// The command it follows, and the `[valve_N]` section it is.
        control: usize = 1, "-", Bound::Within(1.0, 2.0), "the command it follows and its [valve_N] section (1 or 2)";
    }
}

/// A series or parallel group.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Group {
    /// The elements, 1 to [`MAX_GROUP`].
    pub elements: Vec<Element>,
}

/// One element of a branch's path, as files write it: `kind` and the kind's fields. Read field
/// by field against the kind's table, so that a message names the
/// field (`solenoid.control cannot take the value -1`).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(tag = "kind", rename_all = "snake_case"))]
#[allow(missing_docs)]
pub enum Element {
    Orifice(OrificeElement),
    Pack(PackElement),
    Damper(DamperElement),
    ShimPack(ShimPackElement),
    Relief(ReliefElement),
    Seal(SealElement),
    ShutOff(ShutOffElement),
    Solenoid(SolenoidElement),
    Proportional(ProportionalElement),
    Series(Group),
    Parallel(Group),
}

/// One `[[branch]]` table.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct BranchSection {
    /// What the branch is called in messages and tables.
    pub name: String,
    /// Its restrictions from the strut to the accumulator, in series (1 to [`MAX_GROUP`]).
    pub path: Vec<Element>,
}

impl Element {
    /// The element's kind as files write it.
    pub fn kind(&self) -> &'static str {
        match self {
            Element::Orifice(_) => "orifice",
            Element::Pack(_) => "pack",
            Element::Damper(_) => "damper",
            Element::ShimPack(_) => "shim_pack",
            Element::Relief(_) => "relief",
            Element::Seal(_) => "seal",
            Element::ShutOff(_) => "shut_off",
            Element::Solenoid(_) => "solenoid",
            Element::Proportional(_) => "proportional",
            Element::Series(_) => "series",
            Element::Parallel(_) => "parallel",
        }
    }

    /// The restriction this element describes, checked against the parameter table: `at`
    /// names it, `area_m2` is the strut's piston area (for a damper curve), `valves` the
    /// `[valve_N]` sections a proportional element takes (`valves[N - 1]`), `depth` its nesting.
    pub fn restriction(
        &self,
        at: &str,
        area_m2: f64,
        valves: &[Option<&ValveParams>],
        depth: usize,
    ) -> Result<Restriction, ConfigError> {
        let here = format!("{at} ({})", self.kind());
        let err = |m: String| ConfigError::Other(format!("{here}: {m}"));
        let r = match self {
            Element::Orifice(e) => {
                e.validate(self.kind()).map_err(|e| err(e.to_string()))?;
                Restriction::Orifice {
                    area_m2: e.area_m2,
                    discharge_coefficient: e.discharge_coefficient,
                    laminar_pa_s_m3: e.laminar_pa_s_m3,
                }
            }
            Element::Pack(e) => {
                rows(&here, "pack", &e.flow_m3_s, PackElement::SPECS[0])?;
                rows(&here, "pack", &e.drop_pa, PackElement::SPECS[1])?;
                Restriction::Pack {
                    flow_m3_s: e.flow_m3_s.clone(),
                    drop_pa: e.drop_pa.clone(),
                }
            }
            Element::Damper(e) => {
                rows(&here, "damper", &e.velocity_m_s, DamperElement::SPECS[0])?;
                rows(&here, "damper", &e.force_n, DamperElement::SPECS[1])?;
                if e.velocity_m_s.len() != e.force_n.len() {
                    return Err(err(format!(
                        "{} velocities and {} forces: a damper curve needs one force per velocity",
                        e.velocity_m_s.len(),
                        e.force_n.len()
                    )));
                }
                super::preset::pack_from_force(area_m2, &e.velocity_m_s, &e.force_n)
            }
            Element::ShimPack(e) => {
                e.validate(self.kind()).map_err(|e| err(e.to_string()))?;
                Restriction::shim_pack(e.bleed_m2, e.crack_pa, e.resistance_pa_s_m3)
            }
            Element::Relief(e) => {
                e.validate(self.kind()).map_err(|e| err(e.to_string()))?;
                Restriction::Relief {
                    crack_in_pa: e.crack_in_pa,
                    crack_out_pa: e.crack_out_pa,
                    resistance_pa_s_m3: e.resistance_pa_s_m3,
                }
            }
            Element::Seal(e) => {
                e.validate(self.kind()).map_err(|e| err(e.to_string()))?;
                Restriction::Seal {
                    breakaway_pa: e.breakaway_pa,
                    smoothing_m3_s: e.smoothing_m3_s,
                }
            }
            Element::ShutOff(e) => {
                e.validate(self.kind()).map_err(|e| err(e.to_string()))?;
                Restriction::ShutOff {
                    control: e.control,
                    pull_in_a: e.pull_in_a,
                }
            }
            Element::Solenoid(e) => {
                e.validate(self.kind()).map_err(|e| err(e.to_string()))?;
                Restriction::Solenoid {
                    control: e.control,
                    pull_in_a: e.pull_in_a,
                    switching_time_s: e.switching_time_s,
                    normally_open: e.normally == Normally::Open,
                    area_m2: e.area_m2,
                    discharge_coefficient: e.discharge_coefficient,
                }
            }
            Element::Proportional(e) => {
                e.validate(self.kind()).map_err(|e| err(e.to_string()))?;
                let valve = valves.get(e.control - 1).copied().flatten().ok_or_else(|| {
                    err(format!(
                        "a proportional valve on command {0} needs a [valve_{0}] section (its map, response and blow-off)",
                        e.control
                    ))
                })?;
                Restriction::Proportional {
                    control: e.control,
                    valve: valve.clone(),
                }
            }
            Element::Series(g) | Element::Parallel(g) => {
                let parallel = matches!(self, Element::Parallel(_));
                let inner = group(&here, &g.elements, parallel, area_m2, valves, depth + 1)?;
                if matches!(self, Element::Series(_)) {
                    Restriction::Series(inner)
                } else {
                    Restriction::Parallel(inner)
                }
            }
        };
        Ok(r)
    }

    /// The element describing restriction `r` (a proportional valve by its command; a pack as
    /// its flow table): what `hydrostrut config --as-circuit` writes.
    pub fn describe(r: &Restriction) -> Element {
        match r {
            Restriction::Orifice {
                area_m2,
                discharge_coefficient,
                laminar_pa_s_m3,
            } => Element::Orifice(OrificeElement {
                area_m2: *area_m2,
                discharge_coefficient: *discharge_coefficient,
                laminar_pa_s_m3: *laminar_pa_s_m3,
            }),
            Restriction::Pack { flow_m3_s, drop_pa } => Element::Pack(PackElement {
                flow_m3_s: flow_m3_s.clone(),
                drop_pa: drop_pa.clone(),
            }),
            Restriction::Relief {
                crack_in_pa,
                crack_out_pa,
                resistance_pa_s_m3,
            } => Element::Relief(ReliefElement {
                crack_in_pa: *crack_in_pa,
                crack_out_pa: *crack_out_pa,
                resistance_pa_s_m3: *resistance_pa_s_m3,
            }),
            Restriction::Seal {
                breakaway_pa,
                smoothing_m3_s,
            } => Element::Seal(SealElement {
                breakaway_pa: *breakaway_pa,
                smoothing_m3_s: *smoothing_m3_s,
            }),
            Restriction::ShutOff { control, pull_in_a } => Element::ShutOff(ShutOffElement {
                control: *control,
                pull_in_a: *pull_in_a,
            }),
            Restriction::Solenoid {
                control,
                pull_in_a,
                switching_time_s,
                normally_open,
                area_m2,
                discharge_coefficient,
            } => Element::Solenoid(SolenoidElement {
                control: *control,
                pull_in_a: *pull_in_a,
                switching_time_s: *switching_time_s,
                normally: if *normally_open {
                    Normally::Open
                } else {
                    Normally::Closed
                },
                area_m2: *area_m2,
                discharge_coefficient: *discharge_coefficient,
            }),
            Restriction::Proportional { control, .. } => {
                Element::Proportional(ProportionalElement { control: *control })
            }
            Restriction::Series(v) => Element::Series(Group {
                elements: v.iter().map(Element::describe).collect(),
            }),
            Restriction::Parallel(v) => Element::Parallel(Group {
                elements: v.iter().map(Element::describe).collect(),
            }),
        }
    }
}

/// A branch's path (`depth` 0, in series) or a group's elements as restrictions; a relief
/// belongs in parallel (with a path that passes flow), a seal or a shut-off valve in series.
pub fn group(
    at: &str,
    elements: &[Element],
    parallel: bool,
    area_m2: f64,
    valves: &[Option<&ValveParams>],
    depth: usize,
) -> Result<Vec<Restriction>, ConfigError> {
    if depth > MAX_DEPTH {
        return Err(ConfigError::Other(format!(
            "{at}: groups nest at most {MAX_DEPTH} deep"
        )));
    }
    if elements.is_empty() || elements.len() > MAX_GROUP {
        return Err(ConfigError::Other(format!(
            "{at}: a path or group holds 1 to {MAX_GROUP} elements, not {}",
            elements.len()
        )));
    }
    elements
        .iter()
        .enumerate()
        .map(|(k, e)| {
            let here = if depth == 0 {
                format!("{at}, element {}", k + 1)
            } else {
                format!("{at}.{}", k + 1)
            };
            match e {
                Element::Relief(_) if !parallel => {
                    return Err(ConfigError::Other(format!(
                        "{here} (relief): a relief valve belongs in a parallel group, beside a path that passes flow below its cracking pressure"
                    )))
                }
                Element::Seal(_) | Element::ShutOff(_) if parallel => {
                    return Err(ConfigError::Other(format!(
                        "{here} ({}): a seal or a shut-off valve in parallel needs a restriction in series with it",
                        e.kind()
                    )))
                }
                _ => {}
            }
            e.restriction(&here, area_m2, valves, depth)
        })
        .collect()
}

/// Checks a table column of element `name`: 2 to [`MAX_ROWS`] rows, each within `spec`'s
/// bound.
fn rows(at: &str, name: &str, v: &[f64], spec: ParamSpec) -> Result<(), ConfigError> {
    if v.len() < 2 || v.len() > MAX_ROWS {
        return Err(ConfigError::Other(format!(
            "{at}: {name}.{} holds 2 to {MAX_ROWS} rows, not {}",
            spec.key,
            v.len()
        )));
    }
    for (k, x) in v.iter().enumerate() {
        spec.check(name, *x)
            .map_err(|e| ConfigError::Other(format!("{at}: row {}: {e}", k + 1)))?;
    }
    Ok(())
}
