//! Outputs of a strut step, and the one table of output names, units, branches and meanings
//! that the CSV writer, the plots, the FMU and the bindings read. Each column belongs to the
//! strut as a whole (branch 0) or to one branch (`_1`: valve 1 and accumulator 1; `_2`: the
//! second; `_3`, `_4`: a circuit's third and fourth branch, whose restrictions follow the two
//! commands and so have no current columns of their own); a strut with `n` branches has the
//! columns of branches `0..=n`, in table order ([`output_columns`], [`output_indices`]), chosen
//! by the table's branch and never by position. The third and fourth branches' columns come
//! last, so that the columns (and the FMU's value references) of one- and two-branch struts are
//! the ones they always were.

macro_rules! outputs {
    (
        step { $( $field:ident, $unit:literal, $branch:literal, $doc:literal; )* }
        further { $( $xfield:ident, $xunit:literal, $xbranch:literal, $xdoc:literal; )* }
    ) => {
        /// Every quantity of a step, for CSV rows, plots and bindings: the strut's and its first
        /// two branches' (fields of a branch the strut does not have are zero). A circuit's
        /// third and fourth branches are columns of the table too, read from the strut's state
        /// when a row is written ([`crate::strut::StrutModel::values`]), so that the step of
        /// every strut moves no more than it needs.
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        pub struct StepOutput {
            $( #[doc = concat!($doc, ", ", $unit, ".")] pub $field: f64, )*
        }

        /// Name, unit and meaning of each output column, in CSV order (all of them: a
        /// four-branch strut's); [`OUTPUT_BRANCH`] says which branch each belongs to.
        pub const OUTPUT_COLUMNS: &[(&str, &str, &str)] = &[
            $( (stringify!($field), $unit, $doc), )*
            $( (stringify!($xfield), $xunit, $xdoc), )*
        ];

        /// The number of [`StepOutput`]'s own columns, the first of [`OUTPUT_COLUMNS`].
        pub const STEP_COLUMNS: usize = [ $( stringify!($field), )* ].len();

        /// The branch each column of [`OUTPUT_COLUMNS`] belongs to: 0 the strut as a whole,
        /// `i` valve `i` and accumulator `i`.
        pub const OUTPUT_BRANCH: [usize; OUTPUT_COLUMNS.len()] = [ $( $branch, )* $( $xbranch, )* ];

        impl StepOutput {
            /// The values of its own columns, the first [`STEP_COLUMNS`] of [`OUTPUT_COLUMNS`].
            #[inline]
            pub fn values(&self) -> [f64; STEP_COLUMNS] {
                [ $( self.$field, )* ]
            }
        }
    };
}

outputs! {
    step {
    time_s, "s", 0, "simulated time";
    displacement_m, "m", 0, "relative displacement, negative in compression";
    velocity_m_s, "m/s", 0, "relative velocity, negative in compression";
    force_n, "N", 0, "strut force, negative when it resists compression";
    p_strut_pa, "Pa", 0, "oil pressure in the strut cylinder, absolute";
    p_gas_1_pa, "Pa", 1, "gas pressure of accumulator 1, absolute";
    t_gas_1_k, "K", 1, "gas temperature of accumulator 1";
    v_gas_1_m3, "m3", 1, "gas volume of accumulator 1";
    dp_valve_1_pa, "Pa", 1, "pressure drop across valve 1, strut minus accumulator";
    current_cmd_1_a, "A", 1, "current command of valve 1";
    current_eff_1_a, "A", 1, "effective current of valve 1 after its response delay";
    friction_n, "N", 0, "friction force";
    spring_force_n, "N", 0, "conservative part of the force: force - friction - damping force (the gas spring, -A (p_gas - p_atm) in the single layout, the flow-weighted gas pressure in the full one)";
    damping_force_n, "N", 0, "the force whose power is the valves' dissipation: F_d v = sum dp_i Q_i (-A dp_valve_1 in the single layout)";
    q_1_m3_s, "m3/s", 1, "flow through valve 1 into accumulator 1";
    valve_power_1_w, "W", 1, "power dissipated in valve 1, dp_valve_1 q_1 (never negative)";
    friction_power_w, "W", 0, "power dissipated by friction, friction v (never negative)";
    heat_loss_1_w, "W", 1, "heat flow from the gas of accumulator 1 to the surroundings, m c_v (T - T_s) / tau";
    gas_internal_energy_1_j, "J", 1, "internal energy of the gas of accumulator 1, m u(T, v) (real gas; arbitrary zero)";
    oil_energy_j, "J", 0, "energy stored in the oil: the accumulator oil's compression sum kappa_i (P_i - p_atm)^2 / 2, the strut-side column's while every valve blocks, the cavity's (p_atm - p_c) V_c";
    cavity_m3, "m3", 0, "volume of the cavity where the oil column has separated at the cavitation pressure (0 while the column is whole)";
    release_power_w, "W", 0, "power throttled away over the step in which a valve opens on a column shut in compressed: its excess energy V_s^2 / (2 kappa_s) + (p_ref - P) V_s over the step (0 otherwise)";
    p_gas_2_pa, "Pa", 2, "gas pressure of accumulator 2, absolute";
    t_gas_2_k, "K", 2, "gas temperature of accumulator 2";
    v_gas_2_m3, "m3", 2, "gas volume of accumulator 2";
    dp_valve_2_pa, "Pa", 2, "pressure drop across valve 2, strut minus accumulator";
    current_cmd_2_a, "A", 2, "current command of valve 2";
    current_eff_2_a, "A", 2, "effective current of valve 2 after its response delay";
    q_2_m3_s, "m3/s", 2, "flow through valve 2 into accumulator 2";
    valve_power_2_w, "W", 2, "power dissipated in valve 2, dp_valve_2 q_2 (never negative)";
    heat_loss_2_w, "W", 2, "heat flow from the gas of accumulator 2 to the surroundings";
    gas_internal_energy_2_j, "J", 2, "internal energy of the gas of accumulator 2, m u(T, v)";
    equilibrium_error_pa, "Pa", 2, "flow-split equilibrium error |(P1 + dp_V1) - (P2 + dp_V2)|";
    oil_displaced_m3, "m3", 0, "oil displaced by the piston since the start";
    oil_received_1_m3, "m3", 1, "oil received by accumulator 1 since the start";
    oil_received_2_m3, "m3", 2, "oil received by accumulator 2 since the start";
    oil_stored_m3, "m3", 0, "oil held compressed in the strut while every valve blocks";
    }
    // the third and fourth branches, in the order of `BranchOutput::columns`
    further {
    p_gas_3_pa, "Pa", 3, "gas pressure of accumulator 3, absolute";
    t_gas_3_k, "K", 3, "gas temperature of accumulator 3";
    v_gas_3_m3, "m3", 3, "gas volume of accumulator 3";
    dp_valve_3_pa, "Pa", 3, "pressure drop across branch 3's restrictions, strut minus accumulator";
    q_3_m3_s, "m3/s", 3, "flow through branch 3 into accumulator 3";
    valve_power_3_w, "W", 3, "power dissipated in branch 3's restrictions, dp_valve_3 q_3 (never negative)";
    heat_loss_3_w, "W", 3, "heat flow from the gas of accumulator 3 to the surroundings";
    gas_internal_energy_3_j, "J", 3, "internal energy of the gas of accumulator 3, m u(T, v)";
    oil_received_3_m3, "m3", 3, "oil received by accumulator 3 since the start";
    p_gas_4_pa, "Pa", 4, "gas pressure of accumulator 4, absolute";
    t_gas_4_k, "K", 4, "gas temperature of accumulator 4";
    v_gas_4_m3, "m3", 4, "gas volume of accumulator 4";
    dp_valve_4_pa, "Pa", 4, "pressure drop across branch 4's restrictions, strut minus accumulator";
    q_4_m3_s, "m3/s", 4, "flow through branch 4 into accumulator 4";
    valve_power_4_w, "W", 4, "power dissipated in branch 4's restrictions, dp_valve_4 q_4 (never negative)";
    heat_loss_4_w, "W", 4, "heat flow from the gas of accumulator 4 to the surroundings";
    gas_internal_energy_4_j, "J", 4, "internal energy of the gas of accumulator 4, m u(T, v)";
    oil_received_4_m3, "m3", 4, "oil received by accumulator 4 since the start";
    }
}

/// Number of the columns of branches `0..=branches`.
const fn count_columns(branches: usize) -> usize {
    let (mut n, mut i) = (0, 0);
    while i < OUTPUT_BRANCH.len() {
        if OUTPUT_BRANCH[i] <= branches {
            n += 1;
        }
        i += 1;
    }
    n
}

/// Number of output columns of a single-accumulator strut (the strut's and branch 1's).
pub const SINGLE_COLUMNS: usize = count_columns(1);

/// Indices into [`OUTPUT_COLUMNS`] of the columns of branches `0..=branches`, `N` of them.
const fn index_of<const N: usize>(branches: usize) -> [usize; N] {
    let mut out = [0; N];
    let (mut n, mut i) = (0, 0);
    while i < OUTPUT_BRANCH.len() {
        if OUTPUT_BRANCH[i] <= branches {
            out[n] = i;
            n += 1;
        }
        i += 1;
    }
    out
}

/// The columns at `index`.
const fn table_of<const N: usize>(
    index: [usize; N],
) -> [(&'static str, &'static str, &'static str); N] {
    let mut out = [("", "", ""); N];
    let mut n = 0;
    while n < N {
        out[n] = OUTPUT_COLUMNS[index[n]];
        n += 1;
    }
    out
}

const INDEX_1: [usize; count_columns(1)] = index_of(1);
const INDEX_2: [usize; count_columns(2)] = index_of(2);
const INDEX_3: [usize; count_columns(3)] = index_of(3);
const INDEX_4: [usize; count_columns(4)] = index_of(4);
const TABLE_1: [(&str, &str, &str); INDEX_1.len()] = table_of(INDEX_1);
const TABLE_2: [(&str, &str, &str); INDEX_2.len()] = table_of(INDEX_2);
const TABLE_3: [(&str, &str, &str); INDEX_3.len()] = table_of(INDEX_3);
const TABLE_4: [(&str, &str, &str); INDEX_4.len()] = table_of(INDEX_4);

/// The most branches the output table has columns for.
pub const OUTPUT_BRANCHES: usize = 4;

/// Velocity below which the damping force fades to zero, m/s: `F_d = P_v v / (v^2 + v_e^2)`
/// stays finite at rest, where the valves may still pass flow between the accumulators.
pub const DAMPING_FADE_M_S: f64 = 1e-5;

/// The output columns of a strut with `accumulators` accumulators (its branches', 1 to
/// [`OUTPUT_BRANCHES`]; more are clamped), in table order.
///
/// ```
/// use hydrostrut::strut::output_columns;
/// let single: Vec<&str> = output_columns(1).iter().map(|c| c.0).collect();
/// assert!(single.contains(&"oil_received_1_m3") && !single.contains(&"p_gas_2_pa"));
/// let three: Vec<&str> = output_columns(3).iter().map(|c| c.0).collect();
/// assert!(three.contains(&"p_gas_3_pa") && !three.contains(&"p_gas_4_pa"));
/// assert_eq!(output_columns(4).len(), hydrostrut::strut::OUTPUT_COLUMNS.len());
/// ```
pub fn output_columns(
    accumulators: usize,
) -> &'static [(&'static str, &'static str, &'static str)] {
    match accumulators {
        0 | 1 => &TABLE_1,
        2 => &TABLE_2,
        3 => &TABLE_3,
        _ => &TABLE_4,
    }
}

