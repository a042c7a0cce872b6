//! The circuit strut: built from a [`CircuitParams`], stepped as a
//! [`StrutModel`](crate::strut::StrutModel) (its `step` module).
//!
//! A step advances the actuators (each controlled valve towards its command), finds the open
//! branches, and then, as the two-branch model does: with every branch blocked the strut-side
//! oil is compressed (or separates, [`crate::strut::cavity`]); otherwise the [flow
//! split](super::split) gives the strut pressure and each branch's flow, and the column
//! separates at `p_c` where the accumulators would have to deliver more than the restrictions
//! pass. The last open branch receives the rest of the displaced oil, so that
//! `sum_i V_rec,i + V_stored - V_cavity = V_displaced` holds to rounding.

use super::branch::BuiltBranch;
use super::element::{build, Actuator, MAX_ACTUATORS};
use super::{CircuitParams, Coil, Restriction, MAX_BRANCHES};
use crate::accumulator::{Accumulator, GasSpring, GasState};
use crate::error::{ConfigError, StepError};
use crate::params::Parameters;
use crate::strut::cavity;
use crate::strut::cylinder::{Cylinder, CylinderState};
use crate::strut::{BranchOutput, StepOutput, StrutInput};
use crate::valve::ValveMap;

/// A strut built from a circuit description.
#[derive(Debug, Clone)]
pub struct CircuitStrut {
    pub(crate) name: String,
    pub(crate) cylinder: Cylinder,
    pub(crate) branches: Vec<BuiltBranch>,
    pub(crate) actuators: Vec<Actuator>,
    pub(crate) coil: Option<Coil>,
    /// The maps of the proportional valves on commands 1 and 2.
    pub(crate) maps: Vec<ValveMap>,
    /// Largest command of each control, A.
    max_command_a: [f64; 2],
}

/// One branch's state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircuitBranchState {
    /// The accumulator's gas.
    pub gas: GasState,
    /// End flow of the last step, m3/s (positive into the accumulator).
    pub flow_m3_s: f64,
    /// Oil the accumulator has received since the start, m3.
    pub oil_received_m3: f64,
    /// Drop over the branch's restrictions, strut minus accumulator, Pa.
    pub drop_pa: f64,
}

/// State of a circuit strut: small `Copy` data owned by the caller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircuitState {
    pub(crate) cylinder: CylinderState,
    /// The branches (the first `n` of them).
    pub branches: [CircuitBranchState; MAX_BRANCHES],
    /// The actuators' states (damping current, A; a switched valve's opening, 0-1).
    pub actuators: [f64; MAX_ACTUATORS],
    /// Flow-split residual of the last step, Pa.
    pub equilibrium_error_pa: f64,
}

impl CircuitState {
    /// Simulated time, s.
    pub fn time_s(&self) -> f64 {
        self.cylinder.time_s
    }

    /// Strut pressure, Pa.
    pub fn p_strut_pa(&self) -> f64 {
        self.cylinder.p_strut_pa
    }

    /// Oil displaced by the piston since the start, m3.
    pub fn oil_displaced_m3(&self) -> f64 {
        self.cylinder.oil_displaced_m3
    }

    /// Oil held compressed in the strut while every branch blocks, m3.
    pub fn oil_stored_m3(&self) -> f64 {
        self.cylinder.oil_stored_m3
    }

    /// Cavity volume, m3.
    pub fn cavity_m3(&self) -> f64 {
        self.cylinder.cavity_m3
    }
}

impl CircuitStrut {
    /// Builds the circuit; `map` is the map of every proportional valve in it.
    pub fn new(p: &CircuitParams, map: &ValveMap) -> Result<Self, ConfigError> {
        Self::with_maps(p, &[map.clone(), map.clone()])
    }