/// Where each of [`output_columns`]`(accumulators)` sits in [`OUTPUT_COLUMNS`] and in
/// [`StepOutput::values_with`] (the first two branches' also in [`StepOutput::values`]).
pub fn output_indices(accumulators: usize) -> &'static [usize] {
    match accumulators {
        0 | 1 => &INDEX_1,
        2 => &INDEX_2,
        3 => &INDEX_3,
        _ => &INDEX_4,
    }
}

/// One branch's outputs: what [`StepOutput`] holds for the first two branches and
/// [`StepOutput::values_with`] writes for the third and fourth.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BranchOutput {
    /// Gas pressure `P_i`, Pa.
    pub p_gas_pa: f64,
    /// Gas temperature `T_i`, K.
    pub t_gas_k: f64,
    /// Gas volume `V_i`, m3.
    pub v_gas_m3: f64,
    /// Drop across the branch's restrictions `dp_i`, Pa.
    pub dp_pa: f64,
    /// Flow into the accumulator `Q_i`, m3/s.
    pub q_m3_s: f64,
    /// Heat flow from the gas to the surroundings, W.
    pub heat_loss_w: f64,
    /// Internal energy of the gas, J.
    pub gas_internal_energy_j: f64,
    /// Oil received since the start, m3.
    pub oil_received_m3: f64,
}