    /// Builds the circuit; `maps[N - 1]` is the map of the proportional valves on command `N`
    /// (a proportional valve on a command without a map is refused).
    pub fn with_maps(p: &CircuitParams, maps: &[ValveMap]) -> Result<Self, ConfigError> {
        use crate::params::{OIL, STRUT};
        p.cylinder.validate(STRUT)?;
        p.oil.validate(OIL)?;
        let n = p.branches.len();
        if n == 0 || n > MAX_BRANCHES {
            return Err(ConfigError::Other(format!(
                "circuit {}: a strut has 1 to {MAX_BRANCHES} branches, not {n}",
                p.name
            )));
        }
        if !(p.oil_density_kg_m3.is_finite() && p.oil_density_kg_m3 > 0.0) {
            return Err(ConfigError::Other(format!(
                "circuit {}: oil_density_kg_m3 = {} must be finite and positive",
                p.name, p.oil_density_kg_m3
            )));
        }
        if let Some(c) = &p.coil {
            if !(c.rate_n_m.is_finite() && c.rate_n_m >= 0.0 && c.preload_n.is_finite()) {
                return Err(ConfigError::Other(format!(
                    "circuit {}: coil rate {} N/m and preload {} N must be finite, the rate not negative",
                    p.name, c.rate_n_m, c.preload_n
                )));
            }
        }
        let cylinder = Cylinder {
            area_m2: std::f64::consts::PI * p.cylinder.piston_diameter_m.powi(2) / 4.0,
            p_atm: p.cylinder.atmospheric_pressure_pa,
            kappa_strut_m3_pa: p.oil.strut_side_volume_m3 / p.oil.bulk_modulus_pa,
            p_cav_pa: p.oil.cavitation_pressure_pa,
            friction: p.friction.clone(),
        };
        let total_v0: f64 = p
            .branches
            .iter()
            .map(|b| b.accumulator.charge_volume_m3)
            .sum();
        let mut actuators = Vec::new();
        let mut branches = Vec::with_capacity(n);
        for (k, b) in p.branches.iter().enumerate() {
            let at = format!("circuit {}: branch {} ({})", p.name, k + 1, b.name);
            Restriction::Series(vec![b.path.clone()])
                .validate(&at)
                .map_err(ConfigError::Other)?;
            let acc = Accumulator::with_prefix(b.accumulator, &format!("{at}: accumulator"))?;
            if b.accumulator.charge_pressure_pa <= cylinder.p_atm {
                return Err(ConfigError::Other(format!(
                    "{at}: charge pressure {} Pa must be above the atmospheric pressure {} Pa",
                    b.accumulator.charge_pressure_pa, cylinder.p_atm
                )));
            }
            let path = build(
                &b.path,
                &at,
                p.oil_density_kg_m3,
                cylinder.area_m2,
                maps,
                &mut actuators,
            )?;
            branches.push(BuiltBranch {
                number: k + 1,
                name: b.name.clone(),
                path,
                spring: GasSpring::new(
                    acc,
                    p.oil.volume_m3 / p.oil.bulk_modulus_pa * b.accumulator.charge_volume_m3
                        / total_v0,
                ),
            });
        }
        let mut max_command_a = [0.0f64; 2];
        for a in &actuators {
            let c = a.control();
            max_command_a[c] = max_command_a[c].max(a.max_current_a());
        }
        Ok(Self {
            name: p.name.clone(),
            cylinder,
            branches,
            actuators,
            coil: p.coil,
            maps: maps.to_vec(),
            max_command_a,
        })
    }

    /// The circuit's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The map of its proportional valves on command 1 (command 2's when it has only those).
    pub fn map(&self) -> &ValveMap {
        &self.maps[0]
    }

    /// The coil beside the cylinder, if any.
    pub fn coil(&self) -> Option<&Coil> {
        self.coil.as_ref()
    }

    /// Number of branches.
    pub fn branch_count(&self) -> usize {
        self.branches.len()
    }

    /// Branch `k`'s name (0-based).
    pub fn branch_name(&self, k: usize) -> &str {
        &self.branches[k].name
    }

    /// Accumulator of branch `k` (0-based).
    pub fn accumulator(&self, k: usize) -> &Accumulator {
        &self.branches[k].spring.acc
    }

    /// Piston area, m2.
    pub fn area_m2(&self) -> f64 {
        self.cylinder.area_m2
    }

    /// Largest command of control `k` (0-based), A (0: nothing follows it).
    pub fn max_command_a(&self, k: usize) -> f64 {
        self.max_command_a[k]
    }

    /// Number of commands its valves follow (0, 1 or 2).
    pub fn controls(&self) -> usize {
        self.actuators
            .iter()
            .map(|a| a.control() + 1)
            .max()
            .unwrap_or(0)
    }

    /// The first proportional valve on command `k` (0-based), if any.
    fn proportional(&self, k: usize) -> Option<&crate::valve::Valve> {
        self.actuators.iter().find_map(|a| match a {
            Actuator::Proportional { valve, .. } if a.control() == k => Some(&**valve),
            _ => None,
        })
    }

    /// The physical command of command `k` (0-based) for the damping current `i_d`, A: a
    /// proportional valve's convention; a switched valve's command is its damping current
    /// (energised, more damping or a stiffer spring, at and above its pull-in current).
    pub fn command_for(&self, k: usize, damping_current_a: f64) -> f64 {
        self.proportional(k)
            .map_or(damping_current_a, |v| v.physical_current(damping_current_a))
    }

    /// The damping current of command `k` (0-based) at the physical command `i` (A): the
    /// inverse of [`CircuitStrut::command_for`].
    pub fn damping_current_for(&self, k: usize, i: f64) -> f64 {
        self.proportional(k).map_or(i, |v| v.damping_current(i))
    }

    /// The highest damping current of command `k` below blocking, A: a proportional valve's
    /// highest characterised current; for switched valves 0.8 of the largest command (above
    /// the pull-in current, energised).
    pub fn max_damping_current_a(&self, k: usize) -> f64 {
        self.proportional(k)
            .map_or(0.8 * self.max_command_a[k], |v| v.map().current_range().1)
    }

    /// Whether branch `k` passes flow in `state`.
    pub fn is_open(&self, state: &CircuitState, k: usize) -> bool {
        !self.branches[k].path.blocked(&state.actuators)
    }

    /// Energy stored in the strut, J: the gases' internal energy with the atmosphere's share
    /// `p_atm V_gas`, the oil's compression, the cavity's, and the coil's.
    pub fn stored_energy_j(&self, s: &CircuitState) -> f64 {
        let c = &self.cylinder;
        let mut e = cavity::strut_side_energy(
            s.cylinder.p_strut_pa,
            s.cylinder.oil_stored_m3,
            s.cylinder.cavity_m3,
            c.kappa_strut_m3_pa,
            c.p_atm,
            c.p_cav_pa,
        );
        for (k, b) in self.branches.iter().enumerate() {
            let g = &s.branches[k].gas;
            let dp = g.pressure_pa - c.p_atm;
            e += b.spring.acc.energy(g).0
                + c.p_atm * b.spring.acc.gas_volume_m3(g)
                + 0.5 * b.spring.kappa_m3_pa * dp * dp;
        }
        e + self
            .coil
            .map_or(0.0, |k| k.energy_j(s.cylinder.displacement_m))
    }

    /// Power dissipated in the restrictions over the last step's end, `sum_i dp_i Q_i`, W, and
    /// the heat flow to the surroundings, W.
    pub fn losses_w(&self, s: &CircuitState) -> (f64, f64) {
        let mut heat = 0.0;
        let mut valves = 0.0;
        for (k, b) in self.branches.iter().enumerate() {
            heat += b.spring.acc.energy(&s.branches[k].gas).1;
            valves += s.branches[k].drop_pa * s.branches[k].flow_m3_s;
        }
        (valves, heat)
    }

    pub(super) fn commands(&self, time_s: f64, input: &StrutInput) -> Result<[f64; 2], StepError> {
        Cylinder::check_kinematics(time_s, input)?;
        let c = [input.current_1_a, input.current_2_a];
        for k in 0..2 {
            let max = self.max_command_a[k];
            if !(c[k] >= 0.0 && c[k] <= max) {
                return Err(StepError::CurrentOutOfRange {
                    time_s,
                    valve: k + 1,
                    current_a: c[k],
                    max_a: max,
                });
            }
        }
        Ok(c)
    }

    /// Branch `k`'s outputs in state `s` (0-based).
    pub fn branch_output(&self, s: &CircuitState, k: usize) -> BranchOutput {
        let (b, st) = (&self.branches[k], &s.branches[k]);
        let g = &st.gas;
        let (internal, heat) = b.spring.acc.energy(g);
        BranchOutput {
            p_gas_pa: g.pressure_pa,
            t_gas_k: g.temperature_k,
            v_gas_m3: b.spring.acc.gas_volume_m3(g),
            dp_pa: st.drop_pa,
            q_m3_s: st.flow_m3_s,
            heat_loss_w: heat,
            gas_internal_energy_j: internal,
            oil_received_m3: st.oil_received_m3,
        }
    }

    /// The third and fourth branches' outputs in state `s` (zero for those it lacks).
    pub fn further_outputs(&self, s: &CircuitState) -> [BranchOutput; 2] {
        let mut out = [BranchOutput::default(); 2];
        for (k, o) in out.iter_mut().enumerate() {
            if k + 2 < self.branches.len() {
                *o = self.branch_output(s, k + 2);
            }
        }
        out
    }