/// The columns of one further branch, in the table's order.
const FURTHER: usize = 9;

impl BranchOutput {
    /// The power dissipated in the branch's restrictions, `dp_i Q_i`, W.
    #[inline]
    pub fn power_w(&self) -> f64 {
        self.dp_pa * self.q_m3_s
    }

    /// Its columns in the order of the table's third and fourth branches.
    fn columns(&self) -> [f64; FURTHER] {
        [
            self.p_gas_pa,
            self.t_gas_k,
            self.v_gas_m3,
            self.dp_pa,
            self.q_m3_s,
            self.power_w(),
            self.heat_loss_w,
            self.gas_internal_energy_j,
            self.oil_received_m3,
        ]
    }
}

impl StepOutput {
    /// Fills the dissipation columns and splits the force without friction into its
    /// dissipative and conservative parts, from the valve drops, flows and friction already set:
    ///
    /// `P_v = sum_i dp_i Q_i`, `F_d = P_v v / (v^2 + v_e^2)` (so that `F_d v = P_v` but at rest),
    /// `F_s = F - F_f - F_d`.
    ///
    /// Over any motion the work of `F_d` is the valves' dissipation (to the fade below
    /// [`DAMPING_FADE_M_S`]); in the single layout `F_d = -A dp_valve_1`, the paper's damping
    /// force.
    #[inline]
    pub(crate) fn split_force(&mut self) {
        self.valve_power_1_w = self.dp_valve_1_pa * self.q_1_m3_s;
        self.valve_power_2_w = self.dp_valve_2_pa * self.q_2_m3_s;
        self.friction_power_w = self.friction_n * self.velocity_m_s;
        let v = self.velocity_m_s;
        let power = self.valve_power_1_w + self.valve_power_2_w;
        self.finish_force(v, power);
    }