    pub(super) fn output(
        &self,
        s: &CircuitState,
        input: &StrutInput,
    ) -> Result<StepOutput, StepError> {
        let c = &self.cylinder;
        let mut o = c.output(&s.cylinder, input);
        if let Some(coil) = &self.coil {
            o.force_n += coil.force_n(input.displacement_m);
        }
        o.current_cmd_2_a = input.current_2_a;
        let eff = |k: usize| {
            self.actuators
                .iter()
                .enumerate()
                .find_map(|(j, a)| match a {
                    Actuator::Proportional { valve, .. } if a.control() == k => {
                        Some(valve.physical_current(s.actuators[j]))
                    }
                    _ => None,
                })
                .unwrap_or(if k == 0 {
                    input.current_1_a
                } else {
                    input.current_2_a
                })
        };
        let mut further_w = 0.0;
        for (k, b) in self.branches.iter().enumerate() {
            let dp = s.branches[k].gas.pressure_pa - c.p_atm;
            o.oil_energy_j += 0.5 * b.spring.kappa_m3_pa * dp * dp;
            if k < 2 {
                o.set_branch(k, &self.branch_output(s, k));
            } else {
                further_w += s.branches[k].drop_pa * s.branches[k].flow_m3_s;
            }
        }
        o.current_eff_1_a = eff(0);
        if self.branches.len() > 1 {
            o.current_eff_2_a = eff(1);
        }
        o.equilibrium_error_pa = s.equilibrium_error_pa;
        o.split_force_with(further_w);
        o.check_finite(s.cylinder.time_s)?;
        for st in &s.branches[..self.branches.len()] {
            if !(st.gas.temperature_k.is_finite() && st.gas.pressure_pa.is_finite()) {
                return Err(StepError::NonFinite {
                    time_s: s.cylinder.time_s,
                    quantity: "circuit accumulator state".into(),
                    value: st.gas.pressure_pa,
                });
            }
        }
        Ok(o)
    }

    /// The oil received by each open branch when they share `displaced` m3 at rest (equal
    /// gas pressures).
    pub(super) fn rest_split(
        &self,
        time_s: f64,
        open: &[bool],
        displaced: f64,
    ) -> Result<[f64; MAX_BRANCHES], StepError> {
        let p_atm = self.cylinder.p_atm;
        let mut received = [0.0; MAX_BRANCHES];
        let mut failed = None;
        // the oil branch k holds at gas pressure P
        let held = |k: usize, p: f64, failed: &mut Option<StepError>| -> (f64, f64) {
            let b = &self.branches[k];
            let r = crate::solve::increasing_root(
                |r| match b.spring.equilibrium(r, p_atm) {
                    Ok(g) => (
                        g.pressure_pa - p,
                        g.pressure_pa / (b.spring.v0_m3 - r).max(1e-300),
                    ),
                    Err(crate::accumulator::AdvanceError::Bottoming { .. }) => (f64::INFINITY, 0.0),
                    Err(_) => (f64::NAN, 0.0),
                },
                0.0,
                1e-3 * b.spring.v0_m3,
                crate::solve::MonotoneOptions {
                    xtol: 1e-18,
                    rtol: 1e-15,
                    ..Default::default()
                },
            );
            match r {
                Ok(r) => (r.x, (b.spring.v0_m3 - r.x) / p),
                Err(_) => {
                    *failed = Some(StepError::Bottoming {
                        time_s,
                        accumulator: k + 1,
                        gas_volume_m3: 0.0,
                        reason: format!("no rest state at gas pressure {p} Pa"),
                    });
                    (f64::NAN, 0.0)
                }
            }
        };
        let p0 = self.branches[0].spring.acc.params().charge_pressure_pa;
        let r = crate::solve::increasing_root(
            |p| {
                let (mut sum, mut slope) = (-displaced, 0.0);
                for k in (0..self.branches.len()).filter(|&k| open[k]) {
                    let (r, s) = held(k, p, &mut failed);
                    received[k] = r;
                    sum += r;
                    slope += s;
                }
                (sum, slope)
            },
            p0,
            0.1 * p0,
            crate::solve::MonotoneOptions {
                xtol: 1e-6,
                rtol: 1e-15,
                ..Default::default()
            },
        );
        match (r, failed) {
            (Ok(_), _) => Ok(received),
            (Err(_), Some(e)) => Err(e),
            (Err(_), None) => Err(StepError::Bottoming {
                time_s,
                accumulator: 1,
                gas_volume_m3: 0.0,
                reason: format!(
                    "no equilibrium split of the displaced oil {displaced} m3 between the accumulators"
                ),
            }),
        }
    }
}