    /// As [`Self::split_force`], with the power `further_w` dissipated in a circuit's third
    /// and fourth branches.
    #[inline]
    pub(crate) fn split_force_with(&mut self, further_w: f64) {
        self.valve_power_1_w = self.dp_valve_1_pa * self.q_1_m3_s;
        self.valve_power_2_w = self.dp_valve_2_pa * self.q_2_m3_s;
        self.friction_power_w = self.friction_n * self.velocity_m_s;
        let v = self.velocity_m_s;
        let power = self.valve_power_1_w + self.valve_power_2_w + further_w;
        self.finish_force(v, power);
    }

    /// Writes branch `k`'s outputs (0 or 1).
    pub(crate) fn set_branch(&mut self, k: usize, b: &BranchOutput) {
        let f = if k == 0 {
            [
                &mut self.p_gas_1_pa,
                &mut self.t_gas_1_k,
                &mut self.v_gas_1_m3,
                &mut self.dp_valve_1_pa,
                &mut self.q_1_m3_s,
                &mut self.heat_loss_1_w,
                &mut self.gas_internal_energy_1_j,
                &mut self.oil_received_1_m3,
            ]
        } else {
            [
                &mut self.p_gas_2_pa,
                &mut self.t_gas_2_k,
                &mut self.v_gas_2_m3,
                &mut self.dp_valve_2_pa,
                &mut self.q_2_m3_s,
                &mut self.heat_loss_2_w,
                &mut self.gas_internal_energy_2_j,
                &mut self.oil_received_2_m3,
            ]
        };
        let v = [
            b.p_gas_pa,
            b.t_gas_k,
            b.v_gas_m3,
            b.dp_pa,
            b.q_m3_s,
            b.heat_loss_w,
            b.gas_internal_energy_j,
            b.oil_received_m3,
        ];
        for (f, v) in f.into_iter().zip(v) {
            *f = v;
        }
    }

    /// The values of every column of [`OUTPUT_COLUMNS`]: its own, then the third and fourth
    /// branches' `further` (zero for a strut without them).
    pub fn values_with(&self, further: &[BranchOutput; 2]) -> [f64; OUTPUT_COLUMNS.len()] {
        let mut out = [0.0; OUTPUT_COLUMNS.len()];
        out[..STEP_COLUMNS].copy_from_slice(&self.values());
        for (j, b) in further.iter().enumerate() {
            let at = STEP_COLUMNS + FURTHER * j;
            out[at..at + FURTHER].copy_from_slice(&b.columns());
        }
        out
    }

    /// `F_d` and `F_s` from the valves' power `P_v` at velocity `v`.
    #[inline]
    fn finish_force(&mut self, v: f64, power: f64) {
        self.damping_force_n = power * v / (v * v + DAMPING_FADE_M_S * DAMPING_FADE_M_S);
        self.spring_force_n = self.force_n - self.friction_n - self.damping_force_n;
    }

    /// The first output column whose value is not finite, as a step error at `time_s`.
    ///
    /// `sum_k 0 x_k` is 0 exactly when every `x_k` is finite (`0 inf` and `0 NaN` are NaN, and
    /// no sum of zeros overflows), so the common case is one branch-free pass; only a failure
    /// looks for the column.
    #[inline]
    pub fn check_finite(&self, time_s: f64) -> Result<(), crate::error::StepError> {
        let values = self.values();
        if values.iter().fold(0.0, |acc, v| acc + 0.0 * v) == 0.0 {
            return Ok(());
        }
        let k = values.iter().position(|v| !v.is_finite()).unwrap_or(0); // a non-finite value makes the sum NaN
        Err(crate::error::StepError::NonFinite {
            time_s,
            quantity: OUTPUT_COLUMNS[k].0.to_string(),
            value: values[k],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_further_branches_columns_follow_the_branch_outputs_order() {
        assert_eq!(OUTPUT_COLUMNS.len(), STEP_COLUMNS + 2 * FURTHER);
        let names = [
            "p_gas_{}_pa",
            "t_gas_{}_k",
            "v_gas_{}_m3",
            "dp_valve_{}_pa",
            "q_{}_m3_s",
            "valve_power_{}_w",
            "heat_loss_{}_w",
            "gas_internal_energy_{}_j",
            "oil_received_{}_m3",
        ];
        for j in 0..2 {
            for (i, n) in names.iter().enumerate() {
                let k = STEP_COLUMNS + FURTHER * j + i;
                assert_eq!(OUTPUT_COLUMNS[k].0, n.replace("{}", &(j + 3).to_string()));
                assert_eq!(OUTPUT_BRANCH[k], j + 3);
            }
        }
        assert!(OUTPUT_BRANCH[..STEP_COLUMNS].iter().all(|&b| b <= 2));
        let b = BranchOutput {
            dp_pa: 2.0,
            q_m3_s: 3.0,
            oil_received_m3: 7.0,
            ..Default::default()
        };
        let v = StepOutput::default().values_with(&[BranchOutput::default(), b]);
        assert_eq!(v[STEP_COLUMNS + FURTHER + 5], 6.0);
        assert_eq!(v[STEP_COLUMNS + FURTHER + 8], 7.0);
    }
}
